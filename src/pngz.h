/* PNG files with compressed image data: every scanline filtered (PNG
 * section 9: the filter of the five with the smallest sum of absolute
 * differences, the heuristic of PNG section 12.8), the filtered lines in one
 * zlib stream (src/deflate.h) cut into IDAT chunks of ISPH_PNGZ_IDAT bytes.
 * 8-bit RGB like src/out_png.c, which writes the same pictures uncompressed
 * when no work memory is given. The work memory is the caller's
 * (isph_pngz_work_bytes, any alignment); nothing here allocates. The chunk
 * writer and the file header are shared with the animation (src/apng.h). */
#ifndef ISPH_PNGZ_H
#define ISPH_PNGZ_H

#include <stddef.h>
#include <stdint.h>

#include "isph/status.h"
#include "writer.h"

#define ISPH_PNGZ_IDAT 32768u /* bytes of compressed data per IDAT chunk */

/* Work memory for an image `width` pixels wide. */
size_t isph_pngz_work_bytes(int width);
/* The PNG file of the image (rgb: width*height*3 bytes, row 0 at the top):
 * signature, IHDR, IDAT chunks, IEND. ISPH_E_ARG on a bad size, a missing
 * buffer or too little work memory, before anything is written. */
isph_status isph_pngz_write(isph_writer *w, const unsigned char *rgb, int width, int height, void *work,
                            size_t work_bytes, isph_error *err);

/* One chunk: length, type, data, CRC-32 over type and data (PNG 5.3). */
void isph_pngz_chunk(isph_writer *w, const char type[4], const unsigned char *data, uint32_t len);
/* The 8-byte signature and the IHDR chunk of an 8-bit RGB image. */
void isph_pngz_head(isph_writer *w, int width, int height);
/* Big-endian 32-bit integer. */
void isph_pngz_be32(unsigned char *p, uint32_t v);

#endif
