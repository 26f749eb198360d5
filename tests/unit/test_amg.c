/* The smoothed-aggregation multigrid preconditioner (src/amg.h) under CG:
 * iteration counts flat in the problem size on the 2D Poisson problem and on
 * the dam break's PPE, the V-cycle a symmetric positive definite operator,
 * bit-identical set-ups, the PPE's wall columns and P = 0 rows, the list of
 * coupled rows (the exact projection's surrogate), the dense
 * coarsest level, a hierarchy stopped at its carving, and the size check. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "amg.h"
#include "cg.h"
#include "physics.h"
#include "problems.h"
#include "testutil.h"

/* CG tolerance, as in test_cg.c: above float's floor eps kappa. */
#if ISPH_REAL_FLOAT
#define TOL ISPH_R(1e-4)
#else
#define TOL ISPH_R(1e-10)
#endif
#define EPS ((double)ISPH_REAL_EPS)

static void check_le(double got, double bound, const char *what) {
  print_message("  %-56s %10.4g (bound %.4g)\n", what, got, bound);
  if (!(got <= bound)) fail_msg("%s: %.6g > bound %.6g", what, got, bound);
}

/* An AMG hierarchy for `rows` rows and `nnz` entries on a heap buffer; the
 * counting carve must equal the real one. */
typedef struct amg_box {
  void *buf;
  isph_amg m;
} amg_box;

static void amg_make(amg_box *b, int rows, long nnz) {
  isph_arena count, real;
  isph_error err;
  assert_int_equal(isph_arena_init(&count, NULL, 0, &err), ISPH_OK);
  assert_int_equal(isph_amg_carve(&b->m, &count, rows, nnz, ISPH_R(0.08), &err), ISPH_OK);
  b->buf = tu_alloc(count.used);
  assert_int_equal(isph_arena_init(&real, b->buf, count.used, &err), ISPH_OK);
  assert_int_equal(isph_amg_carve(&b->m, &real, rows, nnz, ISPH_R(0.08), &err), ISPH_OK);
  assert_int_equal((long)real.used, (long)count.used);
}

static isph_real *zeros(int n) {
  isph_real *v = tu_alloc(sizeof(isph_real) * (size_t)(n > 0 ? n : 1));
  memset(v, 0, sizeof(isph_real) * (size_t)(n > 0 ? n : 1));
  return v;
}

/* ||b - A x|| / ||b|| in double. */
static double true_residual(const isph_csr *A, const isph_real *b, const isph_real *x) {
  double rr = 0, bb = 0;
  int i;
  for (i = 0; i < A->n; i++) {
    double s = b[i];
    long k;
    for (k = A->row[i]; k < A->row[i + 1]; k++) s -= (double)A->val[k] * (double)x[A->col[k]];
    rr += s * s;
    bb += (double)b[i] * (double)b[i];
  }
  return sqrt(rr / bb);
}

/* CG on p with the AMG (or SSOR when amg is NULL and omega > 0) from x = 0. */
static int solve(pb_poisson *p, isph_amg *amg, double omega, isph_real *x, isph_status *st_out) {
  pb_cg c;
  isph_cg_options opt;
  isph_cg_result res;
  isph_error err;
  isph_status st;
  pb_cg_make(&c, p->ncols);
  isph_cg_defaults(&opt);
  opt.tolerance = TOL;
  opt.max_iterations = 5000;
  opt.ssor_omega = (isph_real)omega;
  opt.amg = amg;
  st = isph_cg_solve(&p->A, p->b, x, &c.w, &opt, &res, &err);
  if (st != ISPH_OK) print_error("CG: %s\n", err.message);
  *st_out = st;
  pb_cg_free(&c);
  return res.iterations;
}

/* Condition number of the 5-point Laplacian on m x m nodes, 4 / (pi h)^2. */
static double kappa(int m) { return 4 * (m + 1.0) * (m + 1.0) / (3.14159265358979 * 3.14159265358979); }

static int amg_iterations(int m, int extra, int *levels, double *true_res) {
  pb_poisson p;
  amg_box b;
  isph_real *x;
  isph_status st;
  int it;
  pb_poisson_make(&p, m, extra);
  amg_make(&b, p.ncols, p.row[p.n]);
  x = zeros(p.ncols);
  it = solve(&p, &b.m, 0, x, &st);
  assert_int_equal(st, ISPH_OK);
  *levels = b.m.levels;
  *true_res = true_residual(&p.A, p.b, x);
  assert_false(b.m.truncated);
  tu_free(x);
  tu_free(b.buf);
  pb_poisson_free(&p);
  return it;
}

/* Multigrid's point (Briggs et al. 2000, ch. 1 and 8): the V-cycle's
 * contraction does not depend on h, so the CG count stays flat while
 * SSOR's grows like sqrt(m) (test_cg.c). From m = 64 to 256 (4096 to 65536
 * unknowns, 4 to 5 levels, the span of the speed issue's goal) the count
 * may vary by at most 1.5 times (measured 14, 15, 17 in double, 7, 8, 9 in
 * float; m = 32 takes 13 and 6), and at m = 128 it is at least 3 times
 * below SSOR's with the best factor (measured 58 against 15, float 29
 * against 8). The true residual stays within the tolerance plus CG's
 * floor eps kappa (Greenbaum 1997, ch. 7), kappa = 4 / (pi h)^2 for the
 * 5-point Laplacian. */
static void test_poisson_flat(void **state) {
  static const int sides[4] = {32, 64, 128, 256};
  int it[4], lv[4], k, lo = 1 << 30, hi = 0, ssor;
  double res[4];
  (void)state;
  for (k = 0; k < 4; k++) {
    it[k] = amg_iterations(sides[k], 0, &lv[k], &res[k]);
    print_message("m = %d: %d AMG-CG iterations, %d levels, true residual %.3g\n", sides[k], it[k], lv[k],
                  res[k]);
    check_le(res[k], (double)TOL + 2 * EPS * kappa(sides[k]), "true residual (tolerance + 2 eps kappa)");
    if (k > 0 && it[k] < lo) lo = it[k];
    if (k > 0 && it[k] > hi) hi = it[k];
  }
  assert_true(lv[3] > lv[0]);
  check_le((double)hi / lo, 1.5, "AMG-CG iterations m = 64-256, largest / smallest count");
  {
    pb_poisson p;
    isph_real *x;
    isph_status st;
    pb_poisson_make(&p, 128, 0);
    x = zeros(p.ncols);
    ssor = solve(&p, NULL, 2 / (1 + 2 * sin(3.14159265358979 / (2.0 * 129))), x, &st);
    assert_int_equal(st, ISPH_OK);
    tu_free(x);
    pb_poisson_free(&p);
  }
  print_message("m = 128: SSOR %d iterations\n", ssor);
  check_le(3.0 * it[2], ssor, "3 x AMG-CG count against SSOR's at m = 128");
}

/* The deterministic pseudo-random vector of the tests. */
static void fill(isph_real *v, int n, uint64_t seed) {
  int i;
  for (i = 0; i < n; i++) v[i] = (isph_real)tu_uniform(&seed);
}

static double dot(const isph_real *a, const isph_real *b, int n) {
  double s = 0;
  int i;
  for (i = 0; i < n; i++) s += (double)a[i] * (double)b[i];
  return s;
}

/* CG needs M^-1 symmetric positive definite: (M^-1 u, v) = (u, M^-1 v) to
 * rounding (forward sweep down, backward up, R = P^T: the adjoint cycle,
 * Tatebe 1993), and (M^-1 u, u) > 0. */
static void test_symmetric_positive(void **state) {
  pb_poisson p;
  amg_box b;
  isph_real *inv, *u, *v, *mu, *mv;
  isph_error err;
  double uv, vu, scale;
  int i;
  (void)state;
  pb_poisson_make(&p, 48, 3);
  amg_make(&b, p.ncols, p.row[p.n]);
  inv = zeros(p.n);
  for (i = 0; i < p.n; i++) inv[i] = ISPH_R(0.25);
  u = zeros(p.ncols), v = zeros(p.ncols), mu = zeros(p.ncols), mv = zeros(p.ncols);
  fill(u, p.n, 7), fill(v, p.n, 11);
  assert_int_equal(isph_amg_setup(&b.m, &p.A, inv, &err), ISPH_OK);
  assert_true(b.m.levels >= 2);
  isph_amg_apply(&b.m, u, mu);
  isph_amg_apply(&b.m, v, mv);
  uv = dot(mu, v, p.n);
  vu = dot(u, mv, p.n);
  scale = sqrt(dot(mu, mu, p.n) * dot(v, v, p.n));
  check_le(fabs(uv - vu) / scale, 100 * EPS, "|(Mu, v) - (u, Mv)| / (|Mu| |v|)");
  assert_true(dot(mu, u, p.n) > 0);
  assert_true(dot(mv, v, p.n) > 0);
  for (i = p.n; i < p.ncols; i++) assert_true(mu[i] == 0); /* wall columns left at zero */
  tu_free(inv), tu_free(u), tu_free(v), tu_free(mu), tu_free(mv);
  tu_free(b.buf);
  pb_poisson_free(&p);
}

/* Same matrix, same bits: a second set-up in a second carving gives the
 * same hierarchy and the same cycle output, bit for bit. */
static void test_deterministic(void **state) {
  pb_poisson p;
  amg_box b1, b2;
  isph_real *inv, *u, *z1, *z2;
  isph_error err;
  int i, l;
  (void)state;
  pb_poisson_make(&p, 40, 0);
  amg_make(&b1, p.ncols, p.row[p.n]);
  amg_make(&b2, p.ncols, p.row[p.n]);
  inv = zeros(p.n), u = zeros(p.n), z1 = zeros(p.n), z2 = zeros(p.n);
  for (i = 0; i < p.n; i++) inv[i] = ISPH_R(0.25);
  fill(u, p.n, 3);
  assert_int_equal(isph_amg_setup(&b1.m, &p.A, inv, &err), ISPH_OK);
  assert_int_equal(isph_amg_setup(&b2.m, &p.A, inv, &err), ISPH_OK);
  assert_int_equal(isph_amg_setup(&b2.m, &p.A, inv, &err), ISPH_OK); /* a set-up over an old one */
  isph_amg_apply(&b1.m, u, z1);
  isph_amg_apply(&b2.m, u, z2);
  assert_int_equal(b1.m.levels, b2.m.levels);
  for (l = 0; l < b1.m.levels; l++) assert_int_equal(b1.m.lev[l].n, b2.m.lev[l].n);
  assert_memory_equal(z1, z2, sizeof(isph_real) * (size_t)p.n);
  tu_free(inv), tu_free(u), tu_free(z1), tu_free(z2);
  tu_free(b1.buf), tu_free(b2.buf);
  pb_poisson_free(&p);
}

/* The PPE's wall columns (zero entries past n) change nothing: the same
 * count as without them. */
static void test_wall_columns(void **state) {
  int lv0, lv1, it0, it1;
  double r0, r1;
  (void)state;
  it0 = amg_iterations(64, 0, &lv0, &r0);
  it1 = amg_iterations(64, 7, &lv1, &r1);
  print_message("m = 64: %d iterations without wall columns, %d with\n", it0, it1);
  assert_int_equal(it0, it1);
  assert_int_equal(lv0, lv1);
}

/* P = 0 rows (the explicit free surface, ppe.c dirichlet_row): unit
 * diagonal, row and column zeroed. They have no strong neighbour, join no
 * aggregate, and the smoother solves them exactly: x = b there. */
static void test_dirichlet_rows(void **state) {
  pb_poisson p;
  amg_box b;
  isph_real *x;
  isph_status st;
  double worst = 0;
  int i, it;
  (void)state;
  pb_poisson_make(&p, 64, 0);
  for (i = 0; i < p.n; i++) {
    const int dirichlet_i = i % 9 == 0;
    long k;
    for (k = p.row[i]; k < p.row[i + 1]; k++) {
      const int j = p.col[k];
      if (j == i) {
        if (dirichlet_i) p.val[k] = 1;
      } else if (dirichlet_i || j % 9 == 0) {
        p.val[k] = 0;
      }
    }
  }
  amg_make(&b, p.ncols, p.row[p.n]);
  x = zeros(p.ncols);
  it = solve(&p, &b.m, 0, x, &st);
  assert_int_equal(st, ISPH_OK);
  print_message("m = 64 with every 9th row P = 0: %d iterations, %d levels\n", it, b.m.levels);
  check_le(true_residual(&p.A, p.b, x), (double)TOL + 2 * EPS * kappa(64), "true residual");
  check_le(it, 20, "AMG-CG iterations");
  for (i = 0; i < p.n; i += 9)
    if (fabs((double)x[i] - (double)p.b[i]) > worst) worst = fabs((double)x[i] - (double)p.b[i]);
  check_le(worst, 1e3 * EPS, "largest |x - b| on the P = 0 rows");
  tu_free(x);
  tu_free(b.buf);
  pb_poisson_free(&p);
}

/* The exact projection's rows that are not unknowns are decoupled (unit
 * diagonal, no other entry, none pointing at them): with the list of
 * coupled rows (isph_amg_carve_coupled) the cycle leaves them out of its
 * sweeps and solves them exactly, z_i = r_i / a_ii. The cycle stays
 * symmetric positive definite, and CG takes the count it takes without the
 * list (measured 10 and 10; every 9th row of m = 64 decoupled). */
static void test_coupled_rows(void **state) {
  pb_poisson p;
  amg_box plain, listed;
  isph_arena a;
  isph_error err;
  isph_real *inv, *u, *v, *mu, *mv, *x;
  isph_status st;
  void *buf;
  double uv, vu, scale;
  int i, it_plain, it_listed, decoupled = 0;
  (void)state;
  pb_poisson_make(&p, 64, 0);
  for (i = 0; i < p.n; i++) {
    long k;
    for (k = p.row[i]; k < p.row[i + 1]; k++) {
      const int j = p.col[k];
      if (j == i && i % 9 == 0) p.val[k] = 1;
      else if (j != i && (i % 9 == 0 || j % 9 == 0)) p.val[k] = 0;
    }
    decoupled += i % 9 == 0;
  }
  amg_make(&plain, p.ncols, p.row[p.n]);
  amg_make(&listed, p.ncols, p.row[p.n]);
  buf = tu_alloc(sizeof(int) * (size_t)p.n + 64);
  assert_int_equal(isph_arena_init(&a, buf, sizeof(int) * (size_t)p.n + 64, &err), ISPH_OK);
  assert_int_equal(isph_amg_carve_coupled(&listed.m, &a, p.n, &err), ISPH_OK);
  inv = zeros(p.n);
  for (i = 0; i < p.n; i++) inv[i] = i % 9 == 0 ? 1 : ISPH_R(0.25);
  assert_int_equal(isph_amg_setup(&listed.m, &p.A, inv, &err), ISPH_OK);
  assert_int_equal(listed.m.n_coupled, p.n - decoupled);
  u = zeros(p.ncols), v = zeros(p.ncols), mu = zeros(p.ncols), mv = zeros(p.ncols);
  fill(u, p.n, 5), fill(v, p.n, 13);
  isph_amg_apply(&listed.m, u, mu);
  isph_amg_apply(&listed.m, v, mv);
  uv = dot(mu, v, p.n);
  vu = dot(u, mv, p.n);
  scale = sqrt(dot(mu, mu, p.n) * dot(v, v, p.n));
  check_le(fabs(uv - vu) / scale, 100 * EPS, "coupled rows: |(Mu, v) - (u, Mv)| / (|Mu| |v|)");
  assert_true(dot(mu, u, p.n) > 0);
  for (i = 0; i < p.n; i += 9) assert_true(mu[i] == u[i]); /* r_i / a_ii, a_ii = 1 */
  x = zeros(p.ncols);
  it_plain = solve(&p, &plain.m, 0, x, &st);
  assert_int_equal(st, ISPH_OK);
  memset(x, 0, sizeof(isph_real) * (size_t)p.ncols);
  it_listed = solve(&p, &listed.m, 0, x, &st);
  assert_int_equal(st, ISPH_OK);
  print_message("m = 64, every 9th row decoupled: %d iterations without the list, %d with it\n", it_plain,
                it_listed);
  check_le(true_residual(&p.A, p.b, x), (double)TOL + 2 * EPS * kappa(64), "true residual with the list");
  check_le(fabs((double)(it_listed - it_plain)), 1, "|count with the list - count without|");
  tu_free(inv), tu_free(u), tu_free(v), tu_free(mu), tu_free(mv), tu_free(x), tu_free(buf);
  tu_free(plain.buf);
  tu_free(listed.buf);
  pb_poisson_free(&p);
}

/* A system of at most ISPH_AMG_COARSEST rows is its own coarsest level: the
 * cycle is the Cholesky solve, so CG stops after one iteration. */
static void test_dense_only(void **state) {
  pb_poisson p;
  amg_box b;
  isph_real *x;
  isph_status st;
  int it;
  (void)state;
  pb_poisson_make(&p, 8, 2);
  amg_make(&b, p.ncols, p.row[p.n]);
  x = zeros(p.ncols);
  it = solve(&p, &b.m, 0, x, &st);
  assert_int_equal(st, ISPH_OK);
  assert_int_equal(b.m.levels, 1);
  assert_true(b.m.dense);
  assert_int_equal(it, 1);
  check_le(true_residual(&p.A, p.b, x), 1e3 * EPS, "true residual after the exact solve");
  tu_free(x);
  tu_free(b.buf);
  pb_poisson_free(&p);
}

/* A hierarchy cut short at its carving (here: two levels kept of the four
 * carved) ends on a level too large for the Cholesky factor, smoothed
 * instead; the cycle stays symmetric and CG still converges, in more
 * iterations. */
static void test_truncated(void **state) {
  pb_poisson p;
  amg_box b;
  isph_real *x;
  isph_status st;
  int it;
  (void)state;
  pb_poisson_make(&p, 64, 0);
  amg_make(&b, p.ncols, p.row[p.n]);
  b.m.cap_levels = 2;
  x = zeros(p.ncols);
  it = solve(&p, &b.m, 0, x, &st);
  assert_int_equal(st, ISPH_OK);
  assert_true(b.m.truncated);
  assert_false(b.m.dense);
  print_message("m = 64, two levels, the coarse one smoothed: %d iterations\n", it);
  check_le(true_residual(&p.A, p.b, x), (double)TOL + 2 * EPS * kappa(64), "true residual");
  tu_free(x);
  tu_free(b.buf);
  pb_poisson_free(&p);
}

/* A matrix larger than the carving is refused with the function to call. */
static void test_too_large(void **state) {
  pb_poisson p;
  amg_box b;
  isph_real *inv;
  isph_error err;
  (void)state;
  pb_poisson_make(&p, 20, 0);
  amg_make(&b, 100, 500);
  inv = zeros(p.n);
  assert_int_equal(isph_amg_setup(&b.m, &p.A, inv, &err), ISPH_E_ARG);
  assert_non_null(strstr(err.message, "isph_amg_carve"));
  tu_free(inv);
  tu_free(b.buf);
  pb_poisson_free(&p);
}

/* The dam break's compact PPE (cases/dam_break.case with solver.projection
 * = compact, the geometry rescaled as in make tradeoff): over its first 15
 * steps the mean CG count per step at a/40 (4358 particles) and a/80 (15.5k)
 * within 1.5 times, and at a/80 below a third of SSOR's (measured 8.9 / 8.8
 * against 60.3; float 5.3 / 5.2 against 40.1). */
static double dambreak_iterations(int across, const char *pc) {
  isph_sim *s = tu_dambreak(across, "compact", pc);
  isph_error err;
  int k;
  double mean;
  assert_non_null(s);
  for (k = 0; k < 15; k++) assert_int_equal(isph_step(s, &err), ISPH_OK);
  mean = (double)s->stats.cg_iterations_total / 15;
  print_message("dam break a/%d, %d particles, %s: %.2f CG iterations per step\n", across, s->n, pc, mean);
  tu_sim_free(s);
  return mean;
}

static void test_dambreak_flat(void **state) {
  double coarse, fine, ssor;
  (void)state;
  coarse = dambreak_iterations(40, "amg");
  fine = dambreak_iterations(80, "amg");
  ssor = dambreak_iterations(80, "ssor");
  check_le(fine / coarse, 1.5, "AMG count a/80 over a/40");
  check_le(coarse / fine, 1.5, "AMG count a/40 over a/80");
  check_le(3 * fine, ssor, "3 x AMG count against SSOR's at a/80");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_poisson_flat),   cmocka_unit_test(test_symmetric_positive),
      cmocka_unit_test(test_deterministic),  cmocka_unit_test(test_wall_columns),
      cmocka_unit_test(test_dirichlet_rows), cmocka_unit_test(test_dense_only),
      cmocka_unit_test(test_truncated),      cmocka_unit_test(test_too_large),
      cmocka_unit_test(test_coupled_rows),   cmocka_unit_test(test_dambreak_flat),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
