/* Explicit predictor of the projection (Cummins & Rudman 1999):
 * u* = u^n + dt (g + f + nu lap u), with the laminar viscous term
 * (nu lap u)_i = sum_j 4 nu m_j F_ij (u_i - u_j) / (rho_i + rho_j)
 * (Morris, Fox & Zhu 1997; Lo & Shao 2002), F_ij from the pair cache,
 * times sim.visc_scale: with it the term is exact for a quadratic velocity on
 * the initial lattice (without it 1.2 % weak, sim.c full_lattice).
 *
 * No-slip walls after Morris, Fox & Zhu (1997): a wall particle at depth d_w
 * behind the wall face takes u_w = -(d_w / d_i) u_i, d_i the distance of the
 * fluid particle to the face, so the velocity vanishes on the face itself:
 * u_i - u_w = beta u_i, beta = 1 + d_w / d_i, d_i at least dx/4 (Morris et al. cap
 * beta at 1.5; that cap left the deeper wall layers too slow and the channel
 * 4 % too fast). d_i = (r_i - r_w).n_i
 * - d_w with n_i the wall normal seen from i (-S_i/|S_i|, pairs.c). The
 * Shepard-averaged wall velocity of Adami et al. (2012) put the no-slip about
 * 0.2 dx inside the wall: 4.7 % error in plane Poiseuille flow, 20 across. */
#include "par.h"
#include "physics.h"

#define BETA_MAX ISPH_R(16.0)

static isph_real wall_beta(const isph_sim *s, int i, int w, isph_real nx, isph_real ny) {
  isph_real dx, dy, dw = s->depth[w - s->n_fluid], di, floor_ = ISPH_R(0.25) * s->prm.dx;
  isph_grid_delta(&s->grid, s->x[i], s->y[i], s->x[w], s->y[w], &dx, &dy);
  di = dx * nx + dy * ny - dw;
  if (di < floor_) di = floor_;
  di = 1 + dw / di;
  return di < BETA_MAX ? di : BETA_MAX;
}

/* The ledger's split of u -> u*: the viscous part alone, u + dt nu lap u
 * (uv, vv), into part[0], and the forces' part, the rest, into part[1]. */
static void account(const isph_sim *s, int i, isph_real uv, isph_real vv, double *part) {
  double visc = isph_ledger_ke(s->m[i], s->u[i], s->v[i], uv, vv);
  part[0] += visc;
  part[1] += isph_ledger_ke(s->m[i], s->u[i], s->v[i], s->us[i], s->vs[i]) - visc;
}

typedef struct predict_ctx {
  isph_sim *s;
  isph_real dt;
} predict_ctx;

/* u* of the fluid rows [begin, end); part = their ledger sums (par.h). */
static void predict_rows(void *ctx, int begin, int end, double *part) {
  const predict_ctx *pc = (const predict_ctx *)ctx;
  isph_sim *s = pc->s;
  const isph_grid *g = &s->grid;
  const isph_real dt = pc->dt;
  isph_real fx = s->prm.gravity[0] + s->prm.body_force[0];
  isph_real fy = s->prm.gravity[1] + s->prm.body_force[1];
  isph_real nu4 = 4 * s->prm.nu * s->visc_scale;
  int i;
  part[0] = part[1] = 0;
  for (i = begin; i < end; i++) {
    isph_real lx = 0, ly = 0, nx, ny, sn = isph_sqrt(s->swx[i] * s->swx[i] + s->swy[i] * s->swy[i]);
    long k;
    nx = sn > 0 ? -s->swx[i] / sn : 0;
    ny = sn > 0 ? -s->swy[i] / sn : 0;
    for (k = g->row[i]; k < g->row[i + 1]; k++) {
      int j = g->col[k];
      /* porous: m_j / eta_j, the fluid mass per bulk volume V_j rho_j (the laminar term acts on u_d:
       * seed eq. 1b has nu lap u_d) */
      isph_real mj = ISPH_SIM_POROUS(s) ? s->m[j] / s->eta[j] : s->m[j];
      isph_real c = mj * s->plf[k] / (s->rho[i] + s->rho[j]);
      if (j < s->n_fluid) {
        lx += c * (s->u[i] - s->u[j]);
        ly += c * (s->v[i] - s->v[j]);
      } else {
        isph_real b = wall_beta(s, i, j, nx, ny);
        lx += c * b * s->u[i];
        ly += c * b * s->v[i];
      }
    }
    if (ISPH_SIM_POROUS(s)) { /* seed eq. (1b): -(eta/rho) grad P + eta g = -(eta/rho)(grad P - rho g),
                               * gravity goes with the pressure (ppe.c); the body force drives u_d
                               * as it is (tests/measured/porous.md) */
      s->us[i] = s->u[i] + dt * (s->prm.body_force[0] + nu4 * lx);
      s->vs[i] = s->v[i] + dt * (s->prm.body_force[1] + nu4 * ly);
    } else {
      s->us[i] = s->u[i] + dt * (fx + nu4 * lx);
      s->vs[i] = s->v[i] + dt * (fy + nu4 * ly);
    }
    account(s, i, s->u[i] + dt * nu4 * lx, s->v[i] + dt * nu4 * ly, part);
  }
}

void isph_predict(isph_sim *s, isph_real dt) {
  predict_ctx pc;
  double ledger[2];
  int i;
  pc.s = s;
  pc.dt = dt;
  isph_par_sum(s->n_fluid, 2, predict_rows, &pc, ledger);
  s->stats.ledger.viscous += ledger[0];
  s->stats.ledger.gravity += ledger[1];
  for (i = s->n_fluid; i < s->n; i++) s->us[i] = s->vs[i] = 0; /* walls at rest */
}
