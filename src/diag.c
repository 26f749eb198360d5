/* Diagnostics after each step: velocity divergence after projection (the
 * error the paper's method is meant to reduce), kinetic and potential energy,
 * mass, the NaN/infinity check and the speed bound.
 *
 * Speed bound: no fluid particle can move faster than the scene's energy
 * allows, u^2 <= u0^2 + 2 |g + f| D (u0 the initial speed scale, D the domain
 * diagonal: a fall or a push across the whole box). A particle above three
 * times that, plus D / time.end, is a blow-up in progress: the run stops with
 * ISPH_E_NUMERIC instead of carrying on silently (the small dam break at
 * time.cfl = 0.05 threw a particle at 20 m/s, five times its surge speed,
 * 0.03 s before the time step collapsed; tests/system/test_extremes.c). */
#include "physics.h"

static isph_status bad(const isph_sim *s, int i, const char *field, isph_error *err) {
  return isph_error_set(err, ISPH_E_NUMERIC,
                        "%s of particle %d is not finite at step %ld, t = %.9g s (x = %g, y = %g m)",
                        field, i, s->step, s->t, (double)s->x[i], (double)s->y[i]);
}

static isph_real speed_bound(const isph_sim *s) {
  const isph_params *p = &s->prm;
  isph_real ax = p->gravity[0] + p->body_force[0], ay = p->gravity[1] + p->body_force[1];
  isph_real lx = p->domain[2] - p->domain[0], ly = p->domain[3] - p->domain[1];
  isph_real d = isph_sqrt(lx * lx + ly * ly), u0 = p->init_flow != ISPH_INIT_REST ? p->init_speed : 0;
  isph_real b = 3 * isph_sqrt(u0 * u0 + 2 * isph_sqrt(ax * ax + ay * ay) * d);
  return p->t_end > 0 ? b + d / (isph_real)p->t_end : b + d;
}

isph_status isph_diag_update(isph_sim *s, isph_error *err) {
  isph_stats *st = &s->stats;
  isph_real maxd = 0, sumd = 0, mass = 0, u2max = 0, a2max = 0, bound;
  double ke = 0, pe = 0;
  int i, nf = s->n_fluid, interior = 0, fastest = 0;
  for (i = 0; i < nf; i++) {
    isph_real u2 = s->u[i] * s->u[i] + s->v[i] * s->v[i];
    isph_real a2 = s->ax[i] * s->ax[i] + s->ay[i] * s->ay[i];
    if (!isph_finite(s->x[i]) || !isph_finite(s->y[i])) return bad(s, i, "position", err);
    if (!isph_finite(u2)) return bad(s, i, "velocity", err);
    if (!isph_finite(s->p[i])) return bad(s, i, "pressure", err);
    if (!s->surface[i]) { /* divergence is measured where the support is full */
      isph_real d = isph_fabs(isph_pairs_divergence(s, s->u, s->v, i));
      if (d > maxd) maxd = d;
      sumd += d;
      interior++;
    }
    ke += (double)s->m[i] * ((double)s->u[i] * s->u[i] + (double)s->v[i] * s->v[i]) / 2;
    pe -= (double)s->m[i] * ((double)s->prm.gravity[0] * s->x[i] + (double)s->prm.gravity[1] * s->y[i]);
    mass += s->m[i];
    if (u2 > u2max) {
      u2max = u2;
      fastest = i;
    }
    if (a2 > a2max) a2max = a2;
  }
  st->max_div = maxd;
  st->mean_div = interior ? sumd / (isph_real)interior : 0;
  st->kinetic_energy = ke;
  st->potential_energy = pe;
  st->mass = mass;
  st->max_speed = isph_sqrt(u2max);
  st->max_accel = isph_sqrt(a2max);
  bound = speed_bound(s);
  if (st->max_speed > bound) {
    char limit[ISPH_MSG_MAX];
    isph_dt_limit_text(s, 1, limit, sizeof limit);
    return isph_error_set(err, ISPH_E_NUMERIC,
                          "particle %d moves at %g m/s at step %ld, t = %.9g s (x = %g, y = %g m), above the "
                          "%g m/s the scene's energy allows: the flow is blowing up; %s",
                          fastest, (double)st->max_speed, s->step, s->t, (double)s->x[fastest],
                          (double)s->y[fastest], (double)bound, limit);
  }
  return ISPH_OK;
}

int isph_diag_first_nonfinite(const isph_sim *s, int from, int to) {
  int i;
  for (i = from; i < to; i++)
    if (!isph_finite(s->x[i]) || !isph_finite(s->y[i]) || !isph_finite(s->u[i]) || !isph_finite(s->v[i]) ||
        !isph_finite(s->p[i]))
      return i;
  return -1;
}
