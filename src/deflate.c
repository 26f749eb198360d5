/* LZ77 + Huffman deflate in a zlib stream (src/deflate.h). The window
 * and the chains follow the classic layout (Deutsch & Gailly, zlib 1.x;
 * RFC 1951 section 4): a window of 2 WSIZE bytes that slides down by WSIZE
 * when it fills, hash heads and back links of 16 bits, and matches at most
 * MAX_DIST back so that a slide never cuts one off. The symbols of a block
 * are kept until ISPH_DEFLATE_BLOCK of them are, then the block goes out
 * with the Huffman codes of its own symbol counts (RFC 1951 section 3.2.7),
 * or with the fixed codes when those cost fewer bits (src/deflateblock.c,
 * src/huffman.c). This file finds the symbols and frames the stream. */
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

size_t isph_deflate_work_bytes(void) { return 2u * WSIZE + 2u * HSIZE + 2u * WSIZE + 4u * ISPH_DEFLATE_BLOCK + 8u; }

static void literal(isph_deflate *z, unsigned b) {
  z->c.sym_ll[z->c.nsym] = (uint16_t)b;
  z->c.sym_dist[z->c.nsym] = 0;
  if (++z->c.nsym == ISPH_DEFLATE_BLOCK) isph_deflate_block(&z->c, 0);
}

static void match(isph_deflate *z, unsigned len, unsigned dist) {
  z->c.sym_ll[z->c.nsym] = (uint16_t)(256u + len);
  z->c.sym_dist[z->c.nsym] = (uint16_t)dist;
  if (++z->c.nsym == ISPH_DEFLATE_BLOCK) isph_deflate_block(&z->c, 0);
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
      literal(z, w[q]);
      z->pos++;
      continue;
    }
    len = longest(z, q, room, &dist);
    insert(z, q);
    if (len > 0 && len < LAZY_BELOW && room > MIN_MATCH) { /* lazy: one byte on a longer match? */
      unsigned d2 = 0, len2 = longest(z, q + 1, room - 1, &d2);
      if (len2 > len) {
        literal(z, w[q]);
        z->pos++;
        continue;
      }
    }
    if (len == 0) {
      literal(z, w[q]);
      z->pos++;
      continue;
    }
    match(z, len, dist);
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
  z->c.sym_ll = z->prev + WSIZE;
  z->c.sym_dist = z->c.sym_ll + ISPH_DEFLATE_BLOCK;
  z->window = (unsigned char *)(z->c.sym_dist + ISPH_DEFLATE_BLOCK);
  z->c.nsym = 0;
  memset(z->head, 0, 2u * HSIZE);
  memset(z->prev, 0, 2u * WSIZE);
  z->fill = z->pos = 0;
  z->c.bits = 0;
  z->c.nbits = 0;
  z->adler = 1;
  z->c.out = out;
  z->c.ctx = ctx;
  z->c.olen = 0;
  /* RFC 1950: CMF 0x78 (deflate, 32 KiB window), FLG 0x9C (FLEVEL 2, FCHECK: 0x789C % 31 == 0) */
  isph_deflate_byte(&z->c, 0x78);
  isph_deflate_byte(&z->c, 0x9C);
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
  isph_deflate_block(&z->c, 1);
  if (z->c.nbits > 0) isph_deflate_bits(&z->c, 0, 8 - z->c.nbits);
  isph_deflate_byte(&z->c, (z->adler >> 24) & 0xFFu);
  isph_deflate_byte(&z->c, (z->adler >> 16) & 0xFFu);
  isph_deflate_byte(&z->c, (z->adler >> 8) & 0xFFu);
  isph_deflate_byte(&z->c, z->adler & 0xFFu);
  isph_deflate_flush(&z->c);
}

