/* The scene of a case laid out as particles (scene.c): where the case's
 * rectangles and discs put fluid and wall particles on the lattice, and
 * their initial state. */
#ifndef ISPH_SCENE_H
#define ISPH_SCENE_H

#include "simdata.h"

/* Lay the particles out in s (counts set and arrays carved by sim.c):
 * fluid first, then walls, each in lattice order; positions, kinds, wall
 * depths, densities and masses (rho dx^2, eta rho dx^2 in a porous zone),
 * the initial concentration, the porosity, then the initial velocity of
 * init.flow. */
void isph_scene_lay_out(isph_sim *s);

/* Why fluid region k lays out no fluid particle (k < n_fluid: fluid.k+1,
 * else disc.k-n_fluid+1): counts of its lattice points. */
typedef struct isph_scene_empty {
  long points;  /* lattice points inside the region */
  long walled;  /* of them, inside a wall.N rectangle */
  long outside; /* of them, beyond the domain's lattice (its last row or column) */
} isph_scene_empty;

/* 1 when region k lays out no fluid particle (*why says why), 0 when it
 * lays out one at least, or spans too many lattice points to count (the
 * particle pool's bound refuses such a scene). Counts as lay_out does. */
int isph_scene_region_empty(const isph_params *p, int k, isph_scene_empty *why);

#endif
