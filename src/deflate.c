/* LZ77 + fixed-Huffman deflate in a zlib stream (src/deflate.h). The window
 * and the chains follow the classic layout (Deutsch & Gailly, zlib 1.x;
 * RFC 1951 section 4): a window of 2 WSIZE bytes that slides down by WSIZE
 * when it fills, hash heads and back links of 16 bits, and matches at most
 * MAX_DIST back so that a slide never cuts one off. */
#include "deflate.h"

#include <string.h>

#include "out_png.h" /* isph_png_adler32 */

#define WSIZE ISPH_DEFLATE_WSIZE
#define HBITS 15
#define HSIZE (1u << HBITS)
#define MIN_MATCH 3
#define MAX_MATCH 258
#define MIN_LOOKAHEAD (MAX_MATCH + MIN_MATCH + 1)
#define MAX_DIST (WSIZE - MIN_LOOKAHEAD)
#define LAZY_BELOW 32 /* a match this long or longer is taken without looking one byte on */

/* RFC 1951 section 3.2.5: length codes 257..285 and distance codes 0..29. */
static const uint16_t len_base[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                      31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
static const unsigned char len_extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                            2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
static const uint16_t dist_base[30] = {1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
                                       193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
static const unsigned char dist_extra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                             6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

size_t isph_deflate_work_bytes(void) { return 2u * WSIZE + 2u * HSIZE + 2u * WSIZE + 8u; }

static void flush_out(isph_deflate *z) {
  if (z->olen) z->out(z->ctx, z->obuf, z->olen);
  z->olen = 0;
}

static void byte_out(isph_deflate *z, unsigned b) {
  z->obuf[z->olen++] = (unsigned char)b;
  if (z->olen == sizeof z->obuf) flush_out(z);
}

/* n bits of v, least significant first (RFC 1951 section 3.1.1). */
static void bits_out(isph_deflate *z, uint32_t v, int n) {
  z->bits |= v << z->nbits;
  z->nbits += n;
  while (z->nbits >= 8) {
    byte_out(z, z->bits & 0xFFu);
    z->bits >>= 8;
    z->nbits -= 8;
  }
}

/* A Huffman code goes out most significant bit first: reversed. */
static void code_out(isph_deflate *z, uint32_t code, int n) {
  uint32_t r = 0;
  int k;
  for (k = 0; k < n; k++) r |= ((code >> k) & 1u) << (n - 1 - k);
  bits_out(z, r, n);
}

/* The fixed literal/length code of symbol 0..287 (RFC 1951 section 3.2.6). */
static void symbol_out(isph_deflate *z, unsigned sym) {
  if (sym < 144) code_out(z, 0x30u + sym, 8);
  else if (sym < 256) code_out(z, 0x190u + (sym - 144), 9);
  else if (sym < 280) code_out(z, sym - 256, 7);
  else code_out(z, 0xC0u + (sym - 280), 8);
}

static void match_out(isph_deflate *z, unsigned len, unsigned dist) {
  int c = 28, d = 29;
  while (len_base[c] > len) c--;
  symbol_out(z, 257u + (unsigned)c);
  bits_out(z, len - len_base[c], len_extra[c]);
  while (dist_base[d] > dist) d--;
  code_out(z, (uint32_t)d, 5);
  bits_out(z, dist - dist_base[d], dist_extra[d]);
}

static unsigned hash3(const unsigned char *p) {
  return (((unsigned)p[0] << 10) ^ ((unsigned)p[1] << 5) ^ p[2]) & (HSIZE - 1);
}

/* Enter position q (q + 2 < fill) into its chain. */
static void insert(isph_deflate *z, unsigned q) {
  unsigned h = hash3(z->window + q);
  z->prev[q & (WSIZE - 1)] = z->head[h];
  z->head[h] = (uint16_t)q;
}

/* The longest match for position q among its chain (q already inserted
 * or not: candidates must lie before q), at most `room` bytes. */
static unsigned longest(const isph_deflate *z, unsigned q, unsigned room, unsigned *dist) {
  const unsigned char *w = z->window;
  unsigned cand = z->head[hash3(w + q)], best = 0;
  int chain = ISPH_DEFLATE_CHAIN;
  if (room > MAX_MATCH) room = MAX_MATCH;
  if (room < MIN_MATCH) return 0;
  while (cand > 0 && chain-- > 0) {
    if (cand < q && q - cand <= MAX_DIST && w[cand + best] == w[q + best]) {
      unsigned k = 0;
      while (k < room && w[cand + k] == w[q + k]) k++;
      if (k > best) {
        best = k;
        *dist = q - cand;
        if (k == room) break;
      }
    }
    if (cand >= q || q - cand > MAX_DIST) break; /* older links are stale or too far */
    {
      unsigned next = z->prev[cand & (WSIZE - 1)];
      if (next >= cand) break; /* the chain wrapped into overwritten slots */
      cand = next;
    }
  }
  return best >= MIN_MATCH ? best : 0;
}

/* Code from z->pos while at least `keep` bytes lie ahead of it. */
static void code_window(isph_deflate *z, unsigned keep) {
  const unsigned char *w = z->window;
  while (z->fill - z->pos >= keep && z->pos < z->fill) {
    unsigned q = z->pos, room = z->fill - q, dist = 0, len, k;
    if (room < MIN_MATCH) {
      symbol_out(z, w[q]);
      z->pos++;
      continue;
    }
    len = longest(z, q, room, &dist);
    insert(z, q);
    if (len > 0 && len < LAZY_BELOW && room > MIN_MATCH) { /* lazy: one byte on a longer match? */
      unsigned d2 = 0, len2 = longest(z, q + 1, room - 1, &d2);
      if (len2 > len) {
        symbol_out(z, w[q]);
        z->pos++;
        continue;
      }
    }
    if (len == 0) {
      symbol_out(z, w[q]);
      z->pos++;
      continue;
    }
    match_out(z, len, dist);
    for (k = 1; k < len; k++)
      if (q + k + 2 < z->fill) insert(z, q + k);
    z->pos += len;
  }
}

/* Drop the oldest WSIZE bytes: positions move down by WSIZE, links to
 * dropped bytes become "none". */
static void slide(isph_deflate *z) {
  unsigned k;
  memmove(z->window, z->window + WSIZE, WSIZE);
  z->fill -= WSIZE;
  z->pos -= WSIZE;
  for (k = 0; k < HSIZE; k++) z->head[k] = (uint16_t)(z->head[k] >= WSIZE ? z->head[k] - WSIZE : 0);
  for (k = 0; k < WSIZE; k++) z->prev[k] = (uint16_t)(z->prev[k] >= WSIZE ? z->prev[k] - WSIZE : 0);
}

void isph_deflate_begin(isph_deflate *z, void *work, isph_deflate_out out, void *ctx) {
  unsigned char *p = (unsigned char *)work;
  p += (8u - (unsigned)((uintptr_t)p & 7u)) & 7u;
  z->head = (uint16_t *)(void *)p;
  z->prev = z->head + HSIZE;
  z->window = (unsigned char *)(z->prev + WSIZE);
  memset(z->head, 0, 2u * HSIZE);
  memset(z->prev, 0, 2u * WSIZE);
  z->fill = z->pos = 0;
  z->bits = 0;
  z->nbits = 0;
  z->adler = 1;
  z->out = out;
  z->ctx = ctx;
  z->olen = 0;
  /* RFC 1950: CMF 0x78 (deflate, 32 KiB window), FLG 0x9C (FLEVEL 2, FCHECK: 0x789C % 31 == 0) */
  byte_out(z, 0x78);
  byte_out(z, 0x9C);
  bits_out(z, 1u | (1u << 1), 3); /* BFINAL = 1, BTYPE = 01: fixed Huffman codes */
}

void isph_deflate_put(isph_deflate *z, const void *bytes, size_t n) {
  const unsigned char *p = (const unsigned char *)bytes;
  z->adler = isph_png_adler32(z->adler, p, n);
  while (n > 0) {
    size_t k = 2u * WSIZE - z->fill;
    if (k > n) k = n;
    memcpy(z->window + z->fill, p, k);
    z->fill += (unsigned)k;
    p += k;
    n -= k;
    code_window(z, MIN_LOOKAHEAD);
    if (z->fill == 2u * WSIZE) slide(z);
  }
}

void isph_deflate_end(isph_deflate *z) {
  code_window(z, 0);
  symbol_out(z, 256); /* end of block */
  if (z->nbits > 0) bits_out(z, 0, 8 - z->nbits);
  byte_out(z, (z->adler >> 24) & 0xFFu);
  byte_out(z, (z->adler >> 16) & 0xFFu);
  byte_out(z, (z->adler >> 8) & 0xFFu);
  byte_out(z, z->adler & 0xFFu);
  flush_out(z);
}
