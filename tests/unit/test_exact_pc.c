/* The exact projection's preconditioners (src/projection_pc.c): the compact
 * surrogate S is symmetric and diagonally dominant (so positive definite),
 * every preconditioner solves the same system to the same pressure, the AMG
 * count stays flat from a/40 to a/80 while Jacobi's grows, and a closed box
 * (no P = 0 row anywhere: the pinned unknown) converges. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "physics.h"
#include "testutil.h"

static void check_le(double got, double bound, const char *what) {
  print_message("  %-60s %10.4g (bound %.4g)\n", what, got, bound);
  if (!(got <= bound)) fail_msg("%s: %.6g > bound %.6g", what, got, bound);
}

/* The dam break of cases/dam_break.case at `across` particles across the
 * column, the geometry of make bench-dambreak (walls 0.40 m high), the exact
 * projection with preconditioner pc. */
static isph_sim *dambreak(int across, const char *pc) {
  isph_sim *s = tu_dambreak(across, "exact", pc);
  assert_non_null(s);
  return s;
}

static void steps(isph_sim *s, int count) {
  isph_error err;
  int k;
  for (k = 0; k < count; k++)
    if (isph_step(s, &err) != ISPH_OK) fail_msg("step %ld: %s", s->step, err.message);
}

/* Slot of column j in row r of the neighbour list, -1 if absent. */
static long slot(const isph_sim *s, int r, int j) {
  long k;
  for (k = s->grid.row[r]; k < s->grid.row[r + 1]; k++)
    if (s->grid.col[k] == j) return k;
  return -1;
}

/* S (the values in s->mat after an AMG or SSOR solve) is symmetric bit for
 * bit (its entries are the pair factors of eps A, products that commute),
 * weakly diagonally dominant with positive diagonal on the unknowns, strictly
 * so on some rows (the surface, the drops), and the identity elsewhere:
 * symmetric positive definite (Varga, "Matrix Iterative Analysis", thm 1.21:
 * irreducibly diagonally dominant). */
static void test_surrogate_spd(void **state) {
  isph_sim *s = dambreak(40, "amg");
  long asym = 0, weak = 0;
  int r, strict = 0, unknowns = 0;
  (void)state;
  steps(s, 5);
  for (r = 0; r < s->n; r++) {
    const long kd = slot(s, r, r);
    isph_real off = 0;
    long k;
    assert_true(kd >= 0);
    if (!s->pact[r]) {
      assert_true(s->mat[kd] == 1);
      for (k = s->grid.row[r]; k < s->grid.row[r + 1]; k++)
        if (k != kd) assert_true(s->mat[k] == 0);
      continue;
    }
    unknowns++;
    assert_true(s->mat[kd] > 0);
    for (k = s->grid.row[r]; k < s->grid.row[r + 1]; k++) {
      const int j = s->grid.col[k];
      long kt;
      if (j == r) continue;
      assert_true(s->mat[k] <= 0);
      off += -s->mat[k];
      kt = slot(s, j, r);
      if (kt < 0 ? s->mat[k] != 0 : s->mat[kt] != s->mat[k]) asym++;
    }
    if (s->mat[kd] < off * (1 - 1e-12)) weak++;
    if (s->mat[kd] > off * (1 + 1e-6)) strict++;
  }
  print_message("  %d unknowns of %d rows; %d strictly dominant rows\n", unknowns, s->n, strict);
  assert_int_equal(asym, 0);
  assert_int_equal(weak, 0);
  assert_true(strict > 0);
  tu_sim_free(s);
}

/* One system (the dam break's 10th step, solved again from p = 0 with each
 * preconditioner at tolerance 1e-10): the pressures agree to what the
 * tolerance allows. The relative residual 1e-10 bounds the error by 1e-10
 * cond(K + eps A); measured differences 2e-10 (SSOR) and 3e-10 (AMG) of
 * max |p| in double, bound 1e-7 (float: tolerance 100 eps = 1.2e-5,
 * measured 3.7e-6 and 3.0e-6, bound 1e-4). */
static void test_same_pressure(void **state) {
#if ISPH_REAL_FLOAT
  const double bound = 1e-4;
#else
  const double bound = 1e-7;
#endif
  static const int pcs[3] = {ISPH_PRECOND_JACOBI, ISPH_PRECOND_SSOR, ISPH_PRECOND_AMG};
  isph_sim *s = dambreak(40, "amg");
  isph_real *ref = tu_alloc(sizeof(isph_real) * (size_t)s->n);
  isph_error err;
  double pmax = 0;
  int k, r, its[3];
  (void)state;
  steps(s, 10);
  s->prm.cg_tolerance = ISPH_R(1e-10);
  for (k = 0; k < 3; k++) {
    double diff = 0;
    s->prm.preconditioner = pcs[k];
    for (r = 0; r < s->n; r++) s->p[r] = 0;
    assert_int_equal(isph_projection_solve(s, s->dt, &err), ISPH_OK);
    its[k] = s->stats.cg_iterations;
    for (r = 0; r < s->n; r++) {
      if (k == 0) {
        ref[r] = s->p[r];
        if (fabs((double)s->p[r]) > pmax) pmax = fabs((double)s->p[r]);
      }
      if (fabs((double)(s->p[r] - ref[r])) > diff) diff = fabs((double)(s->p[r] - ref[r]));
    }
    print_message("  %s: %d iterations from p = 0\n", isph_params_choice(ISPH_CHOICE_PRECONDITIONER, pcs[k]),
                  its[k]);
    if (k > 0) check_le(diff / pmax, bound, "max |p - p_jacobi| / max |p_jacobi|");
  }
  assert_true(pmax > 0);
  check_le(2.0 * its[2], its[0], "2 x AMG count against Jacobi's from p = 0");
  tu_free(ref);
  tu_sim_free(s);
}

static double mean_iterations(int across, const char *pc) {
  isph_sim *s = dambreak(across, pc);
  double mean;
  steps(s, 15);
  mean = (double)s->stats.cg_iterations_total / 15;
  print_message("dam break a/%d, %d particles, exact projection, %s: %.2f CG iterations per step\n", across, s->n,
                pc, mean);
  tu_sim_free(s);
  return mean;
}

/* Issue 18's goal on the exact projection: the AMG count within 1.5x from
 * a/40 to a/80 (4358 to 15092 particles, 15 steps; measured 37.7 / 36.9),
 * Jacobi's growing like sqrt(N) (150.4 at a/80), at a/80 more than twice
 * AMG's. */
static void test_flat(void **state) {
  double coarse, fine, jacobi;
  (void)state;
  coarse = mean_iterations(40, "amg");
  fine = mean_iterations(80, "amg");
  jacobi = mean_iterations(80, "jacobi");
  check_le(fine / coarse, 1.5, "AMG count a/80 over a/40");
  check_le(coarse / fine, 1.5, "AMG count a/40 over a/80");
  check_le(2 * fine, jacobi, "2 x AMG count against Jacobi's at a/80");
}

/* A closed box of water at rest under gravity (no free surface, no drop: no
 * Dirichlet flux and no completion in S, so its first unknown is pinned):
 * its 5th step's system solved again from p = 0 at tolerance 1e-10 by
 * Jacobi and by AMG gives the same pressure acceleration -G p / rho
 * (measured 8e-11 of its largest value; 104 and 89 iterations). The
 * pressures themselves may differ by a constant: G of a constant nearly
 * vanishes where every support is complete (S_i ~ 0), so K + eps A barely
 * sees it. The same weak mode lets two runs of the box with different
 * preconditioners drift apart within the tolerance: after 5 steps their
 * accelerations differ by 2 % of the largest (not asserted). */
static isph_sim *box(const char *pc) {
  char text[768];
  isph_params p;
  snprintf(text, sizeof text,
           "domain = -0.03 -0.03 0.23 0.23\ndx = 0.01\nfluid.1 = 0 0 0.2 0.2\n"
           "wall.1 = -0.03 -0.03 0.23 0\nwall.2 = -0.03 0 0 0.2\nwall.3 = 0.2 0 0.23 0.2\n"
           "wall.4 = -0.03 0.2 0.23 0.23\ntime.end = 1\nsolver.projection = exact\n"
           "solver.free_surface = none\nsolver.preconditioner = %s\n",
           pc);
  assert_int_equal(tu_parse_case(text, &p), 0);
  return tu_sim_new(&p);
}

static void test_closed_box(void **state) {
#if ISPH_REAL_FLOAT
  const double bound = 1e-3; /* measured 1.9e-5 */
#else
  const double bound = 1e-6;
#endif
  static const int pcs[2] = {ISPH_PRECOND_JACOBI, ISPH_PRECOND_AMG};
  isph_sim *s = box("amg");
  isph_real *ref;
  isph_error err;
  double diff = 0, amax = 0;
  int k, r, its[2];
  (void)state;
  assert_non_null(s);
  steps(s, 5);
  ref = tu_alloc(sizeof(isph_real) * 2 * (size_t)s->n_fluid);
  s->prm.cg_tolerance = ISPH_R(1e-10);
  for (k = 0; k < 2; k++) {
    s->prm.preconditioner = pcs[k];
    for (r = 0; r < s->n; r++) s->p[r] = 0;
    assert_int_equal(isph_projection_solve(s, s->dt, &err), ISPH_OK);
    its[k] = s->stats.cg_iterations;
    isph_projection_accel(s);
    for (r = 0; r < s->n_fluid; r++) {
      if (k == 0) {
        ref[2 * r] = s->ax[r], ref[2 * r + 1] = s->ay[r];
        if (hypot((double)s->ax[r], (double)s->ay[r]) > amax) amax = hypot((double)s->ax[r], (double)s->ay[r]);
      } else if (hypot((double)(s->ax[r] - ref[2 * r]), (double)(s->ay[r] - ref[2 * r + 1])) > diff) {
        diff = hypot((double)(s->ax[r] - ref[2 * r]), (double)(s->ay[r] - ref[2 * r + 1]));
      }
    }
  }
  print_message("  closed box, from p = 0: Jacobi %d, AMG %d CG iterations\n", its[0], its[1]);
  assert_true(amax > 0);
  check_le(diff / amax, bound, "max |a_amg - a_jacobi| / max |a_jacobi|, a = -G p");
  tu_free(ref);
  tu_sim_free(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_surrogate_spd),
      cmocka_unit_test(test_same_pressure),
      cmocka_unit_test(test_flat),
      cmocka_unit_test(test_closed_box),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
