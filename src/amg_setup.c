/* The set-up of the smoothed-aggregation hierarchy (isph_amg_setup): level
 * by level, the aggregates and P (amg_coarsen.c), then the Galerkin product
 *   A_l+1 = P^T A_l P, row by row: T = sum_i R_Ii A_l(i, :), then
 *   A_l+1(I, :) = T P, R = P^T
 * (Vanek, Mandel & Brezina 1996), down to ISPH_AMG_COARSEST rows, whose
 * matrix is factored by a dense Cholesky decomposition (amg_cycle.c solves
 * with it). */
#include "amg_build.h"

/* ---- Galerkin product --------------------------------------------------------- */

/* T = sum_i R_Ii A(i, :) of coarse row I, in the fine accumulator; returns its length. */
static int galerkin_left(isph_amg *m, const isph_amg_level *L, int I) {
  const isph_csr *A = &L->A;
  int len = 0;
  long e;
  for (e = m->r_row[I]; e < m->r_row[I + 1]; e++) {
    const int i = m->r_col[e];
    const isph_real r = m->r_val[e];
    long k;
    for (k = A->row[i]; k < A->row[i + 1]; k++)
      if (A->col[k] < A->n) accumulate(m->acc, m->mark, m->list, &len, A->col[k], r * A->val[k]);
  }
  return len;
}

/* A_c = P^T A P into level C; 0 when it does not fit, or a diagonal entry is
 * not positive (rounding on a nearly singular level: stop there). */
static int galerkin(isph_amg *m, const isph_amg_level *L, isph_amg_level *C, int nc) {
  long nnz = 0;
  int i, I;
  for (i = 0; i < L->A.n; i++) m->mark[i] = -1;
  for (I = 0; I < nc; I++) m->mark_c[I] = -1;
  C->a_row[0] = 0;
  for (I = 0; I < nc; I++) {
    const int len = galerkin_left(m, L, I);
    int lenc = 0, e;
    isph_real diag = 0;
    for (e = 0; e < len; e++) {
      const int j = m->list[e];
      const isph_real t = m->acc[j];
      long k;
      for (k = L->p_row[j]; k < L->p_row[j + 1]; k++)
        accumulate(m->acc_c, m->mark_c, m->list_c, &lenc, L->p_col[k], t * L->p_val[k]);
      m->mark[j] = -1;
    }
    if (nnz + lenc > C->cap_nnz) return 0;
    for (e = 0; e < lenc; e++) {
      const int J = m->list_c[e];
      if (J == I) diag = m->acc_c[J];
      C->a_col[nnz] = J;
      C->a_val[nnz++] = m->acc_c[J];
      m->mark_c[J] = -1;
    }
    C->a_row[I + 1] = nnz;
    if (!(diag > 0) || !isph_finite(diag)) return 0;
    C->own_inv[I] = 1 / diag;
  }
  C->n = nc;
  C->A.n = nc;
  C->A.ncols = nc;
  C->A.row = C->a_row;
  C->A.col = C->a_col;
  C->A.val = C->a_val;
  C->inv_diag = C->own_inv;
  m->nnz_total += nnz;
  return 1;
}

/* ---- coarsest level ------------------------------------------------------------- */

/* L L^T = A (lower triangle of A); a pivot that cancels to <= 1e3 eps a_kk
 * (a nearly singular coarsest matrix, e.g. the closed box's Neumann
 * problem) is dropped: that direction is left to the smoother, and the
 * coarse solve stays symmetric positive semidefinite. */
static void cholesky(isph_amg *m, const isph_amg_level *L) {
  const isph_csr *A = &L->A;
  const int n = L->n;
  isph_real *c = m->chol;
  int i, j, k;
  for (i = 0; i < n; i++)
    for (j = 0; j <= i; j++) c[TRI(i, j)] = 0;
  for (i = 0; i < n; i++) {
    long e;
    for (e = A->row[i]; e < A->row[i + 1]; e++)
      if (A->col[e] <= i) c[TRI(i, A->col[e])] += A->val[e];
  }
  for (j = 0; j < n; j++) {
    const isph_real ajj = c[TRI(j, j)];
    isph_real d = ajj;
    for (k = 0; k < j; k++) d -= c[TRI(j, k)] * c[TRI(j, k)];
    if (!(d > (isph_real)(1e3 * ISPH_REAL_EPS) * ajj)) {
      m->chol_inv[j] = 0;
      for (i = j; i < n; i++) c[TRI(i, j)] = 0;
      continue;
    }
    d = isph_sqrt(d);
    c[TRI(j, j)] = d;
    m->chol_inv[j] = 1 / d;
    for (i = j + 1; i < n; i++) {
      isph_real s = c[TRI(i, j)];
      for (k = 0; k < j; k++) s -= c[TRI(i, k)] * c[TRI(j, k)];
      c[TRI(i, j)] = s * m->chol_inv[j];
    }
  }
}

/* ---- set-up ----------------------------------------------------------------------- */

/* The rows of A with a nonzero off-diagonal entry, in index order. */
static void coupled_rows(isph_amg *m, const isph_csr *A) {
  int i, n = 0;
  for (i = 0; i < A->n; i++) {
    long k;
    for (k = A->row[i]; k < A->row[i + 1]; k++)
      if (A->col[k] != i && A->val[k] != 0) break;
    if (k < A->row[i + 1]) m->coupled[n++] = i;
  }
  m->n_coupled = n;
}

isph_status isph_amg_setup(isph_amg *m, const isph_csr *A, const isph_real *inv_diag, isph_error *err) {
  int l = 0;
  if (m->cap_levels == 0 || A->n > m->lev[0].cap)
    return isph_error_set(err, ISPH_E_ARG,
                          "AMG carved for %d rows, the matrix has %d (carve it with isph_amg_carve for the "
                          "largest system; solver.preconditioner = amg)",
                          m->cap_levels ? m->lev[0].cap : 0, A->n);
  m->lev[0].A = *A;
  m->lev[0].n = A->n;
  m->lev[0].inv_diag = inv_diag;
  m->nnz_total = A->row[A->n] - A->row[0];
  m->truncated = 0;
  if (m->coupled) coupled_rows(m, A);
  while (m->lev[l].n > ISPH_AMG_COARSEST) {
    isph_amg_level *L = &m->lev[l];
    int nc;
    if (l + 1 >= m->cap_levels) {
      m->truncated = 1;
      break;
    }
    nc = isph_amg_aggregate(m, L);
    if (nc == 0 || 10 * (long)nc > 9 * (long)L->n) break; /* nothing left to coarsen */
    if (nc > m->lev[l + 1].cap || !isph_amg_prolongation(m, L, nc)) {
      m->truncated = 1;
      break;
    }
    isph_amg_restriction(m, L, nc);
    if (!galerkin(m, L, &m->lev[l + 1], nc)) {
      m->truncated = 1;
      break;
    }
    l++;
  }
  m->levels = l + 1;
  m->dense = m->lev[l].n <= ISPH_AMG_COARSEST;
  if (m->dense) cholesky(m, &m->lev[l]);
  return ISPH_OK;
}
