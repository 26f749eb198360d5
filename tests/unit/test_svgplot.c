/* The Pareto front and the panels of make tradeoff (tests/support/svgplot.c, on the
 * plot writer src/plot.c). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "fake_port.h"
#include "svgplot.h"

/* (cost, err): the front is the staircase of the non-dominated points. */
static void test_pareto(void **state) {
  const double cost[8] = {1, 2, 3, 4, 2, 5, NAN, 4.5}, err[8] = {0.5, 0.2, 0.3, 0.1, 0.2, 0.1, 0.01, 0.09999};
  /* 3 is beaten by 2; 5 by 4; 6 has no cost; 1 and 4 tie; 7 is dearer than 4 for an error equal
   * within SVG_ERR_EQUAL */
  const int expect[8] = {1, 1, 0, 1, 1, 0, 0, 0};
  int front[8], i, n;
  (void)state;
  n = svg_pareto(cost, err, 8, front);
  for (i = 0; i < 8; i++) assert_int_equal(front[i], expect[i]);
  assert_int_equal(n, 4);
}

/* A panel writes one circle per drawable point, rings the front and escapes text. */
static void test_panel(void **state) {
  const svg_point pt[4] = {{0.1, 0.2, 0, 1}, {1, 0.05, 1, 1}, {10, 0.5, 2, 0}, {0, 0.1, 0, 0}};
  const double levels[1] = {0.1};
  char buf[16384];
  int circles = 0, rings = 0;
  const char *p;
  const fake_file *f;
  isph_writer w;
  isph_plot_surface s;
  isph_error err;
  (void)state;
  fake_port_reset();
  assert_int_equal(isph_writer_open(&w, "panel.svg", &err), ISPH_OK);
  isph_plot_svg_begin(&s, &w, 480, 360);
  svg_panel(&s, 0, 0, 480, 360, "a < b & c", "x", "y", pt, 4, levels, 1);
  isph_plot_svg_end(&s);
  assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
  f = fake_port_file("panel.svg");
  assert_non_null(f);
  assert_true(f->len < sizeof buf);
  memcpy(buf, f->data, f->len);
  buf[f->len] = '\0';
  for (p = buf; (p = strstr(p, "<circle")) != NULL; p++) circles++;
  for (p = buf; (p = strstr(p, "stroke-width=\"1.5\"/>")) != NULL; p++) rings++;
  assert_int_equal(circles, 3); /* the point with x = 0 cannot sit on a log axis */
  assert_int_equal(rings, 2);
  assert_non_null(strstr(buf, "a &lt; b &amp; c"));
  assert_non_null(strstr(buf, "<polyline"));
  assert_non_null(strstr(buf, "10 %"));
  assert_non_null(strstr(buf, "</svg>"));
  fake_port_reset();
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_pareto), cmocka_unit_test(test_panel)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
