/* One deflate block out (src/deflateblock.h): the block's symbols counted,
 * Huffman codes of its own counts built (src/huffman.h), their lengths
 * run-length coded in front of it (RFC 1951 section 3.2.7), or the fixed
 * codes (section 3.2.6) when those cost fewer bits; and the bit output of
 * the stream. */
#include "deflateblock.h"

#include <string.h>

#include "huffman.h"

#define NLIT 286  /* literal/length codes 0..285 (256: end of block) */
#define NDIST 30  /* distance codes */
#define NCL 19    /* code-length codes */
#define MAX_CL_BITS 7

/* RFC 1951 section 3.2.5: length codes 257..285 and distance codes 0..29. */
static const uint16_t len_base[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                      31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
static const unsigned char len_extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                            2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
static const uint16_t dist_base[30] = {1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
                                       193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
static const unsigned char dist_extra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                             6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

void isph_deflate_flush(isph_deflate_coder *z) {
  if (z->olen) z->out(z->ctx, z->obuf, z->olen);
  z->olen = 0;
}

void isph_deflate_byte(isph_deflate_coder *z, unsigned b) {
  z->obuf[z->olen++] = (unsigned char)b;
  if (z->olen == sizeof z->obuf) isph_deflate_flush(z);
}

/* n bits of v, least significant first (RFC 1951 section 3.1.1). */
void isph_deflate_bits(isph_deflate_coder *z, uint32_t v, int n) {
  z->bits |= v << z->nbits;
  z->nbits += n;
  while (z->nbits >= 8) {
    isph_deflate_byte(z, z->bits & 0xFFu);
    z->bits >>= 8;
    z->nbits -= 8;
  }
}

static int len_code(unsigned len) {
  int c = 28;
  while (len_base[c] > len) c--;
  return c;
}

static int dist_code(unsigned dist) {
  int d = 29;
  while (dist_base[d] > dist) d--;
  return d;
}

/* The codes of one block: lengths and (reversed, ready to send) codes. */
typedef struct codes {
  unsigned char llen[NLIT], dlen[NDIST];
  uint16_t lcode[NLIT], dcode[NDIST];
} codes;

/* The fixed codes (RFC 1951 section 3.2.6), of all 288 literal/length
 * symbols (286 and 287 take part in the code but never occur) and 32
 * distances (30 and 31 likewise). */
static void fixed_codes(codes *c) {
  unsigned char ll[288], dl[32];
  uint16_t lc[288], dc[32];
  int k;
  for (k = 0; k < 288; k++) ll[k] = (unsigned char)(k < 144 ? 8 : k < 256 ? 9 : k < 280 ? 7 : 8);
  for (k = 0; k < 32; k++) dl[k] = 5;
  isph_huffman_canonical(ll, 288, lc);
  isph_huffman_canonical(dl, 32, dc);
  memcpy(c->llen, ll, NLIT);
  memcpy(c->lcode, lc, sizeof c->lcode);
  memcpy(c->dlen, dl, NDIST);
  memcpy(c->dcode, dc, sizeof c->dcode);
}

static void send(isph_deflate_coder *z, const uint16_t *code, const unsigned char *len, unsigned sym) {
  isph_deflate_bits(z, code[sym], len[sym]);
}

/* The block's symbols with the codes c. */
static void send_symbols(isph_deflate_coder *z, const codes *c) {
  unsigned k;
  for (k = 0; k < z->nsym; k++) {
    unsigned ll = z->sym_ll[k];
    if (ll < 256) {
      send(z, c->lcode, c->llen, ll);
    } else {
      unsigned len = ll - 256, dist = z->sym_dist[k];
      int lc = len_code(len), dc = dist_code(dist);
      send(z, c->lcode, c->llen, 257u + (unsigned)lc);
      isph_deflate_bits(z, len - len_base[lc], len_extra[lc]);
      send(z, c->dcode, c->dlen, (unsigned)dc);
      isph_deflate_bits(z, dist - dist_base[dc], dist_extra[dc]);
    }
  }
  send(z, c->lcode, c->llen, 256); /* end of block */
}

/* The run-length coded sequence of code lengths (RFC 1951 section 3.2.7:
 * 16 repeats the previous length 3-6 times, 17 a zero 3-10 times, 18 a zero
 * 11-138 times) into sym[] (code 0..18) and extra[] (the repeat's extra
 * bits); returns its length. */
static int rle(const unsigned char *len, int n, unsigned char *sym, unsigned char *extra) {
  int k = 0, m = 0;
  while (k < n) {
    int run = 1;
    while (k + run < n && len[k + run] == len[k]) run++;
    if (len[k] == 0 && run >= 3) {
      int r = run > 138 ? 138 : run;
      sym[m] = (unsigned char)(r >= 11 ? 18 : 17);
      extra[m++] = (unsigned char)(r >= 11 ? r - 11 : r - 3);
      k += r;
    } else if (len[k] != 0 && run >= 4) {
      int r = run - 1 > 6 ? 6 : run - 1;
      sym[m] = len[k];
      extra[m++] = 0;
      sym[m] = 16;
      extra[m++] = (unsigned char)(r - 3);
      k += 1 + r;
    } else {
      sym[m] = len[k];
      extra[m++] = 0;
      k++;
    }
  }
  return m;
}

static const unsigned char cl_order[NCL] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
static const unsigned char cl_extra[3] = {2, 3, 7}; /* extra bits of codes 16, 17, 18 */

/* The bits the block's symbols take with the code lengths ll, dl. */
static unsigned long symbol_bits(const uint32_t *lf, const uint32_t *df, const unsigned char *ll,
                                 const unsigned char *dl) {
  unsigned long b = 0;
  int k;
  for (k = 0; k < NLIT; k++) b += (unsigned long)lf[k] * (ll[k] + (k >= 257 ? len_extra[k - 257] : 0));
  for (k = 0; k < NDIST; k++) b += (unsigned long)df[k] * (dl[k] + dist_extra[k]);
  return b;
}

/* Send the symbols collected so far as one block (the last when final),
 * with its own Huffman codes or the fixed ones, whichever is shorter. */
void isph_deflate_block(isph_deflate_coder *z, int final) {
  uint32_t lf[NLIT], df[NDIST], cf[NCL];
  unsigned char lens[NLIT + NDIST], rs[NLIT + NDIST], rx[NLIT + NDIST], cl[NCL];
  codes dyn, fix;
  uint16_t ccode[NCL];
  unsigned long dyn_bits, fix_bits;
  unsigned k;
  int nlit = NLIT, ndist = NDIST, ncl = NCL, nr, i;
  for (i = 0; i < NLIT; i++) lf[i] = 0;
  for (i = 0; i < NDIST; i++) df[i] = 0;
  for (i = 0; i < NCL; i++) cf[i] = 0;
  for (k = 0; k < z->nsym; k++) {
    unsigned ll = z->sym_ll[k];
    if (ll < 256) {
      lf[ll]++;
    } else {
      lf[257 + len_code(ll - 256)]++;
      df[dist_code(z->sym_dist[k])]++;
    }
  }
  lf[256] = 1;
  isph_huffman_lengths(lf, NLIT, ISPH_HUFFMAN_MAX_BITS, dyn.llen);
  isph_huffman_lengths(df, NDIST, ISPH_HUFFMAN_MAX_BITS, dyn.dlen);
  while (nlit > 257 && dyn.llen[nlit - 1] == 0) nlit--;
  while (ndist > 1 && dyn.dlen[ndist - 1] == 0) ndist--;
  memcpy(lens, dyn.llen, (size_t)nlit);
  memcpy(lens + nlit, dyn.dlen, (size_t)ndist);
  nr = rle(lens, nlit + ndist, rs, rx);
  for (i = 0; i < nr; i++) cf[rs[i]]++;
  isph_huffman_lengths(cf, NCL, MAX_CL_BITS, cl);
  while (ncl > 4 && cl[cl_order[ncl - 1]] == 0) ncl--;
  dyn_bits = 14 + 3ul * (unsigned long)ncl + symbol_bits(lf, df, dyn.llen, dyn.dlen);
  for (i = 0; i < nr; i++) dyn_bits += cl[rs[i]] + (rs[i] >= 16 ? cl_extra[rs[i] - 16] : 0);
  fixed_codes(&fix);
  fix_bits = symbol_bits(lf, df, fix.llen, fix.dlen);
  if (fix_bits <= dyn_bits) {
    isph_deflate_bits(z, (final ? 1u : 0u) | (1u << 1), 3); /* BTYPE 01: fixed codes */
    send_symbols(z, &fix);
  } else {
    isph_deflate_bits(z, (final ? 1u : 0u) | (2u << 1), 3); /* BTYPE 10: dynamic codes */
    isph_deflate_bits(z, (uint32_t)(nlit - 257), 5);
    isph_deflate_bits(z, (uint32_t)(ndist - 1), 5);
    isph_deflate_bits(z, (uint32_t)(ncl - 4), 4);
    for (i = 0; i < ncl; i++) isph_deflate_bits(z, cl[cl_order[i]], 3);
    isph_huffman_canonical(cl, NCL, ccode);
    for (i = 0; i < nr; i++) {
      send(z, ccode, cl, rs[i]);
      if (rs[i] >= 16) isph_deflate_bits(z, rx[i], cl_extra[rs[i] - 16]);
    }
    isph_huffman_canonical(dyn.llen, NLIT, dyn.lcode);
    isph_huffman_canonical(dyn.dlen, NDIST, dyn.dcode);
    send_symbols(z, &dyn);
  }
  z->nsym = 0;
}
