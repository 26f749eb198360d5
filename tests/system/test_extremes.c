/* Stability at the edges of the parameter space (issue 6, item 4): short runs
 * of the cases with one key pushed to an extreme. Each must finish without a
 * NaN (every step returns ISPH_OK), keep the kinetic energy below what the
 * initial state can release, keep the fluid mass bit for bit, and leave no
 * fluid particle inside a wall or outside the domain after any step. Where
 * the method cannot run a setting, the solver must refuse it with a message
 * naming the key. tests/measured/extremes.md lists
 * every extreme with its measured outcome. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "keys.h"
#include "physics.h"
#include "testutil.h"

typedef struct extreme {
  const char *name;
  const char *file;
  const char *sets[8];
  double t_end;  /* run to this time ... */
  int max_steps; /* ... or this many steps, whichever comes first */
} extreme;

static int outside(const isph_sim *s, int i) {
  int k;
  if (s->x[i] < s->prm.domain[0] || s->x[i] > s->prm.domain[2] || s->y[i] < s->prm.domain[1] ||
      s->y[i] > s->prm.domain[3])
    return 1;
  for (k = 0; k < s->prm.n_wall; k++) {
    const isph_real *r = s->prm.wall[k];
    if (s->x[i] > r[0] && s->x[i] < r[2] && s->y[i] > r[1] && s->y[i] < r[3]) return 1;
  }
  return 0;
}

/* Energy the initial state can release: its kinetic energy, the potential
 * energy above the lowest fluid particle and the work of the body force over
 * the run (|f| M U t, U = the larger of the initial speed and sqrt(2 |g| H)). */
static double energy_budget(const isph_sim *s, double t_end) {
  double gx = (double)s->prm.gravity[0], gy = (double)s->prm.gravity[1], g = sqrt(gx * gx + gy * gy);
  double fb = sqrt((double)s->prm.body_force[0] * s->prm.body_force[0] + (double)s->prm.body_force[1] * s->prm.body_force[1]);
  double ymin = 1e30, ymax = -1e30, ke = 0, pe = 0, mass = 0, u2 = 0;
  int i;
  for (i = 0; i < s->n_fluid; i++) {
    if (s->y[i] < ymin) ymin = s->y[i];
    if (s->y[i] > ymax) ymax = s->y[i];
  }
  for (i = 0; i < s->n_fluid; i++) {
    double v2 = (double)s->u[i] * s->u[i] + (double)s->v[i] * s->v[i];
    ke += 0.5 * s->m[i] * v2;
    pe += s->m[i] * g * ((double)s->y[i] - ymin + s->prm.dx);
    mass += s->m[i];
    if (v2 > u2) u2 = v2;
  }
  return ke + pe + fb * mass * (sqrt(u2) + sqrt(2 * g * (ymax - ymin + s->prm.dx))) * t_end;
}

static void run_extreme(const extreme *e) {
  isph_params p;
  isph_sim *s;
  double m0, budget, ke_max = 0, mass;
  int nsets = 0, clamps = 0, i;
  while (nsets < 8 && e->sets[nsets]) nsets++;
  if (tu_load_case(e->file, e->sets, nsets, &p)) fail_msg("%s: the case does not load", e->name);
  if (p.t_end > e->t_end) p.t_end = (isph_real)e->t_end;
  s = tu_sim_new(&p);
  assert_non_null(s);
  m0 = tu_fluid_mass(s);
  /* the initial state's energy, plus a floor of the hydrostatic test's rest
   * tolerance (speeds of 1e-3 sqrt(g H), issue 3) for scenes at rest */
  mass = m0;
  budget = energy_budget(s, p.t_end) + 0.5 * mass * 1e-6 * 9.81 * 0.1;
  while (s->t < p.t_end - 1e-12 && s->step < e->max_steps) {
    isph_error err;
    if (isph_step(s, &err)) fail_msg("%s: step %ld, t = %g s: %s", e->name, s->step, s->t, err.message);
    clamps += s->stats.wall_clamps;
    if (s->stats.kinetic_energy > ke_max) ke_max = s->stats.kinetic_energy;
    for (i = 0; i < s->n_fluid; i++)
      if (outside(s, i)) fail_msg("%s: step %ld: fluid particle %d at (%g, %g) is in a wall or out of the domain",
                                  e->name, s->step, i, (double)s->x[i], (double)s->y[i]);
  }
  printf("  %-34s %6d particles %5ld steps t = %-8.4g max KE %-10.3g (budget %-9.3g) max speed %-9.3g "
         "clamps %d out %ld\n",
         e->name, s->n, s->step, s->t, ke_max, budget, (double)s->stats.max_speed, clamps, s->stats.n_out);
  /* the initial state's energy bounds the kinetic energy */
  if (!(ke_max <= budget)) fail_msg("%s: kinetic energy %g exceeds the available %g J/m", e->name, ke_max, budget);
  /* particles carry fixed masses: the fluid's and the mass taken out (spray.c) make the initial mass */
  if (!(fabs(tu_fluid_mass(s) + s->stats.mass_out - m0) <= 1e-12 * m0))
    fail_msg("%s: fluid mass %.17g + mass out %.17g != initial %.17g", e->name, tu_fluid_mass(s), s->stats.mass_out, m0);
  tu_sim_free(s);
}

#define HYDRO "cases/hydrostatic.case"
#define DAM "cases/dam_break_small.case"
#define STRAT "cases/stratified_rest.case"
#define LOCK "cases/lock_exchange.case"
#define LAYER "cases/porous_layer_rest.case"
#define PDAM "cases/porous_dam_break.case"

/* two fluids: the concentration model with a density ratio near 1 and large */
static void test_density_ratio(void **state) {
  static const extreme e[] = {
      {"stratified, rho2/rho1 = 1.0001", STRAT, {"scalar.rho=1000.1", NULL}, 0.3, 100000},
      {"stratified, rho2/rho1 = 1.5", STRAT, {"scalar.rho=1500", NULL}, 0.3, 100000},
      {"lock exchange, rho2/rho1 = 1.0001", LOCK, {"scalar.rho=1000.1", NULL}, 0.3, 100000},
      {"lock exchange, rho2/rho1 = 1.5", LOCK, {"scalar.rho=1500", NULL}, 0.3, 100000},
  };
  size_t k;
  (void)state;
#if !ISPH_WITH_MULTIFLUID
  skip(); /* the two-fluid model is compiled out of this build */
#endif
  for (k = 0; k < sizeof e / sizeof e[0]; k++) run_extreme(&e[k]);
}

/* porous media at porosity 0.1 and 0.99, permeability down to 1e-12 m^2:
 * K = eta^2 d50^2 / (alpha (1 - eta)^2) (the layer, seed law) or eta^3 ...
 * (the dam, Kozeny-Carman); d50 is chosen to give K = 1.0e-12 m^2 at eta = 0.1 */
static void test_porosity(void **state) {
  static const extreme e[] = {
      {"porous layer, eta 0.1, K 1.0e-12 m^2", LAYER, {"porous.1=-1 -1 1 0.04 0.1 1.1e-4 150", NULL}, 0.3, 100000},
      {"porous layer, eta 0.99", LAYER, {"porous.1=-1 -1 1 0.04 0.99 0.01 150", NULL}, 0.3, 100000},
      {"porous dam, eta 0.1, K 1.0e-12 m^2", PDAM, {"porous.1=0.30 -1 0.59 1 0.1 3.49e-4 150", NULL}, 0.3, 100000},
      {"porous dam, eta 0.99", PDAM, {"porous.1=0.30 -1 0.59 1 0.99 0.0159 150", NULL}, 0.3, 100000},
  };
  size_t k;
  (void)state;
#if !ISPH_WITH_POROUS
  skip(); /* the porous model is compiled out of this build */
#endif
  for (k = 0; k < sizeof e / sizeof e[0]; k++) run_extreme(&e[k]);
}

static void test_viscosity(void **state) {
  static const extreme e[] = {
      {"dam break, nu = 1e-7 m^2/s", DAM, {"fluid.nu=1e-7", NULL}, 0.25, 100000},
      {"dam break, nu = 1 m^2/s", DAM, {"fluid.nu=1", NULL}, 0.25, 300},
      {"still tank, nu = 1 m^2/s", HYDRO, {"fluid.nu=1", "dx=0.005", "domain=-0.015 -0.015 0.215 0.15",
                                           "wall.1=-0.015 -0.015 0.215 0", "wall.2=-0.015 0 0 0.15",
                                           "wall.3=0.2 0 0.215 0.15", NULL},
       1.0, 300},
  };
  size_t k;
  (void)state;
  for (k = 0; k < sizeof e / sizeof e[0]; k++) run_extreme(&e[k]);
}

static void test_cfl(void **state) {
  static const extreme e[] = {
      {"dam break, cfl = 0.05", DAM, {"time.cfl=0.05", NULL}, 0.25, 100000},
      {"dam break, cfl = 0.07", DAM, {"time.cfl=0.07", NULL}, 0.25, 100000},
      {"dam break, cfl = 0.5", DAM, {"time.cfl=0.5", NULL}, 0.25, 100000},
  };
  size_t k;
  (void)state;
  for (k = 0; k < sizeof e / sizeof e[0]; k++) run_extreme(&e[k]);
}

static void test_resolution(void **state) {
  static const extreme e[] = {
      {"still tank, 10 particles deep", HYDRO, {"dx=0.01", "domain=-0.03 -0.03 0.23 0.15",
                                               "wall.1=-0.03 -0.03 0.23 0", "wall.2=-0.03 0 0 0.15",
                                               "wall.3=0.2 0 0.23 0.15", NULL},
       1.0, 100000},
      {"still tank, 200 particles deep", HYDRO, {"dx=0.0005", "domain=-0.0015 -0.0015 0.2015 0.15",
                                                "wall.1=-0.0015 -0.0015 0.2015 0", "wall.2=-0.0015 0 0 0.15",
                                                "wall.3=0.2 0 0.2015 0.15", NULL},
       1.0, 15},
  };
  size_t k;
  (void)state;
  for (k = 0; k < sizeof e / sizeof e[0]; k++) run_extreme(&e[k]);
}

static void test_geometry(void **state) {
  static const extreme e[] = {
      {"still tank, zero gravity", HYDRO, {"fluid.gravity=0 0", NULL}, 0.5, 100000},
      {"dam break, zero gravity", DAM, {"fluid.gravity=0 0", NULL}, 0.25, 100000},
      {"one particle in a corner", DAM, {"fluid.1=0 0 0.0073 0.0073", NULL}, 0.25, 100000},
      {"column touching the far wall", DAM, {"fluid.1=0.438 0 0.584 0.292", NULL}, 0.25, 100000},
      {"tank full to the far wall", DAM, {"fluid.1=0 0 0.584 0.146", NULL}, 0.25, 100000},
  };
  size_t k;
  (void)state;
  for (k = 0; k < sizeof e / sizeof e[0]; k++) run_extreme(&e[k]);
}

/* With the explicit free surface the small dam break at time.cfl = 0.05
 * threw a particle at 16 m/s (its surge runs at 3.4 m/s) at t = 0.104 s and
 * the speed bound of diag.c stopped it: a particle with one or two fluid
 * neighbours got a PPE row with a tiny diagonal. Such a particle is now a drop
 * at P = 0 (solver.min_fluid_neighbours, ppe.c) and the run goes through:
 * 929 steps to 0.25 s, max speed 2.6 m/s, no particle taken out. */
static void test_cfl_explicit(void **state) {
  static const extreme cfl = {"dam break, explicit free surface, cfl = 0.05", DAM,
                              {"time.cfl=0.05", "solver.free_surface=explicit", NULL}, 0.25, 100000};
  (void)state;
  run_extreme(&cfl);
}

/* A scene asking for a model the build compiled out (config.h ISPH_WITH_*)
 * is refused by isph_params_check with the key and the switch; in a full
 * build the same scene checks. */
static void test_models_compiled_out(void **state) {
  static const char *sets[][2] = {{"scalar.1=0 0 0.5 0.5", "ISPH_WITH_MULTIFLUID"}, {"sps.enabled=yes", "ISPH_WITH_SPS"}};
  static const int built[2] = {ISPH_WITH_MULTIFLUID, ISPH_WITH_SPS};
  int nkeys, k;
  const isph_key *keys = isph_params_keys(&nkeys);
  (void)state;
  for (k = 0; k < 2; k++) {
    isph_params p;
    isph_error err;
    isph_status st;
    isph_params_defaults(&p);
    isph_error_clear(&err);
    assert_int_equal(isph_case_set(keys, nkeys, &p, "fluid.1=0 0 1 1", &err), ISPH_OK);
    assert_int_equal(isph_case_set(keys, nkeys, &p, sets[k][0], &err), ISPH_OK);
    st = isph_params_check(&p, "test", NULL, &err);
    printf("  %-22s %s\n", sets[k][0], st ? err.message : "accepted (model compiled in)");
    if (built[k]) assert_int_equal(st, ISPH_OK);
    else {
      assert_int_equal(st, ISPH_E_INPUT);
      assert_non_null(strstr(err.message, sets[k][1]));
    }
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_density_ratio), cmocka_unit_test(test_porosity),  cmocka_unit_test(test_viscosity),
      cmocka_unit_test(test_cfl),
      cmocka_unit_test(test_resolution),    cmocka_unit_test(test_geometry),  cmocka_unit_test(test_cfl_explicit),
      cmocka_unit_test(test_models_compiled_out),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
