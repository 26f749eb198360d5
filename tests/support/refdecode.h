/* The reference decoders of the picture tests, outside isph: Python's zlib
 * through tests/support/pngdecode.py (inflate, CRC-32, PNG/APNG chunks and filters,
 * XML for SVG) and pngcheck when it is installed. Bytes go to a scratch file
 * in the temporary folder, named by the process and a counter. */
#ifndef ISPH_REFDECODE_H
#define ISPH_REFDECODE_H

#include <stddef.h>

/* 1 when python3 runs. */
int ref_have_python(void);
/* The decoded frames of a PNG or APNG: pixels of every frame concatenated
 * (malloc'ed, *rgb), the picture's size, the frame count and, per frame,
 * the delay in ms (delays, up to max_frames). 0 on success, else -1 with the
 * decoder's message in msg. */
int ref_png(const void *png, size_t n, unsigned char **rgb, size_t *len, int *width, int *height, int *frames,
            int *delays, int max_frames, char *msg, size_t msglen);
/* zlib.decompress of the stream (malloc'ed, *out); 0 or -1. */
int ref_inflate(const void *z, size_t n, unsigned char **out, size_t *len, char *msg, size_t msglen);
/* pngcheck on the file: 0 it passes, 1 it fails (msg holds its words), -1 not installed. */
int ref_pngcheck(const void *png, size_t n, char *msg, size_t msglen);
/* The SVG parsed as XML: the count of elements named tag, or -1 when it does not parse. */
int ref_svg_count(const void *svg, size_t n, const char *tag, char *msg, size_t msglen);

#endif
