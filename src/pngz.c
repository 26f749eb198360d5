/* PNG with filtered scanlines and deflate (src/pngz.h). Sources: PNG
 * (ISO/IEC 15948:2003) sections 5 (chunks), 9 (filters), 12.8 (filter
 * choice); zlib (RFC 1950). */
#include "pngz.h"

#include "deflate.h"
#include "out_png.h"

void isph_pngz_be32(unsigned char *p, uint32_t v) {
  p[0] = (unsigned char)(v >> 24);
  p[1] = (unsigned char)(v >> 16);
  p[2] = (unsigned char)(v >> 8);
  p[3] = (unsigned char)v;
}

void isph_pngz_chunk(isph_writer *w, const char type[4], const unsigned char *data, uint32_t len) {
  unsigned char b[4];
  uint32_t crc = isph_png_crc32(0, type, 4);
  if (len > 0) crc = isph_png_crc32(crc, data, len);
  isph_pngz_be32(b, len);
  isph_writer_bytes(w, b, 4);
  isph_writer_bytes(w, type, 4);
  if (len > 0) isph_writer_bytes(w, data, len);
  isph_pngz_be32(b, crc);
  isph_writer_bytes(w, b, 4);
}

void isph_pngz_head(isph_writer *w, int width, int height) {
  static const unsigned char signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  unsigned char b[13];
  isph_writer_bytes(w, signature, 8);
  isph_pngz_be32(b, (uint32_t)width);
  isph_pngz_be32(b + 4, (uint32_t)height);
  b[8] = 8;  /* bit depth */
  b[9] = 2;  /* colour type: truecolour RGB */
  b[10] = 0; /* compression: deflate */
  b[11] = 0; /* filter method 0 (five filter types) */
  b[12] = 0; /* no interlace */
  isph_pngz_chunk(w, "IHDR", b, 13);
}

/* ---- filters (PNG section 9.2), 3 bytes per pixel ----------------------- */

static int iabs(int v) { return v < 0 ? -v : v; }

/* Paeth (1991) predictor: of left a, up b and up-left c, the one nearest a + b - c. */
static int paeth(int a, int b, int c) {
  int p = a + b - c, pa = iabs(p - a), pb = iabs(p - b), pc = iabs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

/* Row `cur` filtered by `type` into out (n >= 3 bytes; `up` is the row
 * above, NULL on the first: then it reads as zeros). The first pixel, which
 * has no left neighbour, is done apart, so the loops have no tests. */
static void filter_row(int type, const unsigned char *cur, const unsigned char *up, size_t n, unsigned char *out) {
  size_t k;
  if (type == 0 || (type == 2 && !up)) { /* None, or Up on the first row */
    for (k = 0; k < n; k++) out[k] = cur[k];
    return;
  }
  if (type == 2) { /* Up */
    for (k = 0; k < n; k++) out[k] = (unsigned char)(cur[k] - up[k]);
    return;
  }
  for (k = 0; k < 3; k++) /* left neighbour a = 0 (and up-left c = 0) */
    out[k] = (unsigned char)(cur[k] - (type == 1 ? 0 : type == 3 ? (up ? up[k] : 0) / 2 : (up ? up[k] : 0)));
  if (type == 1 || (type == 4 && !up)) { /* Sub; Paeth with b = c = 0 predicts a */
    for (k = 3; k < n; k++) out[k] = (unsigned char)(cur[k] - cur[k - 3]);
  } else if (type == 3 && !up) {
    for (k = 3; k < n; k++) out[k] = (unsigned char)(cur[k] - cur[k - 3] / 2);
  } else if (type == 3) { /* Average */
    for (k = 3; k < n; k++) out[k] = (unsigned char)(cur[k] - (cur[k - 3] + up[k]) / 2);
  } else { /* Paeth */
    for (k = 3; k < n; k++) out[k] = (unsigned char)(cur[k] - paeth(cur[k - 3], up[k], up[k - 3]));
  }
}

/* Sum of the filtered bytes read as signed, |-128..127|. */
static unsigned long magnitude(const unsigned char *f, size_t n) {
  unsigned long sum = 0;
  size_t k;
  for (k = 0; k < n; k++) sum += (unsigned long)(f[k] < 128 ? f[k] : 256 - f[k]);
  return sum;
}

/* The row filtered by the type of the five whose bytes have the smallest
 * sum of magnitudes (the first of equal sums): rows[0] and rows[1] hold a
 * filter type and n bytes each; returns the one that holds the choice. */
static unsigned char *choose(const unsigned char *cur, const unsigned char *up, size_t n, unsigned char *rows[2]) {
  unsigned long least = 0;
  int type, best = 0, trial = 1;
  for (type = 0; type < 5; type++) {
    unsigned long sum;
    filter_row(type, cur, up, n, rows[trial] + 1);
    sum = magnitude(rows[trial] + 1, n);
    if (type == 0 || sum < least) {
      least = sum;
      rows[trial][0] = (unsigned char)type;
      best = trial;
      trial = 1 - trial;
    }
  }
  return rows[best];
}

/* ---- IDAT chunks of the compressed stream ------------------------------- */

typedef struct idat_sink {
  isph_writer *w;
  unsigned char *buf; /* ISPH_PNGZ_IDAT bytes */
  uint32_t len;
} idat_sink;

static void idat_put(void *ctx, const unsigned char *bytes, size_t n) {
  idat_sink *s = (idat_sink *)ctx;
  while (n > 0) {
    size_t k = ISPH_PNGZ_IDAT - s->len;
    if (k > n) k = n;
    {
      size_t i;
      for (i = 0; i < k; i++) s->buf[s->len + i] = bytes[i];
    }
    s->len += (uint32_t)k;
    bytes += k;
    n -= k;
    if (s->len == ISPH_PNGZ_IDAT) {
      isph_pngz_chunk(s->w, "IDAT", s->buf, s->len);
      s->len = 0;
    }
  }
}

size_t isph_pngz_work_bytes(int width) {
  return isph_deflate_work_bytes() + ISPH_PNGZ_IDAT + 2u * (1u + 3u * (size_t)(width > 0 ? width : 0));
}

isph_status isph_pngz_write(isph_writer *w, const unsigned char *rgb, int width, int height, void *work,
                            size_t work_bytes, isph_error *err) {
  isph_deflate z;
  idat_sink sink;
  unsigned char *rows[2];
  size_t n = 3u * (size_t)width;
  int j;
  if (!rgb || !work || width < 1 || height < 1 || width > ISPH_PNG_MAX_SIDE || height > ISPH_PNG_MAX_SIDE ||
      work_bytes < isph_pngz_work_bytes(width))
    return isph_error_set(err, ISPH_E_ARG,
                          "png: image of %d x %d pixels with %lu bytes of work memory (need 1..ISPH_PNG_MAX_SIDE=%d "
                          "per side, a pixel buffer and isph_pngz_work_bytes = %lu bytes)",
                          width, height, (unsigned long)work_bytes, ISPH_PNG_MAX_SIDE,
                          (unsigned long)isph_pngz_work_bytes(width > 0 ? width : 1));
  sink.w = w;
  sink.buf = (unsigned char *)work + isph_deflate_work_bytes();
  sink.len = 0;
  isph_pngz_head(w, width, height);
  isph_deflate_begin(&z, work, idat_put, &sink);
  rows[0] = sink.buf + ISPH_PNGZ_IDAT;
  rows[1] = rows[0] + n + 1;
  for (j = 0; j < height; j++) {
    const unsigned char *cur = rgb + (size_t)j * n, *up = j > 0 ? cur - n : NULL;
    isph_deflate_put(&z, choose(cur, up, n, rows), n + 1);
  }
  isph_deflate_end(&z);
  if (sink.len > 0) isph_pngz_chunk(w, "IDAT", sink.buf, sink.len);
  isph_pngz_chunk(w, "IEND", NULL, 0);
  return ISPH_OK;
}
