/* Reading a binary state image (isph/state.h): the decoder that image.c's
 * reader and imagedec.c's verifier share. A file is opened checked (magic,
 * version, the header's ranges, its length and its checksum trailer) and
 * then read value by value in the image's little-endian layout; a short read
 * sets short_read and yields zeros, so a caller checks once at the end. */
#ifndef ISPH_IMAGEDEC_H
#define ISPH_IMAGEDEC_H

#include <stddef.h>
#include <stdint.h>

#include "isph/real.h"
#include "isph/status.h"
#include "port.h"

#define ISPH_IMAGE_HEAD_BYTES 28 /* magic, version, real bytes, n, n_fluid, models */

typedef struct isph_dec {
  isph_source src;
  const char *name;
  int short_read;
} isph_dec;

/* What the header says. */
typedef struct isph_head {
  uint32_t version, rb, n, nf, mask;
} isph_head;

void isph_dec_take(isph_dec *d, unsigned char *b, size_t n);
uint32_t isph_dec_get_u32(isph_dec *d);
uint64_t isph_dec_get_u64(isph_dec *d);
double isph_dec_get_f64(isph_dec *d);
float isph_dec_get_f32(isph_dec *d);
isph_real isph_dec_get_real(isph_dec *d);
void isph_dec_get_reals(isph_dec *d, isph_real *v, int n);
/* Bytes of the file a header describes (the layout of isph/state.h). */
uint64_t isph_dec_file_bytes(const isph_head *h);
/* Open name, read the header, check the length and the checksum, and reopen
 * positioned after the header: the file is whole and as written. */
isph_status isph_dec_open_checked(isph_dec *d, const char *name, isph_head *h, isph_error *err);

#endif
