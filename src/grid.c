/* Cell-linked list by a stable counting sort; neighbour lists in CSR, each row
 * sorted by (cell index, particle index). See src/grid.h. */
#include "grid.h"

#include <string.h>

/* One cell of the 3 x 3 block around a particle's cell, with the shift
 * (0 or -+L per axis) that turns x_i - x_j into the minimum image when the
 * block wrapped across a periodic edge to reach it. */
typedef struct blk_cell {
  int cell;
  isph_real sx, sy;
} blk_cell;

/* A stretch [begin, end) of the sorted arrays scanned with one shift. */
typedef struct blk_run {
  int begin, end;
  isph_real sx, sy;
} blk_run;

static const char axis_name[2] = {'x', 'y'};

/* Cells on one axis: the most n with length/n >= radius (1 + slack). The
 * slack covers rounding in the cell index (x - lo) nc/L and in the pair
 * distance: with it, every pair with computed r_ij <= radius lies in the same
 * or adjacent cells, so the lists equal the brute-force ones bit for bit.
 * Error budget in units of one cell: about 7 (nc + 1) u, u = eps/2; the slack
 * is 16 (nc + 1) eps, so boxes whose length is within that of a multiple of
 * the radius get one cell fewer (double: s < 3e-8 up to ISPH_MAX_CELLS; float:
 * s = 2e-3 at 1000 cells, float positions resolve no better). */
static isph_status axis_cells(isph_grid *g, int a, isph_error *err) {
  isph_real len = g->length[a], q = len / g->radius, slack;
  if ((double)q > (double)ISPH_MAX_CELLS)
    return isph_error_set(err, ISPH_E_CAPACITY,
                          "grid: the box needs %.0f cells on axis %c, more than ISPH_MAX_CELLS=%d (a larger "
                          "search radius or a smaller domain, or rebuild with -DISPH_MAX_CELLS=...)",
                          (double)q, axis_name[a], ISPH_MAX_CELLS);
  slack = (isph_real)(16 * ISPH_REAL_EPS) * (q + 1);
  g->nc[a] = (int)(q / (1 + slack));
  if (g->nc[a] < 1) g->nc[a] = 1;
  if (g->periodic[a] && g->nc[a] < 3)
    return isph_error_set(err, ISPH_E_ARG,
                          "grid: periodic axis %c is %g m long, %d cell(s) of the search radius %g m; it "
                          "needs at least 3 (lengthen the box to more than 3 radii or lower h)",
                          axis_name[a], (double)len, g->nc[a], (double)g->radius);
  return ISPH_OK;
}

isph_status isph_grid_setup(isph_grid *g, const isph_real lo[2], const isph_real hi[2], isph_real radius,
                            const int periodic[2], isph_error *err) {
  int a;
  isph_status st;
  isph_real edge;
  memset(g, 0, sizeof *g);
  if (!(radius > 0) || !isph_finite(radius))
    return isph_error_set(err, ISPH_E_ARG, "grid: search radius %g m must be positive and finite",
                          (double)radius);
  g->radius = radius;
  for (a = 0; a < 2; a++) {
    g->lo[a] = lo[a];
    g->hi[a] = hi[a];
    g->length[a] = hi[a] - lo[a];
    g->periodic[a] = periodic[a] != 0;
    if (!isph_finite(lo[a]) || !isph_finite(hi[a]) || !(g->length[a] > 0))
      return isph_error_set(err, ISPH_E_ARG, "grid: empty domain on axis %c: [%g, %g] m", axis_name[a],
                            (double)lo[a], (double)hi[a]);
    st = axis_cells(g, a, err);
    if (st) return st;
  }
  if ((double)g->nc[0] * (double)g->nc[1] > (double)ISPH_MAX_CELLS)
    return isph_error_set(err, ISPH_E_CAPACITY,
                          "grid: the box needs %d x %d cells, more than ISPH_MAX_CELLS=%d (a larger search "
                          "radius or a smaller domain, or rebuild with -DISPH_MAX_CELLS=...)",
                          g->nc[0], g->nc[1], ISPH_MAX_CELLS);
  g->cell = g->length[0] / (isph_real)g->nc[0];
  edge = g->length[1] / (isph_real)g->nc[1];
  if (edge < g->cell) g->cell = edge;
  return ISPH_OK;
}

/* What sizes each carved array, for the arena's message. */
#define PER_CELL "the domain box over the search radius, at most ISPH_MAX_CELLS cells"
#define PER_PARTICLE "the scene's particle count"
#define PER_PAIR "case keys capacity.neighbours and capacity.wall_neighbours, or ISPH_NEIGHBOURS_PER_PARTICLE"

isph_status isph_grid_carve(isph_grid *g, isph_arena *a, int cap_particles, long cap_neighbours,
                            isph_error *err) {
  void *p[7];
  isph_status st;
  size_t ncell = (size_t)g->nc[0] * (size_t)g->nc[1], np = (size_t)cap_particles;
  if (ncell == 0) return isph_error_set(err, ISPH_E_ARG, "grid: carve before isph_grid_setup");
  if (cap_particles < 0 || cap_neighbours < 0)
    return isph_error_set(err, ISPH_E_ARG, "grid: negative capacity (%d particles, %ld neighbours)",
                          cap_particles, cap_neighbours);
  if (cap_particles > ISPH_MAX_PARTICLES)
    return isph_error_set(err, ISPH_E_CAPACITY,
                          "grid: particle pool of %d > ISPH_MAX_PARTICLES=%d (rebuild with "
                          "-DISPH_MAX_PARTICLES=...)",
                          cap_particles, ISPH_MAX_PARTICLES);
  a->sized = ISPH_SIZED_CELLS;
  if ((st = isph_arena_take(a, &p[0], ncell + 1, sizeof(int), "grid cell starts", PER_CELL, err))) return st;
  a->sized = ISPH_SIZED_PARTICLES;
  if ((st = isph_arena_take(a, &p[1], np, sizeof(int), "grid sorted particles", PER_PARTICLE, err)) ||
      (st = isph_arena_take(a, &p[2], np, sizeof(int), "grid particle cells", PER_PARTICLE, err)) ||
      (st = isph_arena_take(a, &p[3], np, sizeof(isph_real), "grid sorted x", PER_PARTICLE, err)) ||
      (st = isph_arena_take(a, &p[4], np, sizeof(isph_real), "grid sorted y", PER_PARTICLE, err)) ||
      (st = isph_arena_take(a, &p[5], np + 1, sizeof(long), "neighbour row starts", PER_PARTICLE, err)))
    return st;
  a->sized = ISPH_SIZED_POOL;
  if ((st = isph_arena_take(a, &p[6], (size_t)cap_neighbours, sizeof(int), "neighbour pool", PER_PAIR, err)))
    return st;
  a->sized = ISPH_SIZED_FIXED;
  g->cell_start = (int *)p[0];
  g->sorted = (int *)p[1];
  g->cell_of = (int *)p[2];
  g->xs = (isph_real *)p[3];
  g->ys = (isph_real *)p[4];
  g->row = (long *)p[5];
  g->col = (int *)p[6];
  g->cap_particles = cap_particles;
  g->cap_neighbours = cap_neighbours;
  isph_grid_walls(g, cap_particles, ISPH_GRID_WALL_ROWS_ALL, cap_neighbours);
  g->n = 0;
  g->max_row = 0;
  return ISPH_OK;
}

void isph_grid_walls(isph_grid *g, int n_fluid, isph_grid_wall_rows wall_rows, long cap_fluid_rows) {
  g->n_fluid = n_fluid;
  g->wall_rows = (int)wall_rows;
  g->cap_fluid_rows = cap_fluid_rows < g->cap_neighbours ? cap_fluid_rows : g->cap_neighbours;
}

void isph_grid_delta(const isph_grid *g, isph_real xi, isph_real yi, isph_real xj, isph_real yj,
                     isph_real *dx, isph_real *dy) {
  isph_real a = xi - xj, b = yi - yj, half;
  if (g->periodic[0]) {
    half = ISPH_R(0.5) * g->length[0];
    if (a > half) a -= g->length[0];
    else if (a < -half) a += g->length[0];
  }
  if (g->periodic[1]) {
    half = ISPH_R(0.5) * g->length[1];
    if (b > half) b -= g->length[1];
    else if (b < -half) b += g->length[1];
  }
  *dx = a;
  *dy = b;
}

/* Cell index of coordinate v >= lo, clamped to the last cell (v = hi). */
static int cell_index(isph_real v, isph_real lo, isph_real inv_cell, int nc) {
  int c = (int)((v - lo) * inv_cell);
  return c < nc ? c : nc - 1;
}

/* Stable counting sort of the particles by cell: counts, inclusive prefix
 * sum (cell_start[c] = end of cell c), then a scatter from the last particle
 * down, which leaves cell_start[c] at the start of c and every cell in
 * ascending particle order. Fails on a particle outside the box. */
static isph_status bin(isph_grid *g, int n, const isph_real *x, const isph_real *y, isph_error *err) {
  const isph_real lo0 = g->lo[0], lo1 = g->lo[1], hi0 = g->hi[0], hi1 = g->hi[1];
  const isph_real ic0 = (isph_real)g->nc[0] / g->length[0], ic1 = (isph_real)g->nc[1] / g->length[1];
  const int nc0 = g->nc[0], nc1 = g->nc[1], ncell = nc0 * nc1;
  int *cs = g->cell_start, *cell_of = g->cell_of, *sorted = g->sorted;
  isph_real *xs = g->xs, *ys = g->ys;
  int i, c;
  for (c = 0; c <= ncell; c++) cs[c] = 0;
  for (i = 0; i < n; i++) {
    isph_real xi = x[i], yi = y[i];
    if (!(xi >= lo0 && xi <= hi0 && yi >= lo1 && yi <= hi1))
      return isph_error_set(err, ISPH_E_DOMAIN,
                            "particle %d at (%g, %g) m is outside the domain [%g, %g] x [%g, %g] m (it "
                            "left the box: widen the domain or lower the time step)",
                            i, (double)xi, (double)yi, (double)lo0, (double)hi0, (double)lo1, (double)hi1);
    c = cell_index(yi, lo1, ic1, nc1) * nc0 + cell_index(xi, lo0, ic0, nc0);
    cell_of[i] = c;
    cs[c]++;
  }
  for (c = 1; c < ncell; c++) cs[c] += cs[c - 1];
  cs[ncell] = n;
  for (i = n - 1; i >= 0; i--) {
    const int k = --cs[cell_of[i]];
    sorted[k] = i;
    xs[k] = x[i];
    ys[k] = y[i];
  }
  return ISPH_OK;
}

/* The up-to-9 cells around cell c in ascending cell index, with their
 * periodic shifts (minimum image). A periodic axis has >= 3 cells, so no cell
 * appears twice. Returns the count. */
static int block_cells(const isph_grid *g, int c, blk_cell *b) {
  const int nc0 = g->nc[0], nc1 = g->nc[1], cx = c % nc0, cy = c / nc0;
  int n = 0, wrapped = 0, ox, oy, i, j;
  for (oy = -1; oy <= 1; oy++) {
    int yy = cy + oy;
    isph_real sy = 0;
    if (yy < 0 || yy >= nc1) {
      if (!g->periodic[1]) continue;
      sy = yy < 0 ? g->length[1] : -g->length[1];
      yy = yy < 0 ? yy + nc1 : yy - nc1;
      wrapped = 1;
    }
    for (ox = -1; ox <= 1; ox++) {
      int xx = cx + ox;
      isph_real sx = 0;
      if (xx < 0 || xx >= nc0) {
        if (!g->periodic[0]) continue;
        sx = xx < 0 ? g->length[0] : -g->length[0];
        xx = xx < 0 ? xx + nc0 : xx - nc0;
        wrapped = 1;
      }
      b[n].cell = yy * nc0 + xx;
      b[n].sx = sx;
      b[n].sy = sy;
      n++;
    }
  }
  if (wrapped) /* insertion sort by cell; unwrapped blocks come out sorted */
    for (i = 1; i < n; i++) {
      blk_cell t = b[i];
      for (j = i; j > 0 && b[j - 1].cell > t.cell; j--) b[j] = b[j - 1];
      b[j] = t;
    }
  return n;
}

/* The block of cell c as runs of the sorted arrays: consecutive cell ids with
 * the same shifts are adjacent in sorted order and merge (a block without
 * wrap is 3 runs, one per cell row). Returns the run count; *cand gets the
 * number of candidates. */
static int block_runs(const isph_grid *g, int c, blk_run *run, int *cand) {
  const int *cs = g->cell_start;
  blk_cell b[9];
  int nb = block_cells(g, c, b), nr = 0, k;
  *cand = 0;
  for (k = 0; k < nb; k++) {
    if (nr > 0 && b[k].cell == b[k - 1].cell + 1 && b[k].sx == run[nr - 1].sx && b[k].sy == run[nr - 1].sy) {
      run[nr - 1].end = cs[b[k].cell + 1];
    } else {
      run[nr].begin = cs[b[k].cell];
      run[nr].end = cs[b[k].cell + 1];
      run[nr].sx = b[k].sx;
      run[nr].sy = b[k].sy;
      nr++;
    }
    *cand += cs[b[k].cell + 1] - cs[b[k].cell];
  }
  return nr;
}

/* Append to col[pos..] the particles of the runs within the radius of
 * (xi, yi); returns the new pos. The caller has checked that col has room for
 * every candidate: each one is stored and pos advances only for a neighbour
 * (no branch on the distance). Unshifted runs, the common case, get their own
 * loop: adding a zero shift costs 15% of the build. Both loops give the bits
 * of isph_grid_delta (x_i - x_j, then -+L). */
static long scan(const isph_grid *g, const blk_run *run, int nr, isph_real xi, isph_real yi, long pos) {
  const isph_real r2 = g->radius * g->radius, *xs = g->xs, *ys = g->ys;
  const int *sorted = g->sorted;
  int *col = g->col;
  int k, m;
  for (k = 0; k < nr; k++) {
    const isph_real sx = run[k].sx, sy = run[k].sy;
    const int end = run[k].end;
    if (sx == 0 && sy == 0) {
      for (m = run[k].begin; m < end; m++) {
        const isph_real dx = xi - xs[m], dy = yi - ys[m];
        col[pos] = sorted[m];
        pos += dx * dx + dy * dy <= r2;
      }
    } else {
      for (m = run[k].begin; m < end; m++) {
        const isph_real dx = (xi - xs[m]) + sx, dy = (yi - ys[m]) + sy;
        col[pos] = sorted[m];
        pos += dx * dx + dy * dy <= r2;
      }
    }
  }
  return pos;
}

/* As scan, near the end of the pool: each store is checked against the
 * capacity, and past it the neighbours are only counted. */
static long scan_checked(const isph_grid *g, const blk_run *run, int nr, isph_real xi, isph_real yi,
                         long pos) {
  const isph_real r2 = g->radius * g->radius, *xs = g->xs, *ys = g->ys;
  int k, m;
  for (k = 0; k < nr; k++)
    for (m = run[k].begin; m < run[k].end; m++) {
      const isph_real dx = (xi - xs[m]) + run[k].sx, dy = (yi - ys[m]) + run[k].sy;
      if (dx * dx + dy * dy <= r2) {
        if (pos < g->cap_neighbours) g->col[pos] = g->sorted[m];
        pos++;
      }
    }
  return pos;
}

/* The row of wall particle i (isph_grid_walls), stored as scan does where
 * every candidate fits (room), else checked against the pool as
 * scan_checked: the particle itself and its fluid neighbours
 * (ISPH_GRID_WALL_ROWS_FLUID: the walls' Shepard sums read no others), or
 * every neighbour of a wall with a fluid one and the particle alone for the
 * others (ISPH_GRID_WALL_ROWS_WET: the exact projection's wall unknowns are
 * the walls with a fluid neighbour; a row without one meets no fluid row).
 * Every row keeps its own entry (the diagonal slot of a matrix on the
 * pattern), and the entries kept are in the order of the full row, so every
 * sum over them is the full row's sum. The dam break's wall rows took 2.4
 * (compact projection) and 5.6 (exact) entries per wall particle at most,
 * where full rows hold 19 per particle (tests/measured/memory.md). */
static long scan_wall(const isph_grid *g, const blk_run *run, int nr, int i, isph_real xi, isph_real yi, long pos,
                      int room) {
  const isph_real r2 = g->radius * g->radius, *xs = g->xs, *ys = g->ys;
  const int *sorted = g->sorted, nf = g->n_fluid, keep_walls = g->wall_rows != ISPH_GRID_WALL_ROWS_FLUID;
  const long start = pos;
  int *col = g->col;
  int k, m, wet = 0;
  for (k = 0; k < nr; k++)
    for (m = run[k].begin; m < run[k].end; m++) {
      const isph_real dx = (xi - xs[m]) + run[k].sx, dy = (yi - ys[m]) + run[k].sy;
      const int j = sorted[m], in = dx * dx + dy * dy <= r2;
      if (room) { /* every candidate fits (as scan): stored, counted without a branch */
        col[pos] = j;
        wet |= in & (j < nf);
        pos += in & (keep_walls | (j < nf) | (j == i));
      } else if (in) {
        if (j < nf) wet = 1;
        else if (!keep_walls && j != i) continue;
        if (pos < g->cap_neighbours) col[pos] = j;
        pos++;
      }
    }
  if (wet || !keep_walls) return pos;
  if (start < g->cap_neighbours) g->col[start] = i;
  return start + 1;
}

/* Rows in particle order, each scanning its block's cells in ascending order
 * (cells hold ascending indices): row i is sorted by (cell, index). The block
 * is made once per run of particles in the same cell. Returns the entries
 * needed, which exceed the capacity when the pool overflowed. */
static long search(isph_grid *g, int n, const isph_real *x, const isph_real *y) {
  const int *cell_of = g->cell_of;
  long *row = g->row, pos = 0, max_row = 0;
  blk_run run[9];
  int nr = 0, cand = 0, last = -1, i;
  for (i = 0; i < n; i++) {
    row[i] = pos;
    if (cell_of[i] != last) {
      last = cell_of[i];
      nr = block_runs(g, last, run, &cand);
    }
    if (i >= g->n_fluid && g->wall_rows != ISPH_GRID_WALL_ROWS_ALL)
      pos = scan_wall(g, run, nr, i, x[i], y[i], pos, pos + cand <= g->cap_neighbours);
    else if (pos + cand <= g->cap_neighbours) pos = scan(g, run, nr, x[i], y[i], pos);
    else pos = scan_checked(g, run, nr, x[i], y[i], pos);
    if (pos - row[i] > max_row) max_row = pos - row[i];
  }
  row[n] = pos;
  g->max_row = max_row;
  return pos;
}

/* Entries of the fluid rows of the last search of n particles (row[n] at
 * most: an overflowing search stores row starts past the pool). */
static long fluid_rows(const isph_grid *g, int n) { return g->row[g->n_fluid < n ? g->n_fluid : n]; }

/* The pool overflowed (need entries), or its fluid rows did: the message
 * splits the need by fluid and wall rows. */
static isph_status pool_full(const isph_grid *g, int n, long need, isph_error *err) {
  const int nf = g->n_fluid < n ? g->n_fluid : n;
  const long in_fluid = fluid_rows(g, n);
  if (need <= g->cap_neighbours)
    return isph_error_set(err, ISPH_E_CAPACITY,
                          "neighbour pool full: the fluid rows need %ld > %ld entries (%.1f per fluid particle for "
                          "%d fluid particles, self included; the pair cache holds the fluid rows; raise the case "
                          "key capacity.neighbours or ISPH_NEIGHBOURS_PER_PARTICLE)",
                          in_fluid, g->cap_fluid_rows, (double)in_fluid / (double)(nf > 0 ? nf : 1), nf);
  return isph_error_set(err, ISPH_E_CAPACITY,
                        "neighbour pool full: need %ld > capacity %ld entries (%.1f per fluid particle for %d fluid "
                        "particles, %.1f per wall particle for %d wall particles, self included; raise the case key "
                        "capacity.neighbours or capacity.wall_neighbours, or ISPH_NEIGHBOURS_PER_PARTICLE)",
                        need, g->cap_neighbours, (double)in_fluid / (double)(nf > 0 ? nf : 1), nf,
                        (double)(need - in_fluid) / (double)(n - nf > 0 ? n - nf : 1), n - nf);
}

isph_status isph_grid_build(isph_grid *g, int n, const isph_real *x, const isph_real *y, isph_error *err) {
  isph_status st;
  long need;
  g->n = 0;
  g->max_row = 0;
  if (!g->cell_start || !g->col)
    return isph_error_set(err, ISPH_E_ARG, "grid: build before isph_grid_carve in a real arena");
  if (n < 0) return isph_error_set(err, ISPH_E_ARG, "grid: negative particle count %d", n);
  if (n > g->cap_particles)
    return isph_error_set(err, ISPH_E_CAPACITY,
                          "grid particle pool full: need %d > capacity %d particles (raise "
                          "ISPH_MAX_PARTICLES or the particle capacity given to isph_grid_carve)",
                          n, g->cap_particles);
  st = bin(g, n, x, y, err);
  if (st) return st;
  need = search(g, n, x, y);
  if (need > g->cap_neighbours || fluid_rows(g, n) > g->cap_fluid_rows) {
    g->max_row = 0;
    return pool_full(g, n, need, err);
  }
  g->n = n;
  return ISPH_OK;
}

int isph_grid_first_outside(const isph_grid *g, int n, const isph_real *x, const isph_real *y) {
  int i;
  for (i = 0; i < n; i++)
    if (!(x[i] >= g->lo[0] && x[i] <= g->hi[0] && y[i] >= g->lo[1] && y[i] <= g->hi[1])) return i;
  return -1;
}
