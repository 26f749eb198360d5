/* LZ77 + Huffman deflate in a zlib stream (src/deflate.h). The window
 * and the chains follow the classic layout (Deutsch & Gailly, zlib 1.x;
 * RFC 1951 section 4): a window of 2 WSIZE bytes that slides down by WSIZE
 * when it fills, hash heads and back links of 16 bits, and matches at most
 * MAX_DIST back so that a slide never cuts one off. The symbols of a block
 * are kept until ISPH_DEFLATE_BLOCK of them are, then the block goes out
 * with the Huffman codes of its own symbol counts (RFC 1951 section 3.2.7),
 * or with the fixed codes when those cost fewer bits. */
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

size_t isph_deflate_work_bytes(void) { return 2u * WSIZE + 2u * HSIZE + 2u * WSIZE + 4u * ISPH_DEFLATE_BLOCK + 8u; }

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

/* ---- the symbols of a block ---------------------------------------------------- */

#define NLIT 286  /* literal/length codes 0..285 (256: end of block) */
#define NDIST 30  /* distance codes */
#define NCL 19    /* code-length codes */
#define MAX_BITS 15
#define MAX_CL_BITS 7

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

/* Canonical codes from code lengths (RFC 1951 section 3.2.2), bit-reversed
 * because Huffman codes go out most significant bit first. */
static void canonical(const unsigned char *len, int n, uint16_t *code) {
  unsigned count[MAX_BITS + 1], next[MAX_BITS + 1], c = 0;
  int k, b;
  for (b = 0; b <= MAX_BITS; b++) count[b] = 0;
  for (k = 0; k < n; k++) count[len[k]]++;
  count[0] = 0;
  for (b = 1; b <= MAX_BITS; b++) {
    c = (c + count[b - 1]) << 1;
    next[b] = c;
  }
  for (k = 0; k < n; k++) {
    unsigned v, r = 0;
    int i;
    if (!len[k]) {
      code[k] = 0;
      continue;
    }
    v = next[len[k]]++;
    for (i = 0; i < len[k]; i++) r |= ((v >> i) & 1u) << (len[k] - 1 - i);
    code[k] = (uint16_t)r;
  }
}

/* The fixed codes (RFC 1951 section 3.2.6), of all 288 literal/length
 * symbols (286 and 287 take part in the code but never occur) and 32
 * distances (30 and 31 likewise). */
static void fixed_codes(codes *c) {
  unsigned char ll[288], dl[32];
  uint16_t lc[288], dc[32];
  int k;
  for (k = 0; k < 288; k++) ll[k] = (unsigned char)(k < 144 ? 8 : k < 256 ? 9 : k < 280 ? 7 : 8);
  for (k = 0; k < 32; k++) dl[k] = 5;
  canonical(ll, 288, lc);
  canonical(dl, 32, dc);
  memcpy(c->llen, ll, NLIT);
  memcpy(c->lcode, lc, sizeof c->lcode);
  memcpy(c->dlen, dl, NDIST);
  memcpy(c->dcode, dc, sizeof c->dcode);
}

/* Huffman code lengths of at most `limit` bits for freq[0..n) (Huffman
 * 1952), deterministic: of equal weights the lower index merges first.
 * Fewer than two symbols used: symbols 0 and 1 get weight 1 as well, so
 * the code is complete (one bit each, as zlib does). Lengths beyond the
 * limit are folded back as JPEG's Annex K.3 does (ISO/IEC 10918-1): a pair
 * of leaves at the deepest level becomes one leaf a level up and one leaf
 * replaces a shallower one, keeping Kraft's sum; the most frequent symbols
 * get the shortest of the resulting lengths. */
static void huffman(const uint32_t *freq_in, int n, int limit, unsigned char *len) {
  uint32_t freq[NLIT], weight[2 * NLIT];
  int parent[2 * NLIT], alive[2 * NLIT], order[NLIT], bits[2 * NLIT], used = 0, nodes, k, i, depth;
  for (k = 0; k < n; k++) {
    freq[k] = freq_in[k];
    len[k] = 0;
    if (freq[k]) used++;
  }
  for (k = 0; used < 2 && k < n; k++)
    if (!freq[k]) {
      freq[k] = 1;
      used++;
    }
  nodes = 0;
  for (k = 0; k < n; k++)
    if (freq[k]) {
      weight[nodes] = freq[k];
      order[nodes] = k; /* leaf nodes[0..used) are symbols order[] */
      alive[nodes] = 1;
      parent[nodes] = -1;
      nodes++;
    }
  for (i = 0; i < used - 1; i++) { /* merge the two lightest live nodes */
    int a = -1, b = -1;
    for (k = 0; k < nodes; k++) {
      if (!alive[k]) continue;
      if (a < 0 || weight[k] < weight[a]) {
        b = a;
        a = k;
      } else if (b < 0 || weight[k] < weight[b]) {
        b = k;
      }
    }
    weight[nodes] = weight[a] + weight[b];
    alive[nodes] = 1;
    parent[nodes] = -1;
    alive[a] = alive[b] = 0;
    parent[a] = parent[b] = nodes;
    nodes++;
  }
  for (k = 0; k < 2 * NLIT; k++) bits[k] = 0;
  for (k = 0; k < used; k++) { /* leaf depths, counted per length */
    int q = k;
    depth = 0;
    while (parent[q] >= 0) {
      q = parent[q];
      depth++;
    }
    bits[depth]++;
  }
  for (i = 2 * NLIT - 1; i > limit; i--) /* fold the levels below the limit */
    while (bits[i] > 0) {
      int j = i - 2;
      while (bits[j] == 0) j--;
      bits[i] -= 2;
      bits[i - 1]++;
      bits[j + 1] += 2;
      bits[j]--;
    }
  /* the symbols by weight, heaviest first (stable: lower symbol first) */
  for (k = 1; k < used; k++) {
    int s = order[k], m = k;
    while (m > 0 && (freq[order[m - 1]] < freq[s] || (freq[order[m - 1]] == freq[s] && order[m - 1] > s))) {
      order[m] = order[m - 1];
      m--;
    }
    order[m] = s;
  }
  for (depth = 1, k = 0; depth <= limit; depth++)
    for (i = 0; i < bits[depth]; i++) len[order[k++]] = (unsigned char)depth;
}

static void send(isph_deflate *z, const uint16_t *code, const unsigned char *len, unsigned sym) {
  bits_out(z, code[sym], len[sym]);
}

/* The block's symbols with the codes c. */
static void send_symbols(isph_deflate *z, const codes *c) {
  unsigned k;
  for (k = 0; k < z->nsym; k++) {
    unsigned ll = z->sym_ll[k];
    if (ll < 256) {
      send(z, c->lcode, c->llen, ll);
    } else {
      unsigned len = ll - 256, dist = z->sym_dist[k];
      int lc = len_code(len), dc = dist_code(dist);
      send(z, c->lcode, c->llen, 257u + (unsigned)lc);
      bits_out(z, len - len_base[lc], len_extra[lc]);
      send(z, c->dcode, c->dlen, (unsigned)dc);
      bits_out(z, dist - dist_base[dc], dist_extra[dc]);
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
static void flush_block(isph_deflate *z, int final) {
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
  huffman(lf, NLIT, MAX_BITS, dyn.llen);
  huffman(df, NDIST, MAX_BITS, dyn.dlen);
  while (nlit > 257 && dyn.llen[nlit - 1] == 0) nlit--;
  while (ndist > 1 && dyn.dlen[ndist - 1] == 0) ndist--;
  memcpy(lens, dyn.llen, (size_t)nlit);
  memcpy(lens + nlit, dyn.dlen, (size_t)ndist);
  nr = rle(lens, nlit + ndist, rs, rx);
  for (i = 0; i < nr; i++) cf[rs[i]]++;
  huffman(cf, NCL, MAX_CL_BITS, cl);
  while (ncl > 4 && cl[cl_order[ncl - 1]] == 0) ncl--;
  dyn_bits = 14 + 3ul * (unsigned long)ncl + symbol_bits(lf, df, dyn.llen, dyn.dlen);
  for (i = 0; i < nr; i++) dyn_bits += cl[rs[i]] + (rs[i] >= 16 ? cl_extra[rs[i] - 16] : 0);
  fixed_codes(&fix);
  fix_bits = symbol_bits(lf, df, fix.llen, fix.dlen);
  if (fix_bits <= dyn_bits) {
    bits_out(z, (final ? 1u : 0u) | (1u << 1), 3); /* BTYPE 01: fixed codes */
    send_symbols(z, &fix);
  } else {
    bits_out(z, (final ? 1u : 0u) | (2u << 1), 3); /* BTYPE 10: dynamic codes */
    bits_out(z, (uint32_t)(nlit - 257), 5);
    bits_out(z, (uint32_t)(ndist - 1), 5);
    bits_out(z, (uint32_t)(ncl - 4), 4);
    for (i = 0; i < ncl; i++) bits_out(z, cl[cl_order[i]], 3);
    canonical(cl, NCL, ccode);
    for (i = 0; i < nr; i++) {
      send(z, ccode, cl, rs[i]);
      if (rs[i] >= 16) bits_out(z, rx[i], cl_extra[rs[i] - 16]);
    }
    canonical(dyn.llen, NLIT, dyn.lcode);
    canonical(dyn.dlen, NDIST, dyn.dcode);
    send_symbols(z, &dyn);
  }
  z->nsym = 0;
}

static void literal(isph_deflate *z, unsigned b) {
  z->sym_ll[z->nsym] = (uint16_t)b;
  z->sym_dist[z->nsym] = 0;
  if (++z->nsym == ISPH_DEFLATE_BLOCK) flush_block(z, 0);
}

static void match(isph_deflate *z, unsigned len, unsigned dist) {
  z->sym_ll[z->nsym] = (uint16_t)(256u + len);
  z->sym_dist[z->nsym] = (uint16_t)dist;
  if (++z->nsym == ISPH_DEFLATE_BLOCK) flush_block(z, 0);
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
  z->sym_ll = z->prev + WSIZE;
  z->sym_dist = z->sym_ll + ISPH_DEFLATE_BLOCK;
  z->window = (unsigned char *)(z->sym_dist + ISPH_DEFLATE_BLOCK);
  z->nsym = 0;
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
  flush_block(z, 1);
  if (z->nbits > 0) bits_out(z, 0, 8 - z->nbits);
  byte_out(z, (z->adler >> 24) & 0xFFu);
  byte_out(z, (z->adler >> 16) & 0xFFu);
  byte_out(z, (z->adler >> 8) & 0xFFu);
  byte_out(z, z->adler & 0xFFu);
  flush_out(z);
}
