/* Huffman codes of the deflate writer (src/deflateblock.c): code lengths
 * limited to a number of bits, built deterministically from symbol counts,
 * and the canonical codes of given lengths (RFC 1951 section 3.2.2).
 * Nothing here allocates. */
#ifndef ISPH_HUFFMAN_H
#define ISPH_HUFFMAN_H

#include <stdint.h>

#define ISPH_HUFFMAN_MAX_SYMBOLS 286 /* symbols of one code (deflate's literal/length alphabet) */
#define ISPH_HUFFMAN_MAX_BITS 15     /* the longest code (RFC 1951) */

/* Code lengths len[0..n) of at most limit bits (<= ISPH_HUFFMAN_MAX_BITS)
 * for the counts freq[0..n), n <= ISPH_HUFFMAN_MAX_SYMBOLS; 0 for an unused
 * symbol. */
void isph_huffman_lengths(const uint32_t *freq, int n, int limit, unsigned char *len);
/* The canonical codes of the lengths len[0..n), bit-reversed, ready to be
 * sent least significant bit first (any n). */
void isph_huffman_canonical(const unsigned char *len, int n, uint16_t *code);

#endif
