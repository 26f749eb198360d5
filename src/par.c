/* Fixed-chunk sums and folds (par.h). */
#include "par.h"

#ifdef _OPENMP
#include <omp.h>
#endif

/* Rows [k ISPH_SUM_CHUNK, ...) of [0, n): the chunk's end. */
static int chunk_end(int begin, int n) { return n - begin > ISPH_SUM_CHUNK ? begin + ISPH_SUM_CHUNK : n; }

#ifdef _OPENMP
/* The chunks in rounds of ISPH_SUM_ROUND: a round's parts are made on the
 * threads, then joined in order. */
void isph_par_fold(int n, int nparts, isph_par_chunk *chunk, isph_par_join *join, void *ctx) {
  double part[ISPH_SUM_ROUND * ISPH_PAR_MAX_PARTS];
  int first;
  for (first = 0; first < n; first += ISPH_SUM_ROUND * ISPH_SUM_CHUNK) {
    const int left = n - first, count = left / ISPH_SUM_CHUNK >= ISPH_SUM_ROUND
                                            ? ISPH_SUM_ROUND
                                            : (left + ISPH_SUM_CHUNK - 1) / ISPH_SUM_CHUNK;
    int k;
    ISPH_PARALLEL_FOR(left)
    for (k = 0; k < count; k++) {
      const int begin = first + k * ISPH_SUM_CHUNK;
      chunk(ctx, begin, chunk_end(begin, n), part + k * nparts);
    }
    for (k = 0; k < count; k++) join(ctx, part + k * nparts);
  }
}

int isph_par_threads(void) { return omp_get_max_threads(); }
#else
/* One chunk after the other, each joined as soon as it is made: the order of
 * the threaded build's. */
void isph_par_fold(int n, int nparts, isph_par_chunk *chunk, isph_par_join *join, void *ctx) {
  double part[ISPH_PAR_MAX_PARTS];
  int begin;
  (void)nparts;
  for (begin = 0; begin < n; begin += ISPH_SUM_CHUNK) {
    chunk(ctx, begin, chunk_end(begin, n), part);
    join(ctx, part);
  }
}

int isph_par_threads(void) { return 1; }
#endif

typedef struct sum_ctx {
  isph_par_chunk *chunk;
  void *ctx;
  double *sum;
  int nparts;
} sum_ctx;

static void sum_chunk(void *ctx, int begin, int end, double *part) {
  const sum_ctx *c = (const sum_ctx *)ctx;
  c->chunk(c->ctx, begin, end, part);
}

static void sum_join(void *ctx, const double *part) {
  const sum_ctx *c = (const sum_ctx *)ctx;
  int q;
  for (q = 0; q < c->nparts; q++) c->sum[q] += part[q];
}

void isph_par_sum(int n, int nparts, isph_par_chunk *chunk, void *ctx, double *sum) {
  sum_ctx c;
  int q;
  c.chunk = chunk;
  c.ctx = ctx;
  c.sum = sum;
  c.nparts = nparts;
  for (q = 0; q < nparts; q++) sum[q] = 0;
  isph_par_fold(n, nparts, sum_chunk, sum_join, &c);
}
