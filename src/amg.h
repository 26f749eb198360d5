/* Algebraic multigrid preconditioner for CG on a symmetric positive definite
 * CSR matrix: smoothed aggregation (Vanek, Mandel & Brezina 1996), one
 * symmetric V-cycle per application (forward Gauss-Seidel before the coarse
 * correction, backward after it, restriction R = P^T), a dense Cholesky
 * factor on the coarsest level. It reads only the matrix: the hierarchy is
 * built again from A in every solve (the PPE matrix changes every step),
 * into arrays carved once from the arena with sizes fixed by the largest
 * system (isph_amg_carve). Aggregation runs in index order, every sum in a
 * fixed order, so the preconditioner gives the same bits on every build.
 * The code: src/amg_carve.c (memory), amg_coarsen.c (aggregates, P, R),
 * amg_setup.c (Galerkin product, coarsest factor), amg_cycle.c (the V-cycle),
 * sharing src/amg_build.h. */
#ifndef ISPH_AMG_H
#define ISPH_AMG_H

#include "arena.h"
#include "csr.h"

/* The capacities ISPH_AMG_MAX_LEVELS, ISPH_AMG_PLAN_RATIO and
 * ISPH_AMG_COARSEST are in isph/config.h. */
typedef struct isph_amg_level {
  int n;         /* rows in the last set-up */
  int cap;       /* rows carved */
  long cap_nnz;  /* matrix entries carved (level 0 borrows the system's matrix) */
  long cap_p;    /* entries of P (this level's rows, the next level's columns) carved */
  isph_csr A;    /* the level's matrix; columns past n hold zeros (level 0's walls) */
  long *a_row;   /* storage of A on the coarse levels */
  int *a_col;
  isph_real *a_val;
  const isph_real *inv_diag; /* 1 / a_ii (level 0: the CG's) */
  isph_real *own_inv;        /* its storage on the coarse levels */
  int *agg;      /* aggregate of each row (its row on the next level), -1 for none */
  long *p_row;   /* prolongation P (n x next n) */
  int *p_col;
  isph_real *p_val;
  isph_real *x, *r;     /* the cycle's iterate and residual */
  const isph_real *b;   /* its right-hand side (level 0: the CG's residual) */
  isph_real *own_b;     /* its storage on the coarse levels */
} isph_amg_level;

typedef struct isph_amg {
  int cap_levels;     /* levels carved, 0 when not carved */
  int levels;         /* levels of the last set-up */
  int dense;          /* 1: the coarsest level has its Cholesky factor; 0: it is smoothed */
  int truncated;      /* the last set-up stopped short of ISPH_AMG_COARSEST at a capacity */
  isph_real strength; /* theta: a_ij is strong when a_ij^2 > theta^2 a_ii a_jj */
  isph_amg_level lev[ISPH_AMG_MAX_LEVELS];
  isph_real *chol;    /* packed lower-triangular factor, ISPH_AMG_COARSEST rows */
  isph_real *chol_inv; /* 1 / L_kk, 0 where the pivot vanished (semidefinite) */
  /* set-up work shared by the levels */
  isph_real *acc;     /* sparse accumulator values [level 0 rows] */
  int *mark, *list;   /* its positions and pattern [level 0 rows] */
  isph_real *acc_c;   /* coarse accumulator [level 1 rows] */
  int *mark_c, *list_c;
  long *r_row;        /* R = P^T of the level being coarsened */
  int *r_col;
  isph_real *r_val;
  long nnz_total;     /* matrix entries over all levels of the last set-up */
  /* level 0's rows with an off-diagonal entry, in index order (NULL: not
   * carved, every row is swept); the cycle solves the others, decoupled,
   * exactly: z_i = r_i / a_ii */
  int *coupled;
  int n_coupled;
} isph_amg;

/* Carve the hierarchy for systems of up to `rows` rows and `nnz` entries; a
 * counting arena only counts. The coarse levels are sized for a coarsening
 * of at least ISPH_AMG_PLAN_RATIO per level; a set-up that needs more stops
 * the hierarchy there (correct, slower: `truncated`). */
isph_status isph_amg_carve(isph_amg *m, isph_arena *a, int rows, long nnz, isph_real strength, isph_error *err);

/* Carve the list of coupled rows for systems of up to `rows` rows: with it
 * the cycle leaves out the rows whose off-diagonal entries are all zero
 * (the exact projection's rows that are not unknowns, projection_pc.c). */
isph_status isph_amg_carve_coupled(isph_amg *m, isph_arena *a, int rows, isph_error *err);

/* Build the hierarchy from A (n rows, ncols >= n columns, the columns past n
 * are zeros) and inv_diag = 1 / diag(A) (positive). ISPH_E_ARG when A is
 * larger than the carving. */
isph_status isph_amg_setup(isph_amg *m, const isph_csr *A, const isph_real *inv_diag, isph_error *err);

/* z = M^-1 r, one V-cycle; z has A->ncols entries (zero past n on return). */
void isph_amg_apply(isph_amg *m, const isph_real *r, isph_real *z);

#endif
