/* The pieces labels are made of: the bitmap font (src/font.c), the raster
 * shapes (src/canvas.c) and the round ticks with their printed numbers
 * (src/ticks.c). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "canvas.h"
#include "font.h"
#include "ticks.h"

#define W 40
#define H 24
static unsigned char px[W * H * 3];
static const isph_canvas cv = {px, W, H};

static void clear(void) { memset(px, 255, sizeof px); }
static int ink(int x, int y) { return px[(y * W + x) * 3] == 0; }

static int count_ink(void) {
  int n = 0, x, y;
  for (y = 0; y < H; y++)
    for (x = 0; x < W; x++) n += ink(x, y);
  return n;
}

/* Every printable character has a glyph 1..5 columns wide, with ink (but
 * the space) only inside its width; only the characters with a descender
 * reach below the baseline. */
static void test_glyphs(void **state) {
  static const char descenders[] = "gjpqy,;_|";
  unsigned char rows[ISPH_FONT_ROWS], q[ISPH_FONT_ROWS];
  int c, r;
  (void)state;
  for (c = 32; c < 127; c++) {
    int w = isph_font_glyph((char)c, rows), any = 0, below = 0;
    assert_in_range(w, 1, 5);
    for (r = 0; r < ISPH_FONT_ROWS; r++) {
      assert_int_equal(rows[r] & ~(0x1Fu << (5 - w)) & 0x1Fu, 0);
      assert_int_equal(rows[r] & ~0x1Fu, 0);
      any |= rows[r];
      if (r >= ISPH_FONT_ASCENT) below |= rows[r];
    }
    if (c != ' ') assert_true(any);
    if ((below != 0) != (strchr(descenders, c) != NULL)) fail_msg("'%c': descender rows %s", c, below ? "used" : "empty");
  }
  assert_int_equal(isph_font_glyph('\t', rows), isph_font_glyph('?', q)); /* outside 32..126: '?' */
  assert_memory_equal(rows, q, sizeof rows);
}

static void test_width(void **state) {
  unsigned char rows[ISPH_FONT_ROWS];
  const char *s = "t = 0.250 s";
  int sum = 0, k;
  (void)state;
  for (k = 0; s[k]; k++) sum += isph_font_glyph(s[k], rows) + ISPH_FONT_GAP;
  assert_int_equal(isph_font_width(s, 1), sum - ISPH_FONT_GAP);
  assert_int_equal(isph_font_width(s, 3), 3 * (sum - ISPH_FONT_GAP));
  assert_int_equal(isph_font_width("", 1), 0);
  assert_int_equal(isph_font_height(2), 2 * ISPH_FONT_ROWS);
}

/* The glyph's bits land at (x + column, y + row), scaled; turned, the text
 * reads upward: (u, v) goes to (x + v, y + len - 1 - u). */
static void test_draw(void **state) {
  unsigned char rows[ISPH_FONT_ROWS];
  int w = isph_font_glyph('7', rows), r, b, n = 0;
  (void)state;
  clear();
  isph_font_draw(&cv, 3, 2, "7", 2, 0, 0x000000UL);
  for (r = 0; r < ISPH_FONT_ROWS; r++)
    for (b = 0; b < w; b++) {
      int on = (rows[r] >> (4 - b)) & 1, dx, dy;
      for (dy = 0; dy < 2; dy++)
        for (dx = 0; dx < 2; dx++) assert_int_equal(ink(3 + 2 * b + dx, 2 + 2 * r + dy), on);
      n += 4 * on;
    }
  assert_int_equal(count_ink(), n);
  clear();
  isph_font_draw(&cv, 5, 1, "7", 1, 1, 0x000000UL);
  for (r = 0; r < ISPH_FONT_ROWS; r++)
    for (b = 0; b < w; b++) assert_int_equal(ink(5 + r, 1 + (w - 1 - b)), (rows[r] >> (4 - b)) & 1);
  assert_int_equal(count_ink(), n / 4);
  clear();
  isph_font_draw(&cv, -3, 20, "88", 1, 0, 0x000000UL); /* clipped, not written past the raster */
  assert_true(count_ink() > 0);
}

/* Shapes: clipped rectangles, discs by pixel centres, squares that tile. */
static void test_shapes(void **state) {
  long one = ISPH_CANVAS_ONE;
  int x, n;
  (void)state;
  clear();
  isph_canvas_rect(&cv, -5, -5, 3, 2, 0);
  assert_int_equal(count_ink(), 3 * 2);
  clear();
  isph_canvas_disc(&cv, 10 * one, 10 * one, 2 * one, 0); /* centres within 2 px of (10, 10) */
  assert_int_equal(count_ink(), 12);                     /* the 4 x 4 block less its corners */
  assert_true(ink(8, 9) && ink(11, 10) && !ink(8, 8));
  clear();
  isph_canvas_disc(&cv, 10 * one + 5, 10 * one + 7, one / 8, 0); /* smaller than a pixel: its centre pixel */
  assert_int_equal(count_ink(), 1);
  assert_true(ink(10, 10));
  clear();
  for (x = 0; x < 7; x++) /* squares of side 2.75 px on a lattice: contiguous, no gaps */
    isph_canvas_square(&cv, (long)(one * 2.75 * (x + 0.5)), 5 * one, (long)(one * 2.75 / 2), 0);
  for (n = 0, x = 0; x < W; x++) n += ink(x, 5);
  assert_true(ink(0, 5) && ink(18, 5) && !ink(20, 5));
  assert_int_equal(n, 19); /* 7 x 2.75 = 19.25 px: the centres 0.5 ... 18.5 */
  clear();
  isph_canvas_line(&cv, 2, 3, 12, 8, 1, 0, NULL, 0);
  assert_true(ink(2, 3) && ink(12, 8));
  assert_int_equal(count_ink(), 11); /* one pixel per column of the longer axis */
}

static void label_of(double lo, double hi, int k, const char *want) {
  isph_ticks t;
  char b[ISPH_NUMBER_MAX];
  isph_ticks_linear(lo, hi, 4, &t);
  isph_ticks_label(&t, k, b);
  if (strcmp(b, want)) fail_msg("[%g, %g] tick %d: '%s', want '%s'", lo, hi, k, b, want);
}

static void number(double v, const char *want) {
  char b[ISPH_NUMBER_MAX];
  isph_number_format(v, 3, b);
  if (strcmp(b, want)) fail_msg("%g: '%s', want '%s'", v, b, want);
}

/* Round steps of 1, 2, 5 x 10^e and their labels, digit by digit. */
static void test_ticks(void **state) {
  isph_ticks t;
  double lo = 0.146, hi = 0.571;
  (void)state;
  isph_ticks_linear(-0.01095, 0.59495, 4, &t);
  assert_int_equal(t.n, 6);
  assert_true(isph_ticks_value(&t, 0) == 0 && isph_ticks_value(&t, 5) == 0.5);
  label_of(-0.01095, 0.59495, 3, "0.3");
  label_of(0, 2860, 5, "2500");
  label_of(0, 0.25, 1, "0.05");
  label_of(0.99, 1.01, 2, "1.000");
  label_of(1e-9, 1e-8, 0, "2e-9");
  label_of(0, 123456, 1, "2e+4");
  label_of(-0.0005, 0.0005, 2, "0");
  number(2860.4, "2860");
  number(-0.0123456, "-0.0123");
  number(9.9996, "10");
  number(1.5e-7, "1.5e-7");
  number(123456, "1.23e+5");
  number(-150, "-150");
  number(0, "0");
  isph_ticks_widen(&lo, &hi, 4, &t); /* the range rounded out to its ticks */
  assert_true(lo == 0.1 && hi == 0.6);
  assert_int_equal(t.n, 6);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_glyphs), cmocka_unit_test(test_width),
                                     cmocka_unit_test(test_draw), cmocka_unit_test(test_shapes),
                                     cmocka_unit_test(test_ticks)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
