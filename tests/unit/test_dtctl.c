/* Time-step control (src/dtctl.c) on small scenes whose limits can be
 * worked out by hand, and the agreement of the controller (isph_dt_next)
 * with the failure report's culprit (isph_dt_culprit) in a porous, an SPS
 * and a two-fluid scene: both take their limits from isph_dt_limit and
 * isph_dt_shared_limit, so the step the controller picks is the culprit's
 * limit, or the shared one when no particle is to blame. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "physics.h"
#include "testutil.h"

/* A block of fluid 0.1 m square at dx = 0.01 m (h = 0.013 m), no walls, plus
 * the extra keys; the defaults give cfl 0.2, visc_factor 0.125,
 * force_factor 0.25, pressure_factor 0.25, dt_max 0.01 s, nu 1e-6 m^2/s. */
static isph_sim *block(const char *extra) {
  char text[512];
  snprintf(text, sizeof text,
           "domain = 0 0 0.1 0.1\ndx = 0.01\nfluid.1 = 0 0 0.1 0.1\ntime.end = 100\n"
           "solver.free_surface = explicit\n%s",
           extra);
  return tu_scene(text);
}

/* a == b within a relative 1e-6 (float builds round the limits to 6e-8) */
static void expect_near(double a, double b, const char *what) {
  printf("  %-44s %.9g s (by hand %.9g s)\n", what, a, b);
  if (!(fabs(a - b) <= 1e-6 * fabs(b))) fail_msg("%s: %.9g, by hand %.9g", what, a, b);
}

/* The controller's limit (s->dtl.value: the step before it is shortened to
 * land on the next output time), after checking the step it takes: the
 * interval to the landing point in equal steps, n = ceil(left / limit). */
static isph_real next_dt(isph_sim *s) {
  isph_real dt = 0, left, n;
  double land = 0;
  isph_error err;
  assert_int_equal(isph_dt_next(s, &dt, &land, &err), ISPH_OK);
  left = (isph_real)(isph_sim_next_landing(s) - s->t);
  n = (isph_real)(int)(left / s->dtl.value);
  if (n * s->dtl.value < left) n += 1;
  assert_true(dt == left / n);
  assert_true(land == (n == 1 ? isph_sim_next_landing(s) : -1));
  return s->dtl.value;
}

static void test_limits_by_hand(void **state) {
  isph_sim *s = block("");
  const double h = 0.013;
  (void)state;
  assert_non_null(s);
  /* shared: dt_max 0.01, visc 0.125 h^2 / 1e-6 = 21.1 s, force 0.25 sqrt(h / 9.81) = 9.10e-3 s */
  expect_near(isph_dt_shared_limit(s), 0.25 * sqrt(h / 9.81), "shared: the force limit of gravity");
  expect_near(isph_dt_limit(s, 3), 0.01, "a particle at rest: time.dt_max");
  assert_int_equal(isph_dt_culprit(s), -1);
  expect_near(next_dt(s), 0.25 * sqrt(h / 9.81), "isph_dt_next at rest");
  assert_int_equal(s->dtl.limit, ISPH_DT_LIMIT_FORCE);
  s->u[5] = 2; /* cfl h / |u| = 0.2 * 0.013 / 2 = 1.3e-3 s */
  expect_near(isph_dt_limit(s, 5), 0.2 * h / 2, "cfl h / |u|, |u| = 2 m/s");
  s->p[6] = 1000; /* pressure_factor h / sqrt(|P| / rho) = 0.25 * 0.013 / 1 */
  expect_near(isph_dt_limit(s, 6), 0.25 * h, "pressure h / sqrt(P / rho), P = 1000 Pa");
  s->ax[7] = 100; /* no acceleration limit before the first step */
  expect_near(isph_dt_limit(s, 7), 0.01, "|a| = 100 m/s^2 at step 0: none");
  s->step = 1; /* force_factor sqrt(h / |a|) */
  expect_near(isph_dt_limit(s, 7), 0.25 * sqrt(h / 100), "force sqrt(h / |a|), |a| = 100 m/s^2");
  s->ax[8] = 5; /* below |g|: the shared limit holds */
  expect_near(isph_dt_limit(s, 8), 0.01, "|a| = 5 m/s^2 < |g|: none");
  expect_near(next_dt(s), 0.2 * h / 2, "isph_dt_next: the fastest particle's");
  assert_int_equal(s->dtl.limit, ISPH_DT_LIMIT_CFL);
  assert_int_equal(isph_dt_culprit(s), 5);
  s->p[6] = 1e6; /* 0.25 * 0.013 / sqrt(1000) = 1.03e-4 s: the pressure wave binds */
  expect_near(next_dt(s), 0.25 * h / sqrt(1000.0), "isph_dt_next: the pressure-wave limit");
  assert_int_equal(s->dtl.limit, ISPH_DT_LIMIT_PRESSURE);
  tu_sim_free(s);
}

/* In a porous zone the particles move with the seepage speed |u_d| / eta. */
static void test_seepage_speed(void **state) {
  isph_sim *s;
  const double h = 0.013;
  (void)state;
  if (!ISPH_WITH_POROUS) skip(); /* config.h: the model compiled out */
  s = block("porous.1 = -1 -1 1 1 0.5 0.01 150\nporous.width = 0\n");
  assert_non_null(s);
  assert_true(s->eta[4] == (isph_real)0.5);
  s->u[4] = 1; /* seepage 2 m/s */
  expect_near(isph_dt_limit(s, 4), 0.2 * h / 2, "cfl h eta / |u_d|, eta = 0.5, |u_d| = 1 m/s");
  assert_int_equal(isph_dt_culprit(s), 4);
  expect_near(next_dt(s), 0.2 * h / 2, "isph_dt_next: the seepage limit");
  assert_int_equal(s->dtl.limit, ISPH_DT_LIMIT_SEEPAGE);
  tu_sim_free(s);
}

/* The SPS eddy viscosity adds to nu; the diffusivity of C is shared. */
static void test_eddy_viscosity_and_diffusivity(void **state) {
  isph_sim *s;
  const double h = 0.013;
  (void)state;
  if (!ISPH_WITH_SPS || !ISPH_WITH_MULTIFLUID) skip();
  s = block("sps.enabled = yes\nfluid.gravity = 0 0\ntime.dt_max = 100\n");
  assert_non_null(s);
  expect_near(isph_dt_shared_limit(s), 0.125 * h * h / 1e-6, "shared: visc_factor h^2 / nu");
  s->nut[9] = (isph_real)1e-3;
  expect_near(isph_dt_limit(s, 9), 0.125 * h * h / (1e-6 + 1e-3), "visc h^2 / (nu + nu_t), nu_t = 1e-3");
  assert_int_equal(isph_dt_culprit(s), 9);
  next_dt(s);
  assert_int_equal(s->dtl.limit, ISPH_DT_LIMIT_SPS);
  tu_sim_free(s);
  s = block("scalar.1 = 0 0 0.05 0.1\nscalar.diffusivity = 1e-3\nfluid.gravity = 0 0\ntime.dt_max = 100\n");
  assert_non_null(s);
  expect_near(isph_dt_shared_limit(s), 0.125 * h * h / 1e-3, "shared: visc_factor h^2 / Gamma");
  assert_int_equal(isph_dt_culprit(s), -1);
  next_dt(s);
  assert_int_equal(s->dtl.limit, ISPH_DT_LIMIT_DIFFUSIVITY);
  tu_sim_free(s);
}

/* After steps of a real scene: the controller's step is the smallest limit,
 * the culprit's when it is below the shared one. */
static void expect_agree(const char *path, const char *const *sets, int nsets, int steps) {
  isph_params p;
  isph_sim *s;
  isph_error err;
  isph_real dt, least, shared;
  int i, bad, k;
  assert_int_equal(tu_load_case(path, sets, nsets, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  for (k = 0; k < steps; k++) assert_int_equal(isph_step(s, &err), ISPH_OK);
  shared = least = isph_dt_shared_limit(s);
  for (i = 0; i < s->n_fluid; i++)
    if (isph_dt_limit(s, i) < least) least = isph_dt_limit(s, i);
  dt = next_dt(s);
  bad = isph_dt_culprit(s);
  printf("  %-36s step %ld: dt %.6g s, shared %.6g s, culprit %d (its limit %.6g s)\n", path, s->step,
         (double)dt, (double)shared, bad, bad >= 0 ? (double)isph_dt_limit(s, bad) : 0.0);
  assert_true(dt == least);
  if (bad >= 0) assert_true(isph_dt_limit(s, bad) == dt && dt < shared);
  else assert_true(dt == shared);
  tu_sim_free(s);
}

static void test_controller_and_report_agree(void **state) {
  static const char *const porous[] = {"time.end=100"};
  static const char *const sps[] = {"time.end=100", "sps.enabled=yes"};
  static const char *const two_fluids[] = {"time.end=100"};
  static const char *const diffusive[] = {"time.end=100", "scalar.diffusivity=0.05"}; /* the shared limit binds */
  (void)state;
  if (!ISPH_WITH_POROUS || !ISPH_WITH_SPS || !ISPH_WITH_MULTIFLUID) skip();
  expect_agree("cases/porous_dam_break.case", porous, 1, 20);
  expect_agree("cases/dam_break_small.case", sps, 2, 20);
  expect_agree("cases/lock_exchange.case", two_fluids, 1, 10);
  expect_agree("cases/lock_exchange.case", diffusive, 2, 10);
}

/* The step lands on the next output time (k time.output_every, a product)
 * or on time.end when that comes first, the last step setting t there
 * exactly; an output time within a rounding of time.end lands in its place. */
static void test_landing_points(void **state) {
  isph_sim *s = tu_scene("domain = 0 0 0.1 0.1\ndx = 0.01\nfluid.1 = 0 0 0.1 0.05\ntime.end = 0.12\n"
                         "time.output_every = 0.05\nsolver.free_surface = explicit\nfluid.gravity = 0 0\n");
  const double every = (double)(isph_real)0.05, end = (double)(isph_real)0.12; /* the keys are reals */
  isph_error err;
  (void)state;
  assert_non_null(s);
  assert_true(isph_sim_next_output(s) == every);
  assert_true(isph_sim_next_landing(s) == every);
  while (s->t < every) assert_int_equal(isph_step(s, &err), ISPH_OK);
  assert_true(s->t == every); /* exactly */
  assert_true(isph_sim_next_output(s) == 2 * every);
  while (s->t < 2 * every) assert_int_equal(isph_step(s, &err), ISPH_OK);
  assert_true(s->t == 2 * every);
  assert_true(isph_sim_next_landing(s) == end); /* time.end before 3 x 0.05 */
  while (!isph_sim_finished(s)) assert_int_equal(isph_step(s, &err), ISPH_OK);
  assert_true(s->t == end);
  printf("  landed on 0.05, 0.1 and time.end = 0.12 s exactly in %ld steps\n", s->step);
  s->prm.output_every = (isph_real)0.1;
  s->prm.t_end = (isph_real)0.3;
  s->t = 0.2;
  /* 3 x 0.1 is 0.30000000000000004 (in float 7.5e-9 short of 0.3f): the output time lands in time.end's place,
   * and the run ends there */
  assert_true(isph_sim_next_landing(s) == 3 * (double)(isph_real)0.1);
  s->t = 3 * (double)(isph_real)0.1;
  assert_true(isph_sim_finished(s));
  s->prm.output_every = 0;
  s->t = 0.2;
  assert_true(isph_sim_next_output(s) < 0);
  assert_true(isph_sim_next_landing(s) == (double)s->prm.t_end);
  tu_sim_free(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_limits_by_hand),
      cmocka_unit_test(test_seepage_speed),
      cmocka_unit_test(test_eddy_viscosity_and_diffusivity),
      cmocka_unit_test(test_controller_and_report_agree),
      cmocka_unit_test(test_landing_points),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
