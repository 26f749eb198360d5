/* The AMG hierarchy's memory (isph_amg_carve): every level's matrix,
 * vectors and prolongation, the coarsest level's dense factor and the set-up's
 * work arrays, carved once from the arena with sizes planned from the largest
 * system (amg.h). A counting arena runs the same code and only counts, so
 * `isph info` shows the same pieces the run takes. */
#include "amg_build.h"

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
  m->coupled = NULL;
  m->n_coupled = 0;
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

isph_status isph_amg_carve_coupled(isph_amg *m, isph_arena *a, int rows, isph_error *err) {
  void *piece;
  isph_status st;
  if (rows < 0) return isph_error_set(err, ISPH_E_ARG, "AMG coupled rows for %d rows (must be >= 0)", rows);
  st = isph_arena_take(a, &piece, (size_t)rows, sizeof(int), "AMG level 0 coupled rows", AMG_KEY, err);
  m->coupled = (int *)piece;
  m->n_coupled = 0;
  return st;
}
