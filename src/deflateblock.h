/* The block writer and bit output of the deflate compressor (src/deflate.h),
 * private to it: src/deflate.c finds the LZ77 symbols of a block,
 * src/deflateblock.c codes them. */
#ifndef ISPH_DEFLATEBLOCK_H
#define ISPH_DEFLATEBLOCK_H

#include "deflate.h"

/* The collected output to the callback. */
void isph_deflate_flush(isph_deflate *z);
/* One byte out (the bits pending must be whole bytes). */
void isph_deflate_byte(isph_deflate *z, unsigned b);
/* n bits of v, least significant first (RFC 1951 section 3.1.1). */
void isph_deflate_bits(isph_deflate *z, uint32_t v, int n);
/* The z->nsym symbols collected as one block (the last when final), with
 * their own Huffman codes or the fixed ones, whichever is shorter; then no
 * symbols are left. */
void isph_deflate_block(isph_deflate *z, int final);

#endif
