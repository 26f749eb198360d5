/* Labelled frames (src/frame.c) on a small scene whose positions and values
 * are exact in float and double: the plot sits where the layout says, the
 * axes' frame, ticks and numbers, the time and step, the colour bar's ends
 * and labels, walls in grey, fluid in the map's colours; the crop to the
 * walls and the fluid (or the domain); the diverging map for signed fields;
 * the compressed and the stored file decode (Python's zlib, pngcheck) to
 * the painted pixels; and the golden hash of the file. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "canvas.h"
#include "fake_port.h"
#include "font.h"
#include "frame.h"
#include "hash.h"
#include "refdecode.h"
#include "ticks.h"

/* The golden hash (FNV-1a 64) of the compressed PNG of scene() (400 x 177): the same in
 * double and float and on every platform (integer and double pixel
 * arithmetic, digits printed by src/ticks.c). Changes only with the picture:
 * a change of layout, font, colours or the PNG encoder updates it (the
 * deflate blocks with their own Huffman codes: 0xfca02f4b7431a30a, 2996
 * bytes; was 0x06f94442ec404609, 3908 bytes, with the fixed codes). */
#define GOLDEN_FRAME UINT64_C(0xfca02f4b7431a30a)

#define NP 40
static isph_params prm;
static isph_real px[NP], py[NP], val[NP];
static unsigned char kind[NP];
static isph_frame_view view;

/* A floor two particles deep (x 0..1, y 0..0.125), a block of fluid on it
 * (x 0..0.5, y 0.125..0.375) with values 0..3 [Pa], in a larger domain. */
static void scene(void) {
  int i, n = 0;
  isph_params_defaults(&prm);
  prm.domain[0] = -0.25, prm.domain[1] = -0.25, prm.domain[2] = 1.25, prm.domain[3] = 1.0;
  prm.dx = 0.0625;
  prm.n_wall = 1;
  prm.wall[0][0] = 0, prm.wall[0][1] = 0, prm.wall[0][2] = 1, prm.wall[0][3] = 0.125;
  prm.n_fluid = 1;
  prm.fluid[0][0] = 0, prm.fluid[0][1] = 0.125, prm.fluid[0][2] = 0.5, prm.fluid[0][3] = 0.375;
  prm.png_width = 400;
  prm.output_every = 0.05;
  for (i = 0; i < 16; i++, n++) { /* fluid: 4 x 4 on a 0.125 grid */
    px[n] = ISPH_R(0.0625) + ISPH_R(0.125) * (i % 4);
    py[n] = ISPH_R(0.1875) + ISPH_R(0.0625) * (i / 4);
    val[n] = (isph_real)(i % 4);
    kind[n] = 0;
  }
  for (i = 0; i < 16; i++, n++) { /* walls: 16 x 1 of the floor's top row */
    px[n] = ISPH_R(0.03125) + ISPH_R(0.0625) * i;
    py[n] = ISPH_R(0.09375);
    val[n] = 99;
    kind[n] = 1;
  }
  view.p = &prm;
  view.n = n;
  view.x = px;
  view.y = py;
  view.value = val;
  view.kind = kind;
  view.t = 0.25;
  view.step = 42;
}

static unsigned char *rgb;
static isph_frame_layout lay;

static unsigned long pixel(int x, int y) {
  const unsigned char *p = rgb + ((size_t)y * lay.width + x) * 3;
  return ((unsigned long)p[0] << 16) | ((unsigned long)p[1] << 8) | p[2];
}

static void render(void) {
  isph_error err;
  free(rgb);
  isph_frame_layout_of(&prm, &lay);
  rgb = malloc(isph_frame_bytes(&prm));
  assert_non_null(rgb);
  assert_int_equal(isph_frame_render(rgb, isph_frame_bytes(&prm), &view, &err), ISPH_OK);
}

/* The picture's pixel of a world point. */
static void at(double x, double y, int *X, int *Y) {
  *X = lay.x0 + (int)((x - lay.box[0]) / (lay.box[2] - lay.box[0]) * lay.w);
  *Y = lay.y0 + (int)((lay.box[3] - y) / (lay.box[3] - lay.box[1]) * lay.h);
}

/* The text drawn alone with its box's top-left at (x, y) matches the frame
 * there, pixel for pixel over the box and a one-pixel ring around it. */
static void expect_text(const char *s, int x, int y) {
  int w = isph_font_width(s, 1), h = ISPH_FONT_ROWS, i, j;
  unsigned char *alone = malloc((size_t)(w + 2) * (h + 2) * 3);
  isph_canvas cv;
  assert_non_null(alone);
  cv.rgb = alone;
  cv.width = w + 2;
  cv.height = h + 2;
  isph_canvas_fill(&cv, 0xFFFFFFUL);
  isph_font_draw(&cv, 1, 1, s, 1, 0, ISPH_FRAME_INK);
  for (j = 0; j < h + 2; j++)
    for (i = 0; i < w + 2; i++) {
      const unsigned char *a = alone + ((size_t)j * (w + 2) + i) * 3;
      unsigned long want = ((unsigned long)a[0] << 16) | ((unsigned long)a[1] << 8) | a[2];
      if (pixel(x - 1 + i, y - 1 + j) != want) fail_msg("'%s' at (%d, %d): pixel (%d, %d) differs", s, x, y, i, j);
    }
  free(alone);
}

static void test_layout(void **state) {
  (void)state;
  scene();
  isph_frame_layout_of(&prm, &lay);
  /* the walls' and the fluid's extent x 0..1, y 0..0.375, padded by 2 dx */
  assert_true(lay.box[0] == -0.125 && lay.box[1] == -0.125 && lay.box[2] == 1.125 && lay.box[3] == 0.5);
  assert_int_equal(lay.width, 400);
  assert_int_equal(lay.w, 400 - 62 - 96);
  assert_int_equal(lay.h, 121); /* 242 x 0.625 / 1.25 */
  assert_int_equal(lay.height, 121 + 20 + 36);
  prm.png_extent = ISPH_PNG_EXTENT_DOMAIN;
  isph_frame_layout_of(&prm, &lay);
  assert_true(lay.box[0] == -0.25 && lay.box[3] == 1.0);
  assert_int_equal(lay.h, 202); /* 242 x 1.25 / 1.5 */
  prm.png_extent = ISPH_PNG_EXTENT_SCENE;
  prm.png_labels = 0; /* the bare picture: the plot is all of it */
  isph_frame_layout_of(&prm, &lay);
  assert_true(lay.scale == 0 && lay.x0 == 0 && lay.w == 400 && lay.height == 200);
  prm.png_labels = 1;
  prm.png_width = 200; /* too narrow for labels */
  isph_frame_layout_of(&prm, &lay);
  assert_int_equal(lay.scale, 0);
}

static void test_labels(void **state) {
  isph_ticks tx;
  char b[ISPH_NUMBER_MAX];
  int k, X, Y, y;
  (void)state;
  scene();
  render();
  /* the frame around the plot */
  for (y = lay.y0 - 1; y <= lay.y0 + lay.h; y++) {
    assert_int_equal(pixel(lay.x0 - 1, y), ISPH_FRAME_INK);
    assert_int_equal(pixel(lay.x0 + lay.w, y), ISPH_FRAME_INK);
  }
  /* x ticks at 0, 0.2, ..., 1.0 with their numbers centred under them */
  isph_ticks_linear(lay.box[0], lay.box[2], 4, &tx);
  assert_int_equal(tx.n, 6);
  for (k = 0; k < tx.n; k++) {
    int w;
    at(isph_ticks_value(&tx, k), 0, &X, &Y);
    for (y = 1; y <= 4; y++) assert_int_equal(pixel(X, lay.y0 + lay.h + y), ISPH_FRAME_INK);
    assert_int_equal(pixel(X + 1, lay.y0 + lay.h + 2), 0xFFFFFFUL);
    isph_ticks_label(&tx, k, b);
    w = isph_font_width(b, 1);
    expect_text(b, X - w / 2, lay.y0 + lay.h + 1 + 4 + 2);
  }
  expect_text("t = 0.250 s      step 42", lay.x0 - 1, 5);
  expect_text("min 0, max 3", lay.x0 + lay.w - isph_font_width("min 0, max 3", 1), 5); /* the fluid's extremes */
  /* the colour bar: the map's top at the top, its bottom at the bottom, the
   * range's ends beside them */
  X = lay.x0 + lay.w + 12 + 6;
  assert_int_equal(pixel(X, lay.y0), isph_frame_map(1, 0));
  assert_int_equal(pixel(X, lay.y0 + lay.h - 1), isph_frame_map(0, 0));
  assert_int_equal(pixel(X, lay.y0 - 1), ISPH_FRAME_INK);
  expect_text("3", lay.x0 + lay.w + 12 + 12 + 5, lay.y0 - 3);
  expect_text("0", lay.x0 + lay.w + 12 + 12 + 5, lay.y0 + lay.h - 1 - 3);
  /* walls grey; fluid at 3 Pa the map's top colour, at 0 Pa its bottom */
  at(0.5, 0.09375, &X, &Y);
  assert_int_equal(pixel(X, Y), ISPH_FRAME_WALL);
  at(0.4375, 0.25, &X, &Y);
  assert_int_equal(pixel(X, Y), isph_frame_map(1, 0));
  at(0.0625, 0.25, &X, &Y);
  assert_int_equal(pixel(X, Y), isph_frame_map(0, 0));
  /* nothing of the fluid above it: white */
  at(0.25, 0.45, &X, &Y);
  assert_int_equal(pixel(X, Y), 0xFFFFFFUL);
}

/* A signed field (the velocity u) gets the cool-warm map symmetric about 0:
 * -2 .. 1 shows as -2 .. 2, 0 in the map's middle; a value that is not
 * finite is magenta. */
static void test_colours(void **state) {
  isph_frame_colours c;
  int X, Y;
  (void)state;
  scene();
  prm.png_field = ISPH_PNG_VELOCITY_X;
  for (X = 0; X < 16; X++) val[X] = (isph_real)(X % 4 - 2); /* -2 .. 1 */
  val[1] = 0;
  val[2] = (isph_real)strtod("nan", NULL);
  isph_frame_colours_of(&view, &c);
  assert_true(c.diverging && c.lo == -2 && c.hi == 2);
  render();
  at(0.0625, 0.1875, &X, &Y);
  assert_int_equal(pixel(X, Y), isph_frame_map(0, 1));
  at(0.1875, 0.1875, &X, &Y);
  assert_int_equal(pixel(X, Y), isph_frame_map(0.5, 1));
  assert_int_equal(isph_frame_map(0.5, 1), 0xDDDDDDUL);
  at(0.3125, 0.1875, &X, &Y);
  assert_int_equal(pixel(X, Y), ISPH_FRAME_NAN);
  expect_text("-2", lay.x0 + lay.w + 12 + 12 + 5, lay.y0 + lay.h - 1 - 3);
  prm.png_field = ISPH_PNG_PRESSURE; /* under a free surface: viridis; output.png_range fixes the range */
  prm.png_range[0] = -1;
  prm.png_range[1] = 5;
  isph_frame_colours_of(&view, &c);
  assert_true(!c.diverging && c.lo == -1 && c.hi == 5);
  prm.free_surface = ISPH_FS_NONE; /* a closed box: zero-mean pressure is signed */
  isph_frame_colours_of(&view, &c);
  assert_true(c.diverging && c.lo == -5 && c.hi == 5);
  /* the ends of the maps (viridis, Moreland's cool-warm) */
  assert_int_equal(isph_frame_map(0, 0), 0x440154UL);
  assert_int_equal(isph_frame_map(1, 0), 0xFDE725UL);
  assert_int_equal(isph_frame_map(0, 1), 0x3B4CC0UL);
  assert_int_equal(isph_frame_map(1, 1), 0xB40426UL);
}

/* The file: compressed with the work memory, stored without; both decode to
 * the pixels; the compressed one has the golden hash. */
static void test_file(void **state) {
  isph_writer w;
  isph_error err;
  const fake_file *f;
  unsigned char *dec;
  size_t len, pixels;
  int dw, dh, frames, pass;
  uint64_t hash = 0;
  char msg[256];
  (void)state;
  scene();
  render();
  pixels = (size_t)lay.width * lay.height * 3;
  for (pass = 0; pass < 2; pass++) {
    unsigned char *buf = malloc(isph_frame_bytes(&prm));
    assert_non_null(buf);
    fake_port_reset();
    assert_int_equal(isph_writer_open(&w, "f.png", &err), ISPH_OK);
    assert_int_equal(isph_frame_png(&w, &view, buf, pass == 0 ? isph_frame_bytes(&prm) : pixels, &err), ISPH_OK);
    assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
    f = fake_port_file("f.png");
    assert_memory_equal(buf, rgb, pixels);
    if (pass == 0 && getenv("ISPH_FRAME_TEST_PNG")) { /* a copy to look at */
      FILE *out = fopen(getenv("ISPH_FRAME_TEST_PNG"), "wb");
      if (out) fwrite(f->data, 1, f->len, out), fclose(out);
    }
    printf("  %s: %d x %d, %lu bytes\n", pass == 0 ? "compressed" : "stored", lay.width, lay.height,
           (unsigned long)f->len);
    if (pass == 0) {
      hash = isph_hash_bytes(ISPH_HASH_INIT, f->data, f->len);
      assert_true(f->len < pixels / 10);
    } else {
      assert_true(f->len > pixels);
    }
    if (ref_have_python()) {
      assert_int_equal(ref_png(f->data, f->len, &dec, &len, &dw, &dh, &frames, NULL, 0, msg, sizeof msg), 0);
      assert_true(dw == lay.width && dh == lay.height && len == pixels);
      assert_memory_equal(dec, rgb, pixels);
      free(dec);
    } else {
      printf("  python3 with zlib is not installed: not decoded (.ci/run installs it)\n");
    }
    if (ref_pngcheck(f->data, f->len, msg, sizeof msg) == 1) fail_msg("pngcheck: %s", msg);
    free(buf);
  }
  printf("  golden hash of the compressed frame: 0x%016llx\n", (unsigned long long)hash);
  assert_true(hash == GOLDEN_FRAME);
  fake_port_reset();
}

static void test_refusals(void **state) {
  isph_error err;
  unsigned char small[16];
  (void)state;
  scene();
  assert_int_equal(isph_frame_render(small, sizeof small, &view, &err), ISPH_E_CAPACITY);
  printf("  %s\n", err.message);
  assert_non_null(strstr(err.message, "isph_frame_bytes"));
  view.x = NULL;
  assert_int_equal(isph_frame_render(small, sizeof small, &view, &err), ISPH_E_ARG);
}

static int teardown(void **state) {
  (void)state;
  free(rgb);
  rgb = NULL;
  return 0;
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_layout), cmocka_unit_test(test_labels),
                                     cmocka_unit_test(test_colours), cmocka_unit_test(test_file),
                                     cmocka_unit_test(test_refusals)};
  return cmocka_run_group_tests(tests, NULL, teardown);
}
