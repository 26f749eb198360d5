/* Everything a case file can say, in SI units, and how a case is read: the
 * parameters, the enumerated choices, reading and checking a case (the key
 * table that drives the reader, with the names, defaults, ranges, units and
 * help of every key, is private: src/keys.c). */
#ifndef ISPH_PARAMS_H
#define ISPH_PARAMS_H

#include <stddef.h>

#include "isph/real.h"
#include "isph/status.h"

/* The enumerated keys of a case file. Each enumeration ends with its COUNT;
 * the case-file names of the values and a description of each are in one
 * table per enumeration (src/keys.c), checked at compile time against
 * COUNT: isph_params_choice gives them. */

typedef enum isph_kernel_kind { /* kernel */
  ISPH_KERNEL_WENDLAND_C2 = 0, /* sigma (1 - q/2)^4 (2q + 1), support 2h, sigma = 7/(4 pi h^2) */
  ISPH_KERNEL_CUBIC = 1,       /* Monaghan 1992 cubic spline, support 2h, sigma = 10/(7 pi h^2) */
  ISPH_KERNEL_QUINTIC = 2,     /* Morris 1997 quintic spline, support 3h, sigma = 7/(478 pi h^2) */
  ISPH_KERNEL_COUNT
} isph_kernel_kind;

typedef enum isph_preconditioner { /* solver.preconditioner */
  ISPH_PRECOND_JACOBI = 0, /* M = diag(A) */
  ISPH_PRECOND_SSOR = 1,   /* symmetric successive over-relaxation, factor solver.ssor_omega */
  ISPH_PRECOND_AMG = 2,    /* smoothed-aggregation multigrid V-cycle (src/amg.h), solver.amg_strength */
  ISPH_PRECOND_COUNT
} isph_preconditioner;

typedef enum isph_fs_mode { /* solver.free_surface */
  ISPH_FS_IMPLICIT = 0, /* virtual linear-pressure completion of truncated supports (pairs.c) */
  ISPH_FS_EXPLICIT = 1, /* detection by position divergence, P = 0 eliminated (ppe.c) */
  ISPH_FS_NONE = 2,     /* closed or periodic box: pressure fixed by zero mean */
  ISPH_FS_COUNT
} isph_fs_mode;

typedef enum isph_pgrad_kind { /* solver.pressure_gradient */
  ISPH_PGRAD_DIFFERENCE = 0, /* G2: -(1/rho_i) sum V_j (P_j - P_i) grad W_ij */
  ISPH_PGRAD_SYMMETRIC = 1,  /* G1: -sum m_j (P_i/rho_i^2 + P_j/rho_j^2) grad W_ij */
  ISPH_PGRAD_DIFFERENCE_KGC = 2, /* G2 with the kernel-gradient correction L_i */
  ISPH_PGRAD_SUM = 3,           /* G3: -sum m_j (P_i + P_j) / (rho_i rho_j) grad W_ij (Grenier et al. 2009) */
  ISPH_PGRAD_HU_ADAMS = 4,      /* G5: -(1/m_i) sum (V_i^2 + V_j^2) Pt_ij grad W_ij (Hu & Adams 2009) */
  ISPH_PGRAD_DENSITY_WEIGHTED = 5, /* G6: G5 with porosity, the paper's operator (pgrad.c) */
  ISPH_PGRAD_COUNT
} isph_pgrad_kind;

typedef enum isph_projection_kind { /* solver.projection */
  ISPH_PROJ_COMPACT = 0, /* compact Laplacian PPE (ppe.c) with the gradient operator of pgrad.c */
  ISPH_PROJ_EXACT = 1,   /* PPE from the divergence and its adjoint gradient (projection.c) */
  ISPH_PROJ_COUNT
} isph_projection_kind;

/* Permeability law of the porous zones (seed eq. 3; Kozeny-Carman and Ergun
 * have eta^3 where the seed prints eta^2: both are offered). */
typedef enum isph_permeability_law { /* porous.permeability */
  ISPH_PERM_SEED = 0,          /* K = eta^2 d50^2 / (alpha (1 - eta)^2), as the seed prints it */
  ISPH_PERM_KOZENY_CARMAN = 1, /* K = eta^3 d50^2 / (alpha (1 - eta)^2) (Kozeny-Carman / Ergun) */
  ISPH_PERM_COUNT
} isph_permeability_law;

typedef enum isph_drag_mode { /* porous.drag: the drag across a zone's edge */
  ISPH_DRAG_POINTWISE = 0, /* from the smoothed porosity at the particle */
  ISPH_DRAG_BLENDED = 1,   /* the zone's drag times its indicator f = (1 - eta) / (1 - eta_k) */
  ISPH_DRAG_COUNT
} isph_drag_mode;

typedef enum isph_init_flow { /* init.flow */
  ISPH_INIT_REST = 0,
  ISPH_INIT_TAYLOR_GREEN = 1, /* u = -U cos 2pi x/L sin 2pi y/L, v = U sin 2pi x/L cos 2pi y/L, L the domain width */
  ISPH_INIT_STRAIN = 2,       /* u = -U (x - xc) / R, v = U (y - yc) / R about disc.1 */
  ISPH_INIT_COUNT
} isph_init_flow;

typedef enum isph_png_field { /* output.png_field */
  ISPH_PNG_PRESSURE = 0,
  ISPH_PNG_SPEED = 1,
  ISPH_PNG_CONCENTRATION = 2, /* 0..1; 0 in one-fluid scenes */
  ISPH_PNG_VELOCITY_X = 3,
  ISPH_PNG_VELOCITY_Y = 4,
  ISPH_PNG_FIELD_COUNT
} isph_png_field;

typedef enum isph_png_extent { /* output.png_extent: what the PNG frames show (src/frame.h) */
  ISPH_PNG_EXTENT_SCENE = 0,  /* the walls' and the fluid's extent (the domain in a scene without walls) */
  ISPH_PNG_EXTENT_DOMAIN = 1,
  ISPH_PNG_EXTENT_COUNT
} isph_png_extent;

typedef enum isph_png_map { /* output.png_map: the colour map of the PNG frames */
  ISPH_PNG_MAP_AUTO = 0,       /* diverging for the velocity components and a closed box's pressure */
  ISPH_PNG_MAP_SEQUENTIAL = 1, /* viridis */
  ISPH_PNG_MAP_DIVERGING = 2,  /* cool-warm, symmetric about 0 */
  ISPH_PNG_MAP_COUNT
} isph_png_map;

/* The enumerated keys, for isph_params_choice. */
typedef enum isph_choice {
  ISPH_CHOICE_KERNEL,
  ISPH_CHOICE_PRECONDITIONER,
  ISPH_CHOICE_FREE_SURFACE,
  ISPH_CHOICE_PRESSURE_GRADIENT,
  ISPH_CHOICE_PERMEABILITY,
  ISPH_CHOICE_POROUS_DRAG,
  ISPH_CHOICE_INIT_FLOW,
  ISPH_CHOICE_PNG_FIELD,
  ISPH_CHOICE_PROJECTION,
  ISPH_CHOICE_PNG_EXTENT,
  ISPH_CHOICE_PNG_MAP,
  ISPH_CHOICE_COUNT
} isph_choice;

/* Components of a porous.N entry. */
#define ISPH_POROUS_NCOMP 7 /* x0 y0 x1 y1 [m], porosity [-], d50 [m], alpha [-] */

typedef struct isph_params {
  /* domain and resolution */
  isph_real domain[4];  /* x0 y0 x1 y1 [m]: particles must stay inside */
  int periodic[2];      /* x, y wrap */
  isph_real dx;         /* initial particle spacing [m] */
  int kernel;           /* isph_kernel_kind (stored as int, as the case reader writes it) */
  isph_real h_over_dx;  /* smoothing length / spacing [-] */
  /* fluid */
  isph_real rho;        /* density [kg/m^3] */
  isph_real nu;         /* kinematic viscosity [m^2/s] */
  isph_real gravity[2]; /* [m/s^2] */
  isph_real body_force[2]; /* extra body acceleration on fluid [m/s^2] */
  /* time */
  isph_real t_end;        /* [s] */
  isph_real output_every; /* [s] between frames, 0: first and last only */
  int max_steps;          /* hard stop on the step count, 0: none */
  isph_real cfl;          /* dt <= cfl h / max|u| */
  isph_real visc_factor;  /* dt <= visc_factor h^2 / nu */
  isph_real force_factor; /* dt <= force_factor sqrt(h / max|a|) */
  isph_real pressure_factor; /* dt <= pressure_factor h / sqrt(max|P| / rho) */
  isph_real dt_max, dt_min; /* [s] bounds; below dt_min the run stops */
  isph_real settle;         /* [s] start-up settling: velocities damped while t < settle (step.c) */
  /* pressure */
  isph_real cg_tolerance; /* relative residual */
  int cg_max_iterations;
  int preconditioner;     /* isph_preconditioner */
  isph_real ssor_omega;   /* SSOR relaxation factor, in (0, 2) */
  isph_real amg_strength; /* AMG strength threshold theta */
  int free_surface;       /* isph_fs_mode */
  isph_real fs_threshold; /* div r below this: free surface (2D: 1.5) */
  isph_real fs_implicit_limit; /* implicit completion applied where div r < this */
  int pressure_gradient;  /* isph_pgrad_kind */
  isph_real volume_relaxation; /* gamma of the volume (density-invariance) source term */
  int projection;         /* isph_projection_kind */
  isph_real stabilisation; /* eps of the compact Laplacian added to the exact projection's D G */
  int min_fluid_neighbours; /* a fluid particle with fewer fluid neighbours is a drop: P = 0 */
  /* shifting (Lind et al. 2012; Skillen et al. 2013 D = A h |u| dt) */
  int shifting;           /* on/off */
  isph_real shift_coef;   /* A [-] */
  isph_real shift_max;    /* cap of |dr| per step, in units of dx */
  isph_real shift_rest;   /* D0 / h^2: a velocity-independent part of D (Lind et al. 2012 use 0.5) */
  int shift_correct_u;    /* Taylor-correct the velocity after the shift (Xu et al. 2009 eq. 34) */
  int shift_energy_bound; /* scale the velocity corrections so that together they add no kinetic energy */
  int shift_keep_centre;  /* take the mass-weighted mean out of the shifts (no work against gravity) */
  /* particles that leave (spray.c) */
  isph_real max_out_fraction; /* the run stops once the mass taken out passes this fraction */
  isph_real max_jump;         /* a particle moving more than this many kernel supports in a step is taken out */
  /* geometry */
  isph_real fluid[ISPH_MAX_RECTS][4]; /* x0 y0 x1 y1 [m] filled with fluid */
  int n_fluid;
  isph_real disc[ISPH_MAX_RECTS][3]; /* xc yc R [m]: discs filled with fluid (a drop) */
  int n_disc;
  isph_real wall[ISPH_MAX_RECTS][4]; /* solid rectangles filled with wall particles */
  int n_wall;
  isph_real probe[ISPH_MAX_PROBES][2]; /* pressure probes x y [m] */
  int n_probe;
  isph_real gauge[ISPH_MAX_PROBES][1]; /* water-level gauges at x [m] */
  int n_gauge;
  /* scalar transport: concentration C in [0, 1], rho = rho + (scalar_rho - rho) C */
  isph_real scalar_rho;     /* density of the fluid at C = 1 [kg/m^3] */
  isph_real scalar_width;   /* width of the initial C ramp across region edges [m] (0: a step) */
  isph_real diffusivity;    /* molecular diffusivity Gamma [m^2/s] */
  isph_real schmidt_t;      /* turbulent Schmidt number: eddy diffusivity nu_t / Sc_t */
  isph_real scalar[ISPH_MAX_RECTS][4]; /* x0 y0 x1 y1: C = 1 inside at t = 0 */
  int n_scalar;
  /* porous zones (seed eqs. 1a, 1b, 3): x0 y0 x1 y1 porosity d50 alpha */
  isph_real porous[ISPH_MAX_RECTS][ISPH_POROUS_NCOMP];
  int n_porous;
  isph_real porous_width;   /* width of the porosity transition across a zone's edge, in h */
  int permeability;         /* isph_permeability_law */
  int forchheimer;          /* on/off: the quadratic (Forchheimer) part of the drag */
  int porous_drag;          /* isph_drag_mode */
  /* SPS turbulence (Smagorinsky; seed eqs. 4-7) */
  int sps;                  /* on/off */
  isph_real sps_cs, sps_cv, sps_ce;
  /* initial state */
  int init_flow;           /* isph_init_flow */
  isph_real init_speed;    /* U [m/s] for init_flow */
  /* capacities */
  int neighbours;          /* neighbour-pool entries per fluid particle (mean); 0: from the kernel (sim.c) */
  int wall_neighbours;     /* neighbour-pool entries per wall particle (mean); 0: from the fluid's (sim.c) */
  /* output */
  int png_width;           /* PNG snapshot width [pixels]; height from the extent shown */
  int png_field;           /* isph_png_field */
  int png_labels;          /* axes, time and step, colour bar with numbers (src/frame.h); 0: the bare picture */
  int png_extent;          /* isph_png_extent */
  int png_map;             /* isph_png_map */
  isph_real png_range[2];  /* colour range lo hi [field's unit]; lo == hi: each frame's (src/frame.h) */
  int animation;           /* DIR/animation.png (APNG of the PNG frames) at the end of a run */
  isph_real animation_delay; /* [s] each frame of the animation is shown */
} isph_params;

/* ---- reading a case (src/case.c) -------------------------------------------- */

/* Keys of a case file that are set once; the numbered ones (fluid, disc,
 * wall, scalar, porous: ISPH_MAX_RECTS entries each; probe, gauge:
 * ISPH_MAX_PROBES each) add one slot per entry (src/keys.c checks its table
 * against this count at compile time). */
#define ISPH_PARAMS_SINGLE_KEYS 66
/* Ints of the line table isph_params_load fills: the line of each key. */
#define ISPH_PARAMS_LINES (ISPH_PARAMS_SINGLE_KEYS + 5 * ISPH_MAX_RECTS + 2 * ISPH_MAX_PROBES)

/* Defaults into p. */
void isph_params_defaults(isph_params *p);
/* Read a case into p: the defaults, then text[0..len) (the case file named
 * `file`: the syntax of src/casefile.h), then each "KEY=VALUE" of sets[0..nsets)
 * (the command line's --set), then isph_params_check. lines (ISPH_PARAMS_LINES
 * ints, caller-owned) receives the line each key was set on. ISPH_E_INPUT with
 * the file and line, or "--set" and the override, of the first error. */
isph_status isph_params_load(isph_params *p, int *lines, const char *text, size_t len, const char *file,
                             const char *const *sets, int nsets, isph_error *err);
/* Checks that need several keys (fluid inside the domain, h resolution vs
 * periodic box, ...): ISPH_E_INPUT naming the keys, at the line of the last
 * of them the file set (lines as isph_params_load fills it; NULL: line 0). */
isph_status isph_params_check(const isph_params *p, const char *file, const int *lines, isph_error *err);
/* Every key with its default, unit, range and help, as a valid case file
 * (isph --print-defaults), to the named sink. ISPH_E_IO on failure. */
isph_status isph_params_write_defaults(const char *sink, isph_error *err);
/* The case-file name of value `value` of an enumerated key ("explicit" for
 * ISPH_CHOICE_FREE_SURFACE, ISPH_FS_EXPLICIT), "unknown" out of range. */
const char *isph_params_choice(isph_choice key, int value);
/* A one-line description of that value ("explicit (P = 0 rows)"), for
 * isph info; "unknown" out of range. */
const char *isph_params_choice_text(isph_choice key, int value);
/* Smoothing length h = h_over_dx * dx. */
isph_real isph_params_h(const isph_params *p);

#endif
