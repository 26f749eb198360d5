/* A zlib stream compressor (RFC 1950 framing, RFC 1951 deflate) for the PNG
 * writer: LZ77 over a 32 KiB window with hash chains and one-step lazy
 * matching, in blocks of ISPH_DEFLATE_BLOCK symbols, each coded with the
 * Huffman codes of its own symbol counts (RFC 1951 section 3.2.7: the code
 * lengths sent run-length coded in front of the block) or with the fixed
 * codes (section 3.2.6) when that is shorter (small inputs). Deterministic:
 * the same input gives the same bytes on every platform (the first longest
 * match in chain order wins; of equal symbol counts the lower symbol gets
 * the shorter code).
 *
 * Streaming: bytes go in through isph_deflate_put in pieces of any size and
 * compressed bytes come out through the callback. The state keeps pointers
 * into caller-owned work memory of isph_deflate_work_bytes() bytes (any
 * alignment); nothing here allocates. */
#ifndef ISPH_DEFLATE_H
#define ISPH_DEFLATE_H

#include <stddef.h>
#include <stdint.h>

#include "deflateblock.h"

#define ISPH_DEFLATE_WSIZE 32768u /* the LZ77 window [bytes] (RFC 1951: at most 32768) */
#define ISPH_DEFLATE_CHAIN 64     /* hash-chain entries tried per position */
#define ISPH_DEFLATE_BLOCK 16384u /* symbols (literals and matches) of a block */

typedef struct isph_deflate {
  unsigned char *window; /* 2 WSIZE bytes: the history and the look-ahead */
  uint16_t *head;        /* newest window position of each 3-byte hash, 0 for none */
  uint16_t *prev;        /* the position before it with the same hash, by position mod WSIZE */
  unsigned fill;         /* bytes in the window */
  unsigned pos;          /* the next byte to code */
  uint32_t adler;        /* Adler-32 of the input */
  isph_deflate_coder c;  /* the block's symbols and the bit output (src/deflateblock.h) */
} isph_deflate;

/* Bytes of work memory a compressor needs (alignment slack included). */
size_t isph_deflate_work_bytes(void);
/* Start a stream: the zlib header goes out. */
void isph_deflate_begin(isph_deflate *z, void *work, isph_deflate_out out, void *ctx);
void isph_deflate_put(isph_deflate *z, const void *bytes, size_t n);
/* Code the rest, the last block and the Adler-32 trailer. */
void isph_deflate_end(isph_deflate *z);

#endif
