/* Fixed-chunk sums and folds (src/par.h): the chunks cover [0, n) once, in
 * rows of ISPH_SUM_CHUNK; their sums are added in chunk order from 0, which
 * a vector is built to tell apart from one running sum; and a threaded build
 * gives the same bits on 1, 2 and 3 threads, for the sums and for whole
 * steps of two cases (the compact PPE with AMG, and the exact projection). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "isph/state.h"
#include "par.h"
#include "physics.h"
#include "testutil.h"

/* More than ISPH_SUM_ROUND chunks (two rounds of a threaded build) and a
 * short last chunk (of an even count, so that every sum of the ones onto
 * 1e16 is exact). */
#define ROWS (ISPH_SUM_CHUNK * (ISPH_SUM_ROUND + 6) + 18)

static double values[ROWS];
static unsigned char seen[ROWS];

/* The vector: 1e16 first, then ones. One running sum from 0 stays at 1e16
 * (1e16 + 1 rounds back to it: the spacing of doubles there is 2); chunk by
 * chunk, the other chunks' ISPH_SUM_CHUNK ones are exact and add up. */
static void fill(void) {
  int i;
  values[0] = 1e16;
  for (i = 1; i < ROWS; i++) values[i] = 1;
}

typedef struct sum_probe {
  const double *v;
  unsigned char *seen;
} sum_probe;

static void chunk_sum(void *ctx, int begin, int end, double *part) {
  const sum_probe *p = (const sum_probe *)ctx;
  double s = 0, t = 0;
  int i;
  for (i = begin; i < end; i++) {
    s += p->v[i];
    t += (double)i * p->v[i];
    if (p->seen) p->seen[i]++;
  }
  part[0] = s;
  part[1] = t;
}

static void test_sum_is_chunk_by_chunk(void **state) {
  sum_probe p;
  double sum[2], running = 0, want = 0;
  int i, k, chunks = (ROWS + ISPH_SUM_CHUNK - 1) / ISPH_SUM_CHUNK;
  (void)state;
  fill();
  memset(seen, 0, sizeof seen);
  p.v = values;
  p.seen = seen;
  isph_par_sum(ROWS, 2, chunk_sum, &p, sum);
  for (i = 0; i < ROWS; i++) assert_int_equal(seen[i], 1); /* every row in exactly one chunk */
  for (i = 0; i < ROWS; i++) running += values[i];
  for (k = 0; k < chunks; k++) {
    double c = 0;
    for (i = k * ISPH_SUM_CHUNK; i < ROWS && i < (k + 1) * ISPH_SUM_CHUNK; i++) c += values[i];
    want += c;
  }
  print_message("%d rows in %d chunks: chunked sum %.17g, one running sum %.17g\n", ROWS, chunks, sum[0], running);
  assert_true(running == 1e16);
  assert_true(want == 1e16 + (ROWS - ISPH_SUM_CHUNK));
  assert_memory_equal(&sum[0], &want, sizeof want);
}

typedef struct order_probe {
  int next, joins, bad;
} order_probe;

static void chunk_bounds(void *ctx, int begin, int end, double *part) {
  (void)ctx;
  part[0] = begin;
  part[1] = end;
}

static void join_in_order(void *ctx, const double *part) {
  order_probe *o = (order_probe *)ctx;
  int begin = (int)part[0], end = (int)part[1];
  if (begin != o->next || end - begin != (end == ROWS ? ROWS - begin : ISPH_SUM_CHUNK)) o->bad++;
  o->next = end;
  o->joins++;
}

static void test_fold_joins_in_chunk_order(void **state) {
  order_probe o = {0, 0, 0};
  (void)state;
  isph_par_fold(ROWS, 2, chunk_bounds, join_in_order, &o);
  assert_int_equal(o.bad, 0);
  assert_int_equal(o.next, ROWS);
  assert_int_equal(o.joins, (ROWS + ISPH_SUM_CHUNK - 1) / ISPH_SUM_CHUNK);
  o.next = o.joins = 0;
  isph_par_fold(0, 2, chunk_bounds, join_in_order, &o); /* no rows: no chunk */
  assert_int_equal(o.joins, 0);
}

#ifdef _OPENMP
/* The fingerprint of CASE after STEPS steps with SETS on `threads` threads. */
static uint64_t case_hash(const char *path, const char *const *sets, int nsets, int steps, int threads) {
  isph_params prm;
  isph_sim *s;
  uint64_t h;
  int k;
  omp_set_num_threads(threads);
  assert_int_equal(tu_load_case(path, sets, nsets, &prm), 0);
  s = tu_sim_new(&prm);
  assert_non_null(s);
  for (k = 0; k < steps; k++) {
    isph_error err;
    if (isph_step(s, &err)) {
      print_error("%s step %d on %d threads: %s\n", path, k, threads, err.message);
      fail();
    }
  }
  h = isph_state_fingerprint(s);
  tu_sim_free(s);
  return h;
}

static void test_threads_keep_the_bits(void **state) {
  static const char *const compact[] = {"solver.projection=compact", "solver.preconditioner=amg"};
  sum_probe p;
  double sum[3][2];
  uint64_t tank[3], dam[3];
  int t, max = omp_get_max_threads();
  (void)state;
  fill();
  p.v = values;
  p.seen = NULL;
  for (t = 0; t < 3; t++) {
    omp_set_num_threads(t + 1);
    isph_par_sum(ROWS, 2, chunk_sum, &p, sum[t]);
    /* the dam break's 5672 particles, the tank's 3818: both above ISPH_THREAD_MIN_ROWS */
    dam[t] = case_hash("cases/dam_break.case", NULL, 0, 8, t + 1);
    tank[t] = case_hash("cases/hydrostatic.case", compact, 2, 8, t + 1);
    print_message("%d thread(s): sums %.17g %.17g, dam break %016llx, still tank %016llx\n", t + 1, sum[t][0],
                  sum[t][1], (unsigned long long)dam[t], (unsigned long long)tank[t]);
  }
  omp_set_num_threads(max);
  for (t = 1; t < 3; t++) {
    assert_memory_equal(sum[t], sum[0], sizeof sum[0]);
    assert_true(dam[t] == dam[0]);
    assert_true(tank[t] == tank[0]);
  }
}
#else
static void test_threads_keep_the_bits(void **state) {
  (void)state;
  print_message("a serial build (make THREADS=1 builds the threaded one): nothing to compare\n");
  skip();
}
#endif

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_sum_is_chunk_by_chunk),
      cmocka_unit_test(test_fold_joins_in_chunk_order),
      cmocka_unit_test(test_threads_keep_the_bits),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
