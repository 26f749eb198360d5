/* The simulation, as an embedder sees it: an opaque isph_sim set up from a
 * case's parameters in one caller-supplied buffer (the arena), whose size
 * isph_sim_bytes says beforehand; the sim's own record lives in it too, so
 * one buffer is all a run needs. Its insides (particle arrays, neighbour
 * grid, PPE matrix, solver state) are private to the library
 * (src/simdata.h); what a program reads goes through isph_sim_view. */
#ifndef ISPH_SIM_H
#define ISPH_SIM_H

#include <stddef.h>

#include "isph/ledger.h"
#include "isph/params.h"

typedef struct isph_sim isph_sim;

/* Particle kinds (the `kind` column of the outputs). */
#define ISPH_KIND_FLUID 0
#define ISPH_KIND_WALL 1  /* wall particle next to the fluid */
#define ISPH_KIND_DUMMY 2 /* wall particle of the inner layers */

/* "fluid", "wall" or "inner wall" for the kinds above. */
const char *isph_kind_name(int kind);

/* What a step measured (diag.c and the pressure solve). */
typedef struct isph_stats {
  int cg_iterations;       /* of the last pressure solve */
  isph_real cg_residual;   /* its final relative residual */
  long cg_iterations_total;
  isph_real max_div;       /* max |div u| after projection [1/s] */
  isph_real mean_div;      /* mean |div u| after projection [1/s] */
  isph_real max_speed;     /* fluid [m/s] */
  isph_real max_accel;     /* fluid [m/s^2] */
  double kinetic_energy;   /* sum m |u|^2 / 2 [J/m], summed in double */
  double potential_energy; /* -sum m g.r [J/m]: with the kinetic energy, the budget of a
                            * free-surface flow (the projection should never add to it) */
  isph_ledger ledger;      /* the step's change of KE + PE, sub-step by sub-step (isph/ledger.h) */
  isph_real mass;           /* sum of fluid masses [kg/m] */
  int n_surface;            /* particles flagged as free surface */
  int wall_clamps;          /* fluid particles put back out of a wall this step */
  int shift_capped;         /* particles whose shift this step was cut to shift.max dx */
  long n_out;               /* fluid particles taken out so far (spray.c) */
  double mass_out;          /* their mass [kg/m] */
  double energy_out;        /* their KE + PE when taken out [J/m] */
} isph_stats;

/* ---- set-up ------------------------------------------------------------------ */

/* Particles the scene lays out (fluid, wall), without carving anything. */
isph_status isph_sim_count(const isph_params *prm, int *n_fluid, int *n_wall, isph_error *err);
/* Exact arena bytes for the scene, the simulation's record included. */
isph_status isph_sim_bytes(const isph_params *prm, size_t *bytes, isph_error *err);
/* Set up a simulation of prm in buf (bytes long, aligned to ISPH_ALIGN:
 * malloc's blocks are): *s points to buf (the simulation's record is the
 * arena's first piece), which must live as long as the simulation; the
 * particles are laid out at rest (or in init.flow) at t = 0.
 * ISPH_E_CAPACITY naming the array when buf is too small (size it with
 * isph_sim_bytes), ISPH_E_ARG on a misaligned buffer. */
isph_status isph_sim_init(isph_sim **s, const isph_params *prm, void *buf, size_t bytes, isph_error *err);

/* ---- the memory plan (isph info) ---------------------------------------------- */

/* The model each array belongs to. */
typedef enum isph_model {
  ISPH_MODEL_CORE,        /* the single-fluid ISPH core */
  ISPH_MODEL_KGC,         /* the kernel-gradient correction of solver.pressure_gradient = difference_kgc */
  ISPH_MODEL_IMPLICIT_FS, /* the completion of solver.free_surface = implicit */
  ISPH_MODEL_AMG,         /* the multigrid hierarchy of solver.preconditioner = amg */
  ISPH_MODEL_SCALAR,      /* two fluids: the concentration */
  ISPH_MODEL_SPS,         /* SPS turbulence */
  ISPH_MODEL_POROUS,      /* porous media */
  ISPH_MODEL_COUNT
} isph_model;

/* What an array's size is proportional to (the split of isph info). */
typedef enum isph_plan_sizing {
  ISPH_PLAN_FIXED,     /* nothing: the record, fixed tables */
  ISPH_PLAN_PARTICLES, /* every particle */
  ISPH_PLAN_FLUID,     /* the fluid particles (the AMG hierarchy: its rows) */
  ISPH_PLAN_WALLS,     /* the wall particles */
  ISPH_PLAN_CELLS,     /* the grid's cells */
  ISPH_PLAN_POOL,      /* the neighbour pool's entries */
  ISPH_PLAN_PAIRS,     /* the pair cache's entries */
  ISPH_PLAN_SIZINGS
} isph_plan_sizing;

typedef struct isph_plan_array {
  const char *what;   /* "pressure", "neighbour pool", ... */
  size_t bytes;       /* rounded to ISPH_ALIGN */
  isph_model model;
  isph_plan_sizing sized;
} isph_plan_array;

typedef struct isph_plan_model {
  const char *name;   /* "SPS turbulence" */
  const char *macro;  /* the config.h switch that compiles it out, "" when none does */
  int built;          /* compiled into this build */
  size_t bytes;       /* what the scene's arrays of the model take; 0: the scene does not use it */
} isph_plan_model;

/* Every array of the arena, in carving order, as isph_sim_init will carve it. */
typedef struct isph_plan {
  int n_fluid, n_wall;
  size_t total;    /* arena bytes: isph_sim_bytes */
  size_t snapshot; /* bytes of a copy of the state (isph_state_snapshot_bytes: the run's last good state) */
  int narrays;
  isph_plan_array array[ISPH_PLAN_MAX];
  isph_plan_model model[ISPH_MODEL_COUNT];
  size_t sized[ISPH_PLAN_SIZINGS]; /* bytes by what sizes them */
  /* the neighbour pool: entries per fluid and per wall particle (capacity.neighbours,
   * capacity.wall_neighbours; from the kernel where those are 0), the mean particle count
   * within the search radius they start from, the pool's and the pair cache's entries, and
   * what a wall row holds */
  int row_fluid, row_wall;
  double mean_neighbours;
  long pool, pairs;
  int wall_rows_wet; /* 1: every neighbour of a wall with a fluid one (exact projection); 0: its fluid ones */
} isph_plan;

/* The memory plan of the scene (counting only: nothing is carved). */
isph_status isph_sim_plan(const isph_params *prm, isph_plan *plan, isph_error *err);

/* ---- running and reading ---------------------------------------------------------- */

/* One projection step (src/step.c): the time step, the neighbour search,
 * shifting, the predictor, the pressure solve, the corrector, the
 * diagnostics. A failure (ISPH_E_NUMERIC, _SOLVER, _DOMAIN, _DT, _CAPACITY)
 * leaves s part-way through the step: isph_run keeps a copy to go back to. */
isph_status isph_step(isph_sim *s, isph_error *err);

/* The run is over: time.end reached (within a rounding), or time.max_steps
 * steps done when that is set. */
int isph_sim_finished(const isph_sim *s);

/* A read-only view of the state: pointers into the arena, valid while s is
 * (the values change with every step). */
typedef struct isph_view {
  double t;       /* time [s] */
  isph_real dt;   /* the last step [s], 0 before the first */
  long step;      /* steps done */
  int n, n_fluid; /* particles; the first n_fluid are fluid, the walls follow */
  const isph_real *x, *y; /* [n] position [m] */
  const isph_real *u, *v; /* [n] velocity [m/s] */
  const isph_real *p;     /* [n] pressure [Pa] */
  const isph_real *rho;   /* [n] density [kg/m^3] */
  const isph_real *m;     /* [n] mass per unit depth [kg/m] */
  const unsigned char *kind, *surface; /* [n] ISPH_KIND_*, 1 on the free surface */
  const isph_real *c;                  /* [n] concentration [-], NULL in a one-fluid scene */
  const isph_real *ax, *ay;            /* [n_fluid] acceleration of the last step [m/s^2] */
  const isph_real *gpx, *gpy;          /* [n_fluid] pressure gradient of the last step [Pa/m] */
  const isph_stats *stats;             /* what the last step measured */
  const isph_params *prm;              /* the parameters s runs */
  long neighbours;                     /* neighbour-list entries of the last search (0 before it) */
  long neighbour_pool;                 /* entries the pool holds (isph_plan: pool) */
  int row_fluid, row_wall;             /* its entries per fluid and per wall particle (isph_plan) */
} isph_view;

void isph_sim_view(const isph_sim *s, isph_view *v);

#endif
