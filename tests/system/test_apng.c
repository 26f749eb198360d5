/* The animation (src/apng.c): PNG frames listed in a frames.csv become one
 * APNG whose frames decode (Python's zlib reader, tests/support/pngdecode.py:
 * acTL count, fcTL/fdAT sequence numbers, CRCs, each frame's pixels) to the
 * frames' pixels with the asked delays; frames of another size, damaged or
 * missing are refused before the animation replaces anything; a run with PNG
 * frames leaves the animation of its index. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "apng.h"
#include "fake_port.h"
#include "frame.h"
#include "isph/run.h"
#include "out_png.h"
#include "pngz.h"
#include "refdecode.h"
#include "testutil.h"

#define FW 53
#define FH 31
#define NF 4
static unsigned char frames[NF][FW * FH * 3];

/* Frame k: a bar that moves right on a white ground, with a gradient. */
static void paint(int k) {
  int i, j;
  for (j = 0; j < FH; j++)
    for (i = 0; i < FW; i++) {
      unsigned char *p = frames[k] + (j * FW + i) * 3;
      int bar = i >= 8 * k && i < 8 * k + 6;
      p[0] = (unsigned char)(bar ? 200 : 255);
      p[1] = (unsigned char)(bar ? 4 * j : 255);
      p[2] = (unsigned char)(bar ? 40 : 255 - i);
    }
}

/* Frame k as dir/frame_00000k.png (compressed, or stored when `stored`). */
static void put_frame(const char *dir, int k, int w, int h, int stored) {
  char name[64];
  size_t work = isph_pngz_work_bytes(w);
  void *mem = malloc(work);
  isph_writer wr;
  isph_error err;
  assert_non_null(mem);
  snprintf(name, sizeof name, "%s/frame_%06d.png", dir, k);
  assert_int_equal(isph_writer_open(&wr, name, &err), ISPH_OK);
  if (stored) assert_int_equal(isph_png_write(&wr, frames[k], w, h, &err), ISPH_OK);
  else assert_int_equal(isph_pngz_write(&wr, frames[k], w, h, mem, work, &err), ISPH_OK);
  assert_int_equal(isph_writer_close(&wr, &err), ISPH_OK);
  free(mem);
}

/* dir/frames.csv listing frames 0 .. n-1 (as a run lists them: the .vtp). */
static void put_index(const char *dir, int n) {
  char name[64], text[1024];
  int k, at;
  at = snprintf(text, sizeof text, "frame,t,file\n");
  for (k = 0; k < n; k++) at += snprintf(text + at, sizeof text - at, "%d,%g,frame_%06d.vtp\n", k, 0.1 * k, k);
  snprintf(name, sizeof name, "%s/frames.csv", dir);
  fake_port_put_file(name, text, (size_t)at);
}

static void setup_frames(int stored) {
  int k;
  fake_port_reset();
  for (k = 0; k < NF; k++) {
    paint(k);
    put_frame("a", k, FW, FH, stored && k % 2);
  }
  put_index("a", NF);
}

static void check_animation(const char *name, int n, const int *want_delay) {
  const fake_file *f = fake_port_file(name);
  unsigned char *px;
  size_t len;
  int w, h, nframes, delays[16], k, rc;
  char msg[256];
  assert_non_null(f);
  if (!ref_have_python()) {
    printf("  python3 with zlib is not installed: not decoded (.ci/run installs it)\n");
    return;
  }
  rc = ref_png(f->data, f->len, &px, &len, &w, &h, &nframes, delays, 16, msg, sizeof msg);
  if (rc) fail_msg("decoder: %s", msg);
  printf("  %s: %d frames of %d x %d, %lu bytes\n", name, nframes, w, h, (unsigned long)f->len);
  assert_int_equal(nframes, n);
  assert_true(w == FW && h == FH && len == (size_t)n * FW * FH * 3);
  for (k = 0; k < n; k++) {
    assert_memory_equal(px + (size_t)k * FW * FH * 3, frames[k], (size_t)FW * FH * 3);
    assert_int_equal(delays[k], want_delay[k]);
  }
  free(px);
  if (ref_pngcheck(f->data, f->len, msg, sizeof msg) == 1) fail_msg("pngcheck: %s", msg);
}

static void test_animation(void **state) {
  static const int delays[NF] = {250, 250, 250, 1250}; /* the last held ISPH_APNG_HOLD longer */
  isph_error err;
  int n = 0, pass;
  (void)state;
  for (pass = 0; pass < 2; pass++) { /* compressed frames; stored and compressed mixed */
    setup_frames(pass);
    assert_int_equal(isph_apng_from_index("a", ISPH_APNG_NAME, 0.25, &n, &err), ISPH_OK);
    assert_int_equal(n, NF);
    check_animation("a/animation.png", NF, delays);
    assert_null(fake_port_file("a/animation.png.tmp"));
  }
  fake_port_reset();
}

static void expect_refused(const char *what, const char *part) {
  isph_error err;
  int n = -1;
  assert_int_equal(isph_apng_from_index("a", ISPH_APNG_NAME, 0.25, &n, &err), ISPH_E_INPUT);
  printf("  %-22s %s\n", what, err.message);
  if (!strstr(err.message, part)) fail_msg("'%s' does not say '%s'", err.message, part);
  assert_int_equal(n, 0);
  assert_null(fake_port_file("a/animation.png"));
}

static void test_refusals(void **state) {
  const fake_file *f;
  (void)state;
  setup_frames(0);
  put_frame("a", 2, FW - 1, FH, 0); /* another size */
  expect_refused("a smaller frame", "frame_000002.png");
  setup_frames(0);
  f = fake_port_file("a/frame_000001.png");
  {
    unsigned char *copy = malloc(f->len);
    size_t len = f->len;
    assert_non_null(copy);
    memcpy(copy, f->data, len);
    copy[len / 2] ^= 0x10; /* one bit of its data */
    fake_port_put_file("a/frame_000001.png", copy, len);
    free(copy);
  }
  expect_refused("a damaged frame", "CRC");
  setup_frames(0);
  put_index("a", NF + 1); /* one more than there are */
  expect_refused("a missing frame", "frame_000004.png");
  setup_frames(0);
  put_index("a", 0);
  expect_refused("an empty index", "lists no frames");
  fake_port_reset();
  expect_refused("no index", "frames.csv");
  fake_port_reset();
}

/* A run with PNG frames ends with the animation of its index. */
static void test_run(void **state) {
  static const char *sets[] = {"time.max_steps=6", "time.output_every=0.002", "output.png_width=240"};
  isph_params p;
  isph_sim *s;
  isph_run_options o;
  static isph_run_state rs;
  isph_error err;
  const fake_file *f;
  (void)state;
  assert_int_equal(tu_load_case("cases/hydrostatic.case", sets, 3, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  memset(&o, 0, sizeof o);
  o.dir = "run";
  o.formats = ISPH_OUT_PNG;
  o.quiet = 1;
  o.image_bytes = (unsigned long)isph_frame_bytes(&p);
  o.image = tu_alloc(o.image_bytes);
  fake_port_reset();
  assert_int_equal(isph_run(s, &o, &rs, &err), ISPH_OK);
  f = fake_port_file("run/animation.png");
  assert_non_null(f);
  printf("  a run of %ld steps: %d frames listed, run/animation.png of %lu bytes\n", s->step, rs.nframes,
         (unsigned long)f->len);
  if (ref_have_python()) {
    unsigned char *px;
    size_t len;
    int w, h, n;
    char msg[256];
    assert_int_equal(ref_png(f->data, f->len, &px, &len, &w, &h, &n, NULL, 0, msg, sizeof msg), 0);
    assert_int_equal(n, rs.nframes);
    free(px);
  }
  s->prm.animation = 0; /* output.animation = no */
  s->prm.max_steps = 8;
  fake_port_reset();
  assert_int_equal(isph_run(s, &o, &rs, &err), ISPH_OK);
  assert_null(fake_port_file("run/animation.png"));
  tu_free(o.image);
  tu_sim_free(s);
  fake_port_reset();
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_animation), cmocka_unit_test(test_refusals),
                                     cmocka_unit_test(test_run)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
