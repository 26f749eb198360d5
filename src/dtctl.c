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
 * is (isph_dt_culprit), from the same two functions; the limit that bound
 * the step is kept (s->dtl) for the messages of a failure.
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

#include <stdarg.h>

#include "par.h"
#include "port.h"

/* The landing point is reached in equal steps when fewer than this many of
 * the limit are left (n = ceil(left / dt) stays an int, exact in float). */
#define TAPER_STEPS 1000000

static void format(char *buf, size_t n, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  isph_port_vformat(buf, n, fmt, ap);
  va_end(ap);
}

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

/* *dt = limit when it is smaller, *kind = which (ISPH_DT_LIMIT_*). */
static void bound(isph_real *dt, int *kind, isph_real limit, int which) {
  if (limit < *dt) {
    *dt = limit;
    *kind = which;
  }
}

static isph_real shared_limit(const isph_sim *s, int *kind) {
  const isph_params *p = &s->prm;
  isph_real h = s->kern.h, g2 = gravity2(p), dt = p->dt_max;
  *kind = ISPH_DT_LIMIT_DT_MAX;
  if (p->nu > 0) bound(&dt, kind, p->visc_factor * h * h / p->nu, ISPH_DT_LIMIT_VISCOSITY);
  if (s->c && p->diffusivity > 0) /* explicit diffusion, as for viscosity */
    bound(&dt, kind, p->visc_factor * h * h / p->diffusivity, ISPH_DT_LIMIT_DIFFUSIVITY);
  if (g2 > 0) bound(&dt, kind, p->force_factor * isph_sqrt(h / isph_sqrt(g2)), ISPH_DT_LIMIT_FORCE);
  return dt;
}

/* Particle i's limits of the flow itself: speed, acceleration, pressure wave. */
static isph_real flow_limit(const isph_sim *s, int i, int *kind) {
  const isph_params *p = &s->prm;
  isph_real h = s->kern.h, u2, a2, pr, lim = p->dt_max;
  terms(s, i, &u2, &a2, &pr);
  *kind = ISPH_DT_LIMIT_DT_MAX;
  if (u2 > 0)
    bound(&lim, kind, p->cfl * h / isph_sqrt(u2),
          ISPH_SIM_POROUS(s) && s->eta[i] < 1 ? ISPH_DT_LIMIT_SEEPAGE : ISPH_DT_LIMIT_CFL);
  /* the first step has no acceleration yet; below |g + f| the shared limit holds */
  if (s->step > 0 && a2 > gravity2(p)) bound(&lim, kind, p->force_factor * isph_sqrt(h / isph_sqrt(a2)), ISPH_DT_LIMIT_FORCE);
  if (pr > 0) bound(&lim, kind, p->pressure_factor * h / isph_sqrt(pr), ISPH_DT_LIMIT_PRESSURE);
  return lim;
}

/* Particle i's limits: the flow's, and the SPS eddy viscosity's. */
static isph_real particle_limit(const isph_sim *s, int i, isph_real *flow, int *kind) {
  const isph_params *p = &s->prm;
  isph_real h = s->kern.h, lim = flow_limit(s, i, kind);
  *flow = lim;
  if (s->nut && p->nu + s->nut[i] > 0) /* the eddy viscosity of the last step adds to nu */
    bound(&lim, kind, p->visc_factor * h * h / (p->nu + s->nut[i]), ISPH_DT_LIMIT_SPS);
  return lim;
}

isph_real isph_dt_shared_limit(const isph_sim *s) {
  int kind;
  return shared_limit(s, &kind);
}

isph_real isph_dt_limit(const isph_sim *s, int i) {
  isph_real flow;
  int kind;
  return particle_limit(s, i, &flow, &kind);
}

/* The step the flow alone would allow starts from time.dt_max and gravity's
 * force limit; every particle's flow limit (without the viscous and
 * diffusive limits) then lowers it (ppe.c: the time scale of the volume
 * source). */
static isph_real flow_start(const isph_sim *s) {
  const isph_params *p = &s->prm;
  isph_real h = s->kern.h, g2 = gravity2(p), dt = p->dt_max;
  if (g2 > 0 && p->force_factor * isph_sqrt(h / isph_sqrt(g2)) < dt) dt = p->force_factor * isph_sqrt(h / isph_sqrt(g2));
  return dt;
}

/* The running minima and maxima of smallest_limit, and the start every
 * chunk of particles takes them from. */
typedef struct limits {
  const isph_sim *s;
  isph_real dt, flow_dt, umax2, amax2; /* the smallest limit, the flow's, max |u|^2, max |a|^2 */
  int kind;                            /* the smallest limit's ISPH_DT_LIMIT_* */
  isph_real start[4];                  /* dt, flow_dt, umax2, amax2 before the particles */
} limits;

/* The chunk's limits from the start's, in particle order: part = dt, its
 * kind (-1: the start's), the flow's step, max |u|^2, max |a|^2 (par.h). */
static void limit_chunk(void *ctx, int begin, int end, double *part) {
  const limits *l = (const limits *)ctx;
  const isph_sim *s = l->s;
  isph_real dt = l->start[0], flow_dt = l->start[1], umax2 = l->start[2], amax2 = l->start[3], u2, a2, pr;
  int i, which = -1;
  for (i = begin; i < end; i++) {
    int kind;
    isph_real flow, lim = particle_limit(s, i, &flow, &kind);
    if (flow < flow_dt) flow_dt = flow;
    if (lim < dt) {
      dt = lim;
      which = kind;
    }
    terms(s, i, &u2, &a2, &pr);
    if (u2 > umax2) umax2 = u2;
    if (s->step > 0 && a2 > amax2) amax2 = a2;
  }
  part[0] = dt;
  part[1] = which;
  part[2] = flow_dt;
  part[3] = umax2;
  part[4] = amax2;
}

/* The chunks in particle order: the first smallest limit keeps its kind, as
 * in one pass over the particles (min and max are exact in any order). */
static void limit_join(void *ctx, const double *part) {
  limits *l = (limits *)ctx;
  if ((isph_real)part[0] < l->dt) {
    l->dt = (isph_real)part[0];
    l->kind = (int)part[1];
  }
  if ((isph_real)part[2] < l->flow_dt) l->flow_dt = (isph_real)part[2];
  if ((isph_real)part[3] > l->umax2) l->umax2 = (isph_real)part[3];
  if ((isph_real)part[4] > l->amax2) l->amax2 = (isph_real)part[4];
}

/* The smallest limit, which one it is, and the fluid's largest speed (as
 * the CFL limit sees it) and acceleration (at least |g + f|), into s->dtl;
 * the flow's own step into s->dt_flow. */
static isph_real smallest_limit(isph_sim *s) {
  limits l;
  l.s = s;
  l.dt = shared_limit(s, &l.kind);
  l.flow_dt = flow_start(s);
  l.umax2 = 0;
  l.amax2 = gravity2(&s->prm);
  l.start[0] = l.dt;
  l.start[1] = l.flow_dt;
  l.start[2] = l.umax2;
  l.start[3] = l.amax2;
  isph_par_fold(s->n_fluid, 5, limit_chunk, limit_join, &l);
  s->dtl.limit = l.kind;
  s->dt_flow = l.flow_dt;
  s->dtl.value = l.dt;
  s->dtl.speed = isph_sqrt(l.umax2);
  s->dtl.accel = isph_sqrt(l.amax2);
  return l.dt;
}

isph_status isph_dt_next(isph_sim *s, isph_real *dt_out, double *land, isph_error *err) {
  const isph_params *p = &s->prm;
  isph_real left, dt = smallest_limit(s);
  double target = isph_sim_next_landing(s);
  char text[ISPH_MSG_MAX];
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
  s->dtl.landing = -1;
  if (left > 0 && left < TAPER_STEPS * dt) {
    isph_real n = (isph_real)(int)(left / dt);
    if (n * dt < left) n += 1;
    dt = left / n;
    if (n == 1) *land = target; /* this step ends on it: step.c puts t there exactly */
    if (dt < ISPH_R(0.999) * s->dtl.value) s->dtl.landing = target; /* by a visible part */
  }
  s->dtl.taken = dt;
  if (!(dt >= p->dt_min)) {
    isph_dt_limit_text(s, 0, text, sizeof text);
    return isph_error_set(err, ISPH_E_DT, "time step %g s fell below time.dt_min = %g s at step %ld, t = %.9g s: %s",
                          (double)dt, (double)p->dt_min, s->step, s->t, text);
  }
  if (s->dt_flow < dt) s->dt_flow = dt;
  *dt_out = dt;
  return ISPH_OK;
}

/* ---- which limit, in words ----------------------------------------------------- */

/* The limit and the keys that set it. */
static const char *const limit_names[ISPH_DT_LIMIT_COUNT] = {
    "time.dt_max",
    "the Courant limit time.cfl h / max|u|",
    "the Courant limit on the seepage speed, time.cfl h eta / max|u| (porous.N porosity)",
    "the viscous limit time.visc_factor h^2 / fluid.nu",
    "the SPS limit time.visc_factor h^2 / (fluid.nu + nu_t) (sps.cs)",
    "the diffusion limit time.visc_factor h^2 / scalar.diffusivity",
    "the force limit time.force_factor sqrt(h / max|a|)",
    "the pressure-wave limit time.pressure_factor h / sqrt(max|P| / rho)",
};

/* What to change when the step fell below time.dt_min under limit k. */
static void floor_advice(const isph_sim *s, int k, char *buf, size_t n) {
  const isph_params *p = &s->prm;
  switch (k) {
  case ISPH_DT_LIMIT_VISCOSITY:
    format(buf, n, "lower fluid.nu (%g m^2/s) or time.dt_min, or use a coarser dx (the limit grows as dx^2)",
           (double)p->nu);
    return;
  case ISPH_DT_LIMIT_SPS: format(buf, n, "lower sps.cs (%g) or time.dt_min", (double)p->sps_cs); return;
  case ISPH_DT_LIMIT_DIFFUSIVITY:
    format(buf, n, "lower scalar.diffusivity (%g m^2/s) or time.dt_min, or use a coarser dx", (double)p->diffusivity);
    return;
  case ISPH_DT_LIMIT_CFL:
  case ISPH_DT_LIMIT_SEEPAGE:
  case ISPH_DT_LIMIT_FORCE:
    if (s->step == 0)
      format(buf, n, "time.dt_min is too large for the start (max |u| %g m/s, max |a| %g m/s^2)",
             (double)s->dtl.speed, (double)s->dtl.accel);
    else
      format(buf, n, "the flow is blowing up (max |u| %g m/s, max |a| %g m/s^2), or time.dt_min is too large",
             (double)s->dtl.speed, (double)s->dtl.accel);
    return;
  case ISPH_DT_LIMIT_PRESSURE: format(buf, n, "lower time.dt_min, or the pressure is blowing up"); return;
  default: format(buf, n, "lower time.dt_min"); return;
  }
}

/* What to change when the flow blew up under limit k. */
static void blowup_advice(const isph_sim *s, int k, char *buf, size_t n) {
  const isph_params *p = &s->prm;
  switch (k) {
  case ISPH_DT_LIMIT_CFL:
  case ISPH_DT_LIMIT_SEEPAGE:
    format(buf, n, "try a smaller time.cfl (%g), a coarser dx or a tighter solver.tolerance (%g)", (double)p->cfl,
           (double)p->cg_tolerance);
    return;
  case ISPH_DT_LIMIT_FORCE:
    format(buf, n, "try a smaller time.force_factor (%g) or time.cfl (%g)", (double)p->force_factor, (double)p->cfl);
    return;
  case ISPH_DT_LIMIT_PRESSURE:
    format(buf, n, "try a smaller time.pressure_factor (%g) or a coarser dx", (double)p->pressure_factor);
    return;
  case ISPH_DT_LIMIT_DT_MAX:
    format(buf, n, "try a smaller time.dt_max (%g s) or time.cfl (%g)", (double)p->dt_max, (double)p->cfl);
    return;
  default: /* viscous, SPS, diffusion: the explicit term is stable under its limit, the motion was not it */
    format(buf, n,
           "the step is not the cause (the %s term is stable at it; the volume source relaxes over the flow's step, %g s): "
           "try a tighter solver.tolerance (%g) or another dx",
           k == ISPH_DT_LIMIT_DIFFUSIVITY ? "diffusion" : "viscous", (double)s->dt_flow, (double)p->cg_tolerance);
    return;
  }
}

void isph_dt_limit_text(const isph_sim *s, int blowup, char *buf, size_t n) {
  int k = s->dtl.limit >= 0 && s->dtl.limit < ISPH_DT_LIMIT_COUNT ? s->dtl.limit : ISPH_DT_LIMIT_DT_MAX;
  char advice[ISPH_MSG_MAX / 2], taper[80] = "";
  if (blowup) blowup_advice(s, k, advice, sizeof advice);
  else floor_advice(s, k, advice, sizeof advice);
  if (s->dtl.landing >= 0)
    format(taper, sizeof taper, ", shortened to %g s to land on t = %.9g s", (double)s->dtl.taken, s->dtl.landing);
  format(buf, n, "the step was bound by %s = %g s (h = %g m)%s: %s", limit_names[k], (double)s->dtl.value,
         (double)s->kern.h, taper, advice);
}

const char *isph_dt_limit_word(const isph_sim *s) {
  static const char *const words[ISPH_DT_LIMIT_COUNT] = {"dt_max",    "courant", "seepage", "viscous",
                                                         "sps",       "diffusion", "force", "pressure_wave"};
  static const char *const landing[ISPH_DT_LIMIT_COUNT] = {
      "dt_max+landing",    "courant+landing", "seepage+landing", "viscous+landing",
      "sps+landing",       "diffusion+landing", "force+landing", "pressure_wave+landing"};
  int k = s->dtl.limit >= 0 && s->dtl.limit < ISPH_DT_LIMIT_COUNT ? s->dtl.limit : ISPH_DT_LIMIT_DT_MAX;
  return s->dtl.landing >= 0 ? landing[k] : words[k];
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
