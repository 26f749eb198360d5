/* Time-step control: the smallest of
 *   cfl h / max|u|            (Courant; ISPH has no sound speed; in a porous
 *                              zone |u| is the seepage speed |u_d| / eta)
 *   visc_factor h^2 / nu      (Morris, Fox & Zhu 1997; nu + nu_t with SPS,
 *                              and the diffusivity of C likewise)
 *   force_factor sqrt(h / max|a|)   (Monaghan 1992)
 *   pressure_factor h / sqrt(max|P| / rho)
 *   time.dt_max,
 * shortened to land in equal steps on the next output time or time.end,
 * whichever comes first.
 * The limits that differ between particles are taken per particle
 * (isph_dt_limit), and the limits every particle shares once
 * (isph_dt_shared_limit): the controller takes the smallest of all, and the
 * report of a time step below time.dt_min names the particle whose limit it
 * is (isph_dt_culprit), from the same two functions.
 * The pressure limit: the pressure field responds to particle positions
 * (through the kernel sums of the PPE and the gradient), and that response
 * is integrated explicitly in the position update. Its celerity is
 * sqrt(P/rho) (sqrt(g H) at rest under a depth H), and a still tank grows a
 * row-wise oscillation from round-off when dt sqrt(P/rho) / h exceeds about
 * 0.3 (cases/hydrostatic.case: stable at 0.28, growing at 0.56 and above, with
 * either position update).
 * The step the flow alone would allow, dt_flow (the limits above but the
 * viscous and diffusive ones, and at least dt), is the time scale of the
 * PPE's volume source (ppe.c), which then stays bounded when a high
 * viscosity makes dt small. */
#include "physics.h"

/* The landing point is reached in equal steps when fewer than this many of
 * the limit are left (n = ceil(left / dt) stays an int, exact in float). */
#define TAPER_STEPS 1000000

/* |g + f|^2: the acceleration every fluid particle has at rest. */
static isph_real gravity2(const isph_params *p) {
  isph_real gx = p->gravity[0] + p->body_force[0], gy = p->gravity[1] + p->body_force[1];
  return gx * gx + gy * gy;
}

/* The square of the speed particle i moves with (the seepage speed |u_d| /
 * eta in a porous zone), of its acceleration, and |P_i| / rho_i. */
static void terms(const isph_sim *s, int i, isph_real *u2, isph_real *a2, isph_real *pr) {
  *u2 = s->u[i] * s->u[i] + s->v[i] * s->v[i];
  if (ISPH_SIM_POROUS(s)) *u2 /= s->eta[i] * s->eta[i]; /* the seepage speed moves particles */
  *a2 = s->ax[i] * s->ax[i] + s->ay[i] * s->ay[i];
  *pr = isph_fabs(s->p[i]) / s->rho[i];
}

isph_real isph_dt_shared_limit(const isph_sim *s) {
  const isph_params *p = &s->prm;
  isph_real h = s->kern.h, g2 = gravity2(p), dt = p->dt_max;
  if (p->nu > 0 && p->visc_factor * h * h / p->nu < dt) dt = p->visc_factor * h * h / p->nu;
  if (s->c && p->diffusivity > 0 && p->visc_factor * h * h / p->diffusivity < dt)
    dt = p->visc_factor * h * h / p->diffusivity; /* explicit diffusion, as for viscosity */
  if (g2 > 0 && p->force_factor * isph_sqrt(h / isph_sqrt(g2)) < dt) dt = p->force_factor * isph_sqrt(h / isph_sqrt(g2));
  return dt;
}

/* Particle i's limits of the flow itself: speed, acceleration, pressure wave. */
static isph_real flow_limit(const isph_sim *s, int i) {
  const isph_params *p = &s->prm;
  isph_real h = s->kern.h, u2, a2, pr, lim = p->dt_max;
  terms(s, i, &u2, &a2, &pr);
  if (u2 > 0 && p->cfl * h / isph_sqrt(u2) < lim) lim = p->cfl * h / isph_sqrt(u2);
  /* the first step has no acceleration yet; below |g + f| the shared limit holds */
  if (s->step > 0 && a2 > gravity2(p) && p->force_factor * isph_sqrt(h / isph_sqrt(a2)) < lim)
    lim = p->force_factor * isph_sqrt(h / isph_sqrt(a2));
  if (pr > 0 && p->pressure_factor * h / isph_sqrt(pr) < lim) lim = p->pressure_factor * h / isph_sqrt(pr);
  return lim;
}

isph_real isph_dt_limit(const isph_sim *s, int i) {
  const isph_params *p = &s->prm;
  isph_real h = s->kern.h, lim = flow_limit(s, i);
  if (s->nut && p->nu + s->nut[i] > 0 && p->visc_factor * h * h / (p->nu + s->nut[i]) < lim)
    lim = p->visc_factor * h * h / (p->nu + s->nut[i]); /* the eddy viscosity of the last step adds to nu */
  return lim;
}

/* The step the flow alone would allow: time.dt_max, gravity's force limit and
 * every particle's flow limit, without the viscous and diffusive limits
 * (ppe.c: the time scale of the volume source). */
static isph_real flow_step(const isph_sim *s) {
  const isph_params *p = &s->prm;
  isph_real h = s->kern.h, g2 = gravity2(p), dt = p->dt_max;
  int i;
  if (g2 > 0 && p->force_factor * isph_sqrt(h / isph_sqrt(g2)) < dt) dt = p->force_factor * isph_sqrt(h / isph_sqrt(g2));
  for (i = 0; i < s->n_fluid; i++) {
    isph_real lim = flow_limit(s, i);
    if (lim < dt) dt = lim;
  }
  return dt;
}

/* The message of a time step below time.dt_min: the largest speed (as the
 * CFL limit sees it) and acceleration (at least |g + f|) over the fluid. */
static isph_status too_small(const isph_sim *s, isph_real dt, isph_error *err) {
  isph_real umax2 = 0, amax2 = gravity2(&s->prm), u2, a2, pr;
  int i;
  for (i = 0; i < s->n_fluid; i++) {
    terms(s, i, &u2, &a2, &pr);
    if (u2 > umax2) umax2 = u2;
    if (s->step > 0 && a2 > amax2) amax2 = a2;
  }
  return isph_error_set(err, ISPH_E_DT,
                        "time step %g s fell below time.dt_min = %g s at step %ld, t = %.9g s "
                        "(max speed %g m/s, max acceleration %g m/s^2): the flow is blowing up or "
                        "time.dt_min is too large",
                        (double)dt, (double)s->prm.dt_min, s->step, s->t, (double)isph_sqrt(umax2),
                        (double)isph_sqrt(amax2));
}

isph_status isph_dt_next(isph_sim *s, isph_real *dt_out, double *land, isph_error *err) {
  const isph_params *p = &s->prm;
  isph_real dt = isph_dt_shared_limit(s), left;
  double target = isph_sim_next_landing(s);
  int i;
  for (i = 0; i < s->n_fluid; i++) {
    isph_real lim = isph_dt_limit(s, i);
    if (lim < dt) dt = lim;
  }
  *land = -1;
  left = (isph_real)(target - s->t);
  /* reach the next output time (or time.end) in n = ceil(left / dt) equal
   * steps: the PPE's divergence and volume sources are divided by dt, so a
   * sudden short step kicks the particles (a still tank showed 5e-4 m/s on a
   * last step of half the size, against 3e-5 m/s before it; 1.6e-4 m/s with a
   * taper over the last 8 steps, which changes dt by up to 1/8; 5.6e-5 m/s
   * over 32). Taken over the whole interval, the step is shortened by at most
   * 1/n of it and, under a steady limit, is the same for every step of the
   * interval: cases/hydrostatic.case settled for 0.5 s keeps 8.6e-7 m/s over
   * 1-2 s landing on every output time (8.3e-7 landing on time.end only;
   * 3.8e-5 with the 32-step taper before every output time). The landing
   * point depends on the output times and time.end only, so a run that stops
   * at an output time and one that goes on take the same steps to it
   * (isph_sim_next_landing). */
  if (left > 0 && left < TAPER_STEPS * dt) {
    isph_real n = (isph_real)(int)(left / dt);
    if (n * dt < left) n += 1;
    dt = left / n;
    if (n == 1) *land = target; /* this step ends on it: step.c puts t there exactly */
  }
  if (!(dt >= p->dt_min)) return too_small(s, dt, err);
  s->dt_flow = flow_step(s);
  if (s->dt_flow < dt) s->dt_flow = dt;
  *dt_out = dt;
  return ISPH_OK;
}

int isph_dt_culprit(const isph_sim *s) {
  isph_real shared = isph_dt_shared_limit(s), best = 0, u2, a2, pr;
  int i, bad = -1;
  for (i = 0; i < s->n_fluid; i++) {
    isph_real lim;
    terms(s, i, &u2, &a2, &pr);
    if (!isph_finite(u2) || !isph_finite(pr)) return i; /* the controller skips these: name them */
    lim = isph_dt_limit(s, i);
    if (lim < shared && (bad < 0 || lim < best)) {
      best = lim;
      bad = i;
    }
  }
  return bad;
}
