/* One projection step (Cummins & Rudman 1999, first order in time, with the
 * seed's eq. 1b in porous zones; README "One time step"):
 *
 *  0. porosity eta_i at the particles (porous scenes)     porous.c
 *  1. dt from the CFL, viscous, force, pressure-wave and
 *     diffusive limits, landing on the next output time
 *     or time.end                                         dtctl.c
 *  2. neighbour lists (cell list, CSR)                     grid.c
 *  3. particle shifting, velocity Taylor-corrected        shift.c
 *  4. pair cache, kernel sums, position divergence,
 *     free-surface flags, wall terms                       pairs.c
 *  4b. scalar diffusion, density from C                   scalar.c
 *  5. wall velocities                                     walls.c
 *  6. predictor u* = u + dt (g + f + nu lap u)            predict.c
 *  6b. SPS turbulence stress, u* += dt div(tau)/rho       sps.c
 *  6c. Darcy-Forchheimer drag, u* /= 1 + dt c (porous)    porous.c
 *  7. the pressure: solver.projection = compact, the PPE
 *     div((eta d/rho) grad P) = div u* / dt by CG        ppe.c, cg.c
 *     or exact, (K + eps A) p = -V D u* / dt             projection.c
 *  7b. wall pressures for output, from this solve         walls.c
 *  8. corrector u = u* - dt eta d grad P / rho,
 *     move with the seepage velocity u / eta              pgrad.c
 *  9. start-up settling (time.settle), fluid kept out
 *     of walls                                            step.c, walls.c
 * 10. spray taken out: the run fails only once its mass
 *     passes run.max_out_fraction                         spray.c
 * 11. diagnostics, NaN check, speed bound                 diag.c
 * Each sub-step that changes a velocity or a position adds its change of
 * KE + PE to the step's energy ledger (isph/ledger.h). */
#include <string.h>

#include "physics.h"
#include "porous.h"

/* Start-up settling (time.settle): a tank laid out on a lattice is not the
 * discrete equilibrium of the scheme (the lattice's truncated supports at the
 * surface and the walls, the particles' densities across a diffuse
 * interface), so the first steps set it moving, and with water's viscosity
 * that motion is not damped: the two-layer tank of cases/stratified_rest.case
 * kept 7e-5 m/s from its first steps. A laboratory tank is left to settle
 * before it is measured; here the velocity after each step is damped by
 * implicit Euler of du/dt = -u / tau, tau = settle / 10, until t = settle.
 * Scaling a divergence-free field keeps it divergence-free. */
static void settle(isph_sim *s, isph_real dt) {
  isph_real f = 1 / (1 + 10 * dt / s->prm.settle);
  int i;
  for (i = 0; i < s->n_fluid; i++) {
    isph_real u0 = s->u[i], v0 = s->v[i];
    s->u[i] *= f;
    s->v[i] *= f;
    s->stats.ledger.settle += isph_ledger_ke(s->m[i], u0, v0, s->u[i], s->v[i]);
  }
}

isph_status isph_step(isph_sim *s, isph_error *err) {
  isph_real dt;
  double land;
  isph_status st;
  memset(&s->stats.ledger, 0, sizeof s->stats.ledger);
  isph_porous_update(s);
  st = isph_dt_next(s, &dt, &land, err);
  if (st) return st;
  st = isph_grid_build(&s->grid, s->n, s->x, s->y, err);
  if (st) return st;
  if (s->step > 0) isph_shift_apply(s, dt); /* the first step starts from the lattice */
  isph_pairs_update(s);
#if ISPH_WITH_MULTIFLUID /* config.h: a build without the model has no code for it */
  isph_scalar_diffuse(s, dt);
#endif
  isph_walls_extrapolate(s);
  isph_predict(s, dt);
#if ISPH_WITH_SPS
  isph_sps_apply(s, dt);
#endif
  isph_porous_drag(s, dt);
  st = s->prm.projection == ISPH_PROJ_EXACT ? isph_projection_solve(s, dt, err) : isph_ppe_solve(s, dt, err);
  if (st) return st;
  isph_walls_pressure(s);
  isph_pgrad_correct_and_move(s, dt);
  if (s->t < s->prm.settle) settle(s, dt);
  s->stats.wall_clamps = isph_walls_clamp(s);
  if (isph_spray_remove(s, dt) > 0 && s->stats.mass_out > s->prm.max_out_fraction * s->mass0) {
    char limit[ISPH_MSG_MAX];
    isph_dt_limit_text(s, 1, limit, sizeof limit); /* the advice for the limit that bound the step */
    return isph_error_set(err, ISPH_E_DOMAIN,
                          "%ld fluid particles (%.3g %% of the fluid mass) have left the fluid (the domain, a "
                          "non-finite value or a jump over run.max_jump supports), more than "
                          "run.max_out_fraction = %g: widen the domain if the flow goes there; %s",
                          s->stats.n_out, 100 * s->stats.mass_out / s->mass0, (double)s->prm.max_out_fraction, limit);
  }
  s->dt = dt;
  s->t += dt;
  /* the step that reaches an output time or time.end lands on it exactly: in
   * float, t + dt may fall a rounding short and leave a sliver of a step */
  if (land >= 0) s->t = land;
  s->step++;
  return isph_diag_update(s, err);
}
