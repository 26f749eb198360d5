/* The measuring instruments of `make compare` (tests/support/compare_metrics.c):
 * the front finder and the front-speed fit of the lock exchange, and the
 * momentum budget of cases/momentum_tank.case. Tolerances and their sources
 * beside each assertion. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <cmocka.h>

#include "compare_metrics.h"
#include "physics.h"
#include "testutil.h"

/* A front that accelerates from rest, then runs at U (the slumping phase),
 * with a deterministic +-0.2 mm jitter: the fit must find the window from the
 * distances alone and recover U. */
static void test_front_speed_fit(void **state) {
  enum { N = 2000 };
  const double H = 0.1, U = 0.0466, dt = 0.004, ta = 1.0; /* constant acceleration U/ta up to ta */
  double t[N], d[N], d_exact[N], fit, to, tc;
  uint64_t r = 88172645463325252ULL;
  int k, first = -1, last = -1;
  (void)state;
  for (k = 0; k < N; k++) {
    double tk = dt * (k + 1), a;
    a = tu_uniform(&r);
    t[k] = tk;
    d_exact[k] = tk < ta ? U * tk * tk / (2 * ta) : U * (tk - ta / 2);
    d[k] = d_exact[k] + 4e-4 * a;
  }
  for (k = 0; k < N; k++) { /* the window by hand, on the exact curve */
    if (first < 0 && d_exact[k] >= H) first = k;
    if (last < 0 && d_exact[k] >= 3 * H) last = k;
  }
  assert_int_equal(cmp_front_speed(t, d_exact, N, H, 1, 3, &fit, &to, &tc), 0);
  printf("  exact front: U %.12g (set %.12g), window %.4f-%.4f s\n", fit, U, to, tc);
  /* a straight line is fitted exactly: round-off of ~1000 sums (1e-12) */
  assert_true(fabs(fit - U) < 1e-12 * U);
  /* the window opens and closes on the first samples past 1 H and 3 H */
  assert_true(to == t[first] && tc == t[last]);
  assert_int_equal(cmp_front_speed(t, d, N, H, 1, 3, &fit, &to, &tc), 0);
  printf("  jittered front: U %.6g, error %.2e\n", fit, fabs(fit - U) / U);
  /* +-0.2 mm uniform noise over a 0.2 m, ~1070-sample window: the slope's
   * standard error is 0.12 mm / (0.2 m sqrt(1070 / 12)) = 6e-5 relative; 1e-3 */
  assert_true(fabs(fit - U) < 1e-3 * U);
  /* a front that stops at 2.5 H never closes the window: no Fr */
  for (k = 0; k < N; k++)
    if (d[k] > 2.5 * H) d[k] = 2.5 * H;
  assert_int_equal(cmp_front_speed(t, d, N, H, 1, 3, &fit, &to, &tc), -1);
  assert_true(isnan(fit) && to == t[first] && isnan(tc));
}

/* The lock exchange at t = 0: the fronts sit at the gate; a heavy particle in
 * the lower half past the gate moves the bed front, one in the upper half
 * does not (and the same for the light current). */
static void test_front_finder(void **state) {
  isph_params p;
  isph_sim *s;
  const double tol = ISPH_REAL_FLOAT ? 1e-6 : 1e-12;
  double gate, bed, H, dx;
  char why[160];
  int i, low = -1, high = -1;
  (void)state;
  assert_int_equal(tu_load_case("cases/lock_exchange.case", NULL, 0, &p), 0);
  assert_int_equal(cmp_lock_gate(&p, &gate, why, (int)sizeof why), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  bed = cmp_bed(&p);
  H = cmp_depth(&p);
  dx = p.dx;
  printf("  gate %.4f m, bed %.4f m, H %.4f m, g' %.5f m/s^2, fronts %.5f %.5f m\n", gate, bed, H,
         cmp_reduced_gravity(&p), cmp_front_x(s, bed, H), cmp_surface_front_x(s, bed, H));
  /* lattice: particles at cell centres, half a spacing either side of the gate (round-off of the
   * positions: 1e-12 m in double, 1e-6 m in float) */
  assert_true(fabs(cmp_front_x(s, bed, H) - (gate - dx / 2)) < tol);
  assert_true(fabs(cmp_surface_front_x(s, bed, H) - (gate + dx / 2)) < tol);
  for (i = 0; i < s->n_fluid; i++) { /* a light particle near the bed and one near the surface, at x > 0.6 m */
    if (s->x[i] > 0.6 && s->y[i] < bed + 0.2 * H && low < 0) low = i;
    if (s->x[i] > 0.6 && s->y[i] > bed + 0.8 * H && high < 0) high = i;
  }
  assert_true(low >= 0 && high >= 0);
  s->c[high] = 1;
  assert_true(fabs(cmp_front_x(s, bed, H) - (gate - dx / 2)) < tol); /* upper half: not the bed front */
  s->c[low] = 1;
  assert_true(cmp_front_x(s, bed, H) == (double)s->x[low]);
  s->c[low] = s->c[high] = 0;
  for (i = 0, low = high = -1; i < s->n_fluid; i++) { /* the same for the light current, at x < 0.2 m */
    if (s->x[i] < 0.2 && s->y[i] < bed + 0.2 * H && low < 0) low = i;
    if (s->x[i] < 0.2 && s->y[i] > bed + 0.8 * H && high < 0) high = i;
  }
  s->c[low] = 0;
  assert_true(fabs(cmp_surface_front_x(s, bed, H) - (gate + dx / 2)) < tol);
  s->c[high] = 0;
  assert_true(cmp_surface_front_x(s, bed, H) == (double)s->x[high]);
  /* g' = 9.81 * 10 / 1000 from the case's densities (round-off of g' ~ 0.1 m/s^2) */
  assert_true(fabs(cmp_reduced_gravity(&p) - 9.81 * (p.scalar_rho - p.rho) / p.rho) < 10 * tol);
  /* a scene whose lock is not at the left end is refused with a reason */
  p.scalar[0][0] = (isph_real)0.1;
  assert_int_equal(cmp_lock_gate(&p, &gate, why, (int)sizeof why), -1);
  printf("  refused: %s\n", why);
  tu_sim_free(s);
}

static double budget_drift(const char *op, int steps) {
  const char *sets[1] = {NULL};
  char set[64];
  isph_params p;
  isph_sim *s;
  double P0[2], P[2], F[2], scale, t = 0, worst = 0;
  int k;
  snprintf(set, sizeof set, "solver.pressure_gradient=%s", op);
  sets[0] = set;
  assert_int_equal(tu_load_case("cases/momentum_tank.case", sets, 1, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  cmp_momentum(s, P0);
  cmp_external_force(s, F);
  scale = cmp_momentum_scale(s);
  assert_true(scale > 0);
  for (k = 0; k < steps; k++) {
    isph_error err;
    double d;
    assert_int_equal(isph_step(s, &err), ISPH_OK);
    t += (double)s->dt;
    cmp_momentum(s, P);
    d = cmp_momentum_drift(P, P0, F, t, scale);
    if (d > worst) worst = d;
  }
  {
    const double none[2] = {0, 0};
    /* the budget's force term matters: without it the drift is t |F| / scale,
     * 0.2 here (f = 1e-3 m/s^2, 1 s, mean |u| 5e-3 m/s); above 1e-3 */
    assert_true(cmp_momentum_drift(P, P0, none, t, scale) > 1e-3);
  }
  tu_sim_free(s);
  return worst;
}

/* The momentum box: a conservative operator keeps the budget to round-off;
 * the difference form, not conservative (src/pgrad.c), is measured above it. */
static void test_momentum_budget(void **state) {
  const int steps = 100;
  /* every velocity rounded at each step (relative eps: 1.1e-16 double, 6e-8
   * float), in random directions over N = 1600 particles: the budget drifts
   * by eps sqrt(steps / N) = 3e-17 / 1.5e-8 relative, more from the rounded
   * pair sums (measured 4e-15 / 6e-9); bounds 1e-12 / 1.5e-7 */
  const double roundoff = ISPH_REAL_FLOAT ? 1.5e-7 : 1e-12;
  double sym = budget_drift("symmetric", steps), dif = budget_drift("difference", steps);
  (void)state;
  printf("  momentum drift after %d steps: symmetric %.2e, difference %.2e\n", steps, sym, dif);
  assert_true(sym < roundoff);
  /* the instrument sees a non-conservative operator: 10 times the round-off bound */
  assert_true(dif > 10 * roundoff);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_front_speed_fit),
      cmocka_unit_test(test_front_finder),
      cmocka_unit_test(test_momentum_budget),
  };
  /* config.h: a build without the model has nothing to test here */
  return TU_RUN_GROUP_IF(ISPH_WITH_MULTIFLUID, "the two-fluid model is compiled out of this build (ISPH_WITH_MULTIFLUID=0)", tests);
}
