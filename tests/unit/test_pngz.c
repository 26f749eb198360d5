/* Compressed PNG files (src/pngz.c): decoded by Python's zlib-based reader
 * (tests/support/pngdecode.py: chunk CRCs, inflate, the five filters) and checked by
 * pngcheck where installed, they give back the exact pixels; several IDAT
 * chunks, odd sizes, flat and noisy pictures; bad arguments are refused
 * before anything is written. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fake_port.h"
#include "pngz.h"
#include "refdecode.h"

static uint64_t rng = 0xD1B54A32D192ED03ull;
static uint32_t next(void) { /* xorshift64 (Marsaglia 2003) */
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return (uint32_t)(rng >> 32);
}

/* Write the picture through the fake port; the file's size. */
static size_t write_png(const unsigned char *rgb, int w, int h, const fake_file **f) {
  size_t work = isph_pngz_work_bytes(w);
  void *mem = malloc(work);
  isph_writer wr;
  isph_error err;
  assert_non_null(mem);
  fake_port_reset();
  assert_int_equal(isph_writer_open(&wr, "p.png", &err), ISPH_OK);
  assert_int_equal(isph_pngz_write(&wr, rgb, w, h, mem, work, &err), ISPH_OK);
  assert_int_equal(isph_writer_close(&wr, &err), ISPH_OK);
  free(mem);
  *f = fake_port_file("p.png");
  assert_non_null(*f);
  return (*f)->len;
}

static size_t check_picture(const char *what, const unsigned char *rgb, int w, int h) {
  const fake_file *f;
  size_t size = write_png(rgb, w, h, &f), len;
  unsigned char *px;
  int dw, dh, frames, rc;
  char msg[256];
  rc = ref_png(f->data, f->len, &px, &len, &dw, &dh, &frames, NULL, 0, msg, sizeof msg);
  printf("  %-34s %4d x %-4d %9lu bytes raw, %8lu as PNG%s%s\n", what, w, h, (unsigned long)w * h * 3,
         (unsigned long)size, rc ? "  decoder: " : "", rc ? msg : "");
  assert_int_equal(rc, 0);
  assert_int_equal(dw, w);
  assert_int_equal(dh, h);
  assert_int_equal(frames, 1);
  assert_int_equal(len, (size_t)w * h * 3);
  assert_memory_equal(px, rgb, len);
  free(px);
  rc = ref_pngcheck(f->data, f->len, msg, sizeof msg);
  if (rc < 0) printf("  (pngcheck is not installed; .ci/run installs it)\n");
  else if (rc) fail_msg("pngcheck: %s", msg);
  return size;
}

static void test_pictures(void **state) {
  int w = 331, h = 217, i, j;
  unsigned char *rgb = malloc((size_t)w * h * 3);
  size_t size;
  (void)state;
  assert_non_null(rgb);
  if (!ref_have_python()) {
    printf("  python3 with zlib is not installed (.ci/run installs it)\n");
    skip();
  }
  memset(rgb, 255, (size_t)w * h * 3);
  size = check_picture("white", rgb, w, h);
  assert_true(size < 2000);
  for (j = 0; j < h; j++) /* smooth gradients: the Sub, Up, Average and Paeth filters pay */
    for (i = 0; i < w; i++) {
      unsigned char *p = rgb + ((size_t)j * w + i) * 3;
      p[0] = (unsigned char)(i * 255 / (w - 1));
      p[1] = (unsigned char)(j * 255 / (h - 1));
      p[2] = (unsigned char)((i + j) / 3);
    }
  size = check_picture("gradients", rgb, w, h);
  assert_true(size < (size_t)w * h * 3 / 10);
  for (i = 0; i < w * h * 3; i++) rgb[i] = (unsigned char)next(); /* noise: many IDAT chunks */
  size = check_picture("noise (several IDAT chunks)", rgb, w, h);
  assert_true(size > 2 * ISPH_PNGZ_IDAT);
  for (j = 0; j < h; j++) /* flat blocks with edges, as a frame's particles and walls */
    for (i = 0; i < w; i++) {
      unsigned char *p = rgb + ((size_t)j * w + i) * 3;
      int block = (i / 3 + j / 3) % 5;
      p[0] = (unsigned char)(40 * block);
      p[1] = (unsigned char)(255 - 30 * block);
      p[2] = (unsigned char)(j < h / 2 ? 255 : 90);
    }
  check_picture("blocks", rgb, w, h);
  check_picture("one pixel", rgb, 1, 1);
  check_picture("one row", rgb, w, 1);
  check_picture("one column", rgb, 1, h);
  free(rgb);
  fake_port_reset();
}

static void test_refusals(void **state) {
  unsigned char rgb[12] = {0};
  unsigned char work[64];
  isph_writer wr;
  isph_error err;
  (void)state;
  fake_port_reset();
  assert_int_equal(isph_writer_open(&wr, "bad.png", &err), ISPH_OK);
  assert_int_equal(isph_pngz_write(&wr, rgb, 2, 2, work, sizeof work, &err), ISPH_E_ARG);
  printf("  %s\n", err.message);
  assert_non_null(strstr(err.message, "isph_pngz_work_bytes"));
  assert_int_equal(isph_pngz_write(&wr, rgb, 0, 2, work, sizeof work, &err), ISPH_E_ARG);
  assert_int_equal(isph_pngz_write(&wr, NULL, 2, 2, work, sizeof work, &err), ISPH_E_ARG);
  assert_int_equal(isph_writer_close(&wr, &err), ISPH_OK);
  assert_int_equal(fake_port_file("bad.png")->len, 0); /* nothing written */
  fake_port_reset();
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_pictures), cmocka_unit_test(test_refusals)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
