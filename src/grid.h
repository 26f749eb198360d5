/* Cell-linked list and neighbour lists in compressed sparse rows (CSR).
 *
 * The cell list is built by a stable counting sort of particle indices by cell,
 * so particles in a cell stay in index order. The neighbours of particle i,
 * the particle itself included, are stored in row i of the CSR, sorted by
 * (cell index, particle index): the order is fixed by the positions alone and
 * every sum over a row is reproducible bit for bit. Each axis may be periodic
 * (minimum-image separation). The PPE matrix reuses this pattern (the self
 * entry is its diagonal).
 *
 * Cells: nc[a] = the largest n with length[a]/n >= radius (1 + s), at least
 * 1, with a rounding slack s = 16 (length/radius + 1) eps (double: below 3e-8
 * for any box ISPH_MAX_CELLS allows). The slack makes the cell a little larger
 * than the radius when the box is an exact multiple of it (1 m, 0.1 m: 9
 * cells, not 10), so that rounding in the cell index can never put a pair with
 * computed |r_ij| <= radius two cells apart: the lists are exactly those of
 * the O(N^2) search with isph_grid_delta.
 *
 * A position must lie in [lo, hi] on every axis. x = hi is binned in the last
 * cell; on a periodic axis particles are expected in [lo, hi), and x = hi is
 * accepted as the same point as lo (its minimum-image separations are right
 * whichever of the two adjacent cells holds it). */
#ifndef ISPH_GRID_H
#define ISPH_GRID_H

#include "arena.h"
#include "isph/real.h"

/* What the rows of the wall particles hold (isph_grid_walls); every row
 * holds its own particle. */
typedef enum isph_grid_wall_rows {
  ISPH_GRID_WALL_ROWS_ALL = 0,   /* every neighbour, as a fluid row */
  ISPH_GRID_WALL_ROWS_FLUID = 1, /* the fluid neighbours only */
  ISPH_GRID_WALL_ROWS_WET = 2    /* every neighbour where one of them is fluid, else none */
} isph_grid_wall_rows;

typedef struct isph_grid {
  /* geometry, fixed at set-up */
  isph_real lo[2], hi[2]; /* domain box [m]; particles must stay inside */
  isph_real length[2];    /* hi - lo [m] */
  isph_real cell;         /* the smaller cell edge length[a]/nc[a] [m], >= radius */
  isph_real radius;       /* search radius [m] (kernel support) */
  int nc[2];              /* cells per axis */
  int periodic[2];        /* 1 if the axis wraps */
  /* capacities (fixed at carving) */
  int cap_particles;  /* particles the arrays hold */
  long cap_neighbours; /* entries the neighbour pool holds */
  long cap_fluid_rows; /* entries the fluid rows (the first n_fluid) may take, <= cap_neighbours */
  /* rows: the particles from n_fluid on are walls, their rows as wall_rows says */
  int n_fluid;
  int wall_rows;       /* isph_grid_wall_rows */
  /* cell list */
  int *cell_start; /* [nc0*nc1 + 1] first sorted slot of each cell */
  int *sorted;     /* [cap_particles] particle indices sorted by cell, stable */
  int *cell_of;    /* [cap_particles] cell of each particle */
  isph_real *xs;   /* [cap_particles] x[sorted[k]]: positions in cell order, so */
  isph_real *ys;   /* [cap_particles] y[sorted[k]]  the search reads them in a row */
  /* neighbour CSR */
  int n;          /* particles in the last build */
  long *row;      /* [cap_particles + 1] row starts */
  int *col;       /* [cap_neighbours] neighbour indices */
  long max_row;   /* longest row of the last build */
} isph_grid;

/* Geometry of the grid: domain box, search radius, periodic flags.
 * Fails (ISPH_E_ARG) on an empty box or radius <= 0, (ISPH_E_CAPACITY) when
 * the box needs more than ISPH_MAX_CELLS cells, and (ISPH_E_ARG) when a
 * periodic axis has fewer than 3 cells (the minimum image would be ambiguous). */
isph_status isph_grid_setup(isph_grid *g, const isph_real lo[2], const isph_real hi[2], isph_real radius,
                            const int periodic[2], isph_error *err);

/* Carve the arrays for cap_particles particles and cap_neighbours neighbour
 * entries in arena a (a counting arena only counts): (nc0 nc1 + 1) ints,
 * cap_particles (2 ints + 2 isph_real), cap_particles + 1 longs and
 * cap_neighbours ints, each rounded to ISPH_ALIGN. Call after setup.
 * Fails (ISPH_E_CAPACITY) past ISPH_MAX_PARTICLES or when the arena is full. */
isph_status isph_grid_carve(isph_grid *g, isph_arena *a, int cap_particles, long cap_neighbours,
                            isph_error *err);

/* The particles from n_fluid on are walls, whose rows hold what wall_rows
 * (isph_grid_wall_rows) says, in the order of a full row; the fluid rows
 * before them may take cap_fluid_rows entries of the pool at most (a pair
 * cache of that length covers them: sim.c). Call after carving; without
 * it every row is full and may take the whole pool. */
void isph_grid_walls(isph_grid *g, int n_fluid, isph_grid_wall_rows wall_rows, long cap_fluid_rows);

/* Build the cell list and the neighbour CSR for n particles at (x[i], y[i]).
 * Every pair with separation r <= radius is listed (r < radius strictly is not
 * required: the kernel is zero at the support edge). Fails with
 * ISPH_E_DOMAIN if a particle is outside the box (naming it), or with
 * ISPH_E_CAPACITY if the pool would overflow, or the fluid rows would take
 * more than cap_fluid_rows (nothing is written past it; the message names the
 * exact need and the case keys capacity.neighbours and
 * capacity.wall_neighbours), or n > cap_particles. On failure n is 0 and the lists are not valid. Cost: one
 * pass to bin, then per particle its up-to-9 cells (the block is made once per
 * run of consecutive particles in one cell). */
isph_status isph_grid_build(isph_grid *g, int n, const isph_real *x, const isph_real *y, isph_error *err);

/* The first of the n particles at (x[i], y[i]) outside the domain box (a
 * non-finite coordinate is outside), or -1. */
int isph_grid_first_outside(const isph_grid *g, int n, const isph_real *x, const isph_real *y);

/* Separation r_i - r_j with the minimum image on periodic axes. */
void isph_grid_delta(const isph_grid *g, isph_real xi, isph_real yi, isph_real xj, isph_real yj, isph_real *dx,
                     isph_real *dy);

#endif
