/* Threads that keep the bits. make THREADS=1 builds with OpenMP; without it
 * every macro here is empty and the code is plain C99.
 *
 * A loop over particles or matrix rows whose row i writes only row i's data
 * (its own entries of the arrays, its own pairs of the pair cache) runs on
 * the threads as it stands:
 *   ISPH_PARALLEL_FOR(n)
 *   for (i = 0; i < n; i++) { ...every temporary declared in here... }
 * and an int count over the rows (exact in any order) with
 * ISPH_PARALLEL_FOR_COUNT(n, count). The threads split the rows, so nothing
 * any row computes depends on their number.
 *
 * A sum of reals does: addition is not associative. Every sum of reals over
 * rows that runs on the threads is therefore made of fixed chunks of
 * ISPH_SUM_CHUNK rows (config.h): each chunk summed from 0 in index order,
 * the chunks' sums then added in chunk order (isph_par_sum), or folded in
 * chunk order by the caller (isph_par_fold: minima with the index where they
 * occur, first failures). The serial build does the same arithmetic in the
 * same order, so 1, 2, 3 threads and the serial build give the same bits
 * (.ci/run compares their fingerprints; tests/unit/test_par.c). */
#ifndef ISPH_PAR_H
#define ISPH_PAR_H

#include "isph/config.h"

#ifdef _OPENMP
#define ISPH_PRAGMA(x) _Pragma(#x)
#define ISPH_PARALLEL_FOR(n) ISPH_PRAGMA(omp parallel for schedule(static) if ((n) >= ISPH_THREAD_MIN_ROWS))
#define ISPH_PARALLEL_FOR_COUNT(n, count)                                                                   \
  ISPH_PRAGMA(omp parallel for schedule(static) if ((n) >= ISPH_THREAD_MIN_ROWS) reduction(+ : count))
#else
#define ISPH_PARALLEL_FOR(n)
#define ISPH_PARALLEL_FOR_COUNT(n, count)
#endif

/* Partial results of one chunk, at most this many. */
#define ISPH_PAR_MAX_PARTS 8

/* Rows [begin, end) of one chunk: part[0 .. nparts) gets its partial sums,
 * each summed from 0 in index order. Called on any thread; writes only the
 * chunk's own rows. */
typedef void isph_par_chunk(void *ctx, int begin, int end, double *part);
/* Takes one chunk's part into ctx; called for the chunks in order, on one
 * thread at a time. */
typedef void isph_par_join(void *ctx, const double *part);

/* sum[q] = the chunks' part[q] added in chunk order, from 0 (q < nparts <=
 * ISPH_PAR_MAX_PARTS), chunk k being rows [k ISPH_SUM_CHUNK, (k + 1)
 * ISPH_SUM_CHUNK) of [0, n). */
void isph_par_sum(int n, int nparts, isph_par_chunk *chunk, void *ctx, double *sum);
/* The chunks' parts of [0, n) given to join in chunk order. */
void isph_par_fold(int n, int nparts, isph_par_chunk *chunk, isph_par_join *join, void *ctx);

/* The threads a parallel loop of this build uses (1 without OpenMP). */
int isph_par_threads(void);

#endif
