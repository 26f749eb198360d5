/* Grid tests: cell list and neighbour CSR against an O(N^2) brute force
 * (same pairs, same order), periodic axes, borders and corners, the short
 * rows of wall particles, capacity and domain errors, exact arena sizing. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "grid.h"
#include "testutil.h"

/* ---- helpers ----------------------------------------------------------- */

static uint64_t rng_state;
static void rng_seed(uint64_t s) { rng_state = s ? s : 88172645463325252ULL; }
static double rng_uniform(void) { return tu_rng_unit(&rng_state); }

/* A grid carved in its own heap buffer, sized by a counting arena. */
typedef struct fixture {
  isph_grid g;
  void *buf;
  size_t bytes;
} fixture;

static void fixture_make(fixture *f, const isph_real lo[2], const isph_real hi[2], isph_real radius,
                         const int periodic[2], int cap_particles, long cap_neighbours, size_t extra) {
  isph_arena a;
  isph_error err;
  isph_error_clear(&err);
  assert_int_equal(isph_grid_setup(&f->g, lo, hi, radius, periodic, &err), ISPH_OK);
  assert_int_equal(isph_arena_init(&a, NULL, 0, &err), ISPH_OK);
  assert_int_equal(isph_grid_carve(&f->g, &a, cap_particles, cap_neighbours, &err), ISPH_OK);
  f->bytes = a.used;
  f->buf = tu_alloc(f->bytes + extra);
  assert_int_equal(isph_arena_init(&a, f->buf, f->bytes + extra, &err), ISPH_OK);
  assert_int_equal(isph_grid_carve(&f->g, &a, cap_particles, cap_neighbours, &err), ISPH_OK);
  assert_true(a.used == f->bytes);
}

static void fixture_free(fixture *f) { tu_free(f->buf); }

/* Brute-force neighbour lists: every j with |r_ij|^2 <= radius^2 (minimum
 * image through isph_grid_delta), ordered by (cell of j, j). Returns the total
 * count; rows/cols are heap arrays the caller frees. */
static const int *sort_cell;
static int by_cell_index(const void *a, const void *b) {
  int i = *(const int *)a, j = *(const int *)b;
  if (sort_cell[i] != sort_cell[j]) return sort_cell[i] < sort_cell[j] ? -1 : 1;
  return (i > j) - (i < j);
}

static long brute(const isph_grid *g, int n, const isph_real *x, const isph_real *y, const int *cell_of,
                  long **rows, int **cols) {
  const isph_real r2 = g->radius * g->radius;
  long total = 0, cap = 64;
  int i, j;
  *rows = tu_alloc(sizeof(long) * (size_t)(n + 1));
  *cols = tu_alloc(sizeof(int) * (size_t)cap);
  for (i = 0; i < n; i++) {
    (*rows)[i] = total;
    for (j = 0; j < n; j++) {
      isph_real dx, dy;
      isph_grid_delta(g, x[i], y[i], x[j], y[j], &dx, &dy);
      if (dx * dx + dy * dy <= r2) {
        if (total == cap) {
          cap *= 2;
          *cols = realloc(*cols, sizeof(int) * (size_t)cap);
          assert_non_null(*cols);
        }
        (*cols)[total++] = j;
      }
    }
    sort_cell = cell_of;
    qsort(*cols + (*rows)[i], (size_t)(total - (*rows)[i]), sizeof(int), by_cell_index);
  }
  (*rows)[n] = total;
  return total;
}

/* Cell list: cell_start runs 0..n, `sorted` is a permutation holding every
 * cell's particles in ascending index, and each particle lies geometrically in
 * its cell (within 8 eps of the box length: the cell index is rounded). */
static void check_cells(const isph_grid *g, int n, const isph_real *x, const isph_real *y) {
  const int nc0 = g->nc[0], ncell = g->nc[0] * g->nc[1];
  const double ex = (double)g->length[0] / nc0, ey = (double)g->length[1] / g->nc[1];
  const double tx = 8 * ISPH_REAL_EPS * (double)g->length[0], ty = 8 * ISPH_REAL_EPS * (double)g->length[1];
  int *seen = calloc((size_t)n + 1, sizeof(int));
  int c, k, i;
  assert_non_null(seen);
  assert_int_equal(g->cell_start[0], 0);
  assert_int_equal(g->cell_start[ncell], n);
  for (c = 0; c < ncell; c++) {
    assert_true(g->cell_start[c] <= g->cell_start[c + 1]);
    for (k = g->cell_start[c]; k < g->cell_start[c + 1]; k++) {
      i = g->sorted[k];
      assert_true(i >= 0 && i < n);
      assert_int_equal(g->cell_of[i], c);
      if (k > g->cell_start[c]) assert_true(g->sorted[k - 1] < i);
      seen[i]++;
    }
  }
  for (i = 0; i < n; i++) {
    double u = (double)x[i] - (double)g->lo[0], v = (double)y[i] - (double)g->lo[1];
    int cx = g->cell_of[i] % nc0, cy = g->cell_of[i] / nc0;
    assert_int_equal(seen[i], 1);
    if (!(u >= cx * ex - tx && u <= (cx + 1) * ex + tx && v >= cy * ey - ty && v <= (cy + 1) * ey + ty)) {
      print_error("particle %d at (%.17g, %.17g) is not in its cell (%d, %d)\n", i, (double)x[i],
                  (double)y[i], cx, cy);
      fail();
    }
  }
  free(seen);
}

/* The grid's CSR equals the brute force entry by entry; every row holds its
 * particle; the pattern is symmetric; max_row is the longest row. */
static void check_lists(const isph_grid *g, int n, const isph_real *x, const isph_real *y) {
  long *rows, total, longest = 0, k, m;
  int *cols, i;
  check_cells(g, n, x, y);
  total = brute(g, n, x, y, g->cell_of, &rows, &cols);
  assert_int_equal(g->n, n);
  assert_true(g->row[0] == 0);
  if (g->row[n] != total) {
    print_error("grid lists %ld pairs, brute force %ld\n", g->row[n], total);
    fail();
  }
  for (i = 0; i < n; i++) {
    int self = 0;
    if (g->row[i + 1] != rows[i + 1]) {
      print_error("row %d (%.17g, %.17g): grid ends at %ld, brute force at %ld\n", i, (double)x[i],
                  (double)y[i], g->row[i + 1], rows[i + 1]);
      fail();
    }
    for (k = rows[i]; k < rows[i + 1]; k++) {
      int j = g->col[k];
      if (j != cols[k]) {
        print_error("row %d entry %ld: grid %d, brute force %d\n", i, k - rows[i], j, cols[k]);
        fail();
      }
      if (j == i) self++;
      for (m = g->row[j]; m < g->row[j + 1] && g->col[m] != i; m++) {
      }
      if (m == g->row[j + 1]) {
        print_error("%d is in row %d but %d is not in row %d\n", j, i, i, j);
        fail();
      }
    }
    assert_int_equal(self, 1);
    if (rows[i + 1] - rows[i] > longest) longest = rows[i + 1] - rows[i];
  }
  assert_true(g->max_row == longest);
  tu_free(rows);
  tu_free(cols);
}

/* Random points in the box, then points on cell borders (exact multiples of
 * the cell edges, the border lines crossed with random coordinates and with
 * each other), corners, and pairs exactly one radius apart. On periodic axes
 * points lie in [lo, hi) except a few exactly at hi (accepted, see grid.h). */
static int fill_points(const isph_grid *g, int nrand, isph_real *x, isph_real *y, int max) {
  const isph_real ex = g->length[0] / (isph_real)g->nc[0], ey = g->length[1] / (isph_real)g->nc[1];
  const isph_real lo0 = g->lo[0], lo1 = g->lo[1], hi0 = g->hi[0], hi1 = g->hi[1];
  const isph_real d[3] = {0, g->radius * (isph_real)1e-7, g->radius * (isph_real)0.3};
  int n = 0, i, k, l;
#define PUT(a, b)                                                                                            \
  do {                                                                                                       \
    isph_real a_ = (a), b_ = (b);                                                                            \
    if (n < max && a_ >= lo0 && a_ <= hi0 && b_ >= lo1 && b_ <= hi1) {                                       \
      x[n] = a_;                                                                                             \
      y[n] = b_;                                                                                             \
      n++;                                                                                                   \
    }                                                                                                        \
  } while (0)
  for (i = 0; i < nrand; i++)
    PUT(lo0 + g->length[0] * (isph_real)rng_uniform(), lo1 + g->length[1] * (isph_real)rng_uniform());
  for (k = 0; k <= g->nc[0]; k++) {
    PUT(lo0 + (isph_real)k * ex, lo1 + g->length[1] * (isph_real)rng_uniform());
    for (l = 0; l <= g->nc[1]; l += 3) PUT(lo0 + (isph_real)k * ex, lo1 + (isph_real)l * ey);
  }
  for (l = 0; l <= g->nc[1]; l++) PUT(lo0 + g->length[0] * (isph_real)rng_uniform(), lo1 + (isph_real)l * ey);
  for (k = 0; k < 3; k++) {
    PUT(lo0 + d[k], lo1 + d[k]);
    PUT(hi0 - d[k], lo1 + d[k]);
    PUT(lo0 + d[k], hi1 - d[k]);
    PUT(hi0 - d[k], hi1 - d[k]);
  }
  for (i = 0; i < 20; i++) {
    isph_real a = lo0 + g->length[0] * (isph_real)rng_uniform();
    isph_real b = lo1 + g->length[1] * (isph_real)rng_uniform();
    PUT(a, b);
    PUT(a + g->radius, b);
    PUT(a, b - g->radius);
  }
#undef PUT
  return n;
}

/* Build on random + border points for every combination of periodic axes,
 * then move the points and build again (the grid is rebuilt every step). */
static void run_geometry(const isph_real lo[2], const isph_real hi[2], isph_real radius, int nrand,
                         uint64_t seed) {
  static const int per[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  const int max = nrand + 2000;
  isph_real *x = tu_alloc(sizeof(isph_real) * (size_t)max), *y = tu_alloc(sizeof(isph_real) * (size_t)max);
  int p, n, i;
  for (p = 0; p < 4; p++) {
    fixture f;
    isph_error err;
    isph_grid probe;
    isph_error_clear(&err);
    if (isph_grid_setup(&probe, lo, hi, radius, per[p], &err) != ISPH_OK) continue; /* < 3 periodic cells */
    fixture_make(&f, lo, hi, radius, per[p], max, (long)max * 200, 0);
    rng_seed(seed + (uint64_t)p);
    n = fill_points(&f.g, nrand, x, y, max);
    assert_int_equal(isph_grid_build(&f.g, n, x, y, &err), ISPH_OK);
    check_lists(&f.g, n, x, y);
    for (i = 0; i < n; i++) { /* move within the box */
      isph_real nx = x[i] + radius * (isph_real)(0.4 * (rng_uniform() - 0.5));
      if (nx >= lo[0] && nx < hi[0]) x[i] = nx;
    }
    assert_int_equal(isph_grid_build(&f.g, n, x, y, &err), ISPH_OK);
    check_lists(&f.g, n, x, y);
    fixture_free(&f);
  }
  tu_free(x);
  tu_free(y);
}

/* ---- tests ----------------------------------------------------------------- */

/* Cells: the largest count n with length/n >= radius (independent loop),
 * cell = the smaller edge, >= radius. */
static void test_setup_geometry(void **state) {
  const isph_real lo[2] = {(isph_real)-0.3, (isph_real)0.1}, hi[2] = {(isph_real)0.9, (isph_real)0.85};
  const isph_real radius = (isph_real)0.07;
  const int per[2] = {1, 0};
  isph_grid g;
  isph_error err;
  int a;
  (void)state;
  isph_error_clear(&err);
  assert_int_equal(isph_grid_setup(&g, lo, hi, radius, per, &err), ISPH_OK);
  for (a = 0; a < 2; a++) {
    int n = 1;
    while (g.length[a] / (isph_real)(n + 1) >= radius) n++;
    assert_int_equal(g.nc[a], n);
    assert_true(g.length[a] / (isph_real)g.nc[a] >= radius);
  }
  assert_int_equal(g.nc[0], 17);
  assert_int_equal(g.nc[1], 10);
  assert_true(g.cell >= radius);
  assert_true(g.cell == g.length[0] / (isph_real)17 || g.cell == g.length[1] / (isph_real)10);
  assert_true(g.periodic[0] == 1 && g.periodic[1] == 0);
}

static void test_setup_errors(void **state) {
  const isph_real lo[2] = {0, 0}, hi[2] = {1, 1}, bad_hi[2] = {1, 0};
  const int none[2] = {0, 0}, px[2] = {1, 0};
  isph_grid g;
  isph_error err;
  (void)state;
  isph_error_clear(&err);
  assert_int_equal(isph_grid_setup(&g, lo, hi, 0, none, &err), ISPH_E_ARG);
  assert_int_equal(isph_grid_setup(&g, lo, hi, (isph_real)-0.1, none, &err), ISPH_E_ARG);
  assert_int_equal(isph_grid_setup(&g, lo, hi, (isph_real)NAN, none, &err), ISPH_E_ARG);
  assert_int_equal(isph_grid_setup(&g, lo, bad_hi, (isph_real)0.1, none, &err), ISPH_E_ARG);
  assert_non_null(strstr(err.message, "axis y"));
  /* 1/0.4 = 2.5: two cells, too few for a periodic axis, fine otherwise */
  assert_int_equal(isph_grid_setup(&g, lo, hi, (isph_real)0.4, px, &err), ISPH_E_ARG);
  assert_non_null(strstr(err.message, "at least 3"));
  assert_int_equal(isph_grid_setup(&g, lo, hi, (isph_real)0.4, none, &err), ISPH_OK);
  assert_int_equal(g.nc[0], 2);
  /* a radius larger than the box: one cell */
  assert_int_equal(isph_grid_setup(&g, lo, hi, 3, none, &err), ISPH_OK);
  assert_int_equal(g.nc[0] * g.nc[1], 1);
  /* 1e4 x 1e4 cells > ISPH_MAX_CELLS */
  assert_int_equal(isph_grid_setup(&g, lo, hi, (isph_real)1e-4, none, &err), ISPH_E_CAPACITY);
  assert_non_null(strstr(err.message, "ISPH_MAX_CELLS"));
}

/* Box 1.2 x 0.75, radius 0.07: 17 x 10 cells. */
static void test_lists_random_box(void **state) {
  const isph_real lo[2] = {(isph_real)-0.3, (isph_real)0.1}, hi[2] = {(isph_real)0.9, (isph_real)0.85};
  (void)state;
  run_geometry(lo, hi, (isph_real)0.07, 1500, 12345);
}

/* A dense set (about 40 per cell) in a box with 3 x 4 cells: the periodic
 * minimum, every block wraps. */
static void test_lists_three_cells(void **state) {
  const isph_real lo[2] = {0, 0}, hi[2] = {(isph_real)0.22, (isph_real)0.3};
  (void)state;
  run_geometry(lo, hi, (isph_real)0.07, 500, 777);
}

/* A box shorter than the radius on x (1 cell) and two cells on y: the block
 * is clipped (non-periodic only; periodic needs 3 cells). */
static void test_lists_one_and_two_cells(void **state) {
  const isph_real lo[2] = {0, 0}, hi[2] = {(isph_real)0.05, (isph_real)0.15};
  (void)state;
  run_geometry(lo, hi, (isph_real)0.07, 200, 99);
}

#if ISPH_REAL_FLOAT
#define NEXT(v, to) nextafterf(v, to)
#else
#define NEXT(v, to) nextafter(v, to)
#endif

/* Lengths that are exact multiples of the radius (1 = k x 1/k), a lattice
 * of spacing radius/2 (many pairs exactly one radius apart), and points a few
 * ulps either side of every multiple of the radius on the line y = 0.5.
 * With k cells of edge = radius, some of those pairs (double, k = 10:
 * 0.19999999999999998 and 0.3) have computed r_ij <= radius but cell indices
 * 1 and 3, and would be missed; the rounding slack of grid.c takes k - 1
 * cells instead, and the lists equal the brute force. */
static void test_lists_exact_multiple(void **state) {
  static const int per[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}}, ks[5] = {10, 7, 9, 11, 13};
  const isph_real lo[2] = {0, 0}, hi[2] = {1, 1};
  enum { MAXP = 27 * 27 + 2 * 14 * 17 };
  isph_real x[MAXP], y[MAXP];
  int p, i, j, n, c;
  (void)state;
  for (c = 0; c < 5; c++)
    for (p = 0; p < 4; p++) {
      const int k = ks[c];
      const isph_real r = 1 / (isph_real)k;
      fixture f;
      isph_error err;
      isph_error_clear(&err);
      fixture_make(&f, lo, hi, r, per[p], MAXP, (long)MAXP * 60, 0);
      assert_true(f.g.cell >= r);
      n = 0;
      for (j = 0; j <= 2 * k; j++)
        for (i = 0; i <= 2 * k; i++) {
          x[n] = (isph_real)i * r / 2;
          y[n] = (isph_real)j * r / 2;
          if ((!per[p][0] || x[n] < hi[0]) && (!per[p][1] || y[n] < hi[1]) && x[n] <= hi[0] && y[n] <= hi[1])
            n++;
        }
      for (i = 0; i <= 2 * k + 1; i++) { /* multiples i r, then i L / k */
        isph_real v = i <= k ? (isph_real)i * r : (isph_real)(i - k - 1) * (hi[0] - lo[0]) / (isph_real)k;
        for (j = 0; j < 8; j++) v = NEXT(v, (isph_real)-1);
        for (j = 0; j < 17; j++, v = NEXT(v, (isph_real)2))
          if (v >= lo[0] && (per[p][0] ? v < hi[0] : v <= hi[0])) {
            x[n] = v;
            y[n] = (isph_real)0.5;
            n++;
          }
      }
      assert_true(n <= MAXP);
      assert_int_equal(isph_grid_build(&f.g, n, x, y, &err), ISPH_OK);
      check_lists(&f.g, n, x, y);
      fixture_free(&f);
    }
}

/* Build with a pool of cap entries and a canary of 0xA5 bytes from col[cap]
 * to the end of the buffer; returns the status, checks the canary. */
static isph_status build_guarded(const isph_real lo[2], const isph_real hi[2], isph_real r, const int per[2],
                                 int n, const isph_real *x, const isph_real *y, long cap, isph_error *err) {
  const size_t canary = 256;
  unsigned char *guard, *end;
  isph_status st;
  fixture f;
  fixture_make(&f, lo, hi, r, per, n, cap, canary);
  guard = (unsigned char *)(f.g.col + cap);
  end = (unsigned char *)f.buf + f.bytes + canary;
  memset(guard, 0xA5, (size_t)(end - guard));
  st = isph_grid_build(&f.g, n, x, y, err);
  for (; guard < end; guard++)
    if (*guard != 0xA5) {
      print_error("pool of %ld entries: byte %ld past its end was written\n", cap,
                  (long)(guard - (unsigned char *)(f.g.col + cap)));
      fail();
    }
  if (st == ISPH_OK) check_lists(&f.g, n, x, y);
  else assert_int_equal(f.g.n, 0);
  fixture_free(&f);
  return st;
}

/* A pool too small fails with ISPH_E_CAPACITY, names the pool, the exact
 * need and the key, and leaves a canary right after the pool intact; the
 * exact need succeeds. Two sets: random points, and random points plus a
 * tight cluster numbered last and alone in its 3 x 3 block (every candidate a
 * neighbour, so the last rows fill all the room they are checked for), with
 * every capacity from need - 150 to need - 1. */
static void test_neighbour_pool_overflow(void **state) {
  const isph_real lo[2] = {0, 0}, hi[2] = {1, 1}, r = (isph_real)0.06;
  const int per[2] = {1, 0};
  enum { N = 800 };
  isph_real x[N], y[N];
  isph_error err;
  long need, cap;
  int set, i;
  (void)state;
  isph_error_clear(&err);
  rng_seed(4242);
  for (set = 0; set < 2; set++) {
    fixture f;
    for (i = 0; i < N; i++) {
      x[i] = (isph_real)rng_uniform();
      y[i] = (isph_real)rng_uniform();
      if (set == 1 && i < N / 2) x[i] *= (isph_real)0.5; /* x < 0.5, away from the cluster */
      if (set == 1 && i >= N / 2) { /* 400 points inside cell (11, 11) = [0.6875, 0.75)^2 */
        x[i] = (isph_real)(0.71375 + 0.01 * rng_uniform());
        y[i] = (isph_real)(0.71375 + 0.01 * rng_uniform());
      }
    }
    fixture_make(&f, lo, hi, r, per, N, 1000L * N, 0);
    assert_int_equal(isph_grid_build(&f.g, N, x, y, &err), ISPH_OK);
    need = f.g.row[N];
    fixture_free(&f);
    for (cap = 0; cap < need; cap++) {
      char text[64];
      if (!(cap == 0 || cap == need / 3 || cap >= need - (set ? 150 : 1))) continue;
      assert_int_equal(build_guarded(lo, hi, r, per, N, x, y, cap, &err), ISPH_E_CAPACITY);
      assert_int_equal(err.code, ISPH_E_CAPACITY);
      assert_non_null(strstr(err.message, "neighbour pool"));
      assert_non_null(strstr(err.message, "capacity.neighbours"));
      assert_non_null(strstr(err.message, "ISPH_NEIGHBOURS_PER_PARTICLE"));
      snprintf(text, sizeof text, "need %ld > capacity %ld", need, cap);
      assert_non_null(strstr(err.message, text));
    }
    assert_int_equal(build_guarded(lo, hi, r, per, N, x, y, need, &err), ISPH_OK);
  }
}

/* Wall rows (isph_grid_walls): the particles from nf on are walls; with
 * ISPH_GRID_WALL_ROWS_FLUID a wall row is the full row's fluid entries and
 * its own, with _WET the full row where it has a fluid one and its own entry
 * alone elsewhere, in the full row's order; fluid rows are full rows. Checked against the brute force on random
 * points (a band of fluid in the middle of the box, walls everywhere, so
 * that both kinds of wall row occur) for every periodic combination, then
 * the pool at the exact need and one entry short, and the fluid rows' own
 * limit: one entry short of their need fails naming it, the pool aside. */
static long expected_wall_rows(const long *rows, const int *cols, int n, int nf, int mode, long *erow, int *ecol) {
  long total = 0, k;
  int i;
  for (i = 0; i < n; i++) {
    int wet = 0;
    erow[i] = total;
    for (k = rows[i]; k < rows[i + 1]; k++) wet |= cols[k] < nf;
    for (k = rows[i]; k < rows[i + 1]; k++)
      if (i < nf || cols[k] == i || (mode == ISPH_GRID_WALL_ROWS_FLUID ? cols[k] < nf : wet)) ecol[total++] = cols[k];
  }
  erow[n] = total;
  return total;
}

static void test_wall_rows(void **state) {
  static const int per[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  const isph_real lo[2] = {0, 0}, hi[2] = {1, 1}, r = (isph_real)0.07;
  enum { N = 900, NF = 300 };
  isph_real x[N], y[N];
  long *rows, *erow = tu_alloc(sizeof(long) * (N + 1)), total;
  int *cols, *ecol, p, mode, i;
  isph_error err;
  (void)state;
  isph_error_clear(&err);
  rng_seed(2024);
  for (i = 0; i < N; i++) { /* fluid in 0.4 < y < 0.6, walls anywhere */
    x[i] = (isph_real)rng_uniform();
    y[i] = i < NF ? (isph_real)(0.4 + 0.2 * rng_uniform()) : (isph_real)rng_uniform();
  }
  for (p = 0; p < 4; p++)
    for (mode = ISPH_GRID_WALL_ROWS_FLUID; mode <= ISPH_GRID_WALL_ROWS_WET; mode++) {
      fixture f;
      long k, need, fluid_need, empty = 0;
      fixture_make(&f, lo, hi, r, per[p], N, 200L * N, 0);
      isph_grid_walls(&f.g, NF, (isph_grid_wall_rows)mode, 200L * N);
      assert_int_equal(isph_grid_build(&f.g, N, x, y, &err), ISPH_OK);
      total = brute(&f.g, N, x, y, f.g.cell_of, &rows, &cols);
      ecol = tu_alloc(sizeof(int) * (size_t)total);
      need = expected_wall_rows(rows, cols, N, NF, mode, erow, ecol);
      assert_true(need < total);
      for (i = 0; i <= N; i++) assert_true(f.g.row[i] == erow[i]);
      for (k = 0; k < need; k++) assert_int_equal(f.g.col[k], ecol[k]);
      for (i = NF; i < N; i++) empty += f.g.row[i + 1] == f.g.row[i] + 1; /* itself alone */
      assert_true(empty > 0 && empty < N - NF); /* walls near the fluid and away from it */
      fluid_need = f.g.row[NF];
      fixture_free(&f);
      /* the pool at its need and one short; the fluid rows one short of theirs */
      for (k = 0; k < 3; k++) {
        const long cap = k == 1 ? need - 1 : need, cap_fluid = k == 2 ? fluid_need - 1 : cap;
        fixture_make(&f, lo, hi, r, per[p], N, cap, 0);
        isph_grid_walls(&f.g, NF, (isph_grid_wall_rows)mode, cap_fluid);
        if (k == 0) {
          assert_int_equal(isph_grid_build(&f.g, N, x, y, &err), ISPH_OK);
        } else {
          char text[96];
          assert_int_equal(isph_grid_build(&f.g, N, x, y, &err), ISPH_E_CAPACITY);
          assert_int_equal(f.g.n, 0);
          if (k == 1) snprintf(text, sizeof text, "need %ld > capacity %ld entries", need, cap);
          else snprintf(text, sizeof text, "the fluid rows need %ld > %ld entries", fluid_need, cap_fluid);
          assert_non_null(strstr(err.message, text));
          assert_non_null(strstr(err.message, "capacity.neighbours"));
          if (k == 1) assert_non_null(strstr(err.message, "capacity.wall_neighbours"));
        }
        fixture_free(&f);
      }
      tu_free(rows);
      tu_free(cols);
      tu_free(ecol);
    }
  tu_free(erow);
}

static void test_particle_pool_overflow(void **state) {
  const isph_real lo[2] = {0, 0}, hi[2] = {1, 1};
  const int none[2] = {0, 0};
  isph_real x[11] = {0}, y[11] = {0};
  fixture f;
  isph_error err;
  isph_arena a;
  (void)state;
  isph_error_clear(&err);
  fixture_make(&f, lo, hi, (isph_real)0.1, none, 10, 1000, 0);
  assert_int_equal(isph_grid_build(&f.g, 11, x, y, &err), ISPH_E_CAPACITY);
  assert_non_null(strstr(err.message, "particle pool"));
  assert_non_null(strstr(err.message, "ISPH_MAX_PARTICLES"));
  assert_int_equal(isph_grid_build(&f.g, 10, x, y, &err), ISPH_OK);
  fixture_free(&f);
  /* carving for more than ISPH_MAX_PARTICLES */
  assert_int_equal(isph_grid_setup(&f.g, lo, hi, (isph_real)0.1, none, &err), ISPH_OK);
  assert_int_equal(isph_arena_init(&a, NULL, 0, &err), ISPH_OK);
  assert_int_equal(isph_grid_carve(&f.g, &a, ISPH_MAX_PARTICLES + 1, 10, &err), ISPH_E_CAPACITY);
  assert_non_null(strstr(err.message, "ISPH_MAX_PARTICLES"));
}

/* Outside the box -> ISPH_E_DOMAIN naming the particle; exactly on hi of a
 * non-periodic axis is inside (last cell). */
static void test_domain(void **state) {
  const isph_real lo[2] = {(isph_real)-1, (isph_real)2}, hi[2] = {(isph_real)1, (isph_real)3};
  const int none[2] = {0, 0};
  const isph_real bad[5][2] = {{(isph_real)1.001, (isph_real)2.5},
                               {(isph_real)-1.0001, (isph_real)2.5},
                               {0, (isph_real)3.0001},
                               {0, (isph_real)1.999},
                               {(isph_real)NAN, (isph_real)2.5}};
  isph_real x[8], y[8];
  fixture f;
  isph_error err;
  int b, i;
  (void)state;
  isph_error_clear(&err);
  fixture_make(&f, lo, hi, (isph_real)0.1, none, 8, 200, 0);
  for (i = 0; i < 8; i++) {
    x[i] = (isph_real)(-0.9 + 0.2 * i);
    y[i] = (isph_real)2.5;
  }
  x[0] = hi[0];
  y[0] = hi[1];
  x[1] = lo[0];
  y[1] = lo[1];
  assert_int_equal(isph_grid_build(&f.g, 8, x, y, &err), ISPH_OK);
  assert_int_equal(f.g.cell_of[0], f.g.nc[0] * f.g.nc[1] - 1);
  assert_int_equal(f.g.cell_of[1], 0);
  check_lists(&f.g, 8, x, y);
  for (b = 0; b < 5; b++) {
    isph_real sx = x[5], sy = y[5];
    x[5] = bad[b][0];
    y[5] = bad[b][1];
    assert_int_equal(isph_grid_build(&f.g, 8, x, y, &err), ISPH_E_DOMAIN);
    assert_non_null(strstr(err.message, "particle 5 "));
    assert_non_null(strstr(err.message, "outside the domain"));
    x[5] = sx;
    y[5] = sy;
  }
  assert_int_equal(isph_grid_build(&f.g, 0, x, y, &err), ISPH_OK);
  assert_true(f.g.row[0] == 0 && f.g.max_row == 0);
  fixture_free(&f);
}

/* The counting arena's byte count is what a real arena of exactly that size
 * uses; one alignment unit less fails naming a pool. The count equals the
 * seven rounded arrays. */
static void test_arena_count(void **state) {
  const isph_real lo[2] = {0, 0}, hi[2] = {(isph_real)2, (isph_real)1};
  const int per[2] = {1, 1};
  const int cap = 1001;
  const long capn = 33333;
  isph_grid g;
  isph_arena a;
  isph_error err;
  size_t counted, ncell, want;
  void *buf;
  (void)state;
  isph_error_clear(&err);
  assert_int_equal(isph_grid_setup(&g, lo, hi, (isph_real)0.03, per, &err), ISPH_OK);
  assert_int_equal(isph_arena_init(&a, NULL, 0, &err), ISPH_OK);
  assert_int_equal(isph_grid_carve(&g, &a, cap, capn, &err), ISPH_OK);
  assert_null(g.col);
  counted = a.used;
  ncell = (size_t)g.nc[0] * (size_t)g.nc[1];
  want = isph_arena_round((ncell + 1) * sizeof(int)) + 2 * isph_arena_round(cap * sizeof(int)) +
         2 * isph_arena_round(cap * sizeof(isph_real)) + isph_arena_round((cap + 1) * sizeof(long)) +
         isph_arena_round((size_t)capn * sizeof(int));
  assert_true(counted == want);
  buf = tu_alloc(counted);
  assert_int_equal(isph_arena_init(&a, buf, counted, &err), ISPH_OK);
  assert_int_equal(isph_grid_carve(&g, &a, cap, capn, &err), ISPH_OK);
  assert_true(a.used == counted);
  assert_int_equal(isph_arena_init(&a, buf, counted - ISPH_ALIGN, &err), ISPH_OK);
  assert_int_equal(isph_grid_carve(&g, &a, cap, capn, &err), ISPH_E_CAPACITY);
  assert_non_null(strstr(err.message, "neighbour pool"));
  assert_non_null(strstr(err.message, "capacity.neighbours"));
  tu_free(buf);
}

/* The periodic separation is the minimum image; a non-periodic axis never
 * wraps. */
static void test_delta(void **state) {
  const isph_real lo[2] = {0, 0}, hi[2] = {1, 2};
  const int per[2] = {1, 1}, none[2] = {0, 0};
  isph_grid g;
  isph_error err;
  isph_real dx, dy;
  (void)state;
  isph_error_clear(&err);
  assert_int_equal(isph_grid_setup(&g, lo, hi, (isph_real)0.1, per, &err), ISPH_OK);
  isph_grid_delta(&g, (isph_real)0.95, (isph_real)0.05, (isph_real)0.05, (isph_real)1.95, &dx, &dy);
  assert_true(fabs((double)dx - (-0.1)) < 1e-6 && fabs((double)dy - 0.1) < 1e-6); /* float rounding */
  isph_grid_delta(&g, (isph_real)0.2, (isph_real)0.3, (isph_real)0.6, (isph_real)0.1, &dx, &dy);
  assert_true(dx == (isph_real)0.2 - (isph_real)0.6 && dy == (isph_real)0.3 - (isph_real)0.1);
  assert_int_equal(isph_grid_setup(&g, lo, hi, (isph_real)0.1, none, &err), ISPH_OK);
  isph_grid_delta(&g, (isph_real)0.95, (isph_real)0.05, (isph_real)0.05, (isph_real)1.95, &dx, &dy);
  assert_true(dx == (isph_real)0.95 - (isph_real)0.05 && dy == (isph_real)0.05 - (isph_real)1.95);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_setup_geometry),
      cmocka_unit_test(test_setup_errors),
      cmocka_unit_test(test_delta),
      cmocka_unit_test(test_lists_random_box),
      cmocka_unit_test(test_lists_three_cells),
      cmocka_unit_test(test_lists_one_and_two_cells),
      cmocka_unit_test(test_lists_exact_multiple),
      cmocka_unit_test(test_neighbour_pool_overflow),
      cmocka_unit_test(test_wall_rows),
      cmocka_unit_test(test_particle_pool_overflow),
      cmocka_unit_test(test_domain),
      cmocka_unit_test(test_arena_count),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
