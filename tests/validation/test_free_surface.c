/* The implicit free surface (solver.free_surface = implicit, the default;
 * tests/measured/free_surface.md): the PPE completes a
 * truncated support with virtual particles carrying the linear pressure that
 * vanishes on the surface, and the corrector's gradient sees the same
 * completed support (src/pairs.c: virtual_sums; src/pgrad.c: has_kgc). The
 * explicit treatment fails at the dam break's impact on the far wall
 * (t = 0.257 s), which the implicit one passes. Monaghan's elliptic drop
 * checks the free surface against a closed form, with no wall in the scene. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "isph/run.h"
#include "physics.h"
#include "series.h"
#include "testutil.h"

static double total_energy(const isph_sim *s) {
  return (double)s->stats.kinetic_energy + (double)s->stats.potential_energy;
}

/* cases/hydrostatic.case with one more case key, run to t_to (time.end
 * 0.1 s beyond: the taper of dt onto it stays outside the window): the
 * largest speed of the steps ending in [t_from, t_to], the bed pressure at
 * the end; the fluid mass must not change. */
static double still_tank(const char *set, double t_from, double t_to, double *pbed) {
  const char *sets[1];
  isph_params p;
  isph_sim *s;
  double vmax = 0, m0;
  sets[0] = set;
  assert_int_equal(tu_load_case("cases/hydrostatic.case", sets, 1, &p), 0);
  p.t_end = t_to + 0.1;
  s = tu_sim_new(&p);
  assert_non_null(s);
  m0 = tu_fluid_mass(s);
  while (s->t < t_to - 1e-12) {
    isph_error err;
    if (isph_step(s, &err)) fail_msg("step %ld: %s", s->step, err.message);
    if (s->t >= t_from && s->stats.max_speed > vmax) vmax = s->stats.max_speed;
  }
  *pbed = tu_bed_pressure(s, 1000, 9.81);
  assert_true(tu_fluid_mass(s) == m0);
  tu_sim_free(s);
  return vmax;
}

/* The still tank with the implicit free surface, 3 s. */
static void test_implicit_still_tank(void **state) {
  const double H = 0.1, g = 9.81, rho = 1000;
  double pbed, vmax = still_tank("solver.free_surface=implicit", 0.5, 3.0, &pbed);
  (void)state;
  /* issue 3's bound for the still tank: bed pressure within 2 % of rho g H */
  TU_CHECK_LE(fabs(pbed - rho * g * H) / (rho * g * H), 0.02, "bed pressure error / (rho g H)");
  /* issue 3: max speed below 1e-3 sqrt(g H) after the start-up transient
   * (1.1e-4 m/s here over 0.5-3 s). The simpler completions gave 1.3e-3
   * (mirror images at -P_i) and 0.020 m/s (virtual particles at P = 0), and
   * with L_i over the real neighbours in the gradient the tank blew up at
   * 0.26 s; with the support's deficit direction as the surface normal the
   * top row slid toward the middle, 1e-4 m/s at 1 s, 2.3e-3 at 2.5 s
   * (pairs.c: virtual_sums): hence 3 s. */
  TU_CHECK_LE(vmax, 1e-3 * sqrt(g * H), "max speed over 0.5-3 s [m/s]");
}

/* The same tank settled for 0.5 s (time.settle, src/step.c), then free:
 * what is left of the start-up motion is the scheme's own noise. */
static void test_settled_still_tank(void **state) {
  const double H = 0.1, g = 9.81;
  double pbed, vmax = still_tank("time.settle=0.5", 1.0, 2.0, &pbed);
  (void)state;
  /* 8e-7 m/s measured over 1-2 s (1.1e-4 unsettled): the bound is 1e-5
   * sqrt(g H), a hundredth of issue 3's, so a settling that does not settle
   * fails it. In float 1.1e-5 m/s (the PPE is solved to 100 eps = 1.2e-5
   * only, ppe.c): 1e-4 sqrt(g H) there. */
  TU_CHECK_LE(vmax, (ISPH_REAL_FLOAT ? 1e-4 : 1e-5) * sqrt(g * H), "settled for 0.5 s: max speed over 1-2 s [m/s]");
}

/* cases/dam_break.case with the implicit free surface and walls 0.8 m high
 * (the run-up jet climbs past the case's 0.4 m), through the impact on the
 * far wall at t = 0.257 s to t = 0.30 s. Later, while the jet climbs the
 * wall, the total energy rises again (by 4.2 % of E from 0.3 to 0.4 s in
 * double, 2.1 % with the surface normal switched rather than turned, pairs.c;
 * a particle is thrown over the wall at 0.455 s): the impact is passed, the
 * run-up is not yet right. */
static void test_implicit_dam_break_impact(void **state) {
  static const char *const sets[] = {"solver.free_surface=implicit", "domain=-0.01095 -0.01095 0.59495 0.9",
                                     "wall.2=-0.01095 0 0 0.8", "wall.3=0.584 0 0.59495 0.8"};
  isph_params p;
  isph_sim *s;
  double m0, e0, emax = 0, front = 0;
  int i;
  (void)state;
  assert_int_equal(tu_load_case("cases/dam_break.case", sets, 4, &p), 0);
  p.t_end = 0.30;
  s = tu_sim_new(&p);
  assert_non_null(s);
  m0 = tu_fluid_mass(s);
  e0 = -1;
  while (s->t < p.t_end - 1e-12) {
    isph_error err;
    if (isph_step(s, &err)) fail_msg("step %ld, t = %.4f s: %s", s->step, (double)s->t, err.message);
    if (e0 < 0) e0 = total_energy(s); /* after the first step: the potential energy of the lattice */
    if (total_energy(s) > emax) emax = total_energy(s);
  }
  for (i = 0; i < s->n_fluid; i++)
    if (s->x[i] > front) front = s->x[i];
  printf("  %ld steps, E = %.4f J/m at the first step, %.4f at t = 0.30 s\n", s->step, e0, total_energy(s));
  /* the water reached the far wall (x = 0.584 m) */
  assert_true(front > 0.57);
  /* nothing feeds energy into the flow: E = KE + PE can only fall (viscosity,
   * the impact), so any rise is the discretisation's. With the compact
   * projection it rose by 0.24 % at most, before the impact, and by up to
   * 1.8 % after it depending on the time step; the explicit treatment gained
   * 12 J/m (20 %) in the impact and blew up at t = 0.257 s. With the exact
   * projection (the case's) and the steps landing on the output times it
   * never rises above E at the first step (the ratio prints 1, double and
   * float). Bound: 1 %. */
  TU_CHECK_LE(emax / e0, 1.01, "max E(t) / E(first step)");
  assert_true(tu_fluid_mass(s) == m0);
  tu_sim_free(s);
}

/* Monaghan's (1994) elliptic drop, cases/elliptic_drop.case, against the
 * closed-form solution in cases/ref/analytic_elliptic_drop_Monaghan.csv
 * (columns t, a, b, A): semi-axes a(t), b(t), strain rate A(t), pressure
 * rho P(t) (1 - x^2/a^2 - y^2/b^2) with P = A^2 a^2 b^2 / (a^2 + b^2). */
typedef struct drop {
  double a, b, A;
} drop;

static drop drop_at(const double *ref, int rows, double t) {
  drop d = {ref[1], ref[2], ref[3]};
  int r;
  for (r = 0; r + 1 < rows; r++) {
    const double *lo = ref + 5 * r, *hi = lo + 5;
    if (t >= lo[0] && t <= hi[0]) {
      double w = (t - lo[0]) / (hi[0] - lo[0]);
      d.a = lo[1] + w * (hi[1] - lo[1]);
      d.b = lo[2] + w * (hi[2] - lo[2]);
      d.A = lo[3] + w * (hi[3] - lo[3]);
    }
  }
  return d;
}

/* Semi-axes from the second moments of the particles (equal volumes): a
 * uniform ellipse has <x^2> = a^2 / 4. Unlike "outermost particle + dx/2"
 * it does not depend on the spacing along each axis, which the strain
 * makes unequal. */
static void semi_axes(const isph_sim *s, double *a, double *b) {
  double sx = 0, sy = 0;
  int i;
  for (i = 0; i < s->n_fluid; i++) {
    sx += (double)s->x[i] * (double)s->x[i];
    sy += (double)s->y[i] * (double)s->y[i];
  }
  *a = 2 * sqrt(sx / s->n_fluid);
  *b = 2 * sqrt(sy / s->n_fluid);
}

static void test_elliptic_drop(void **state) {
  double ref[16 * 5], ke0 = 0, impulse = 0, impulse_exact = 0, pmin = 1e30, pmax = -1e30, a, b;
  int rows = tu_read_csv("analytic_elliptic_drop_Monaghan.csv", 5, ref, NULL, 16), i;
  isph_params p;
  isph_sim *s;
  drop d;
  (void)state;
  assert_true(rows >= 10);
  assert_int_equal(tu_load_case("cases/elliptic_drop.case", NULL, 0, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  for (i = 0; i < s->n_fluid; i++) ke0 += (double)s->m[i] * ((double)s->u[i] * s->u[i] + (double)s->v[i] * s->v[i]) / 2;
  while (s->t < p.t_end - 1e-12) {
    isph_error err;
    double pc, pe;
    if (isph_step(s, &err)) fail_msg("step %ld, t = %.6f s: %s", s->step, (double)s->t, err.message);
    /* the step's pressure against the solution at the step's middle */
    d = drop_at(ref, rows, (double)s->t - (double)s->dt / 2);
    pe = p.rho * d.A * d.A * d.a * d.a * d.b * d.b / (d.a * d.a + d.b * d.b);
    pc = isph_series_probe_pressure(s, 0, 0); /* the case's probe.1 */
    impulse += pc * (double)s->dt;
    impulse_exact += pe * (double)s->dt;
    if (s->step > 1 && pc / pe < pmin) pmin = pc / pe;
    if (s->step > 1 && pc / pe > pmax) pmax = pc / pe;
  }
  d = drop_at(ref, rows, (double)s->t);
  semi_axes(s, &a, &b);
  printf("  t = %.4f s, %ld steps: a = %.5f m (exact %.5f), b = %.5f m (exact %.5f); centre pressure / exact "
         "%.2f ... %.2f after the first step\n",
         (double)s->t, s->step, a, d.a, b, d.b, pmin, pmax);
  /* tolerance 1 %: the lattice disc's own moment radius is 0.3 % off R at
   * R/20, and the semi-axes converge (Jacobi; a: 1.3 / 0.01 / 0.07 %, b: 0.7 / 0.2 /
   * 0.14 % at R/20, R/40, R/80) */
  TU_CHECK_LE(fabs(a - d.a) / d.a, 0.01, "|a - a_exact| / a_exact at t = 8 ms");
  TU_CHECK_LE(fabs(b - d.b) / d.b, 0.01, "|b - b_exact| / b_exact at t = 8 ms");
  /* inviscid, no gravity, the surface at P = 0: the kinetic energy is
   * conserved; 1.4 / 0.7 / 0.3 % gained at R/20, R/40, R/80. Bound 1 %. */
  TU_CHECK_LE(fabs((double)s->stats.kinetic_energy - ke0) / ke0, 0.01, "|KE - KE(0)| / KE(0)");
  /* The centre pressure oscillates about the solution (tests/measured/
   * free_surface.md: the divergence of the moved particles' velocity, from which the
   * projection takes the pressure of a strain, is 21 % off on a strained
   * lattice); its time integral, the impulse that decelerates the drop, is
   * within 10 % (-1.2 % at R/40; with Jacobi -1.3 / -2.1 / +0.6 % at R/20,
   * R/40, R/80 and -9.0 % with the explicit free surface). */
  TU_CHECK_LE(fabs(impulse / impulse_exact - 1), 0.10, "|int p_c dt / exact - 1| over 0-8 ms");
  tu_sim_free(s);
}

/* disc.N and init.flow = strain are checked like the rectangles: a bad
 * radius, a disc outside the domain, a strain without its disc are refused
 * with the key; the disc holds the lattice points inside it. */
static void test_disc_checks(void **state) {
  isph_params p;
  isph_error err;
  isph_sim *s;
  (void)state;
  assert_int_equal(tu_load_case("cases/elliptic_drop.case", NULL, 0, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  /* pi R^2 / dx^2 = 5026.5 lattice cells: within one perimeter row, 2 pi R / dx = 251 */
  assert_true(fabs(s->n_fluid - 3.14159265358979 / (0.025 * 0.025)) < 2 * 3.14159265358979 / 0.025);
  tu_sim_free(s);
  p.disc[0][2] = -1;
  assert_int_equal(isph_params_check(&p, "drop", NULL, &err), ISPH_E_INPUT);
  assert_non_null(strstr(err.message, "disc.1: radius -1 must be positive"));
  p.disc[0][2] = 2;
  assert_int_equal(isph_params_check(&p, "drop", NULL, &err), ISPH_E_INPUT);
  assert_non_null(strstr(err.message, "disc.1 is not inside the domain"));
  p.n_disc = 0;
  assert_int_equal(isph_params_check(&p, "drop", NULL, &err), ISPH_E_INPUT);
  assert_non_null(strstr(err.message, "no fluid"));
  p.n_fluid = 1;
  p.fluid[0][0] = p.fluid[0][1] = -0.5;
  p.fluid[0][2] = p.fluid[0][3] = 0.5;
  assert_int_equal(isph_params_check(&p, "drop", NULL, &err), ISPH_E_INPUT);
  assert_non_null(strstr(err.message, "init.flow = strain is centred on disc.1"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_implicit_still_tank),
      cmocka_unit_test(test_settled_still_tank),
      cmocka_unit_test(test_implicit_dam_break_impact),
      cmocka_unit_test(test_elliptic_drop),
      cmocka_unit_test(test_disc_checks),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
