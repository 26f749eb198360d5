/* The simulation (isph/sim.h): its record and every array carved from the
 * one arena, in one pass that a counting arena runs too (so the size query
 * and the memory plan are exact), the lattice sums of the set-up, the view
 * of the state, and the end of a run. The particles are laid out by scene.c. */
#include "simdata.h"

#include <string.h>

#include "isph/state.h"
#include "scene.h"

const char *isph_kind_name(int kind) {
  return kind == ISPH_KIND_FLUID ? "fluid" : kind == ISPH_KIND_WALL ? "wall" : "inner wall";
}

int isph_sim_reached(const isph_sim *s, double when) { return s->t >= when || when - s->t < ISPH_TIME_TOL * when; }

int isph_sim_output_reached(const isph_sim *s, double when) {
  return isph_sim_reached(s, when) || when - s->t < (double)s->prm.dt_min;
}

double isph_sim_next_output(const isph_sim *s) {
  double every = (double)s->prm.output_every, k;
  if (!(every > 0) || !(s->t / every < 1e15)) return -1;
  k = (double)(long long)(s->t / every); /* t >= 0: rounded down */
  if (k < 1) k = 1;
  while (k > 1 && !isph_sim_output_reached(s, (k - 1) * every)) k -= 1;
  while (isph_sim_output_reached(s, k * every)) k += 1;
  return k * every;
}

double isph_sim_next_landing(const isph_sim *s) {
  double next = isph_sim_next_output(s), end = (double)s->prm.t_end;
  if (next > 0 && next - end <= ISPH_TIME_TOL * end) return next;
  if (isph_sim_reached(s, end)) return next; /* a step past the end: never a sliver of one to time.end */
  return end;
}

int isph_sim_finished(const isph_sim *s) {
  if (s->prm.max_steps > 0 && s->step >= s->prm.max_steps) return 1;
  return isph_sim_reached(s, s->prm.t_end);
}

/* Carve `count` elements of *ptr named `what`, recorded as sized by `by`
 * (isph_arena_sizing: the split of isph info). */
#define TAKE(ptr, count, by, what)                                                               \
  do {                                                                                          \
    void *t_;                                                                                   \
    a->sized = (by);                                                                            \
    st = isph_arena_take(a, &t_, (size_t)(count), sizeof *(ptr), what, "the scene size", err); \
    if (st) return st;                                                                          \
    (ptr) = t_;                                                                                 \
  } while (0)
#define ALL ISPH_SIZED_PARTICLES
#define FLUID ISPH_SIZED_FLUID

static isph_status carve(isph_sim *s, isph_arena *a, isph_error *err) {
  isph_status st;
  int n = s->n, nf = s->n_fluid;
  long np = s->cap_pairs;
  const int exact = s->prm.projection == ISPH_PROJ_EXACT;
  TAKE(s->x, n, ALL, "x");
  TAKE(s->y, n, ALL, "y");
  TAKE(s->u, n, ALL, "u");
  TAKE(s->v, n, ALL, "v");
  TAKE(s->p, n, ALL, "pressure");
  TAKE(s->rho, n, ALL, "density");
  TAKE(s->m, n, ALL, "mass");
  TAKE(s->kind, n, ALL, "kind");
  TAKE(s->surface, n, ALL, "surface flag");
  TAKE(s->depth, n - nf, ISPH_SIZED_WALLS, "wall depth");
  /* model arrays, only for a scene that uses the model (and a build that has
   * it: isph_params_check refuses the keys of a model compiled out) */
  a->group = ISPH_MODEL_SCALAR;
  if (s->with_c) TAKE(s->c, n, ALL, "concentration");
  a->group = ISPH_MODEL_POROUS;
  if (s->with_porous) {
    TAKE(s->eta, n, ALL, "porosity");
    TAKE(s->dfac, nf, FLUID, "drag factor");
  }
  a->group = ISPH_MODEL_SPS;
  if (s->with_sps) {
    TAKE(s->nut, nf, FLUID, "SPS eddy viscosity");
    TAKE(s->tau, 3 * (long)nf, FLUID, "SPS stress");
  }
  a->group = ISPH_MODEL_CORE;
  TAKE(s->us, n, ALL, "u*");
  TAKE(s->vs, n, ALL, "v*");
  TAKE(s->phi, n, ALL, "kernel sum");
  TAKE(s->divr, n, ALL, "position divergence");
  TAKE(s->ax, nf, FLUID, "acceleration x");
  TAKE(s->ay, nf, FLUID, "acceleration y");
  /* the wall ghosts' sums of the compact PPE (ppe.c) and its corrector
   * (pgrad.c): the exact projection solves wall pressures instead */
  if (!exact) {
    TAKE(s->hwx, nf, FLUID, "PPE wall term x");
    TAKE(s->hwy, nf, FLUID, "PPE wall term y");
    TAKE(s->gw, 4 * (long)nf, FLUID, "wall pressure-gradient tensor");
  }
  TAKE(s->swx, nf, FLUID, "wall kernel-gradient sum x");
  TAKE(s->swy, nf, FLUID, "wall kernel-gradient sum y");
  if (exact) TAKE(s->rhs, n, ALL, "PPE right-hand side");
  else TAKE(s->rhs, nf, FLUID, "PPE right-hand side");
  if (exact) {
    TAKE(s->pact, n, ALL, "projection unknowns");
    TAKE(s->psx, n, ALL, "projection kernel-gradient sum x");
    TAKE(s->psy, n, ALL, "projection kernel-gradient sum y");
    TAKE(s->pdiag, n, ALL, "projection diagonal");
    TAKE(s->pvol, n, ALL, "projection volumes");
  }
  TAKE(s->gpx, nf, FLUID, "pressure gradient x");
  TAKE(s->gpy, nf, FLUID, "pressure gradient y");
  a->group = ISPH_MODEL_KGC; /* pgrad.c's operator: the compact projection's corrector */
  if (!exact && s->prm.pressure_gradient == ISPH_PGRAD_DIFFERENCE_KGC)
    TAKE(s->kgc, 4 * (long)nf, FLUID, "kernel-gradient correction");
  a->group = ISPH_MODEL_IMPLICIT_FS;
  if (s->prm.free_surface == ISPH_FS_IMPLICIT) TAKE(s->fsv, 3 * (long)nf, FLUID, "implicit free-surface completion");
  a->group = ISPH_MODEL_POROUS;
  if (s->prm.free_surface == ISPH_FS_IMPLICIT && s->with_porous)
    TAKE(s->fsg, 3 * (long)nf, FLUID, "porous free-surface completion");
  a->group = ISPH_MODEL_CORE;
  TAKE(s->pgx, np, ISPH_SIZED_PAIRS, "pair kernel gradient x");
  TAKE(s->pgy, np, ISPH_SIZED_PAIRS, "pair kernel gradient y");
  TAKE(s->plf, np, ISPH_SIZED_PAIRS, "pair Laplacian factor");
  TAKE(s->mat, np, ISPH_SIZED_PAIRS, "PPE matrix values");
  a->sized = ALL;
  st = isph_cg_carve(&s->cg, a, n, err);
  if (st) return st;
  /* the multigrid hierarchy: the compact PPE's (nf rows), or that of the
   * exact projection's surrogate (n rows, projection_pc.c) */
  a->group = ISPH_MODEL_AMG;
  a->sized = exact ? ALL : FLUID;
  if (s->prm.preconditioner == ISPH_PRECOND_AMG)
    st = isph_amg_carve(&s->amg, a, exact ? n : nf, np, s->prm.amg_strength, err);
  if (st == ISPH_OK && s->prm.preconditioner == ISPH_PRECOND_AMG && exact)
    st = isph_amg_carve_coupled(&s->amg, a, n, err);
  a->group = ISPH_MODEL_CORE;
  if (st) return st;
  st = isph_grid_carve(&s->grid, a, n, s->cap_pool, err);
  if (st) return st;
  isph_grid_walls(&s->grid, nf, exact ? ISPH_GRID_WALL_ROWS_WET : ISPH_GRID_WALL_ROWS_FLUID, np);
  return ISPH_OK;
}

/* Particles within the search radius R of a particle at the spacing dx of
 * the lattice, on average: pi (R / dx)^2, 22.9 for the Wendland kernel at
 * h/dx = 1.3 with shift.max = 0.05 (R = 2.7 dx; the square lattice itself
 * has 21 points within it, a disordered set about this many). */
static double mean_neighbours(isph_real radius, isph_real dx) {
  const double q = (double)radius / (double)dx;
  return (double)ISPH_PI * q * q;
}

/* The neighbour pool: capacity.neighbours entries per fluid particle and
 * capacity.wall_neighbours per wall particle, where 0 means from the kernel:
 * mean_neighbours plus ISPH_NEIGHBOURS_HEADROOM percent for a fluid particle
 * (28 at the defaults; the fluid rows took 1.055 mean_neighbours at most, a
 * strained drop), and a third of that for a wall particle whose row holds
 * itself and its fluid neighbours (the compact projection: the walls'
 * Shepard sums, walls.c; 4.7 per particle of a channel's three layers all
 * wet), two thirds where it holds every neighbour of a wall with a fluid one
 * (the exact projection's wall unknowns: 13.3 per particle there). The fluid rows come
 * first, so a pair cache of the fluid rows' capacity covers them (the compact
 * projection reads no pair of a wall row); the exact projection's covers
 * the wall rows as well. Sized per row kind, not per particle at the
 * longest row: the dam break needs at most 22.5 entries per fluid particle
 * and 5.6 per wall particle, where 40 per particle of either kind had been
 * carved (tests/measured/memory.md). */
static void capacities(isph_sim *s, isph_real radius) {
  const isph_params *p = &s->prm;
  const long nw = s->n - s->n_fluid;
  const int exact = p->projection == ISPH_PROJ_EXACT;
  const double mean = mean_neighbours(radius, p->dx) * (100 + ISPH_NEIGHBOURS_HEADROOM) / 100;
  s->row_fluid = p->neighbours > 0 ? p->neighbours : (int)mean + ((double)(int)mean < mean);
  s->row_wall = p->wall_neighbours > 0 ? p->wall_neighbours : (s->row_fluid * (exact ? 2 : 1) + 2) / 3;
  s->cap_pool = (long)s->n_fluid * s->row_fluid + nw * s->row_wall;
  s->cap_pairs = exact ? s->cap_pool : (long)s->n_fluid * s->row_fluid;
}

/* Grid search radius: the kernel support plus a skin covering the shifting of
 * both particles of a pair, done after the neighbour search (step.c). */
static isph_real search_radius(const isph_params *p, const isph_kernel *k) {
  return k->support + 2 * p->shift_max * p->dx;
}

static isph_status setup(isph_sim *s, const isph_params *prm, isph_error *err) {
  int nw;
  isph_status st;
  isph_real lo[2], hi[2];
  memset(s, 0, sizeof *s);
  s->prm = *prm;
  s->with_c = ISPH_WITH_MULTIFLUID && prm->n_scalar > 0;
  s->with_sps = ISPH_WITH_SPS && prm->sps;
  s->with_porous = ISPH_WITH_POROUS && prm->n_porous > 0;
  st = isph_sim_count(prm, &s->n_fluid, &nw, err);
  if (st) return st;
  s->n = s->n_fluid + nw;
  isph_kernel_init(&s->kern, (isph_kernel_kind)prm->kernel, isph_params_h(prm));
  capacities(s, search_radius(prm, &s->kern));
  lo[0] = prm->domain[0];
  lo[1] = prm->domain[1];
  hi[0] = prm->domain[2];
  hi[1] = prm->domain[3];
  return isph_grid_setup(&s->grid, lo, hi, search_radius(prm, &s->kern), prm->periodic, err);
}

/* The arena's pieces in order: the simulation record, then its arrays. In a
 * counting arena the record is *counting (the caller's), set up all the same. */
static isph_status build(isph_arena *a, isph_sim *counting, const isph_params *prm, isph_sim **out,
                         isph_error *err) {
  void *record;
  isph_status st = isph_arena_take(a, &record, 1, sizeof(isph_sim), "simulation record", "the scene size", err);
  if (st) return st;
  *out = record ? (isph_sim *)record : counting;
  st = setup(*out, prm, err);
  if (st) return st;
  return carve(*out, a, err);
}

/* The models of isph_plan, in the order of isph_model. */
static const struct {
  const char *name, *macro;
  int built;
} model_info[] = {{"single-fluid ISPH core", "", 1},
              {"pressure gradient G2+KGC", "", 1},
              {"implicit free surface", "", 1},
              {"AMG preconditioner", "", 1},
              {"two fluids (concentration)", "ISPH_WITH_MULTIFLUID", ISPH_WITH_MULTIFLUID},
              {"SPS turbulence", "ISPH_WITH_SPS", ISPH_WITH_SPS},
              {"porous media", "ISPH_WITH_POROUS", ISPH_WITH_POROUS}};
ISPH_STATIC_ASSERT(sizeof model_info / sizeof model_info[0] == ISPH_MODEL_COUNT, models_count);
/* the arena's sizing tags are the plan's */
ISPH_STATIC_ASSERT((int)ISPH_SIZED_COUNT == (int)ISPH_PLAN_SIZINGS && (int)ISPH_SIZED_POOL == (int)ISPH_PLAN_POOL &&
                       (int)ISPH_SIZED_PAIRS == (int)ISPH_PLAN_PAIRS && (int)ISPH_SIZED_FLUID == (int)ISPH_PLAN_FLUID &&
                       (int)ISPH_SIZED_WALLS == (int)ISPH_PLAN_WALLS && (int)ISPH_SIZED_CELLS == (int)ISPH_PLAN_CELLS &&
                       (int)ISPH_SIZED_PARTICLES == (int)ISPH_PLAN_PARTICLES,
                   sizings);

isph_status isph_sim_plan(const isph_params *prm, isph_plan *plan, isph_error *err) {
  static isph_sim counting; /* large struct: not on a small stack */
  isph_arena_record records[ISPH_PLAN_MAX];
  isph_arena a;
  isph_sim *s;
  isph_status st;
  int k;
  memset(plan, 0, sizeof *plan);
  isph_arena_init(&a, NULL, 0, err);
  a.records = records;
  a.max_records = ISPH_PLAN_MAX;
  st = build(&a, &counting, prm, &s, err);
  if (st) return st;
  plan->n_fluid = s->n_fluid;
  plan->n_wall = s->n - s->n_fluid;
  plan->total = a.used;
  plan->snapshot = isph_state_snapshot_bytes(s);
  for (k = 0; k < ISPH_MODEL_COUNT; k++) {
    plan->model[k].name = model_info[k].name;
    plan->model[k].macro = model_info[k].macro;
    plan->model[k].built = model_info[k].built;
  }
  plan->narrays = a.nrecords;
  for (k = 0; k < a.nrecords; k++) {
    plan->array[k].what = records[k].what;
    plan->array[k].bytes = records[k].bytes;
    plan->array[k].model = (isph_model)records[k].group;
    plan->array[k].sized = (isph_plan_sizing)records[k].sized;
    plan->model[records[k].group].bytes += records[k].bytes;
    plan->sized[records[k].sized] += records[k].bytes;
  }
  plan->row_fluid = s->row_fluid;
  plan->row_wall = s->row_wall;
  plan->mean_neighbours = mean_neighbours(s->grid.radius, prm->dx);
  plan->pool = s->cap_pool;
  plan->pairs = s->cap_pairs;
  plan->wall_rows_wet = s->grid.wall_rows == ISPH_GRID_WALL_ROWS_WET;
  return ISPH_OK;
}

isph_status isph_sim_bytes(const isph_params *prm, size_t *bytes, isph_error *err) {
  static isph_sim counting; /* large struct: not on a small stack */
  isph_arena a;
  isph_sim *s;
  isph_status st;
  isph_arena_init(&a, NULL, 0, err);
  st = build(&a, &counting, prm, &s, err);
  *bytes = a.used;
  return st;
}

/* Sums over a full lattice of spacing dx around a particle (the particle's
 * own term only in phi), the references of an interior particle:
 *  divr = -sum_j dx^2 r_ij . grad W_ij: the position divergence, 2 for an exact
 *         quadrature; Wendland at h/dx = 1.3 gives 1.948 (kernel tests), so the
 *         Laplacians built on F_ij are 2.7 % weak on the particle lattice unless
 *         scaled by 2/divr (sim.lap_scale);
 *  phi  = sum_j dx^2 W_ij: the kernel sum, the volume source's reference;
 *  quad = -sum_j dx^2 (r_ij . grad W_ij) r_ij^2 / (r_ij^2 + eps^2): what the
 *         Morris Laplacian 2 sum_j V_j (f_i - f_j) F_ij actually sees for the
 *         quadratic f = r^2 (2 when exact). F_ij carries the eps^2 regulariser
 *         and lap_scale = 2 / divr does not, so the scaled Laplacian is
 *         quad / divr = 0.9885 of exact (Wendland, h/dx = 1.3): the viscous
 *         term 1.2 % weak at every resolution, a floor under the Poiseuille
 *         error (1.46 % at 40 across, slope 0.5). sim.visc_scale = divr / quad
 *         removes it from the viscous term (predict.c). */
typedef struct lattice_sums {
  isph_real divr, phi, quad;
} lattice_sums;

static lattice_sums full_lattice(const isph_kernel *k, isph_real dx) {
  int reach = (int)(k->support / dx) + 1, i, j;
  isph_real eps2 = ISPH_R(0.01) * k->h * k->h;
  lattice_sums a = {0, 0, 0};
  for (j = -reach; j <= reach; j++)
    for (i = -reach; i <= reach; i++) {
      isph_real rx = (isph_real)i * dx, ry = (isph_real)j * dx, r2 = rx * rx + ry * ry, r = isph_sqrt(r2);
      a.phi += dx * dx * isph_kernel_w(k, r);
      if (i == 0 && j == 0) continue;
      a.divr -= dx * dx * isph_kernel_f(k, r) * r2;
      a.quad -= dx * dx * isph_kernel_f(k, r) * r2 * r2 / (r2 + eps2);
    }
  return a;
}

isph_status isph_sim_init(isph_sim **out, const isph_params *prm, void *buf, size_t bytes, isph_error *err) {
  isph_arena a;
  isph_sim *s;
  lattice_sums full;
  isph_status st;
  if (!out || !prm || !buf) return isph_error_set(err, ISPH_E_ARG, "isph_sim_init: NULL simulation, parameters or buffer");
  *out = NULL;
  st = isph_arena_init(&a, buf, bytes, err);
  if (!st) st = build(&a, NULL, prm, &s, err);
  if (st) return st;
  isph_scene_lay_out(s);
  full = full_lattice(&s->kern, prm->dx);
  s->lap_scale = 2 / full.divr;
  s->visc_scale = full.divr / full.quad;
  s->phi_full = full.phi;
  s->dt = 0;
  *out = s;
  return ISPH_OK;
}

void isph_sim_view(const isph_sim *s, isph_view *v) {
  v->t = s->t;
  v->dt = s->dt;
  v->step = s->step;
  v->n = s->n;
  v->n_fluid = s->n_fluid;
  v->x = s->x;
  v->y = s->y;
  v->u = s->u;
  v->v = s->v;
  v->p = s->p;
  v->rho = s->rho;
  v->m = s->m;
  v->kind = s->kind;
  v->surface = s->surface;
  v->c = s->c;
  v->ax = s->ax;
  v->ay = s->ay;
  v->gpx = s->gpx;
  v->gpy = s->gpy;
  v->stats = &s->stats;
  v->prm = &s->prm;
  v->neighbours = s->grid.n == s->n ? s->grid.row[s->grid.n] : 0;
  v->neighbour_pool = s->grid.cap_neighbours;
  v->row_fluid = s->row_fluid;
  v->row_wall = s->row_wall;
}
