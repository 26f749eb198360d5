/* Huffman codes for the deflate writer (src/huffman.h). */
#include "huffman.h"

#define NSYM ISPH_HUFFMAN_MAX_SYMBOLS

/* Canonical codes from code lengths (RFC 1951 section 3.2.2), bit-reversed
 * because Huffman codes go out most significant bit first. */
void isph_huffman_canonical(const unsigned char *len, int n, uint16_t *code) {
  unsigned count[ISPH_HUFFMAN_MAX_BITS + 1], next[ISPH_HUFFMAN_MAX_BITS + 1], c = 0;
  int k, b;
  for (b = 0; b <= ISPH_HUFFMAN_MAX_BITS; b++) count[b] = 0;
  for (k = 0; k < n; k++) count[len[k]]++;
  count[0] = 0;
  for (b = 1; b <= ISPH_HUFFMAN_MAX_BITS; b++) {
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

/* Huffman code lengths of at most `limit` bits for freq[0..n) (Huffman
 * 1952), deterministic: of equal weights the lower index merges first.
 * Fewer than two symbols used: symbols 0 and 1 get weight 1 as well, so
 * the code is complete (one bit each, as zlib does). Lengths beyond the
 * limit are folded back as JPEG's Annex K.3 does (ISO/IEC 10918-1): a pair
 * of leaves at the deepest level becomes one leaf a level up and one leaf
 * replaces a shallower one, keeping Kraft's sum; the most frequent symbols
 * get the shortest of the resulting lengths. */
void isph_huffman_lengths(const uint32_t *freq_in, int n, int limit, unsigned char *len) {
  uint32_t freq[NSYM], weight[2 * NSYM];
  int parent[2 * NSYM], alive[2 * NSYM], order[NSYM], bits[2 * NSYM], used = 0, nodes, k, i, depth;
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
  for (k = 0; k < 2 * NSYM; k++) bits[k] = 0;
  for (k = 0; k < used; k++) { /* leaf depths, counted per length */
    int q = k;
    depth = 0;
    while (parent[q] >= 0) {
      q = parent[q];
      depth++;
    }
    bits[depth]++;
  }
  for (i = 2 * NSYM - 1; i > limit; i--) /* fold the levels below the limit */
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
