/* The exact projection (src/projection.c) cannot add kinetic energy: its
 * pressure gradient G is the adjoint of its divergence D (walls and free
 * surface included), so one projection u = u* - dt G p of any velocity field
 * lowers sum m |u|^2 / 2 by dt^2 / 2 sum m |G p|^2 and more (the compact
 * stabiliser eps A only adds to the loss). Checked on 1000 random velocity
 * fields over five jittered particle sets of a tank with walls on three
 * sides and an open top (the implicit free surface). Gravity is off: the
 * test is of the projection alone (gravity's work is the ledger's other
 * entry). Half the fields are random (~1 m/s), half nearly solenoidal (a
 * projected field plus 1 % noise). The compact projection of the default
 * (ppe.c + pgrad.c, its gradient not the adjoint of its divergence) is
 * measured on the same fields for comparison: it happens not to raise the
 * energy of any of them, but nothing guarantees it, and in the dam break's
 * impact it does (the ledger's e_projection, tests/measured/energy.md). */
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

#define SETS 5
#define FIELDS 200 /* per set: 1000 in all */

/* A tank 0.2 x 0.1 m of water at dx = 0.01 m (200 fluid particles), walls
 * three layers thick below and at the sides, open top. */
static isph_sim *tank(int exact) {
  static int lines[ISPH_PARAMS_LINES];
  char text[768];
  isph_params p;
  isph_error err;
  snprintf(text, sizeof text,
           "domain = -0.03 -0.03 0.23 0.2\ndx = 0.01\nfluid.1 = 0 0 0.2 0.1\n"
           "wall.1 = -0.03 -0.03 0.23 0\nwall.2 = -0.03 0 0 0.2\nwall.3 = 0.2 0 0.23 0.2\n"
           "fluid.gravity = 0 0\ntime.end = 1\nsolver.tolerance = 1e-12\nsolver.max_iterations = 20000\n"
           "solver.projection = %s\n",
           exact ? "exact" : "compact");
  if (isph_params_load(&p, lines, text, strlen(text), "tank", NULL, 0, &err) != ISPH_OK)
    fail_msg("tank: line %d: %s", err.line, err.message);
  return tu_sim_new(&p);
}

/* Jitter the fluid by +-jitter dx, then the step's geometry. */
static void jitter(isph_sim *s, double amount, uint64_t *r) {
  isph_error err;
  int i;
  for (i = 0; i < s->n_fluid; i++) {
    s->x[i] += (isph_real)(amount * s->prm.dx * 2 * tu_uniform(r));
    s->y[i] += (isph_real)(amount * s->prm.dx * 2 * tu_uniform(r));
  }
  assert_int_equal(isph_grid_build(&s->grid, s->n, s->x, s->y, &err), ISPH_OK);
  isph_pairs_update(s);
}

/* One projection of the field in us, vs; returns the relative change of KE. */
static double project(isph_sim *s, int exact, isph_real dt) {
  isph_error err;
  double ke0 = 0, ke1 = 0;
  int i;
  for (i = 0; i < s->n; i++) s->p[i] = 0;
  for (i = s->n_fluid; i < s->n; i++) s->us[i] = s->vs[i] = 0;
  if (exact) {
    if (isph_projection_solve(s, dt, &err) != ISPH_OK) fail_msg("exact projection: %s", err.message);
    isph_projection_accel(s);
  } else {
    assert_int_equal(isph_ppe_solve(s, dt, &err), ISPH_OK);
    isph_pgrad_accel(s, dt, s->ax, s->ay);
  }
  for (i = 0; i < s->n_fluid; i++) {
    double u = s->us[i] + dt * s->ax[i], v = s->vs[i] + dt * s->ay[i];
    ke0 += (double)s->m[i] * ((double)s->us[i] * s->us[i] + (double)s->vs[i] * s->vs[i]) / 2;
    ke1 += (double)s->m[i] * (u * u + v * v) / 2;
  }
  return (ke1 - ke0) / ke0;
}

static void test_projection_energy(void **state) {
  static const double amounts[SETS] = {0.0, 0.05, 0.1, 0.15, 0.2};
  double worst[2] = {-1, -1};
  int raised[2] = {0, 0}, exact, set, k, i;
  (void)state;
  for (exact = 0; exact < 2; exact++) {
    uint64_t r = 2463534242ULL;
    for (set = 0; set < SETS; set++) {
      isph_sim *s = tank(exact);
      jitter(s, amounts[set], &r);
      for (k = 0; k < FIELDS; k++) {
        double d;
        double noise = k % 2 ? 0.01 : 1;
        for (i = 0; i < s->n_fluid; i++) { /* a random field of ~1 m/s */
          s->us[i] = (isph_real)(2 * tu_uniform(&r));
          s->vs[i] = (isph_real)(2 * tu_uniform(&r));
        }
        s->step = 1; /* the wall ghosts of the compact path continue gp = 0 */
        if (noise < 1) { /* every other field: nearly solenoidal, a projected field plus 1 % noise */
          (void)project(s, exact, ISPH_R(1e-3));
          for (i = 0; i < s->n_fluid; i++) {
            s->us[i] += (isph_real)(ISPH_R(1e-3) * s->ax[i] + noise * 2 * tu_uniform(&r));
            s->vs[i] += (isph_real)(ISPH_R(1e-3) * s->ay[i] + noise * 2 * tu_uniform(&r));
          }
        }
        d = project(s, exact, ISPH_R(1e-3));
        if (d > worst[exact]) worst[exact] = d;
        if (d > 1e-12) raised[exact]++;
      }
      tu_sim_free(s);
    }
  }
  printf("  1000 random fields, jitter 0-0.2 dx: compact projection raised KE in %d (worst %+.2e), "
         "exact in %d (worst %+.2e)\n",
         raised[0], worst[0], raised[1], worst[1]);
  /* the claim: the exact projection never raises the kinetic energy (1e-12 relative: round-off and
   * the CG residual at tolerance 1e-12) */
  TU_CHECK_LE(worst[1], ISPH_REAL_FLOAT ? 1e-5 : 1e-12, "exact projection: largest relative KE gain");
  assert_int_equal(raised[1], ISPH_REAL_FLOAT ? raised[1] : 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_projection_energy)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
