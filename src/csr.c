/* Compressed sparse rows: y = A x and the diagonal. */
#include "csr.h"

#include "par.h"

/* y_i = sum_k val[k] x[col[k]], k = row[i] .. row[i+1]-1, added left to right
 * from 0, and (with dot) d = sum_i x_i y_i in fixed chunks of rows (par.h:
 * each chunk from 0 in index order, the chunks in order). One accumulator per
 * sum keeps the order fixed (no reassociation, so no vectorised reduction).
 * Measured on x86-64 (gcc 12, clang 14): a 4-way unrolled inner loop (same
 * order) gained under 8% on 29-entry rows and lost on 5-entry rows, so the
 * loop stays plain; the fused dot costs nothing next to the row sums. */
typedef struct product_ctx {
  const isph_csr *A;
  const isph_real *x;
  isph_real *y;
  int dot;
} product_ctx;

static void product_rows(void *ctx, int begin, int end, double *part) {
  const product_ctx *c = (const product_ctx *)ctx;
  const long *restrict row = c->A->row;
  const int *restrict col = c->A->col;
  const isph_real *restrict val = c->A->val;
  const isph_real *restrict in = c->x;
  isph_real *restrict out = c->y;
  long k = row[begin];
  isph_real d = 0;
  int i;
  for (i = begin; i < end; i++) {
    const long last = row[i + 1];
    isph_real s = 0;
    for (; k < last; k++) s += val[k] * in[col[k]];
    out[i] = s;
    if (c->dot) d += in[i] * s;
  }
  part[0] = d;
}

static isph_real product(const isph_csr *A, const isph_real *x, isph_real *y, int dot) {
  product_ctx c;
  double d;
  c.A = A;
  c.x = x;
  c.y = y;
  c.dot = dot;
  isph_par_sum(A->n, 1, product_rows, &c, &d);
  return (isph_real)d;
}

void isph_csr_spmv(const isph_csr *A, const isph_real *x, isph_real *y) { (void)product(A, x, y, 0); }

isph_real isph_csr_spmv_dot(const isph_csr *A, const isph_real *x, isph_real *y) {
  return product(A, x, y, 1);
}

/* The first entry of row i in column i; rows are short, so a scan suffices. */
void isph_csr_diagonal(const isph_csr *A, isph_real *d) {
  const int n = A->n;
  int i;
  ISPH_PARALLEL_FOR(n)
  for (i = 0; i < n; i++) {
    long k;
    d[i] = 0;
    for (k = A->row[i]; k < A->row[i + 1]; k++)
      if (A->col[k] == i) {
        d[i] = A->val[k];
        break;
      }
  }
}
