/* Preconditioned conjugate gradient (Hestenes & Stiefel 1952), in the form
 * of Saad, "Iterative Methods for Sparse Linear Systems" (2nd ed. 2003),
 * alg. 9.1, with M = diag(A) (Jacobi), the SSOR matrix below or an AMG cycle:
 *   r0 = b - A x0,  z0 = M^-1 r0,  p0 = z0
 *   alpha_j = (r_j, z_j) / (A p_j, p_j)
 *   x_j+1 = x_j + alpha_j p_j,   r_j+1 = r_j - alpha_j A p_j,   z_j+1 = M^-1 r_j+1
 *   beta_j = (r_j+1, z_j+1) / (r_j, z_j),   p_j+1 = z_j+1 + beta_j p_j
 * Stops when the recurrence residual satisfies ||r_j|| <= tolerance ||b||.
 * Every dot product is summed in fixed chunks of ISPH_SUM_CHUNK rows, each
 * in index order with one accumulator, the chunks' sums then in chunk order
 * (src/par.h), so the iterates are the same bits on every compiler and
 * target (with -ffp-contract=off) and with any number of threads.
 *
 * SSOR (Saad §10.2; Axelsson & Barker 1984), A = L + D + U, L = U^T strictly
 * lower: M = (D + wL) D^-1 (D + wU) / (w (2 - w)), symmetric positive definite
 * for 0 < w < 2, applied as a forward sweep (D + wL) y = r, then a backward
 * sweep (D + wU) z = D y, then the scale w (2 - w). An iteration then makes
 * three passes over the matrix (the product and two sweeps) against Jacobi's
 * one, and on the PPE takes 4-5 times fewer iterations (tests/measured/
 * speed.md); w = 1 is symmetric Gauss-Seidel.
 * Rows are swept in index order, columns past n (walls) are left out.
 *
 * AMG (opt->amg, src/amg.h): M^-1 is one smoothed-aggregation V-cycle,
 * built from A in prepare() (the matrix changes every solve); symmetric
 * positive definite, so the same recurrence applies. Its count does not
 * grow with N (compact PPE of the dam break: 10-11 per step from 4k to 94k
 * particles, SSOR's 50-144; tests/measured/speed.md). */
#include "cg.h"

#include "par.h"

#define CG_KEY "the largest system's column count (ISPH_MAX_PARTICLES bounds it)"

void isph_cg_defaults(isph_cg_options *opt) {
  opt->tolerance = (isph_real)1e-8;
  opt->max_iterations = 1000;
  opt->ssor_omega = 0;
  opt->amg = NULL;
}

isph_status isph_cg_carve(isph_cg_work *w, isph_arena *a, int cap, isph_error *err) {
  static const char *const what[5] = {"CG residual r", "CG preconditioned residual z",
                                      "CG search direction p", "CG product q = A p",
                                      "CG inverse diagonal"};
  isph_real **v[5];
  isph_status st;
  int i;
  v[0] = &w->r;
  v[1] = &w->z;
  v[2] = &w->p;
  v[3] = &w->q;
  v[4] = &w->inv_diag;
  w->cap = 0;
  if (cap < 0) return isph_error_set(err, ISPH_E_ARG, "CG work space for %d columns (must be >= 0)", cap);
  for (i = 0; i < 5; i++) {
    void *piece;
    st = isph_arena_take(a, &piece, (size_t)cap, sizeof(isph_real), what[i], CG_KEY, err);
    *v[i] = (isph_real *)piece;
    if (st != ISPH_OK) return st;
  }
  w->cap = cap;
  return ISPH_OK;
}

/* Index of the first NaN or infinity in v[0..n), or -1. */
static int first_bad(const isph_real *v, int n) {
  int i;
  for (i = 0; i < n; i++)
    if (!isph_finite(v[i])) return i;
  return -1;
}

/* The vectors and the step of one pass over the unknowns (a chunk of it per
 * call: the chunk functions below, summed by isph_par_sum). */
typedef struct pass {
  const isph_real *b, *q, *inv;
  isph_real *x, *r, *z, *p;
  isph_real alpha;
} pass;

/* part[0] = (b, b) over the chunk. */
static void dot_chunk(void *ctx, int begin, int end, double *part) {
  const pass *c = (const pass *)ctx;
  const isph_real *restrict b = c->b;
  isph_real s = 0;
  int i;
  for (i = begin; i < end; i++) s += b[i] * b[i];
  part[0] = s;
}

static isph_real dot_self(const isph_real *b, int n) {
  pass c;
  double sum;
  c.b = b;
  isph_par_sum(n, 1, dot_chunk, &c, &sum);
  return (isph_real)sum;
}

static isph_status check_args(const isph_csr *A, const isph_cg_work *w, const isph_cg_options *opt,
                              isph_error *err) {
  if (A->n < 0 || A->ncols < A->n)
    return isph_error_set(err, ISPH_E_ARG,
                          "CG: matrix with %d rows and %d columns (need 0 <= rows <= columns)", A->n,
                          A->ncols);
  if (w->cap < A->ncols)
    return isph_error_set(err, ISPH_E_ARG,
                          "CG work space holds %d columns, the matrix has %d (carve it with "
                          "isph_cg_carve for the largest system)",
                          w->cap, A->ncols);
  if (!(opt->tolerance >= 0) || !isph_finite(opt->tolerance))
    return isph_error_set(err, ISPH_E_ARG, "CG tolerance %g must be finite and >= 0 (set solver.tolerance)",
                          (double)opt->tolerance);
  if (!(opt->ssor_omega >= 0 && opt->ssor_omega < 2))
    return isph_error_set(err, ISPH_E_ARG,
                          "CG: SSOR factor %g must be in (0, 2), or 0 for Jacobi (set solver.ssor_omega)",
                          (double)opt->ssor_omega);
  if (opt->max_iterations < 0)
    return isph_error_set(err, ISPH_E_ARG, "CG iteration cap %d must be >= 0 (set solver.max_iterations)",
                          opt->max_iterations);
  return ISPH_OK;
}

/* inv[i] = 1 / a_ii; an SPD matrix has a_ii > 0 (a_ii = e_i' A e_i). */
static isph_status jacobi(const isph_csr *A, isph_real *inv, isph_error *err) {
  int i;
  isph_csr_diagonal(A, inv);
  for (i = 0; i < A->n; i++) {
    const isph_real d = inv[i];
    if (d > 0 && isph_finite(d)) inv[i] = 1 / d;
    if (!(d > 0 && isph_finite(d) && isph_finite(inv[i])))
      return isph_error_set(err, ISPH_E_SOLVER,
                            "CG: diagonal entry of row %d is %g, not a positive finite number, so the matrix "
                            "is not symmetric positive definite (a row with no diagonal entry or no "
                            "neighbours gives 0: check the matrix assembly)",
                            i, (double)d);
  }
  return ISPH_OK;
}

/* z = M^-1 r for SSOR with factor w (see the top of the file); inv = 1 / diag(A). */
static void ssor(const isph_csr *A, isph_real w, const isph_real *restrict inv, const isph_real *restrict r,
                 isph_real *restrict z) {
  const long *restrict row = A->row;
  const int *restrict col = A->col;
  const isph_real *restrict val = A->val;
  const int n = A->n;
  const isph_real scale = w * (2 - w);
  int i;
  /* Each sweep runs over whole rows rather than branching on the triangle (a
   * row's columns are in no particular order, so the branch is a coin toss
   * for the CPU). z is zeroed first: in the forward sweep the entries at and
   * above the diagonal and past n meet z = 0, so the sum is the lower
   * triangle's; the backward sweep multiplies the lower triangle by 0. */
  for (i = 0; i < A->ncols; i++) z[i] = 0;
  for (i = 0; i < n; i++) { /* (D + wL) y = r, y in z */
    isph_real s = 0;
    long k;
    for (k = row[i]; k < row[i + 1]; k++) s += val[k] * z[col[k]];
    z[i] = (r[i] - w * s) * inv[i];
  }
  for (i = n - 1; i >= 0; i--) { /* (D + wU) z = D y; z past n is 0 */
    isph_real s = 0;
    long k;
    for (k = row[i]; k < row[i + 1]; k++) s += (isph_real)(col[k] > i) * val[k] * z[col[k]];
    z[i] -= w * s * inv[i];
  }
  for (i = 0; i < n; i++) z[i] *= scale;
}

/* part[0] = (r, z) over the chunk, and p = z there when p is given. */
static void rz_chunk(void *ctx, int begin, int end, double *part) {
  const pass *c = (const pass *)ctx;
  const isph_real *restrict r = c->r, *restrict z = c->z;
  isph_real *restrict p = c->p;
  isph_real rz = 0;
  int i;
  for (i = begin; i < end; i++) {
    rz += r[i] * z[i];
    if (p) p[i] = z[i];
  }
  part[0] = rz;
}

/* SSOR's or the AMG cycle's z = M^-1 r and p = z (when p is given); returns (r, z). */
static isph_real ssor_step(const isph_csr *A, isph_cg_work *w, const isph_cg_options *opt, isph_real *p) {
  pass c;
  double rz;
  if (opt->amg) isph_amg_apply(opt->amg, w->r, w->z);
  else ssor(A, opt->ssor_omega, w->inv_diag, w->r, w->z);
  c.r = w->r;
  c.z = w->z;
  c.p = p;
  isph_par_sum(A->n, 1, rz_chunk, &c, &rz);
  return (isph_real)rz;
}

/* r = b - q, z = p = inv r over the chunk; part = (r, z), (r, r). */
static void start_chunk(void *ctx, int begin, int end, double *part) {
  const pass *c = (const pass *)ctx;
  const isph_real *restrict b = c->b, *restrict q = c->q, *restrict inv = c->inv;
  isph_real *restrict r = c->r, *restrict z = c->z, *restrict p = c->p;
  isph_real rz = 0, rr = 0;
  int i;
  for (i = begin; i < end; i++) {
    const isph_real ri = b[i] - q[i], zi = inv[i] * ri;
    r[i] = ri;
    z[i] = zi;
    p[i] = zi;
    rz += ri * zi;
    rr += ri * ri;
  }
  part[0] = rz;
  part[1] = rr;
}

/* With q = A x0: r0 = b - q, z0 = p0 = M^-1 r0, p zero on the columns past n;
 * returns (r0, z0) and sets *rr_out = (r0, r0). */
static isph_real start(const isph_csr *A, const isph_real *b, isph_cg_work *w, const isph_cg_options *opt,
                       isph_real *rr_out) {
  pass c;
  double sum[2];
  int i;
  c.b = b;
  c.q = w->q;
  c.inv = w->inv_diag;
  c.r = w->r;
  c.z = w->z;
  c.p = w->p;
  isph_par_sum(A->n, 2, start_chunk, &c, sum);
  for (i = A->n; i < A->ncols; i++) w->p[i] = 0;
  *rr_out = (isph_real)sum[1];
  return opt->ssor_omega > 0 || opt->amg ? ssor_step(A, w, opt, w->p) : (isph_real)sum[0];
}

/* x += alpha p, r -= alpha q over the chunk; part[0] = (r, r). */
static void update_chunk(void *ctx, int begin, int end, double *part) {
  const pass *c = (const pass *)ctx;
  const isph_real *restrict p = c->p, *restrict q = c->q;
  isph_real *restrict x = c->x, *restrict r = c->r;
  const isph_real alpha = c->alpha;
  isph_real rr = 0;
  int i;
  for (i = begin; i < end; i++) {
    const isph_real ri = r[i] - alpha * q[i];
    x[i] += alpha * p[i];
    r[i] = ri;
    rr += ri * ri;
  }
  part[0] = rr;
}

/* The same and z = inv r (Jacobi); part = (r, z), (r, r). */
static void jacobi_chunk(void *ctx, int begin, int end, double *part) {
  const pass *c = (const pass *)ctx;
  const isph_real *restrict p = c->p, *restrict q = c->q, *restrict inv = c->inv;
  isph_real *restrict x = c->x, *restrict r = c->r, *restrict z = c->z;
  const isph_real alpha = c->alpha;
  isph_real rz = 0, rr = 0;
  int i;
  for (i = begin; i < end; i++) {
    const isph_real ri = r[i] - alpha * q[i], zi = inv[i] * ri;
    x[i] += alpha * p[i];
    r[i] = ri;
    z[i] = zi;
    rz += ri * zi;
    rr += ri * ri;
  }
  part[0] = rz;
  part[1] = rr;
}

/* x += alpha p, r -= alpha q, z = M^-1 r (Jacobi in the same pass); returns
 * (r, z) and sets *rr_out = (r, r). */
static isph_real advance(const isph_csr *A, isph_real alpha, isph_real *x, isph_cg_work *w,
                         const isph_cg_options *opt, isph_real *rr_out) {
  pass c;
  double sum[2];
  c.p = w->p;
  c.q = w->q;
  c.inv = w->inv_diag;
  c.x = x;
  c.r = w->r;
  c.z = w->z;
  c.alpha = alpha;
  if (opt->ssor_omega > 0 || opt->amg) { /* z from the sweeps or the cycle, after the whole r */
    isph_par_sum(A->n, 1, update_chunk, &c, sum);
    *rr_out = (isph_real)sum[0];
    return ssor_step(A, w, opt, NULL);
  }
  isph_par_sum(A->n, 2, jacobi_chunk, &c, sum);
  *rr_out = (isph_real)sum[1];
  return (isph_real)sum[0];
}

/* p = z + beta p on the n unknowns (p stays 0 past n). */
static void direction(int n, isph_real beta, isph_cg_work *w) {
  isph_real *restrict p = w->p;
  const isph_real *restrict z = w->z;
  int i;
  ISPH_PARALLEL_FOR(n)
  for (i = 0; i < n; i++) p[i] = z[i] + beta * p[i];
}

/* A NaN or infinity in vector v (named `what`), or in a sum over it, at
 * iteration `iteration`. */
static isph_status not_finite(isph_error *err, int iteration, const char *what, const isph_real *v,
                              int n) {
  static const char *const hint = "the matrix or the start x holds a NaN/infinity, or the iteration "
                                  "overflowed (a blown-up step: reduce the time step)";
  const int bad = first_bad(v, n);
  if (bad < 0)
    return isph_error_set(err, ISPH_E_SOLVER, "CG: a sum over the %s overflowed in iteration %d: %s",
                          what, iteration, hint);
  return isph_error_set(err, ISPH_E_SOLVER,
                        "CG: NaN or infinity in the %s in iteration %d (first at row %d): %s", what,
                        iteration, bad, hint);
}

/* Before the loop: *bb = (b, b); unless b = 0 also the preconditioner, r0, z0,
 * p0, *rr = (r0, r0) and *rz = (r0, z0). */
static isph_status prepare(const isph_csr *A, const isph_real *b, const isph_real *x, isph_cg_work *w,
                           const isph_cg_options *opt, isph_real *bb, isph_real *rr, isph_real *rz,
                           isph_error *err) {
  isph_status st;
  int bad;
  *bb = dot_self(b, A->n);
  if (!isph_finite(*bb)) {
    bad = first_bad(b, A->n);
    if (bad >= 0)
      return isph_error_set(err, ISPH_E_SOLVER,
                            "CG: right-hand side b[%d] = %g is not finite (the PPE source, i.e. the "
                            "velocity divergence, holds a NaN/infinity: a blown-up step; reduce the "
                            "time step)",
                            bad, (double)b[bad]);
    return isph_error_set(err, ISPH_E_SOLVER, "CG: ||b||^2 overflows %s (rescale the system)",
                          ISPH_REAL_NAME);
  }
  if (*bb == 0) return ISPH_OK;
  st = jacobi(A, w->inv_diag, err);
  if (st == ISPH_OK && opt->amg) st = isph_amg_setup(opt->amg, A, w->inv_diag, err);
  if (st != ISPH_OK) return st;
  isph_csr_spmv(A, x, w->q);
  *rz = start(A, b, w, opt, rr);
  if (!isph_finite(*rr)) return not_finite(err, 0, "initial residual b - A x", w->r, A->n);
  return ISPH_OK;
}

static isph_status no_convergence(isph_error *err, int it, isph_real residual, isph_real tolerance) {
  return isph_error_set(err, ISPH_E_SOLVER,
                        "CG did not converge in %d iterations: relative residual %.3e > tolerance %.3e "
                        "(raise solver.max_iterations or loosen solver.tolerance)",
                        it, (double)residual, (double)tolerance);
}

static isph_status not_spd(isph_error *err, int it, isph_real pq) {
  return isph_error_set(err, ISPH_E_SOLVER,
                        "CG breakdown in iteration %d: curvature p.Ap = %.3e <= 0, so the matrix is not "
                        "symmetric positive definite (check the matrix assembly: signs, symmetry)",
                        it, (double)pq);
}

isph_status isph_cg_solve(const isph_csr *A, const isph_real *b, isph_real *x, isph_cg_work *w,
                          const isph_cg_options *opt, isph_cg_result *res, isph_error *err) {
  isph_real bb = 0, rr = 0, rz = 0, bnorm, limit, rnorm;
  isph_status st;
  int i;
  res->iterations = 0;
  res->residual = 0;
  st = check_args(A, w, opt, err);
  if (st == ISPH_OK) st = prepare(A, b, x, w, opt, &bb, &rr, &rz, err);
  if (st != ISPH_OK) return st;
  if (bb == 0) { /* the solution of A x = 0 is x = 0 */
    for (i = 0; i < A->n; i++) x[i] = 0;
    return ISPH_OK;
  }
  bnorm = isph_sqrt(bb);
  limit = opt->tolerance * bnorm;
  rnorm = isph_sqrt(rr);
  res->residual = rnorm / bnorm;
  while (!(rnorm <= limit)) {
    isph_real pq, rz_next;
    if (res->iterations == opt->max_iterations)
      return no_convergence(err, res->iterations, res->residual, opt->tolerance);
    pq = isph_csr_spmv_dot(A, w->p, w->q); /* q = A p, pq = (A p, p) */
    if (!isph_finite(pq)) return not_finite(err, res->iterations + 1, "product A p", w->q, A->n);
    if (!(pq > 0)) return not_spd(err, res->iterations + 1, pq);
    rz_next = advance(A, rz / pq, x, w, opt, &rr);
    res->iterations++;
    if (!isph_finite(rr)) return not_finite(err, res->iterations, "residual", w->r, A->n);
    rnorm = isph_sqrt(rr);
    res->residual = rnorm / bnorm;
    if (rnorm <= limit) break; /* converged: no next direction needed */
    direction(A->n, rz_next / rz, w);
    rz = rz_next;
  }
  return ISPH_OK;
}
