/* Reading a case (src/case.c, src/keys.c): the line table has exactly one
 * slot per key, the enumerations' name tables agree with the key table's
 * choices, every check that involves several keys names the line of the
 * last of them the file set, a scene without fluid particles and probes
 * outside the domain are refused. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "casefile.h"
#include "isph/params.h"
#include "keys.h"

static int lines[ISPH_PARAMS_LINES];

/* The text must fail isph_params_load with ISPH_E_INPUT at `line`, with
 * `part` in the message. */
static void expect_at(const char *text, const char *const *sets, int nsets, int line, const char *part) {
  isph_params p;
  isph_error err;
  isph_error_clear(&err);
  assert_int_equal(isph_params_load(&p, lines, text, strlen(text), "t.case", sets, nsets, &err), ISPH_E_INPUT);
  printf("  t.case:%d: %s\n", err.line, err.message);
  assert_string_equal(err.file, "t.case");
  assert_int_equal(err.line, line);
  assert_non_null(strstr(err.message, part));
}

static void test_line_slots(void **state) {
  int nkeys;
  const isph_key *keys = isph_params_keys(&nkeys);
  (void)state;
  assert_int_equal(isph_case_seen_size(keys, nkeys), ISPH_PARAMS_LINES);
}

/* Each enumerated key's choices "a|b|c" name the values in the order of the
 * name table (both come from one list in keys.c; this reads them back). */
static void test_choices_agree(void **state) {
  static const struct {
    const char *key;
    isph_choice choice;
    int count;
  } enums[] = {{"kernel", ISPH_CHOICE_KERNEL, ISPH_KERNEL_COUNT},
               {"solver.preconditioner", ISPH_CHOICE_PRECONDITIONER, ISPH_PRECOND_COUNT},
               {"solver.free_surface", ISPH_CHOICE_FREE_SURFACE, ISPH_FS_COUNT},
               {"solver.pressure_gradient", ISPH_CHOICE_PRESSURE_GRADIENT, ISPH_PGRAD_COUNT},
               {"porous.permeability", ISPH_CHOICE_PERMEABILITY, ISPH_PERM_COUNT},
               {"porous.drag", ISPH_CHOICE_POROUS_DRAG, ISPH_DRAG_COUNT},
               {"init.flow", ISPH_CHOICE_INIT_FLOW, ISPH_INIT_COUNT},
               {"output.png_field", ISPH_CHOICE_PNG_FIELD, ISPH_PNG_FIELD_COUNT},
               {"output.png_extent", ISPH_CHOICE_PNG_EXTENT, ISPH_PNG_EXTENT_COUNT},
               {"output.png_map", ISPH_CHOICE_PNG_MAP, ISPH_PNG_MAP_COUNT}};
  int nkeys, e, v;
  const isph_key *keys = isph_params_keys(&nkeys);
  (void)state;
  for (e = 0; e < (int)(sizeof enums / sizeof enums[0]); e++) {
    const isph_key *k = isph_case_find(keys, nkeys, enums[e].key, NULL);
    char want[160] = "";
    assert_non_null(k);
    assert_int_equal(k->type, ISPH_KEY_ENUM);
    for (v = 0; v < enums[e].count; v++) {
      strcat(want, v ? "|" : "");
      strcat(want, isph_params_choice(enums[e].choice, v));
      assert_string_not_equal(isph_params_choice_text(enums[e].choice, v), "unknown");
    }
    assert_string_equal(k->choices, want);
    assert_string_equal(isph_params_choice(enums[e].choice, enums[e].count), "unknown");
  }
}

static void test_multi_key_lines(void **state) {
  static const char *const fluid_set[] = {"fluid.1=0 0 2 1"};
  (void)state;
  /* fluid.1 against the domain: the later of the two lines */
  expect_at("domain = 0 0 1 1\ndx = 0.1\nfluid.1 = 0 0 2 1\n", NULL, 0, 3, "fluid.1 is not inside the domain");
  expect_at("fluid.1 = 0 0 2 1\n# a comment\ndomain = 0 0 1 1\n", NULL, 0, 3, "fluid.1 is not inside the domain");
  /* a key set by --set has no line: the other key's */
  expect_at("dx = 0.1\ndomain = 0 0 1 1\n", fluid_set, 1, 2, "fluid.1 is not inside the domain");
  expect_at("fluid.1 = 0 0 1 1\ntime.dt_max = 1e-4\n[time]\ndt_min = 1e-3\n", NULL, 0, 4, "time.dt_min");
  expect_at("fluid.1 = 0 0 1 1\nperiodic_x = yes\ndx = 0.2\n", NULL, 0, 3, "periodic_x");
  expect_at("fluid.1 = 0 0 0.5 0.5\nwall.1 = 0 0 0.5 2\n", NULL, 0, 2, "wall.1 is not inside");
  expect_at("fluid.1 = 0 0 0.5 0.5\ndisc.1 = 0.5 0.5 0.8\n", NULL, 0, 2, "disc.1 is not inside");
  expect_at("init.flow = strain\nfluid.1 = 0 0 0.5 0.5\n", NULL, 0, 1, "init.flow = strain");
  /* porous.1 with an operator that carries no porosity: the later of porous.1's line and the key's */
  expect_at("solver.pressure_gradient = sum\nfluid.1 = 0 0 1 1\nporous.1 = 0 0 1 0.5 0.4 0.01 150\n", NULL, 0, 3,
            "solver.pressure_gradient");
  expect_at("solver.free_surface = explicit\nporous.1 = 0 0 1 0.5 0.4 0.01 150\nfluid.1 = 0 0 1 1\n"
            "solver.pressure_gradient = sum\n",
            NULL, 0, 4, "solver.pressure_gradient");
}

/* A scene whose fluid regions lay out no fluid particle is refused, each
 * region named with why (the line of the first); one region with a
 * particle is enough. */
static void test_no_fluid(void **state) {
  static const char *const sliver[] = {"fluid.1=0.3 0.3 0.3001 0.3001"};
  (void)state;
  expect_at("domain = 0 0 1 1\ndx = 0.1\nfluid.1 = 0 0 1 1\n", sliver, 1, 3, "fluid.1 holds no point");
  expect_at("domain = 0 0 1 1\ndx = 0.1\nfluid.1 = 0.3 0.3 0.34 0.34\n", NULL, 0, 3, "(empty lattice)");
  expect_at("domain = 0 0 1 1\ndx = 0.1\nwall.1 = 0 0 1 0.5\nfluid.1 = 0 0 1 0.4\n", NULL, 0, 4,
            "its 40 lattice point(s) are all inside walls (covered by walls)");
  expect_at("domain = 0 0 1 1\ndx = 0.1\nwall.1 = 0 0 1 0.5\nfluid.1 = 0 0 1 0.4\ndisc.1 = 0.5 0.5 0.04\n", NULL, 0,
            4, "fluid.1: its 40 lattice point(s) are all inside walls (covered by walls); disc.1 holds no point");
  {
    static const char ok[] = "domain = 0 0 1 1\ndx = 0.1\nfluid.1 = 0.3 0.3 0.34 0.34\nfluid.2 = 0 0 0.2 0.2\n";
    isph_params p;
    isph_error err;
    assert_int_equal(isph_params_load(&p, lines, ok, strlen(ok), "t.case", NULL, 0, &err), ISPH_OK);
  }
}

/* Probes and gauges outside the domain would read 0 all run: refused. */
static void test_probes_inside(void **state) {
  (void)state;
  expect_at("domain = 0 0 1 1\nfluid.1 = 0 0 1 0.5\nprobe.1 = 0.5 0.1\nprobe.2 = 5 5\n", NULL, 0, 4,
            "probe.2 = 5 5 m is outside the domain");
  expect_at("domain = 0 0 1 1\nfluid.1 = 0 0 1 0.5\ngauge.1 = -0.1\n", NULL, 0, 3, "gauge.1 at x = -0.1 m is outside");
}

static void test_load_ok(void **state) {
  static const char text[] = "fluid.1 = 0 0 1 1\n\ndx = 0.05\n";
  static const char *const sets[] = {"time.end=2"};
  isph_params p;
  isph_error err;
  int nkeys;
  const isph_key *keys = isph_params_keys(&nkeys);
  (void)state;
  assert_int_equal(isph_params_load(&p, lines, text, strlen(text), "t.case", sets, 1, &err), ISPH_OK);
  assert_true(p.dx == (isph_real)0.05 && p.t_end == 2 && p.n_fluid == 1);
  assert_int_equal(isph_case_line(keys, nkeys, lines, "fluid", 1), 1);
  assert_int_equal(isph_case_line(keys, nkeys, lines, "dx", 0), 3);
  assert_int_equal(isph_case_line(keys, nkeys, lines, "time.end", 0), 0); /* --set: no line */
  assert_int_equal(isph_case_line(keys, nkeys, lines, "fluid", 2), 0);
  assert_int_equal(isph_case_line(keys, nkeys, NULL, "dx", 0), 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_line_slots), cmocka_unit_test(test_choices_agree),
                                     cmocka_unit_test(test_multi_key_lines), cmocka_unit_test(test_no_fluid),
                                     cmocka_unit_test(test_probes_inside), cmocka_unit_test(test_load_ok)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
