/* The simulation's insides (the struct behind the opaque isph_sim of
 * isph/sim.h): particles as a structure of arrays carved from the one
 * caller-supplied arena, the neighbour grid, the PPE matrix and the solver
 * state. Fluid particles come first (indices 0 .. n_fluid-1), wall particles
 * after them, so the PPE has exactly the fluid rows. */
#ifndef ISPH_SIMDATA_H
#define ISPH_SIMDATA_H

#include "arena.h"
#include "cg.h"
#include "grid.h"
#include "isph/sim.h"
#include "kernel.h"

/* What bound the last time step (dtctl.c). */
typedef struct isph_dt_info {
  int limit;          /* ISPH_DT_LIMIT_* (physics.h) */
  isph_real value;    /* the limit's value [s] */
  isph_real taken;    /* the step: the limit, or less to land on an output time [s] */
  double landing;     /* the output time (or time.end) it was shortened for by 0.1 % or more, else -1 */
  isph_real speed;    /* max |u| of the fluid (the seepage speed in porous zones) [m/s] */
  isph_real accel;    /* max |a| (gravity and body force before the first step) [m/s^2] */
} isph_dt_info;

struct isph_sim {
  isph_params prm;
  isph_kernel kern;
  isph_grid grid;
  int n;       /* particles */
  int n_fluid; /* the first n_fluid are fluid */
  /* the models whose arrays the scene carves (the case uses them and the build has them: sim.c) */
  int with_c;      /* concentration c: scalar.N regions */
  int with_sps;    /* SPS nut, tau: sps.enabled */
  int with_porous; /* porosity eta, drag factors dfac: porous.N zones */
  /* neighbour capacities (sim.c): entries per fluid and per wall particle
   * (capacity.neighbours, capacity.wall_neighbours, or from the kernel), the
   * pool of both, and the pair cache: the fluid rows (the compact projection
   * reads no pair of a wall row) or, with the exact projection, the pool */
  int row_fluid, row_wall;
  long cap_pool;
  long cap_pairs;
  /* particle state (what a restart needs) */
  isph_real *x, *y;   /* position [m] */
  isph_real *u, *v;   /* velocity [m/s] */
  isph_real *p;       /* pressure [Pa] (warm start of the next solve) */
  isph_real *rho;     /* density [kg/m^3] */
  isph_real *m;       /* mass per unit depth [kg/m] */
  unsigned char *kind;    /* ISPH_KIND_* */
  unsigned char *surface; /* 1 on the free surface (detection by div r) */
  isph_real *depth;       /* [n - n_fluid] wall particles: distance to the wall's fluid-side face [m] */
  isph_real *c;           /* concentration [-], carved when the scene has scalar.N regions */
  isph_real *nut;         /* SPS eddy viscosity [m^2/s], carved when sps.enabled */
  isph_real *tau;         /* SPS stress / rho, 3 per fluid particle: xx xy yy [m^2/s^2] */
  isph_real *eta;         /* porosity [-] at the particle (walls 1), carved when the scene has porous.N
                           * zones; a function of position (porous.c), so not part of the state */
  isph_real *dfac;        /* [n_fluid] semi-implicit drag factor 1 / (1 + dt c_i) of the step [-] */
  /* work arrays, recomputed every step */
  isph_real *us, *vs;   /* intermediate velocity u* */
  isph_real *ax, *ay;   /* fluid acceleration of the last step [m/s^2] */
  isph_real *phi;       /* kernel sum sum_j V_j W_ij [-] */
  isph_real *divr;      /* position divergence -sum_j V_j r_ij . grad W_ij [-] */
  /* wall terms (pairs.c), with dr_w = r_w - r_i over the wall neighbours w of i: */
  isph_real *hwx, *hwy; /* H_i = sum_w -2 V_w F_iw dr_w (PPE Neumann term) */
  isph_real *gw;        /* G_i = sum_w V_w grad_i W_iw (x) dr_w, 4 per particle: xx xy yx yy;
                         * hwx, hwy and gw carved for the compact projection only */
  isph_real *swx, *swy; /* S_i = sum_w V_w grad_i W_iw */
  isph_real *gpx, *gpy; /* pressure gradient of the last step [Pa/m] (state: restarts need it) */
  isph_real *kgc;       /* L_i = [sum_j V_j grad_i W_ij (x) (r_j - r_i)]^-1, 4 per fluid particle
                         * (Bonet & Lok 1999), carved for difference_kgc with the compact projection only */
  isph_real *fsv;       /* implicit free surface: the virtual part of a truncated support, 3 per fluid
                         * particle: M_i / delta_i (PPE) and (B_full - B_i) n_i / delta_i (gradient),
                         * pairs.c; carved for solver.free_surface = implicit only */
  isph_real *fsg;       /* implicit free surface in a porous scene: gravity's part of the virtual
                         * neighbours' reduced steps, 3 per fluid particle: g . m_i (PPE) and
                         * (B_full - B_i) g (gradient), pairs.c; carved there only */
  isph_real *rhs;       /* PPE right-hand side ([n] with the exact projection) */
  unsigned char *pact;  /* [n] exact projection: the particle's pressure is an unknown */
  isph_real *psx, *psy; /* [n] exact projection: S_r = sum_k V_k grad W_rk over all neighbours */
  isph_real *pdiag;     /* [n] exact projection: diagonal of its operator */
  isph_real *pvol;      /* [n] exact projection: the volumes m / rho of the step */
  /* pair cache (one entry per neighbour-list entry of the rows it covers: cap_pairs) */
  isph_real *pgx, *pgy; /* grad_i W_ij */
  isph_real *plf;       /* (r_ij . grad_i W_ij) / (r_ij^2 + eps^2) <= 0 */
  isph_real *mat;       /* PPE matrix values */
  isph_cg_work cg;
  isph_amg amg; /* carved with solver.preconditioner = amg only (either projection) */
  /* time */
  double t;       /* [s] */
  isph_real dt;   /* last step [s] */
  long step;
  isph_real dt_flow; /* the step's dt without its viscous and diffusive limits, at least dt (dtctl.c) */
  double mass0; /* fluid mass the case lays out [kg/m]: spray.c's reference */
  isph_dt_info dtl;  /* what bound the last time step (dtctl.c), for the messages */
  isph_real phi_full; /* sum over a full lattice of dx^2 W: the volume source's reference */
  isph_real lap_scale; /* d / (div r of a full lattice): makes the SPH Laplacians exact for
                        * quadratic fields on the initial lattice (pairs.c scales F_ij by it) */
  isph_real visc_scale; /* divr / quad of the full lattice (sim.c): the part of the eps^2 regulariser
                         * of F_ij that lap_scale leaves in the viscous Laplacian (predict.c) */
  isph_stats stats;
};

/* Relative tolerance of "the time has reached T" (time.end, an output
 * time), as a fraction of T: a state read back from elsewhere may hold a
 * time a rounding short of it, and time.end and time.output_every are reals
 * of the build's precision, so in float k output_every and time.end differ
 * by roundings of up to about 1e-7 of them (3 x 0.1f is 7.5e-9 s short of
 * 0.3f): within it the output time takes time.end's place as the landing
 * point and the run ends there (a step of 1.9e-8 s to time.end blew a float
 * dam break up). The steps land on output times and time.end exactly
 * (isph_sim_next_landing). */
#if ISPH_REAL_FLOAT
#define ISPH_TIME_TOL 1e-6
#else
#define ISPH_TIME_TOL 1e-9
#endif

/* s->t has reached the time `when` (>= 0): t >= when, or short of it by less
 * than ISPH_TIME_TOL when. The test of time.end (isph_sim_finished). */
int isph_sim_reached(const isph_sim *s, double when);

/* s->t has reached the output time `when`: as isph_sim_reached, or short of
 * it by less than time.dt_min (no step could end on it). The test of the
 * frame schedule (loop.c) and of the landing points. */
int isph_sim_output_reached(const isph_sim *s, double when);

/* The output times are k time.output_every, k = 1, 2, ... (a product, not a
 * sum, so every run computes the same ones): the first that s->t has not
 * reached, or -1 without output times (time.output_every = 0, or more than
 * 1e15 of them before t). */
double isph_sim_next_output(const isph_sim *s);

/* Where the next step may end at most: the next output time, or time.end
 * when that comes first; an output time within ISPH_TIME_TOL of time.end
 * takes its place, and once time.end is reached (a program that steps on)
 * the next output time is (-1 without one: no landing point). The steps land
 * on it (dtctl.c), so the state at an output time is the same whether the run
 * stops there or goes on. */
double isph_sim_next_landing(const isph_sim *s);

/* The scene has porous zones and the porous model is compiled in. */
#define ISPH_SIM_POROUS(s) (ISPH_WITH_POROUS && (s)->eta != NULL)

/* Representative (bulk) volume V_j = m_j / (eta_j rho_j) of seed eq. (1b)
 * (the paper's "varying representative volume"), used in every kernel sum;
 * m_j / rho_j without porous
 * zones (the same bits as before porosity existed). */
static inline isph_real isph_sim_volume(const isph_sim *s, int j) {
  if (ISPH_SIM_POROUS(s)) return s->m[j] / (s->rho[j] * s->eta[j]);
  return s->m[j] / s->rho[j];
}

/* Mobility ratio mu_i = eta_i d_i of fluid particle i: the PPE coefficient
 * and the pressure correction are (mu_i / rho_i) grad P (seed eq. 1b with the
 * drag folded into the projection, porous.h); 1 without porous zones. */
static inline isph_real isph_sim_mobility(const isph_sim *s, int i) {
  if (ISPH_SIM_POROUS(s)) return s->eta[i] * s->dfac[i];
  return 1;
}

#endif
