/* Diagnostics after each step: velocity divergence after projection (the
 * error the paper's method is meant to reduce), kinetic energy, mass, and the
 * NaN/infinity check. */
#include "isph/physics.h"

/* div(u^{n+1})_i with the pair cache of the step (positions before the move). */
static isph_real divergence(const isph_sim *s, int i) {
  const isph_grid *g = &s->grid;
  isph_real d = 0;
  long k;
  for (k = g->row[i]; k < g->row[i + 1]; k++) {
    int j = g->col[k];
    isph_real vj;
    if (j >= s->n_fluid) continue; /* walls as in the PPE (ppe.c) */
    vj = isph_sim_volume(s, j);
    d += vj * ((s->u[j] - s->u[i]) * s->pgx[k] + (s->v[j] - s->v[i]) * s->pgy[k]);
  }
  return d;
}

static isph_status bad(const isph_sim *s, int i, const char *field, isph_error *err) {
  return isph_error_set(err, ISPH_E_NUMERIC,
                        "%s of particle %d is not finite at step %ld, t = %.9g s (x = %g, y = %g m)",
                        field, i, s->step, s->t, (double)s->x[i], (double)s->y[i]);
}

isph_status isph_diag_update(isph_sim *s, isph_error *err) {
  isph_stats *st = &s->stats;
  isph_real maxd = 0, sumd = 0, ke = 0, mass = 0, u2max = 0, a2max = 0;
  int i, nf = s->n_fluid, interior = 0;
  for (i = 0; i < nf; i++) {
    isph_real u2 = s->u[i] * s->u[i] + s->v[i] * s->v[i];
    isph_real a2 = s->ax[i] * s->ax[i] + s->ay[i] * s->ay[i];
    if (!isph_finite(s->x[i]) || !isph_finite(s->y[i])) return bad(s, i, "position", err);
    if (!isph_finite(u2)) return bad(s, i, "velocity", err);
    if (!isph_finite(s->p[i])) return bad(s, i, "pressure", err);
    if (!s->surface[i]) { /* divergence is measured where the support is full */
      isph_real d = isph_fabs(divergence(s, i));
      if (d > maxd) maxd = d;
      sumd += d;
      interior++;
    }
    ke += s->m[i] * u2 / 2;
    mass += s->m[i];
    if (u2 > u2max) u2max = u2;
    if (a2 > a2max) a2max = a2;
  }
  st->max_div = maxd;
  st->mean_div = interior ? sumd / (isph_real)interior : 0;
  st->kinetic_energy = ke;
  st->mass = mass;
  st->max_speed = isph_sqrt(u2max);
  st->max_accel = isph_sqrt(a2max);
  return ISPH_OK;
}
