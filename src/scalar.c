/* Scalar transport and the density it sets (seed eqs. 2 and 8).
 *
 *   DC/Dt = div(Gamma_eff grad C),  Gamma_eff = Gamma + nu_t / Sc_t
 *
 * discretised in the conservative Cleary & Monaghan (1999) form
 *
 *   m_i dC_i/dt = sum_j (m_i m_j / (rho_i rho_j)) (rho_i G_i + rho_j G_j) (C_i - C_j) F_ij,
 *
 * whose pair terms are antisymmetric, so sum_i m_i C_i (the solute) is kept to
 * round-off; walls carry no flux (they are left out). With one density it is
 * the usual 2 Gamma sum_j V_j (C_i - C_j) F_ij.
 *
 * Density follows the linear mixing rule rho = rho_1 + (rho_2 - rho_1) C.
 * Particle masses stay fixed (set from the initial density), so the volume
 * m / rho changes by O(Delta rho / rho) as C diffuses: that keeps the mass of
 * every particle, and with it the total mass, exact; the alternative (mass
 * following C at fixed volume) would make mass itself diffuse. */
#include "physics.h"

static isph_real gamma_eff(const isph_sim *s, int i) {
  isph_real g = s->prm.diffusivity;
  if (s->nut) g += s->nut[i] / s->prm.schmidt_t;
  return g;
}

void isph_scalar_diffuse(isph_sim *s, isph_real dt) {
  const isph_grid *g = &s->grid;
  int i, nf = s->n_fluid;
  if (!s->c) return;
  for (i = 0; i < nf; i++) { /* dC/dt into us (free until the predictor) */
    isph_real sum = 0, ri = s->rho[i], gi = ri * gamma_eff(s, i);
    long k;
    for (k = g->row[i]; k < g->row[i + 1]; k++) {
      int j = g->col[k];
      if (j >= nf || j == i) continue;
      isph_real w = s->m[j] / (ri * s->rho[j]);
      /* porous: V_j for m_j / rho_j with a symmetric pair weight, 1 / sqrt(eta_i eta_j), keeps the solute conserved */
      if (ISPH_SIM_POROUS(s)) w /= isph_sqrt(s->eta[i] * s->eta[j]);
      sum += w * (gi + s->rho[j] * gamma_eff(s, j)) * (s->c[i] - s->c[j]) * s->plf[k];
    }
    s->us[i] = sum;
  }
  for (i = 0; i < nf; i++) {
    s->c[i] += dt * s->us[i];
    s->rho[i] = s->prm.rho + (s->prm.scalar_rho - s->prm.rho) * s->c[i];
  }
}
