/* The neighbour rows' high-water marks of a run (make neighbours; the
 * figures of tests/measured/memory.md):
 *
 *   neighbours CASE STEPS [KEY=VALUE]...
 *
 * runs CASE for STEPS steps at most (or to time.end) with the pool made
 * large enough for any of them (capacity.neighbours = capacity.wall_neighbours
 * = 200 unless a KEY=VALUE sets them) and prints, over the steps, the most
 * entries the fluid rows took per fluid particle (against pi (R/dx)^2, the
 * mean count within the search radius R that the automatic capacity starts
 * from), the longest fluid row, the most the wall rows took per wall
 * particle and the longest wall row. The wall rows are those of the case's
 * projection (src/grid.c: the fluid neighbours of a wall with the compact
 * one, every neighbour of a wall with a fluid one with the exact one). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "physics.h"
#include "testutil.h"

#define MAX_SETS 32

int main(int argc, char **argv) {
  const char *sets[MAX_SETS + 2];
  char fluid_cap[32] = "capacity.neighbours=200", wall_cap[32] = "capacity.wall_neighbours=200";
  isph_params p;
  isph_sim *s;
  isph_error err;
  long max_steps, fluid_rows = 0, wall_rows = 0, longest_fluid = 0, longest_wall = 0;
  double q;
  int nsets = 0, i;
  if (argc < 3 || argc - 3 > MAX_SETS) {
    fprintf(stderr, "usage: neighbours CASE STEPS [KEY=VALUE]...\n");
    return 2;
  }
  max_steps = atol(argv[2]);
  sets[nsets++] = fluid_cap; /* the user's KEY=VALUE come after and win */
  sets[nsets++] = wall_cap;
  for (i = 3; i < argc; i++) sets[nsets++] = argv[i];
  if (tu_load_case(argv[1], sets, nsets, &p)) return 1;
  s = tu_sim_new(&p);
  if (!s) return 1;
  while (!isph_sim_finished(s) && s->step < max_steps) {
    const isph_grid *g = &s->grid;
    int r;
    if (isph_step(s, &err)) {
      fprintf(stderr, "neighbours: %s: step %ld: %s\n", argv[1], s->step, err.message);
      break;
    }
    if (g->row[s->n_fluid] > fluid_rows) fluid_rows = g->row[s->n_fluid];
    if (g->row[s->n] - g->row[s->n_fluid] > wall_rows) wall_rows = g->row[s->n] - g->row[s->n_fluid];
    for (r = 0; r < s->n; r++) {
      long len = g->row[r + 1] - g->row[r], *longest = r < s->n_fluid ? &longest_fluid : &longest_wall;
      if (len > *longest) *longest = len;
    }
  }
  q = (double)s->grid.radius / (double)p.dx;
  printf("%s: %d particles (%d fluid), %s projection, %ld steps to t = %.4g s: fluid rows %.2f entries per fluid "
         "particle at most (%.3f pi (R/dx)^2 = %.2f), longest %ld; wall rows %.2f per wall particle at most, "
         "longest %ld\n",
         argv[1], s->n, s->n_fluid, p.projection == ISPH_PROJ_EXACT ? "exact" : "compact", s->step, s->t,
         (double)fluid_rows / (double)(s->n_fluid > 0 ? s->n_fluid : 1),
         (double)fluid_rows / (double)(s->n_fluid > 0 ? s->n_fluid : 1) / (3.141592653589793 * q * q),
         3.141592653589793 * q * q, longest_fluid,
         (double)wall_rows / (double)(s->n > s->n_fluid ? s->n - s->n_fluid : 1), longest_wall);
  tu_sim_free(s);
  return 0;
}
