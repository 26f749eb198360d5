/* Animated PNG from PNG frames (src/apng.h). Source: APNG specification 1.0
 * (Mozilla, 2008): acTL (frames, plays) before the first IDAT; per frame an
 * fcTL (sequence number, size, offset, delay numerator / denominator,
 * dispose and blend operations), then its data: IDAT for the first frame,
 * fdAT (sequence number + the IDAT bytes) for the others; fcTL and fdAT
 * share one sequence counter from 0. */
#include "apng.h"

#include <stdarg.h>
#include <string.h>

#include "csvread.h"
#include "isph/params.h"
#include "isph/run.h"
#include "out_png.h"
#include "pngz.h"
#include "port.h"

#define PATH_MAX_LEN ISPH_RUN_PATH_MAX

static void fmt(char *buf, size_t n, const char *f, ...) {
  va_list ap;
  va_start(ap, f);
  isph_port_vformat(buf, n, f, ap);
  va_end(ap);
}

static void join(char *buf, const char *dir, const char *file) {
  if (!dir || !dir[0]) fmt(buf, PATH_MAX_LEN, "%s", file);
  else fmt(buf, PATH_MAX_LEN, "%s/%s", dir, file);
}

static uint32_t be32(const unsigned char *p) {
  return ((uint32_t)p[0] << 24) | ((uint32_t)p[1] << 16) | ((uint32_t)p[2] << 8) | p[3];
}

/* ---- one PNG frame, read chunk by chunk -------------------------------------- */

typedef struct png_in {
  isph_source src;
  const char *name;
  int open;
  unsigned char head[13]; /* its IHDR */
} png_in;

/* Exactly n bytes, or -1. */
static int read_all(png_in *f, void *bytes, size_t n) {
  unsigned char *p = (unsigned char *)bytes;
  while (n > 0) {
    long got = isph_port_source_read(&f->src, p, n);
    if (got <= 0) return -1;
    p += got;
    n -= (size_t)got;
  }
  return 0;
}

static isph_status damaged(png_in *f, const char *what, isph_error *err) {
  return isph_error_set(err, ISPH_E_INPUT, "animation: frame '%s': %s", f->name, what);
}

/* Open a frame and read its signature and IHDR. */
static isph_status png_open(png_in *f, const char *name, isph_error *err) {
  static const unsigned char signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  unsigned char b[8 + 8 + 13 + 4];
  f->name = name;
  f->open = 0;
  if (isph_port_source_open(&f->src, name) != 0)
    return isph_error_set(err, ISPH_E_INPUT, "animation: cannot read frame '%s' (written with --format png?)", name);
  f->open = 1;
  if (read_all(f, b, sizeof b) != 0 || memcmp(b, signature, 8) != 0 || be32(b + 8) != 13 ||
      memcmp(b + 12, "IHDR", 4) != 0)
    return damaged(f, "not a PNG file (no signature and IHDR)", err);
  if (isph_png_crc32(0, b + 12, 17) != be32(b + 29)) return damaged(f, "the IHDR's CRC does not match", err);
  memcpy(f->head, b + 16, 13);
  return ISPH_OK;
}

static void png_close(png_in *f) {
  if (f->open) isph_port_source_close(&f->src);
  f->open = 0;
}

typedef struct apng_out {
  isph_writer *w;
  uint32_t seq; /* the next sequence number */
} apng_out;

static void fctl(apng_out *o, const unsigned char *head, double delay) {
  unsigned char b[26];
  double ms = delay * 1000 + 0.5;
  unsigned num = ms < 1 ? 1u : ms > 65535 ? 65535u : (unsigned)ms;
  isph_pngz_be32(b, o->seq++);
  memcpy(b + 4, head, 8); /* width, height */
  memset(b + 12, 0, 8);   /* x, y offsets */
  b[20] = (unsigned char)(num >> 8);
  b[21] = (unsigned char)num;
  b[22] = 1000 >> 8; /* delay in milliseconds */
  b[23] = 1000 & 0xFF;
  b[24] = 0; /* dispose: none */
  b[25] = 0; /* blend: source (every frame covers the whole picture) */
  isph_pngz_chunk(o->w, "fcTL", b, 26);
}

/* Copy the frame's IDAT chunks to o (as IDAT when first, else as fdAT),
 * checking each chunk's CRC; other chunks are skipped. */
static isph_status copy_data(png_in *f, apng_out *o, int first, isph_error *err) {
  unsigned char b[8], chunk[1024];
  for (;;) {
    uint32_t len, crc_in, crc_out, left;
    int idat;
    if (read_all(f, b, 8) != 0) return damaged(f, "ends before its IEND chunk", err);
    len = be32(b);
    if (len > 0x7FFFFFFFu) return damaged(f, "a chunk longer than 2^31 bytes", err);
    if (memcmp(b + 4, "IEND", 4) == 0) return ISPH_OK;
    idat = memcmp(b + 4, "IDAT", 4) == 0;
    crc_in = isph_png_crc32(0, b + 4, 4);
    if (idat) { /* header of the copy: IDAT as it is, or fdAT = sequence number + data */
      unsigned char h[12];
      isph_pngz_be32(h, first ? len : len + 4);
      memcpy(h + 4, first ? "IDAT" : "fdAT", 4);
      isph_pngz_be32(h + 8, o->seq);
      isph_writer_bytes(o->w, h, first ? 8u : 12u);
      crc_out = isph_png_crc32(0, h + 4, first ? 4u : 8u);
      if (!first) o->seq++;
    } else {
      crc_out = 0;
    }
    for (left = len; left > 0;) {
      uint32_t k = left < sizeof chunk ? left : (uint32_t)sizeof chunk;
      if (read_all(f, chunk, k) != 0) return damaged(f, "ends inside a chunk", err);
      crc_in = isph_png_crc32(crc_in, chunk, k);
      if (idat) {
        crc_out = isph_png_crc32(crc_out, chunk, k);
        isph_writer_bytes(o->w, chunk, k);
      }
      left -= k;
    }
    if (read_all(f, b, 4) != 0 || be32(b) != crc_in) return damaged(f, "a chunk's CRC does not match", err);
    if (idat) {
      isph_pngz_be32(b, crc_out);
      isph_writer_bytes(o->w, b, 4);
    }
  }
}

/* ---- the index ------------------------------------------------------------------ */

/* The PNG of index row `text` ("frame,t,file") into name; 0 if not a row. */
static int frame_png(const char *dir, char *text, char *name) {
  char *f[4], *dot;
  if (isph_csv_split(text, f, 4) < 3 || strncmp(f[2], "frame_", 6) != 0) return 0;
  dot = strrchr(f[2], '.');
  if (dot) *dot = '\0';
  {
    char file[64];
    fmt(file, sizeof file, "%.50s.png", f[2]);
    join(name, dir, file);
  }
  return 1;
}

/* Count the frames of the index and read the first one's IHDR. */
static isph_status survey(const char *dir, const char *index, int *n, unsigned char head[13], isph_error *err) {
  char text[256], name[PATH_MAX_LEN];
  isph_lines r;
  long got;
  isph_status st = isph_lines_open(&r, index, NULL);
  *n = 0;
  if (st) return isph_error_set(err, ISPH_E_INPUT, "animation: cannot read %s (not the output folder of a run?)", index);
  while (!st && (got = isph_lines_next(&r, text, sizeof text)) != -1) {
    if (got < 0 || r.line == 1 || !frame_png(dir, text, name)) continue;
    if (*n == 0) {
      png_in f;
      st = png_open(&f, name, err);
      if (!st) memcpy(head, f.head, 13);
      png_close(&f);
    }
    (*n)++;
  }
  isph_lines_close(&r);
  if (!st && *n == 0) st = isph_error_set(err, ISPH_E_INPUT, "animation: %s lists no frames", index);
  return st;
}

static isph_status frames(const char *dir, const char *index, apng_out *o, const unsigned char head[13], int n,
                          double delay, isph_error *err) {
  char text[256], name[PATH_MAX_LEN];
  isph_lines r;
  long got;
  int k = 0;
  isph_status st = isph_lines_open(&r, index, err);
  while (!st && k < n && (got = isph_lines_next(&r, text, sizeof text)) != -1) {
    png_in f;
    if (got < 0 || r.line == 1 || !frame_png(dir, text, name)) continue;
    st = png_open(&f, name, err);
    if (!st && memcmp(f.head, head, 13) != 0)
      st = damaged(&f, "its size or pixel format differs from the first frame's", err);
    if (!st) {
      fctl(o, head, k == n - 1 ? delay + ISPH_APNG_HOLD : delay);
      st = copy_data(&f, o, k == 0, err);
    }
    png_close(&f);
    k++;
  }
  isph_lines_close(&r);
  return st;
}

isph_status isph_apng_from_index(const char *dir, const char *out_name, double delay, int *nframes, isph_error *err) {
  char index[PATH_MAX_LEN], out[PATH_MAX_LEN], tmp[PATH_MAX_LEN + 8];
  unsigned char head[13], actl[8];
  isph_writer w;
  apng_out o;
  int n = 0;
  isph_status st;
  if (nframes) *nframes = 0;
  join(index, dir, "frames.csv");
  join(out, dir, out_name ? out_name : ISPH_APNG_NAME);
  fmt(tmp, sizeof tmp, "%s.tmp", out);
  st = survey(dir, index, &n, head, err);
  if (st) return st;
  if (head[8] != 8 || head[9] != 2 || head[10] != 0 || head[11] != 0 || head[12] != 0)
    return isph_error_set(err, ISPH_E_INPUT, "animation: the frames are not 8-bit RGB without interlace");
  st = isph_writer_open(&w, tmp, err);
  if (st) return st;
  isph_pngz_head(&w, (int)be32(head), (int)be32(head + 4));
  isph_pngz_be32(actl, (uint32_t)n);
  isph_pngz_be32(actl + 4, 0); /* plays: 0, forever */
  isph_pngz_chunk(&w, "acTL", actl, 8);
  o.w = &w;
  o.seq = 0;
  st = frames(dir, index, &o, head, n, delay, err);
  isph_pngz_chunk(&w, "IEND", NULL, 0);
  if (st) {
    isph_writer_close(&w, NULL);
    return st;
  }
  st = isph_writer_close(&w, err);
  if (!st && isph_port_rename(tmp, out) != 0)
    st = isph_error_set(err, ISPH_E_IO, "cannot rename %s to %s", tmp, out);
  if (!st && nframes) *nframes = n;
  return st;
}

isph_status isph_apng_after_run(const char *dir, const isph_params *p, int formats, isph_error *err) {
  isph_status st;
  if (!(formats & ISPH_OUT_PNG) || !p->animation) return ISPH_OK;
  st = isph_apng_from_index(dir, ISPH_APNG_NAME, (double)p->animation_delay, NULL, err);
  if (st && err) err->code = ISPH_E_IO;
  return st ? ISPH_E_IO : ISPH_OK;
}
