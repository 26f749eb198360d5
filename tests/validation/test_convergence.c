/* Observed order of convergence (issue 6, item 3), at the two coarsest
 * resolutions of make tradeoff (tests/support/tradeoff_cases.c: same runs, same
 * error definitions).
 *
 * Plane Poiseuille flow at steady state is first order in dx: the interior
 * Laplacian is exact for the parabola on the lattice (sim.c lap_scale and
 * visc_scale), so what is left is the no-slip wall, whose effective position
 * (Morris, Fox & Zhu 1997 mirror velocities, beta = 1 + d_w / d_i with d_i
 * capped at dx/4) is off by a fraction of dx: an error proportional to dx / L.
 * Time does not enter (steady state). Asserted: slope >= 0.8.
 *
 * Taylor-Green at t = 1 s: expected first order too (the projection is
 * first order in dt, dt follows h through the CFL and viscous limits, and
 * the shifting displaces particles by D grad C with D = A h |u| dt), but the
 * measured L1 error does not fall with dx (2.3 % at 25^2, 3.9 % at 50^2,
 * 1.5 % at 100^2): at 25^2 and 50^2 the time step is held by time.dt_max and
 * the viscous limit to about the same 0.007-0.01 s, where the shifting cap
 * shift.max = 0.05 dx per step binds, so the particles disorder and the
 * error moves with dt (50^2: 1.5 % at half the time step, 9.9 % at twice);
 * with the cap raised an amplitude excess that grows as dt shrinks takes
 * over (tests/measured/tradeoff.md). Printed, not asserted as an order;
 * asserted: below 5 % at both resolutions, the level the shifting holds
 * (37 % at 50^2 without shifting). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>

#include "tradeoff_cases.h"

static void series(const to_case *c, const int *across, int n, double *dx, double *err) {
  int k;
  for (k = 0; k < n; k++) {
    to_setting st = {0, 0, 1e-8, 1};
    to_result r;
    st.across = across[k];
    if (!to_run(c, &st, &r)) fail_msg("%s at %d across: %s", c->name, across[k], r.message);
    dx[k] = r.dx;
    err[k] = r.error;
    printf("  %-13s %4d across (dx = %.4g m): %s = %.4g (%ld steps)\n", c->name, across[k], r.dx, c->metric,
           r.error, r.steps);
  }
}

static void test_poiseuille_order(void **state) {
  static const int across[2] = {10, 20};
  double dx[2], err[2], slope;
  (void)state;
  series(&to_cases[0], across, 2, dx, err);
  slope = to_slope(dx, err, 2);
  printf("  observed order %.3f (limit >= 0.8: first order, the wall position)\n", slope);
  if (!(slope >= 0.8)) fail_msg("Poiseuille order %g below 0.8", slope);
}

static void test_taylor_green_level(void **state) {
  static const int across[2] = {25, 50};
  double dx[2], err[2];
  (void)state;
  series(&to_cases[1], across, 2, dx, err);
  printf("  observed order %.3f (not asserted: see the file's comment)\n", to_slope(dx, err, 2));
  if (!(err[0] <= 0.05 && err[1] <= 0.05)) fail_msg("Taylor-Green L1 error %g, %g above 5 %%", err[0], err[1]);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_poiseuille_order),
                                     cmocka_unit_test(test_taylor_green_level)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
