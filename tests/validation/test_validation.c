/* Validation of the single-fluid solver against analytic solutions and
 * experiments. Each assertion gives its tolerance and where it comes from. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>

#include "physics.h"
#include "testutil.h"
#include "tradeoff_cases.h"

static int inside_wall(const isph_sim *s, int i) {
  int k;
  for (k = 0; k < s->prm.n_wall; k++) {
    const isph_real *r = s->prm.wall[k];
    if (s->x[i] > r[0] && s->x[i] < r[2] && s->y[i] > r[1] && s->y[i] < r[3]) return 1;
  }
  return 0;
}

/* Still water, cases/hydrostatic.case: H = 0.1 m, 40 particles deep. */
static void test_hydrostatic(void **state) {
  const double H = 0.1, g = 9.81, rho = 1000, settle = 0.5, t_end = 1.0;
  isph_params p;
  isph_sim *s;
  double vmax = 0, m0, pbed;
  int i, clamps = 0;
  (void)state;
  assert_int_equal(tu_load_case("cases/hydrostatic.case", NULL, 0, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  m0 = tu_fluid_mass(s);
  while (s->t < t_end - 1e-12) {
    isph_error err;
    if (isph_step(s, &err)) fail_msg("step %ld: %s", s->step, err.message);
    clamps += s->stats.wall_clamps;
    if (s->t >= settle && s->stats.max_speed > vmax) vmax = s->stats.max_speed;
  }
  /* bed pressure: bottom row mean continued hydrostatically to y = 0 */
  pbed = tu_bed_pressure(s, rho, g);
  printf("hydrostatic: %ld steps, bed pressure %.2f Pa, rho g H = %.2f Pa\n", s->step, pbed, rho * g * H);
  /* issue 3: bed pressure within 2 % of rho g H after settling */
  TU_CHECK_LE(fabs(pbed - rho * g * H) / (rho * g * H), 0.02, "bed pressure error / (rho g H)");
  /* issue 3: max speed below 1e-3 sqrt(g H) after the start-up transient */
  TU_CHECK_LE(vmax, 1e-3 * sqrt(g * H), "max speed after 0.5 s [m/s]");
  /* no particle crosses a wall: the guard never acted, none is inside */
  TU_CHECK_LE(clamps, 0, "fluid particles put back out of a wall");
  for (i = 0; i < s->n_fluid; i++) assert_false(inside_wall(s, i));
  /* mass is carried by particles: exact */
  assert_true(tu_fluid_mass(s) == m0);
  tu_sim_free(s);
}

/* Plane Poiseuille flow, cases/poiseuille.case, against the steady series
 * solution (Morris, Fox & Zhu 1997; cases/ref/analytic_Poiseuille_Couette_startup.csv). */
static void test_poiseuille(void **state) {
  double ref[300 * 3], err2 = 0, ref2 = 0;
  char labels[300][32];
  isph_params p;
  isph_sim *s;
  int n = tu_read_csv("analytic_Poiseuille_Couette_startup.csv", 4, ref, labels, 300), i, k;
  const double L = 1e-3;
  (void)state;
  assert_true(n > 0);
  assert_int_equal(tu_load_case("cases/poiseuille.case", NULL, 0, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  assert_int_equal(tu_run_until(s, 2.0), 0);
  for (i = 0; i < s->n_fluid; i++) {
    double eta = (double)s->y[i] / L, ue = 0;
    /* linear interpolation in the steady (t = 1e9) rows of y/L, spacing 0.05 */
    for (k = 0; k + 1 < n; k++) {
      const double *a = ref + 4 * k, *b = ref + 4 * (k + 1);
      if (labels[k][0] == 'p' && labels[k + 1][0] == 'p' && a[1] > 1e8 && b[1] > 1e8 && eta >= a[2] &&
          eta <= b[2])
        ue = a[3] + (b[3] - a[3]) * (eta - a[2]) / (b[2] - a[2]);
    }
    err2 += ((double)s->u[i] - ue) * ((double)s->u[i] - ue);
    ref2 += ue * ue;
  }
  printf("poiseuille: %ld steps, %d fluid particles, 20 across\n", s->step, s->n_fluid);
  /* issue 3: L2 error below 2 % at steady state with 20 particles across */
  TU_CHECK_LE(sqrt(err2 / ref2), 0.02, "L2 error of u at steady state");
  tu_sim_free(s);
}

/* Dry-bed dam break, cases/dam_break.case, T <= 3.
 *
 * What an instantaneous inviscid release must do, asserted:
 *  - the first instants: at t = 0+ the column is a potential flow whose
 *    pressure solves Laplace's equation in [0, a] x [0, 2a] with P = 0 on the
 *    free faces (y = 2a, x = a), dP/dx = 0 on the wall and dP/dy = -rho g on
 *    the bed. With P = rho g (2a - y) + q, q = sum_n A_n cosh(k_n x) cos(k_n y),
 *    k_n = (2n + 1) pi / (4a), A_n = -rho g / (a k_n^2 cosh(k_n a)), the wall
 *    pushes the fluid with F = rho g a^2 [2 - sum_n (-1)^n / ((k_n a)^3
 *    cosh(k_n a))] = 0.45578 rho g a^2, so its horizontal momentum grows as
 *    P_x / (M g t) = F / (2 rho g a^2) = 0.2279 while the flow is that of
 *    t = 0+ (10 ms here: 0.2275 at a/40 with the case's exact projection,
 *    0.2286 with the compact one);
 *  - the front of Koshizuka & Oka's (1996) MPS computation of the same
 *    geometry, also released at once (cases/ref/dambreak_KoshizukaOka1996_MPS.csv),
 *    within 3 % at t = 0.05 ... 0.24 s.
 * Against the experiment of Martin & Moyce (1952) (column a = 2.25 in,
 * cases/ref/dambreak_MartinMoyce1952.csv; a = 1.125 in, _a1125.csv, a
 * cross-check) the model runs 14-18 % ahead on raw times at every
 * resolution; DFSPH (SPlisHSPlasH 2.16) started from a column at its rest
 * density runs +14.6 ... +20.2 % ahead as well (its "within 2.5 %" with the
 * default set-up comes from its particles starting at 80 % of the rest
 * density and the column packing down by 16 % in the first 50 ms;
 * tests/measured/dam_break.md). One shift of the experiment's clock (its release is not
 * instantaneous) brings both columns within 5 %: kept as a diagnostic. */
#define FRONT_DT 0.01 /* sampling interval of the front history, in T */
#define FRONT_MAX 301 /* samples for T = 0 ... 3 */

/* Z(T) from the history sampled every FRONT_DT (linear between samples);
 * Z = 1 before the release. */
static double front_at(const double *Zh, int n, double T) {
  double u = T / FRONT_DT;
  int k = (int)u;
  if (T <= 0) return 1.0;
  if (k >= n - 1) return Zh[n - 1];
  return Zh[k] + (Zh[k + 1] - Zh[k]) * (u - k);
}

/* Worst |Z(T - shift) - Z_exp| / Z_exp over the rows of ref with T up to
 * the history's end, (n - 1) FRONT_DT. */
static double worst_error(const double *Zh, int n, const double *ref, int rows, double shift) {
  double worst = 0;
  int r;
  for (r = 0; r < rows && ref[2 * r] <= (n - 1) * FRONT_DT; r++) {
    double e = fabs(front_at(Zh, n, ref[2 * r] - shift) - ref[2 * r + 1]) / ref[2 * r + 1];
    if (e > worst) worst = e;
  }
  return worst;
}

/* The experiment's time origin relative to the model's: the shift
 * 0 <= dT <= 0.5 (step 0.001) that minimises the worst error. */
static double best_shift(const double *Zh, int n, const double *ref, int rows) {
  double best = 0, least = 1e30;
  int i;
  for (i = 0; i <= 500; i++) {
    double e = worst_error(Zh, n, ref, rows, 0.001 * i);
    if (e < least) least = e, best = 0.001 * i;
  }
  return best;
}

/* F / (2 rho g a^2) of the t = 0+ potential flow (see above): 0.22789. */
static double wall_force_ratio(void) {
  const double pi = 3.14159265358979323846;
  double f = 2;
  int k;
  for (k = 0; k < 40; k++) {
    double ka = (2 * k + 1) * pi / 4;
    f -= (k % 2 ? -1 : 1) / (ka * ka * ka * cosh(ka));
  }
  return f / 2;
}

/* The fluid's horizontal momentum over M g t. */
static double momentum_ratio(const isph_sim *s) {
  double px = 0, m = 0;
  int i;
  for (i = 0; i < s->n_fluid; i++) {
    px += (double)s->m[i] * s->u[i];
    m += (double)s->m[i];
  }
  return px / (m * 9.81 * s->t);
}

/* Z of the KO MPS table at T (linear), or -1 past its end. */
static double table_at(const double *tab, int rows, double T) {
  int r;
  for (r = 0; r + 1 < rows; r++)
    if (tab[2 * r] <= T && T <= tab[2 * r + 2])
      return tab[2 * r + 1] + (tab[2 * r + 3] - tab[2 * r + 1]) * (T - tab[2 * r]) / (tab[2 * r + 2] - tab[2 * r]);
  return -1;
}

static void test_dam_break(void **state) {
  double ref[16 * 2], ref_half[16 * 2], ko[32 * 2], Zh[FRONT_MAX], m0, t_end = 0, shift, px5 = 0, px10 = 0, ko_worst = 0;
  isph_params p;
  isph_sim *s;
  const double a = 0.146, g = 9.81, k = sqrt(2 * g / a);
  int n = tu_read_csv("dambreak_MartinMoyce1952.csv", 2, ref, NULL, 16),
      n_half = tu_read_csv("dambreak_MartinMoyce1952_a1125.csv", 2, ref_half, NULL, 16),
      n_ko = tu_read_csv("dambreak_KoshizukaOka1996_MPS.csv", 2, ko, NULL, 32), r, j, samples, failures = 0;
  (void)state;
  assert_true(n >= 4 && n_half >= 4 && n_ko >= 10);
  /* to the last row with T <= 3 of the reference; the a = 1.125 in column's
   * row at T = 2.95 (Z = 3.73) lies past it, with the model's front at the
   * far wall (Z = 4) */
  for (r = 0; r < n && ref[2 * r] <= 3.0; r++) t_end = ref[2 * r];
  samples = (int)(t_end / FRONT_DT) + 2; /* one sample past the last row */
  if (samples < (int)(0.24 * k / FRONT_DT) + 2) samples = (int)(0.24 * k / FRONT_DT) + 2; /* and to t = 0.24 s */
  assert_true(samples <= FRONT_MAX);
  assert_int_equal(tu_load_case("cases/dam_break.case", NULL, 0, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  m0 = tu_fluid_mass(s);
  for (j = 0; j < samples; j++) {
    while (s->t < j * FRONT_DT / k) {
      isph_error err;
      if (isph_step(s, &err)) fail_msg("step %ld: %s", s->step, err.message);
      /* CG converges in every step: solver.tolerance of the case, raised to
       * 100 eps where the precision cannot reach it (ppe.c) */
      if (!(s->stats.cg_residual <= p.cg_tolerance || s->stats.cg_residual <= 100 * ISPH_REAL_EPS)) failures++;
      if (px5 == 0 && s->t >= 0.005) px5 = momentum_ratio(s);
      if (px10 == 0 && s->t >= 0.010) px10 = momentum_ratio(s);
    }
    /* front of the continuous water, not spray (tests/support/tradeoff_cases.h), and
     * its leading edge half a spacing beyond the particle's centre */
    Zh[j] = (to_front(s) + p.dx / 2) / a;
  }
  assert_int_equal(failures, 0);
  assert_true(tu_fluid_mass(s) == m0);
  printf("  P_x / (M g t) = %.4f at 5 ms, %.4f at 10 ms; t = 0+ potential flow %.4f\n", px5, px10, wall_force_ratio());
  /* 5 ms is the first step (dt = 5.5 ms): the exact projection's stabiliser eps A (src/projection.c) acts on
   * the whole pressure there (the warm start is 0), -5.1 % (the compact projection: +0.3 %); by 10 ms
   * the momentum has caught up */
  TU_CHECK_LE(fabs(px5 / wall_force_ratio() - 1), 0.06, "t = 0+ wall force, relative error at 5 ms");
  TU_CHECK_LE(fabs(px10 / wall_force_ratio() - 1), 0.01, "t = 0+ wall force, relative error at 10 ms");
  for (j = 1; j <= 5; j++) { /* t = 0.05 ... 0.20 s and 0.24 s (the case ends at 0.25 s) */
    double t = j < 5 ? 0.05 * j : 0.24, T = t * k, zk = table_at(ko, n_ko, T), z = front_at(Zh, samples, T);
    printf("  t = %.2f s: Z = %.3f, Koshizuka & Oka MPS %.3f (%+.1f %%)\n", t, z, zk, 100 * (z - zk) / zk);
    if (fabs(z - zk) / zk > ko_worst) ko_worst = fabs(z - zk) / zk;
  }
  TU_CHECK_LE(ko_worst, 0.03, "worst |Z - Z_KO| / Z_KO, t = 0.05 ... 0.24 s");
  shift = best_shift(Zh, samples, ref, n);
  for (r = 0; r < n && ref[2 * r] <= 3.0; r++) {
    double T = ref[2 * r], Z = ref[2 * r + 1], zs = front_at(Zh, samples, T), zl = front_at(Zh, samples, T - shift);
    printf("  T = %.3f: Z = %.3f, Martin & Moyce %.3f (%+.1f %%; at T - %.3f: %+.1f %%), Ritter bound %.3f\n", T, zs,
           Z, 100 * (zs - Z) / Z, shift, 100 * (zl - Z) / Z, 1 + 2 * T);
    /* Ritter's inviscid shallow-water front, Z = 1 + 2T (H = 2a: 2 sqrt(g H) t / a
     * = 2T, Ritter 1892), is an upper bound */
    assert_true(zs < 1 + 2 * T);
  }
  printf("  the experiment's time origin lies dT = %.3f (%.1f ms) before the model's\n", shift, 1e3 * shift / k);
  /* against the experiment, raw: 14-18 % ahead at every resolution (a/20,
   * a/40, a/80), as an instantaneous inviscid release is (see the top); the
   * bound asserted is what the solver holds, 20 %. */
  TU_CHECK_LE(worst_error(Zh, samples, ref, n, 0), 0.20, "worst |Z - Z_exp| / Z_exp for T <= 3");
  /* The lead is a delay of the experiment's time origin, not a faster front:
   * one shift dT of the experiment's clock brings every row within 5 %, the
   * reproducibility of the experiment (its two column sizes differ by up to
   * 3.5 % at equal T, the two files in cases/ref), and the shift fitted on the
   * a = 2.25 in column holds for the a = 1.125 in one. The shift is the time
   * the real column takes to be let go (the model's starts at once); a/20,
   * a/40, a/80 give dT = 0.263, 0.288, 0.292 (23-25 ms). */
  TU_CHECK_LE(worst_error(Zh, samples, ref, n, shift), 0.05, "worst error at T - dT, a = 2.25 in");
  TU_CHECK_LE(worst_error(Zh, samples, ref_half, n_half, shift), 0.05, "worst error at T - dT, a = 1.125 in");
  tu_sim_free(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_hydrostatic),
      cmocka_unit_test(test_poiseuille),
      cmocka_unit_test(test_dam_break),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
