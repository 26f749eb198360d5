/* Smoothed-aggregation algebraic multigrid (Vanek, Mandel & Brezina,
 * Computing 56 (1996) 179-196), used as the CG preconditioner M^-1 = one
 * V-cycle (Briggs, Henson & McCormick, "A Multigrid Tutorial", 2nd ed. 2000,
 * §8). Per level l with matrix A_l:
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
 *            sum_j |A_F,ij| / A_F,ii (Gershgorin) bounding rho(D_F^-1 A_F);
 *  Galerkin  A_l+1 = P^T A_l P, row by row: T = sum_i R_Ii A_l(i, :), then
 *            A_l+1(I, :) = T P, R = P^T.
 *
 * The V-cycle on A_l x = b from x = 0: one forward Gauss-Seidel sweep, the
 * residual restricted by P^T, the cycle on the next level, x += P x_l+1, one
 * backward Gauss-Seidel sweep; on the coarsest level x = A^-1 b from the
 * Cholesky factor. The backward sweep is the adjoint of the forward one and
 * R = P^T, so the cycle is a symmetric positive definite operator and CG
 * keeps its theory (Tatebe 1993, "The multigrid preconditioned conjugate
 * gradient method"). */
#include "amg.h"

/* Carving plan: a coarse level holds at most 1 / ISPH_AMG_PLAN_RATIO of the
 * rows above (1/2 below 8 ISPH_AMG_COARSEST rows), AMG_PLAN_ROW entries per
 * matrix row and AMG_PLAN_P entries per row of P. */
#define AMG_PLAN_ROW 28
#define AMG_PLAN_P 4

#define AMG_KEY "the largest system (ISPH_MAX_PARTICLES, capacity.neighbours, ISPH_AMG_PLAN_RATIO)"

/* Several arrays carved as one piece of the arena, each on an ISPH_ALIGN
 * boundary: sizes first (part), then the piece (take), then each array's
 * start (at; NULL in a counting arena). */
#define MAX_PARTS 6
typedef struct parts {
  int n, overflow;
  size_t bytes[MAX_PARTS];
  unsigned char *base;
} parts;

static void part(parts *p, size_t count, size_t size) {
  if (p->n == 0) p->overflow = 0;
  if (size != 0 && count > ((size_t)-1 / 4) / size) p->overflow = 1;
  p->bytes[p->n++] = p->overflow ? 0 : isph_arena_round(count * size);
}

/* Carve the piece named `what` (a static string: the ledger may keep it). */
static isph_status take(isph_arena *a, parts *p, const char *what, isph_error *err) {
  size_t bytes = 0;
  void *piece;
  isph_status st;
  int k;
  p->base = NULL;
  if (p->overflow) return isph_error_set(err, ISPH_E_CAPACITY, "arena: %s overflows size_t (%s)", what, AMG_KEY);
  for (k = 0; k < p->n; k++) bytes += p->bytes[k];
  st = isph_arena_take(a, &piece, bytes, 1, what, AMG_KEY, err);
  p->base = (unsigned char *)piece;
  return st;
}

static void *at(const parts *p, int k) {
  size_t off = 0;
  int j;
  if (!p->base) return NULL;
  for (j = 0; j < k; j++) off += p->bytes[j];
  return p->base + off;
}

/* The ledger's names of each level's pieces (ISPH_AMG_MAX_LEVELS <= 10, config.h). */
#define LEVEL_NAMES(l)                                                                             \
  { "AMG level " #l " matrix", "AMG level " #l " vectors", "AMG level " #l " prolongation" }
static const char *const level_names[10][3] = {
    LEVEL_NAMES(0), LEVEL_NAMES(1), LEVEL_NAMES(2), LEVEL_NAMES(3), LEVEL_NAMES(4),
    LEVEL_NAMES(5), LEVEL_NAMES(6), LEVEL_NAMES(7), LEVEL_NAMES(8), LEVEL_NAMES(9)};

/* A CSR matrix of `rows` rows and `nnz` entries as one piece named `what`:
 * row starts, values, columns. */
static isph_status carve_csr(isph_arena *a, size_t rows, size_t nnz, const char *what, long **row,
                             isph_real **val, int **col, isph_error *err) {
  parts p;
  isph_status st;
  p.n = 0;
  part(&p, rows + 1, sizeof(long));
  part(&p, nnz, sizeof(isph_real));
  part(&p, nnz, sizeof(int));
  st = take(a, &p, what, err);
  *row = at(&p, 0), *val = at(&p, 1), *col = at(&p, 2);
  return st;
}

/* Level l's vectors (level 0: the residual and the aggregates only; its
 * iterate and right-hand side are the CG's z and r). */
static isph_status carve_vectors(isph_arena *a, isph_amg_level *L, int l, isph_error *err) {
  const size_t rows = (size_t)L->cap;
  parts p;
  isph_status st;
  int k = 0;
  p.n = 0;
  part(&p, rows, sizeof(isph_real)); /* r */
  part(&p, rows, sizeof(int));       /* agg */
  if (l > 0) {
    part(&p, rows, sizeof(isph_real)); /* own_inv */
    part(&p, rows, sizeof(isph_real)); /* x */
    part(&p, rows, sizeof(isph_real)); /* own_b */
  }
  st = take(a, &p, level_names[l][1], err);
  L->r = at(&p, k++);
  L->agg = at(&p, k++);
  L->own_inv = l > 0 ? at(&p, k++) : NULL;
  L->x = l > 0 ? at(&p, k++) : NULL;
  L->own_b = l > 0 ? at(&p, k++) : NULL;
  L->b = L->own_b;
  return st;
}

/* Level l: its matrix (coarse levels only: level 0 borrows the system's),
 * its vectors, and its prolongation P to the next level's rows (has_next). */
static isph_status carve_level(isph_arena *a, isph_amg_level *L, int l, int has_next, isph_error *err) {
  isph_status st = ISPH_OK;
  L->a_row = NULL, L->a_val = NULL, L->a_col = NULL;
  L->p_row = NULL, L->p_val = NULL, L->p_col = NULL;
  if (l > 0)
    st = carve_csr(a, (size_t)L->cap, (size_t)L->cap_nnz, level_names[l][0], &L->a_row, &L->a_val, &L->a_col, err);
  if (st == ISPH_OK) st = carve_vectors(a, L, l, err);
  if (st == ISPH_OK && has_next)
    st = carve_csr(a, (size_t)L->cap, (size_t)L->cap_p, level_names[l][2], &L->p_row, &L->p_val, &L->p_col, err);
  return st;
}

/* Level sizes: each a fraction of the one above, down to the coarsest. */
static int plan_levels(isph_amg *m, int rows, long nnz) {
  int l, levels = 1, cap = rows;
  m->lev[0].cap = rows;
  m->lev[0].cap_nnz = 0;
  while (cap > ISPH_AMG_COARSEST && levels < ISPH_AMG_MAX_LEVELS) {
    /* small levels: half the rows above, the bound aggregates of >= 2 rows give */
    const int ratio = cap > 8 * ISPH_AMG_COARSEST ? ISPH_AMG_PLAN_RATIO : 2;
    cap = (cap + ratio - 1) / ratio;
    m->lev[levels].cap = cap;
    m->lev[levels].cap_nnz = (long)cap * (cap < AMG_PLAN_ROW ? cap : AMG_PLAN_ROW);
    levels++;
  }
  for (l = 0; l < levels; l++) {
    isph_amg_level *L = &m->lev[l];
    /* a row of P has at most 1 + its strong neighbours: no more than A's row */
    L->cap_p = l + 1 < levels ? (long)L->cap * AMG_PLAN_P : 0;
    if (l == 0 && L->cap_p > nnz) L->cap_p = nnz;
    if (l > 0 && L->cap_p > L->cap_nnz) L->cap_p = L->cap_nnz;
  }
  return levels;
}

isph_status isph_amg_carve(isph_amg *m, isph_arena *a, int rows, long nnz, isph_real strength, isph_error *err) {
  const size_t dense = (size_t)ISPH_AMG_COARSEST * (ISPH_AMG_COARSEST + 1) / 2;
  size_t c1, np;
  parts p;
  isph_status st = ISPH_OK;
  int l, levels;
  m->cap_levels = 0;
  m->levels = 0;
  m->strength = strength;
  if (rows < 0 || nnz < 0)
    return isph_error_set(err, ISPH_E_ARG, "AMG for %d rows and %ld entries (must be >= 0)", rows, nnz);
  levels = plan_levels(m, rows, nnz);
  c1 = levels > 1 ? (size_t)m->lev[1].cap : 0;
  np = (size_t)m->lev[0].cap_p;
  for (l = 0; l < levels && st == ISPH_OK; l++) st = carve_level(a, &m->lev[l], l, l + 1 < levels, err);
  if (st) return st;
  p.n = 0;
  part(&p, dense, sizeof(isph_real));
  part(&p, ISPH_AMG_COARSEST, sizeof(isph_real));
  st = take(a, &p, "AMG coarsest Cholesky factor", err);
  m->chol = at(&p, 0), m->chol_inv = at(&p, 1);
  if (st) return st;
  /* the set-up's accumulators: fine-indexed, and coarse-indexed with R = P^T */
  p.n = 0;
  part(&p, (size_t)rows, sizeof(isph_real));
  part(&p, (size_t)rows, sizeof(int));
  part(&p, (size_t)rows, sizeof(int));
  part(&p, c1, sizeof(isph_real));
  part(&p, c1, sizeof(int));
  part(&p, c1, sizeof(int));
  st = take(a, &p, "AMG set-up accumulators", err);
  m->acc = at(&p, 0), m->mark = at(&p, 1), m->list = at(&p, 2);
  m->acc_c = at(&p, 3), m->mark_c = at(&p, 4), m->list_c = at(&p, 5);
  if (st) return st;
  st = carve_csr(a, c1, np, "AMG set-up restriction R = P^T", &m->r_row, &m->r_val, &m->r_col, err);
  if (st) return st;
  m->cap_levels = levels;
  return ISPH_OK;
}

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

static int aggregate(isph_amg *m, const isph_amg_level *L) {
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

/* Entry (i, col) of the row being built in the accumulator. */
static void accumulate(isph_real *acc, int *mark, int *list, int *len, int col, isph_real v) {
  if (mark[col] < 0) {
    mark[col] = *len;
    list[(*len)++] = col;
    acc[col] = v;
  } else {
    acc[col] += v;
  }
}

/* P of level L to nc aggregates; 0 when it does not fit the carving. */
static int prolongation(isph_amg *m, isph_amg_level *L, int nc) {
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
static void restriction(isph_amg *m, const isph_amg_level *L, int nc) {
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

#define TRI(i, j) ((long)(i) * ((i) + 1) / 2 + (j)) /* packed lower triangle, j <= i */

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

/* ---- set-up ----------------------------------------------------------------------- */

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
  while (m->lev[l].n > ISPH_AMG_COARSEST) {
    isph_amg_level *L = &m->lev[l];
    int nc;
    if (l + 1 >= m->cap_levels) {
      m->truncated = 1;
      break;
    }
    nc = aggregate(m, L);
    if (nc == 0 || 10 * (long)nc > 9 * (long)L->n) break; /* nothing left to coarsen */
    if (nc > m->lev[l + 1].cap || !prolongation(m, L, nc)) {
      m->truncated = 1;
      break;
    }
    restriction(m, L, nc);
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

/* ---- the V-cycle ------------------------------------------------------------------- */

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

void isph_amg_apply(isph_amg *m, const isph_real *r, isph_real *z) {
  const int last = m->levels - 1;
  int l, i;
  m->lev[0].b = r;
  m->lev[0].x = z;
  for (i = 0; i < m->lev[0].A.ncols; i++) z[i] = 0;
  for (l = 0; l < last; l++) { /* down: smooth, restrict */
    isph_amg_level *L = &m->lev[l];
    if (l > 0)
      for (i = 0; i < L->n; i++) L->x[i] = 0;
    gauss_seidel(L, L->x, L->b, 1);
    residual(L, L->x, L->b, L->r);
    restrict_residual(L, m->lev[l + 1].n, L->r, m->lev[l + 1].own_b);
  }
  coarsest(m, &m->lev[last]);
  for (l = last - 1; l >= 0; l--) { /* up: correct, smooth */
    isph_amg_level *L = &m->lev[l];
    prolong(L, m->lev[l + 1].x, L->x);
    gauss_seidel(L, L->x, L->b, 0);
  }
}
