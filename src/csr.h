/* A sparse matrix in compressed sparse rows. The index arrays are borrowed
 * (the PPE matrix uses the neighbour list's rows), only the values belong to
 * the matrix.
 *
 * The matrix has n rows; its column indices may reach up to ncols - 1 >= n - 1.
 * The PPE uses this: fluid particles are the first n indices and wall particles
 * follow, so the neighbour pattern holds wall columns; their values are zero,
 * and every vector multiplied by the matrix has ncols entries. */
#ifndef ISPH_CSR_H
#define ISPH_CSR_H

#include "isph/real.h"

typedef struct isph_csr {
  int n;            /* rows (unknowns) */
  int ncols;        /* columns the index arrays may name, >= n */
  const long *row;  /* [n + 1] row starts; row[0] may be > 0 */
  const int *col;   /* column indices, row i is col[row[i] .. row[i+1]-1] */
  isph_real *val;   /* values, indexed like col */
} isph_csr;

/* y[0..n) = A x, x having ncols entries; each row summed in column-list order
 * (a fixed order, so the result is reproducible bit for bit). */
void isph_csr_spmv(const isph_csr *A, const isph_real *x, isph_real *y);
/* The same y, and returns x[0..n) . y[0..n) summed in fixed chunks of rows
 * (par.h): CG's p.Ap in the same pass (saves re-reading both vectors). */
isph_real isph_csr_spmv_dot(const isph_csr *A, const isph_real *x, isph_real *y);
/* d[0..n) = diagonal of A; 0 where a row has no diagonal entry. */
void isph_csr_diagonal(const isph_csr *A, isph_real *d);

#endif
