/* The block coder and bit output of the deflate compressor (src/deflate.h),
 * below it: src/deflate.c finds the LZ77 symbols of a block and puts them
 * here, src/deflateblock.c codes them. */
#ifndef ISPH_DEFLATEBLOCK_H
#define ISPH_DEFLATEBLOCK_H

#include <stddef.h>
#include <stdint.h>

typedef void (*isph_deflate_out)(void *ctx, const unsigned char *bytes, size_t n);

/* The symbols of the block being collected and the stream's bit output. */
typedef struct isph_deflate_coder {
  uint16_t *sym_ll;        /* the block's symbols: a literal byte, or 256 + a match's length */
  uint16_t *sym_dist;      /* a match's distance (0 for a literal) */
  unsigned nsym;           /* symbols in the block */
  uint32_t bits;           /* bits not yet output, first at bit 0 */
  int nbits;
  isph_deflate_out out;
  void *ctx;
  unsigned char obuf[256]; /* output collected for the callback */
  unsigned olen;
} isph_deflate_coder;

/* The collected output to the callback. */
void isph_deflate_flush(isph_deflate_coder *z);
/* One byte out (the bits pending must be whole bytes). */
void isph_deflate_byte(isph_deflate_coder *z, unsigned b);
/* n bits of v, least significant first (RFC 1951 section 3.1.1). */
void isph_deflate_bits(isph_deflate_coder *z, uint32_t v, int n);
/* The z->nsym symbols collected as one block (the last when final), with
 * their own Huffman codes or the fixed ones, whichever is shorter; then no
 * symbols are left. */
void isph_deflate_block(isph_deflate_coder *z, int final);

#endif
