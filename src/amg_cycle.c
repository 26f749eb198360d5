/* The AMG preconditioner's application (isph_amg_apply): M^-1 r = one
 * V-cycle (Briggs, Henson & McCormick, "A Multigrid Tutorial", 2nd ed. 2000,
 * §8) on the hierarchy of isph_amg_setup (amg_setup.c).
 *
 * The V-cycle on A_l x = b from x = 0: one forward Gauss-Seidel sweep, the
 * residual restricted by P^T, the cycle on the next level, x += P x_l+1, one
 * backward Gauss-Seidel sweep; on the coarsest level x = A^-1 b from the
 * Cholesky factor. The backward sweep is the adjoint of the forward one and
 * R = P^T, so the cycle is a symmetric positive definite operator and CG
 * keeps its theory (Tatebe 1993, "The multigrid preconditioned conjugate
 * gradient method"). */
#include "amg_build.h"

/* x = A^-1 b on the coarsest level: L y = b, then L^T x = y (amg_setup.c
 * factors A = L L^T; a dropped pivot, chol_inv 0, leaves its direction 0). */
static void cholesky_solve(const isph_amg *m, int n, const isph_real *b, isph_real *x) {
  const isph_real *c = m->chol;
  int i, k;
  for (i = 0; i < n; i++) {
    isph_real s = b[i];
    for (k = 0; k < i; k++) s -= c[TRI(i, k)] * x[k];
    x[i] = s * m->chol_inv[i];
  }
  for (i = n - 1; i >= 0; i--) {
    isph_real s = x[i];
    for (k = i + 1; k < n; k++) s -= c[TRI(k, i)] * x[k];
    x[i] = s * m->chol_inv[i];
  }
}

/* One Gauss-Seidel sweep on A x = b, rows in increasing (forward) or
 * decreasing order; x past n is zero (level 0's wall columns). */
static void gauss_seidel(const isph_amg_level *L, isph_real *restrict x, const isph_real *restrict b,
                         int forward) {
  const long *restrict row = L->A.row;
  const int *restrict col = L->A.col;
  const isph_real *restrict val = L->A.val, *restrict inv = L->inv_diag;
  const int n = L->n;
  int q;
  for (q = 0; q < n; q++) {
    const int i = forward ? q : n - 1 - q;
    isph_real s = b[i];
    long k;
    for (k = row[i]; k < row[i + 1]; k++) s -= val[k] * x[col[k]];
    x[i] += s * inv[i];
  }
}

/* r = b - A x */
static void residual(const isph_amg_level *L, const isph_real *x, const isph_real *b, isph_real *r) {
  int i;
  isph_csr_spmv(&L->A, x, r);
  for (i = 0; i < L->n; i++) r[i] = b[i] - r[i];
}

/* bc = P^T r, scattered in row order. */
static void restrict_residual(const isph_amg_level *L, int nc, const isph_real *r, isph_real *bc) {
  int i;
  for (i = 0; i < nc; i++) bc[i] = 0;
  for (i = 0; i < L->n; i++) {
    long k;
    for (k = L->p_row[i]; k < L->p_row[i + 1]; k++) bc[L->p_col[k]] += L->p_val[k] * r[i];
  }
}

/* x += P xc */
static void prolong(const isph_amg_level *L, const isph_real *xc, isph_real *x) {
  int i;
  for (i = 0; i < L->n; i++) {
    isph_real s = 0;
    long k;
    for (k = L->p_row[i]; k < L->p_row[i + 1]; k++) s += L->p_val[k] * xc[L->p_col[k]];
    x[i] += s;
  }
}

/* The coarsest level: the Cholesky solve, or (a hierarchy stopped at a
 * capacity) two symmetric Gauss-Seidel sweeps from 0, a symmetric operator. */
static void coarsest(const isph_amg *m, const isph_amg_level *L) {
  int i;
  if (m->dense) {
    cholesky_solve(m, L->n, L->b, L->x);
    return;
  }
  for (i = 0; i < L->n; i++) L->x[i] = 0;
  for (i = 0; i < 2; i++) {
    gauss_seidel(L, L->x, L->b, 1);
    gauss_seidel(L, L->x, L->b, 0);
  }
}

/* Level 0 with the list of coupled rows (isph_amg_carve_coupled): the
 * smoothing, the residual and the transfers over those rows only, in the
 * list's order (index order; backward for the post-smoothing sweep). */
static void gauss_seidel_rows(const isph_amg_level *L, const int *rows, int nr, isph_real *restrict x,
                              const isph_real *restrict b, int forward) {
  const long *restrict row = L->A.row;
  const int *restrict col = L->A.col;
  const isph_real *restrict val = L->A.val, *restrict inv = L->inv_diag;
  int q;
  for (q = 0; q < nr; q++) {
    const int i = rows[forward ? q : nr - 1 - q];
    isph_real s = b[i];
    long k;
    for (k = row[i]; k < row[i + 1]; k++) s -= val[k] * x[col[k]];
    x[i] += s * inv[i];
  }
}

/* bc = P^T (b - A x) over the coupled rows (the others have no P entries:
 * no strong neighbour, so no aggregate). */
static void restrict_rows(const isph_amg_level *L, const int *rows, int nr, int nc, const isph_real *x,
                          const isph_real *b, isph_real *bc) {
  int q, i;
  for (i = 0; i < nc; i++) bc[i] = 0;
  for (q = 0; q < nr; q++) {
    const int r = rows[q];
    isph_real res = b[r];
    long k;
    for (k = L->A.row[r]; k < L->A.row[r + 1]; k++) res -= L->A.val[k] * x[L->A.col[k]];
    for (k = L->p_row[r]; k < L->p_row[r + 1]; k++) bc[L->p_col[k]] += L->p_val[k] * res;
  }
}

static void prolong_rows(const isph_amg_level *L, const int *rows, int nr, const isph_real *xc, isph_real *x) {
  int q;
  for (q = 0; q < nr; q++) {
    const int i = rows[q];
    isph_real s = 0;
    long k;
    for (k = L->p_row[i]; k < L->p_row[i + 1]; k++) s += L->p_val[k] * xc[L->p_col[k]];
    x[i] += s;
  }
}

/* x_i = b_i / a_ii on the rows not in the list (decoupled: an exact solve). */
static void decoupled_rows(const isph_amg_level *L, const int *rows, int nr, isph_real *x, const isph_real *b) {
  int i, q = 0;
  for (i = 0; i < L->n; i++) {
    if (q < nr && rows[q] == i) {
      q++;
      continue;
    }
    x[i] = b[i] * L->inv_diag[i];
  }
}

void isph_amg_apply(isph_amg *m, const isph_real *r, isph_real *z) {
  const int last = m->levels - 1;
  int l, i;
  m->lev[0].b = r;
  m->lev[0].x = z;
  for (i = 0; i < m->lev[0].A.ncols; i++) z[i] = 0;
  for (l = 0; l < last; l++) { /* down: smooth, restrict */
    isph_amg_level *L = &m->lev[l];
    if (l == 0 && m->coupled) {
      gauss_seidel_rows(L, m->coupled, m->n_coupled, L->x, L->b, 1);
      restrict_rows(L, m->coupled, m->n_coupled, m->lev[1].n, L->x, L->b, m->lev[1].own_b);
      continue;
    }
    if (l > 0)
      for (i = 0; i < L->n; i++) L->x[i] = 0;
    gauss_seidel(L, L->x, L->b, 1);
    residual(L, L->x, L->b, L->r);
    restrict_residual(L, m->lev[l + 1].n, L->r, m->lev[l + 1].own_b);
  }
  coarsest(m, &m->lev[last]);
  for (l = last - 1; l >= 0; l--) { /* up: correct, smooth */
    isph_amg_level *L = &m->lev[l];
    if (l == 0 && m->coupled) {
      prolong_rows(L, m->coupled, m->n_coupled, m->lev[1].x, L->x);
      gauss_seidel_rows(L, m->coupled, m->n_coupled, L->x, L->b, 0);
      continue;
    }
    prolong(L, m->lev[l + 1].x, L->x);
    gauss_seidel(L, L->x, L->b, 0);
  }
  if (m->coupled) decoupled_rows(&m->lev[0], m->coupled, m->n_coupled, z, r);
}

