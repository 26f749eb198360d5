/* The physics modules of one projection step, one file each, each stating
 * its equation and its source in its header comment (README "One time step"
 * and "Method"). They act on the particles of a simulation; step.c calls
 * them in order. */
#ifndef ISPH_PHYSICS_H
#define ISPH_PHYSICS_H

#include "simdata.h"

/* src/pairs.c: kernel gradients and Laplacian factors of every fluid row,
 * the kernel sum phi, the position divergence div r, the wall terms, and the
 * free-surface flags (div r < solver.fs_threshold). */
void isph_pairs_update(isph_sim *s);
/* src/pairs.c: the pressure gradient divided by rho_i that wall ghosts near
 * particle i continue, q_i = (u*.n) n / dt + (I - n n) grad P_prev / rho_i
 * with n = S_i / |S_i| (S_i = sum_w V_w grad_i W_iw points at the wall). */
void isph_pairs_wall_gradient(const isph_sim *s, int i, isph_real dt, isph_real *qx, isph_real *qy);
/* src/pairs.c: the implicit free surface completes particle i's support
 * (div r < solver.fs_implicit_limit): its virtual part (virtual_sums) and the
 * corrector's completed gradient (pgrad.c) both ask. */
int isph_pairs_completes(const isph_sim *s, int i);
/* src/pairs.c: the velocity divergence of the fluid field (u, v) at row i in
 * difference form, sum_j V_j (u_j - u_i) . grad_i W_ij over the fluid
 * neighbours (walls left out): div(u*) of the PPE (ppe.c) and div(u^{n+1})
 * of the diagnostics (diag.c). */
isph_real isph_pairs_divergence(const isph_sim *s, const isph_real *u, const isph_real *v, int i);

/* src/walls.c: wall velocities for the no-slip viscous term (Adami, Hu &
 * Adams 2012: u_w = 2 u_wall - sum_f u_f W_wf / sum_f W_wf, wall at rest). */
void isph_walls_extrapolate(isph_sim *s);
/* src/walls.c: wall pressures for output, from the step's own solve (after the PPE). */
void isph_walls_pressure(isph_sim *s);
/* src/walls.c: put fluid particles that entered a wall rectangle back on its
 * nearest face and remove their velocity into the wall; returns how many. */
int isph_walls_clamp(isph_sim *s);

/* src/shift.c: Fickian shifting (Lind et al. 2012) with the free-surface
 * tangential-only correction and a Taylor correction of the velocity. */
void isph_shift_apply(isph_sim *s, isph_real dt);

/* src/scalar.c: C += dt div(Gamma_eff grad C) (conservative Cleary &
 * Monaghan 1999 form), then rho = rho_1 + (rho_2 - rho_1) C. Nothing when the
 * scene has no scalar. */
void isph_scalar_diffuse(isph_sim *s, isph_real dt);

/* src/predict.c: u* = u + dt (g + f + nu lap u) (Morris et al. 1997 /
 * Lo & Shao 2002 laminar viscosity). */
void isph_predict(isph_sim *s, isph_real dt);

/* src/sps.c: Smagorinsky SPS stress (seed eqs. 4-7): nu_t and tau/rho from
 * the strain rate, then u* += dt (1/rho) div tau. Nothing unless sps.enabled. */
void isph_sps_apply(isph_sim *s, isph_real dt);

/* src/ppe.c: assemble the pressure Poisson equation in the neighbour pattern
 * (symmetric once each row is scaled by V_i: V_i a_ij = -2 V_i V_j kbar_ij F_ij)
 * and solve it by CG. */
isph_status isph_ppe_solve(isph_sim *s, isph_real dt, isph_error *err);
/* src/ppe.c: the row a failed solve is about: a non-finite value it was
 * handed (the first fluid particle with one, then the first non-finite
 * right-hand side), else the row with the largest CG residual; -1 if none.
 * *how says which. */
int isph_ppe_culprit(const isph_sim *s, const char **how);

/* src/projection.c: the exact projection's pressure (D G p = D u* / dt, G
 * the adjoint of D; walls' pressures solved too), and its acceleration -G p
 * into ax, ay. */
isph_status isph_projection_solve(isph_sim *s, isph_real dt, isph_error *err);
void isph_projection_accel(isph_sim *s);
/* src/projection_pc.c: the preconditioner of its CG (solver.preconditioner):
 * set up from the step's unknowns, pair factors and diagonal (the
 * surrogate's diagonal goes into the own slots of s->mat, its inverse into
 * s->cg.inv_diag), then z = M^-1 r. */
isph_status isph_projection_pc_setup(isph_sim *s, isph_error *err);
void isph_projection_pc_apply(isph_sim *s, const isph_real *r, isph_real *z);

/* src/pgrad.c: u^{n+1} = u* - dt grad(P)/rho with the chosen operator,
 * then x^{n+1} = x^n + dt u^{n+1} (u^{n+1} / eta in a porous zone). */
void isph_pgrad_correct_and_move(isph_sim *s, isph_real dt);
/* src/pgrad.c: the pressure acceleration -(grad P)_i / rho_i of every fluid
 * particle by the chosen operator, into ax, ay (for tests and diagnostics). */
void isph_pgrad_accel(const isph_sim *s, isph_real dt, isph_real *ax, isph_real *ay);

/* src/dtctl.c: the next time step, the smallest of isph_dt_shared_limit and
 * every fluid particle's isph_dt_limit, shortened to land in equal steps on
 * the next output time or time.end (isph_sim_next_landing): *land is that
 * time when the step ends on it (step.c then sets t to it exactly), else -1.
 * What bound it goes to s->dtl. ISPH_E_DT when it falls below time.dt_min,
 * naming the limit. */
isph_status isph_dt_next(isph_sim *s, isph_real *dt, double *land, isph_error *err);
/* src/dtctl.c: the limits every particle shares: time.dt_max, the viscous
 * visc_factor h^2 / nu, the diffusive visc_factor h^2 / Gamma (two-fluid
 * scenes), the force limit of |g + f|. */
isph_real isph_dt_shared_limit(const isph_sim *s);
/* src/dtctl.c: the limit of fluid particle i alone (at most time.dt_max):
 * cfl h / |u_i| (|u_i| / eta_i in a porous zone), visc_factor h^2 /
 * (nu + nu_t,i) with SPS, force_factor sqrt(h / |a_i|) after the first step
 * where |a_i| > |g + f|, pressure_factor h / sqrt(|P_i| / rho_i). */
isph_real isph_dt_limit(const isph_sim *s, int i);
/* The limits of isph_dt_next (s->dtl.limit). */
enum {
  ISPH_DT_LIMIT_DT_MAX,      /* time.dt_max */
  ISPH_DT_LIMIT_CFL,         /* time.cfl h / max|u| */
  ISPH_DT_LIMIT_SEEPAGE,     /* the same on the seepage speed |u| / eta of a porous zone */
  ISPH_DT_LIMIT_VISCOSITY,   /* time.visc_factor h^2 / fluid.nu */
  ISPH_DT_LIMIT_SPS,         /* time.visc_factor h^2 / (fluid.nu + nu_t) */
  ISPH_DT_LIMIT_DIFFUSIVITY, /* time.visc_factor h^2 / scalar.diffusivity */
  ISPH_DT_LIMIT_FORCE,       /* time.force_factor sqrt(h / max|a|) */
  ISPH_DT_LIMIT_PRESSURE,    /* time.pressure_factor h / sqrt(max|P| / rho) */
  ISPH_DT_LIMIT_COUNT
};
/* src/dtctl.c: "the step was bound by <the limit and its keys> = <its
 * value>: <what to change>" for the last isph_dt_next, into buf; the advice
 * for a time step below time.dt_min (blowup 0) or for a flow that blew up
 * (blowup 1: diag.c). */
void isph_dt_limit_text(const isph_sim *s, int blowup, char *buf, size_t n);
/* src/dtctl.c: the limit that bound the last isph_dt_next as a word of
 * series.csv's dt_limit column: dt_max, courant, seepage, viscous, sps,
 * diffusion, force, pressure_wave; with "+landing" when the step was
 * shortened by 0.1 % or more to land on an output time or time.end. */
const char *isph_dt_limit_word(const isph_sim *s);
/* src/dtctl.c: the fluid particle with the smallest isph_dt_limit, -1 when
 * the shared limit is smaller still (a particle with a non-finite speed or
 * pressure is named at once). */
int isph_dt_culprit(const isph_sim *s);

/* src/spray.c: take out the fluid particles that left the domain, turned
 * non-finite or jumped more than run.max_jump supports; returns how many. */
int isph_spray_remove(isph_sim *s, isph_real dt);

/* src/diag.c: divergence after projection, energies, mass; ISPH_E_NUMERIC on
 * a NaN or infinity (naming the particle and field). */
isph_status isph_diag_update(isph_sim *s, isph_error *err);
/* src/diag.c: the first particle of from .. to-1 with a non-finite position,
 * velocity or pressure, or -1. */
int isph_diag_first_nonfinite(const isph_sim *s, int from, int to);

/* src/step.c: one whole step, isph_step (isph/sim.h). */

#endif
