/* Preconditioned conjugate gradient for symmetric positive definite CSR
 * systems (Hestenes & Stiefel 1952; Saad, "Iterative Methods for Sparse
 * Linear Systems", alg. 9.1), with the Jacobi, the SSOR or the algebraic
 * multigrid (amg.h) preconditioner.
 * Dot products and sweeps run in index order, so the result does not depend
 * on the build. */
#ifndef ISPH_CG_H
#define ISPH_CG_H

#include "amg.h"
#include "arena.h"
#include "csr.h"

typedef struct isph_cg_options {
  isph_real tolerance; /* stop when ||b - A x|| <= tolerance ||b|| */
  int max_iterations;  /* give up after this many iterations (ISPH_E_SOLVER) */
  isph_real ssor_omega; /* 0: Jacobi, M = diag(A); in (0, 2): SSOR with this relaxation factor */
  isph_amg *amg;        /* not NULL: M^-1 = one AMG V-cycle (src/amg.h), set up from A in each solve */
} isph_cg_options;

/* tolerance 1e-8, 1000 iterations, Jacobi (no AMG). */
void isph_cg_defaults(isph_cg_options *opt);

typedef struct isph_cg_result {
  int iterations;     /* iterations done */
  isph_real residual; /* final ||b - A x|| / ||b|| (0 when b = 0), from the CG recurrence's r,
                         which follows b - A x to about eps cond(A) */
} isph_cg_result;

/* Work space for systems whose matrices have up to cap columns: 5 vectors of
 * cap reals (p must cover every column; the others use the first n entries). */
typedef struct isph_cg_work {
  int cap;
  isph_real *r, *z, *p, *q, *inv_diag;
} isph_cg_work;

/* Carve the 5 named vectors; a counting arena (NULL buffer) only counts.
 * ISPH_E_CAPACITY (from the arena) when the buffer is too small. */
isph_status isph_cg_carve(isph_cg_work *w, isph_arena *a, int cap, isph_error *err);

/* Solve A x = b for the n unknowns. b has n entries; x has A->ncols entries,
 * and x[n..ncols) is only met through zero matrix entries (it must be finite
 * and is left unchanged). x[0..n) holds the initial guess on entry (warm
 * start) and the solution on return. Failures: ISPH_E_SOLVER with the reason: a non-positive
 * diagonal or curvature p.Ap <= 0 (matrix not SPD), a NaN/infinite value, or
 * no convergence within max_iterations; res holds the state reached (and x
 * the iterate reached, at the cap). b = 0 gives x = 0 in 0 iterations. Each
 * solve zeroes p[n..ncols), so stale work values never meet the zero wall
 * columns. ISPH_E_ARG: work space smaller than ncols, tolerance < 0 or NaN,
 * max_iterations < 0. */
isph_status isph_cg_solve(const isph_csr *A, const isph_real *b, isph_real *x, isph_cg_work *w,
                          const isph_cg_options *opt, isph_cg_result *res, isph_error *err);

#endif
