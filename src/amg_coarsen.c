/* One level of the smoothed-aggregation hierarchy (Vanek, Mandel & Brezina,
 * Computing 56 (1996) 179-196): its aggregates, its prolongation and the
 * restriction R = P^T. Per level l with matrix A_l:
 *
 *  strength  j is a strong neighbour of i when a_ij^2 > theta^2 a_ii a_jj
 *            (Vanek et al. eq. 3.1; symmetric for a symmetric A);
 *  aggregates  pass 1: in index order, a row whose strong neighbours are all
 *            free starts an aggregate of itself and them; pass 2: every row
 *            left joins the pass-1 aggregate of its strongest strong
 *            neighbour; a row without strong neighbours is left out (the
 *            smoother alone handles it, e.g. a P = 0 surface row);
 *  prolongation  P = (I - omega D_F^-1 A_F) P_t, P_t the aggregates'
 *            indicator (the constant, the PPE's near null space), A_F the
 *            strong part of A with the weak entries added to the diagonal
 *            (row sums kept), omega = 4 / (3 rho), rho <= max_i
 *            sum_j |A_F,ij| / A_F,ii (Gershgorin) bounding rho(D_F^-1 A_F).
 * Every pass runs in index order, so the hierarchy is the same on every build. */
#include "amg_build.h"

/* ---- aggregation ------------------------------------------------------------ */

/* a_ij (column j of row i) is strong: |a_ij| > s_i s_j, s_i = sqrt(theta a_ii)
 * (the level's r holds s during the set-up). */
static int strong(const isph_amg_level *L, int i, int j, isph_real a) {
  return j != i && j < L->A.n && isph_fabs(a) > L->r[i] * L->r[j];
}

static void strength_scale(const isph_amg *m, const isph_amg_level *L) {
  int i;
  for (i = 0; i < L->A.n; i++) L->r[i] = isph_sqrt(m->strength / L->inv_diag[i]);
}

#define FREE (-2)

/* Pass 1 (see the top of the file); returns the aggregates started. */
static int aggregate_roots(const isph_amg_level *L) {
  const isph_csr *A = &L->A;
  int *agg = L->agg, i, nc = 0;
  for (i = 0; i < A->n; i++) {
    long k;
    int nstrong = 0, taken = 0;
    if (agg[i] != FREE) continue;
    for (k = A->row[i]; k < A->row[i + 1]; k++)
      if (strong(L, i, A->col[k], A->val[k])) {
        nstrong++;
        if (agg[A->col[k]] != FREE) taken = 1;
      }
    if (nstrong == 0) {
      agg[i] = -1; /* no strong neighbour: left to the smoother */
      continue;
    }
    if (taken) continue;
    agg[i] = nc;
    for (k = A->row[i]; k < A->row[i + 1]; k++)
      if (strong(L, i, A->col[k], A->val[k])) agg[A->col[k]] = nc;
    nc++;
  }
  return nc;
}

/* Pass 2: rows still free join the aggregate of their strongest strong
 * neighbour that pass 1 placed (choices recorded in mark, applied after the
 * pass so that no row joins through another joiner); a row with no such
 * neighbour (possible only where rounding makes the strength test
 * asymmetric) starts an aggregate with its free strong neighbours. */
static int aggregate_rest(isph_amg *m, const isph_amg_level *L, int nc) {
  const isph_csr *A = &L->A;
  int *agg = L->agg, *join = m->mark, i;
  for (i = 0; i < A->n; i++) {
    isph_real best = 0;
    long k;
    join[i] = FREE;
    if (agg[i] != FREE) continue;
    for (k = A->row[i]; k < A->row[i + 1]; k++) {
      const int j = A->col[k];
      isph_real s;
      if (!strong(L, i, j, A->val[k])) continue; /* a wall column j >= n has no inv_diag[j] */
      s = A->val[k] * A->val[k] * L->inv_diag[j];
      if (agg[j] >= 0 && s > best) {
        best = s;
        join[i] = agg[j];
      }
    }
  }
  for (i = 0; i < A->n; i++)
    if (join[i] != FREE) agg[i] = join[i];
  for (i = 0; i < A->n; i++) {
    long k;
    if (agg[i] != FREE) continue;
    agg[i] = nc;
    for (k = A->row[i]; k < A->row[i + 1]; k++)
      if (strong(L, i, A->col[k], A->val[k]) && agg[A->col[k]] == FREE) agg[A->col[k]] = nc;
    nc++;
  }
  return nc;
}

int isph_amg_aggregate(isph_amg *m, const isph_amg_level *L) {
  int i, nc;
  strength_scale(m, L);
  for (i = 0; i < L->A.n; i++) L->agg[i] = FREE;
  nc = aggregate_roots(L);
  return aggregate_rest(m, L, nc);
}

/* ---- prolongation ------------------------------------------------------------ */

/* Filtered diagonal A_F,ii = a_ii + sum of the weak a_ij (j < n, j != i);
 * a_ii where that is not positive. */
static isph_real filtered_diagonal(const isph_amg_level *L, int i, isph_real *abs_strong) {
  const isph_csr *A = &L->A;
  const isph_real aii = 1 / L->inv_diag[i];
  isph_real d = aii, sum = 0;
  long k;
  for (k = A->row[i]; k < A->row[i + 1]; k++) {
    const int j = A->col[k];
    if (j == i || j >= A->n) continue;
    if (strong(L, i, j, A->val[k])) sum += isph_fabs(A->val[k]);
    else d += A->val[k];
  }
  if (!(d > 0)) d = aii;
  *abs_strong = sum;
  return d;
}

/* P of level L to nc aggregates; 0 when it does not fit the carving. */
int isph_amg_prolongation(isph_amg *m, isph_amg_level *L, int nc) {
  const isph_csr *A = &L->A;
  isph_real rho = 0, omega, *df = m->acc; /* the fine accumulator is free until the Galerkin product */
  long nnz = 0;
  int i;
  for (i = 0; i < A->n; i++) {
    isph_real s;
    df[i] = filtered_diagonal(L, i, &s);
    if ((df[i] + s) / df[i] > rho) rho = (df[i] + s) / df[i];
  }
  omega = rho > 0 ? 4 / (3 * rho) : 0;
  for (i = 0; i < nc; i++) m->mark_c[i] = -1;
  L->p_row[0] = 0;
  for (i = 0; i < A->n; i++) {
    int len = 0, e;
    if (L->agg[i] >= 0) {
      const isph_real d = df[i];
      long k;
      accumulate(m->acc_c, m->mark_c, m->list_c, &len, L->agg[i], 1 - omega);
      for (k = A->row[i]; k < A->row[i + 1]; k++) {
        const int j = A->col[k];
        if (strong(L, i, j, A->val[k]) && L->agg[j] >= 0)
          accumulate(m->acc_c, m->mark_c, m->list_c, &len, L->agg[j], -omega * A->val[k] / d);
      }
    }
    if (nnz + len > L->cap_p) return 0;
    for (e = 0; e < len; e++) {
      const int J = m->list_c[e];
      L->p_col[nnz] = J;
      L->p_val[nnz++] = m->acc_c[J];
      m->mark_c[J] = -1;
    }
    L->p_row[i + 1] = nnz;
  }
  return 1;
}

/* R = P^T by a counting sort on the columns (fine rows ascending in each row). */
void isph_amg_restriction(isph_amg *m, const isph_amg_level *L, int nc) {
  long *rr = m->r_row, k;
  int i, I;
  for (I = 0; I <= nc; I++) rr[I] = 0;
  for (k = 0; k < L->p_row[L->A.n]; k++) rr[L->p_col[k] + 1]++;
  for (I = 0; I < nc; I++) rr[I + 1] += rr[I];
  for (i = 0; i < L->A.n; i++)
    for (k = L->p_row[i]; k < L->p_row[i + 1]; k++) {
      const long at = rr[L->p_col[k]]++;
      m->r_col[at] = i;
      m->r_val[at] = L->p_val[k];
    }
  for (I = nc; I > 0; I--) rr[I] = rr[I - 1];
  rr[0] = 0;
}
