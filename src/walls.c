/* Wall particles: their velocities and, with the compact projection, their
 * output pressures (Adami, Hu & Adams 2012; the exact projection solves the
 * wall pressures with the fluid's, projection.c), and the guard that keeps
 * fluid out of walls: a fluid particle inside a wall rectangle is put back on
 * its nearest face and its velocity into the wall removed (series.csv
 * wall_clamps; its energy change is the ledger's e_clamp). */
#include "par.h"
#include "physics.h"

/* Shepard sums over the fluid neighbours of wall w: sum W_wf (returned),
 * sum u_f W_wf, sum v_f W_wf and sum (P_f + rho_f g.(r_w - r_f)) W_wf. */
static isph_real fluid_sums(const isph_sim *s, int w, isph_real *su, isph_real *sv, isph_real *sp) {
  const isph_grid *g = &s->grid;
  isph_real sw = 0;
  long k;
  *su = *sv = *sp = 0;
  for (k = g->row[w]; k < g->row[w + 1]; k++) {
    int f = g->col[k];
    isph_real dx, dy, wf;
    if (f >= s->n_fluid) continue;
    isph_grid_delta(g, s->x[w], s->y[w], s->x[f], s->y[f], &dx, &dy);
    wf = isph_kernel_w(&s->kern, isph_sqrt(dx * dx + dy * dy));
    *su += s->u[f] * wf;
    *sv += s->v[f] * wf;
    *sp += (s->p[f] + s->rho[f] * (s->prm.gravity[0] * dx + s->prm.gravity[1] * dy)) * wf;
    sw += wf;
  }
  return sw;
}

/* u_w = -sum_f u_f W_wf / sum_f W_wf: the wall at rest seen by the viscous
 * term (Adami, Hu & Adams 2012, eq. 22-23), before the predictor. */
void isph_walls_extrapolate(isph_sim *s) {
  int w;
  ISPH_PARALLEL_FOR(s->n - s->n_fluid)
  for (w = s->n_fluid; w < s->n; w++) { /* wall w reads the fluid's u, v, writes its own */
    isph_real su, sv, sp, sw = fluid_sums(s, w, &su, &sv, &sp);
    s->u[w] = sw > 0 ? -su / sw : 0;
    s->v[w] = sw > 0 ? -sv / sw : 0;
  }
}

/* P_w = sum_f (P_f + rho_f g.(r_w - r_f)) W_wf / sum_f W_wf, the hydrostatic
 * continuation of the step's own fluid pressure, for output only: taken after
 * the compact PPE (ppe.c, whose walls are ghosts of each fluid particle,
 * pairs.c), so a frame's wall pressures belong to its fluid's. The exact
 * projection (projection.c) solves the walls' pressures itself. */
void isph_walls_pressure(isph_sim *s) {
  int w;
  if (s->prm.projection == ISPH_PROJ_EXACT) return;
  ISPH_PARALLEL_FOR(s->n - s->n_fluid)
  for (w = s->n_fluid; w < s->n; w++) {
    isph_real su, sv, sp, sw = fluid_sums(s, w, &su, &sv, &sp);
    s->p[w] = sw > 0 ? sp / sw : 0;
  }
}

/* Move particle i out of rectangle r through its nearest face. */
static void push_out(isph_sim *s, int i, const isph_real r[4]) {
  isph_real d[4], x0 = s->x[i], y0 = s->y[i], u0 = s->u[i], v0 = s->v[i];
  int f, best = 0;
  d[0] = s->x[i] - r[0];
  d[1] = r[2] - s->x[i];
  d[2] = s->y[i] - r[1];
  d[3] = r[3] - s->y[i];
  for (f = 1; f < 4; f++)
    if (d[f] < d[best]) best = f;
  switch (best) {
  case 0: s->x[i] = r[0]; if (s->u[i] > 0) s->u[i] = 0; break;
  case 1: s->x[i] = r[2]; if (s->u[i] < 0) s->u[i] = 0; break;
  case 2: s->y[i] = r[1]; if (s->v[i] > 0) s->v[i] = 0; break;
  default: s->y[i] = r[3]; if (s->v[i] < 0) s->v[i] = 0; break;
  }
  s->stats.ledger.clamp += isph_ledger_pe(s->m[i], s->prm.gravity, s->x[i] - x0, s->y[i] - y0) +
                           isph_ledger_ke(s->m[i], u0, v0, s->u[i], s->v[i]);
}

int isph_walls_clamp(isph_sim *s) {
  int i, k, count = 0;
  for (i = 0; i < s->n_fluid; i++)
    for (k = 0; k < s->prm.n_wall; k++) {
      const isph_real *r = s->prm.wall[k];
      if (s->x[i] > r[0] && s->x[i] < r[2] && s->y[i] > r[1] && s->y[i] < r[3]) {
        push_out(s, i, r);
        count++;
      }
    }
  return count;
}
