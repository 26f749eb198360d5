/* Porous media (seed eqs. 1a, 1b, 3; README "Method"): Darcy-Forchheimer drag
 * and the particles' porosity. See src/porous.h. */
#include "porous.h"

#include "porosity.h"

#if ISPH_WITH_POROUS

isph_real isph_porous_permeability(const isph_params *p, int zone, isph_real eta) {
  const isph_real *z = p->porous[zone];
  isph_real d = z[5], one = 1 - eta, k = eta * eta * d * d / (z[6] * one * one);
  if (p->permeability == ISPH_PERM_KOZENY_CARMAN) k *= eta;
  return k;
}

void isph_porous_drag_coefs(const isph_params *p, int zone, isph_real eta, isph_real *lin, isph_real *quad) {
  isph_real k, fch;
  *lin = *quad = 0;
  if (zone < 0 || !(eta < 1 - ISPH_R(1e-6))) return;
  k = isph_porous_permeability(p, zone, eta);
  *lin = p->nu * eta / k;
  if (!p->forchheimer) return;
  fch = ISPH_R(1.75) / isph_sqrt(150 * eta * eta * eta);
  *quad = fch * eta / isph_sqrt(k);
}

void isph_porous_update(isph_sim *s) {
  if (s->eta) isph_porosity_fill(&s->prm, s->kern.h, s->n, s->n_fluid, s->x, s->y, s->eta);
}

void isph_porous_drag(isph_sim *s, isph_real dt) {
  int i;
  if (!s->eta) return;
  for (i = 0; i < s->n_fluid; i++) {
    int zone;
    isph_real lin, quad, c;
    (void)isph_porosity_at(&s->prm, s->kern.h, s->x[i], s->y[i], &zone);
    if (s->prm.porous_drag == ISPH_DRAG_BLENDED && zone >= 0 && s->prm.porous[zone][4] < 1) {
      /* the zone's resistance times its indicator f = (1 - eta)/(1 - eta_k) */
      isph_real ek = s->prm.porous[zone][4];
      isph_porous_drag_coefs(&s->prm, zone, ek, &lin, &quad);
      lin *= (1 - s->eta[i]) / (1 - ek);
      quad *= (1 - s->eta[i]) / (1 - ek);
    } else {
      isph_porous_drag_coefs(&s->prm, zone, s->eta[i], &lin, &quad);
    }
    c = lin + quad * isph_sqrt(s->u[i] * s->u[i] + s->v[i] * s->v[i]);
    {
      isph_real u0 = s->us[i], v0 = s->vs[i];
      s->dfac[i] = 1 / (1 + dt * c);
      s->us[i] *= s->dfac[i];
      s->vs[i] *= s->dfac[i];
      s->stats.ledger.drag += isph_ledger_ke(s->m[i], u0, v0, s->us[i], s->vs[i]);
    }
  }
}

isph_real isph_porous_pair_mobility(const isph_sim *s, int i, int j) {
  isph_real ki = isph_sim_mobility(s, i) / s->rho[i], kj;
  if (j >= s->n_fluid) return ki;
  kj = isph_sim_mobility(s, j) / s->rho[j];
  return 2 * ki * kj / (ki + kj);
}

isph_real isph_porous_clear(const isph_sim *s, int i) {
  int zone;
  isph_real eta;
  if (!s->eta) return 1;
  eta = isph_porosity_at(&s->prm, s->kern.h, s->x[i], s->y[i], &zone);
  if (zone < 0 || !(s->prm.porous[zone][4] < 1)) return 1;
  return (eta - s->prm.porous[zone][4]) / (1 - s->prm.porous[zone][4]);
}

#else /* the porous model compiled out: scenes with zones are refused by isph_params_check */

isph_real isph_porous_permeability(const isph_params *p, int zone, isph_real eta) {
  (void)p, (void)zone, (void)eta;
  return 0;
}
void isph_porous_drag_coefs(const isph_params *p, int zone, isph_real eta, isph_real *lin, isph_real *quad) {
  (void)p, (void)zone, (void)eta;
  *lin = *quad = 0;
}
void isph_porous_update(isph_sim *s) { (void)s; }
isph_real isph_porous_pair_mobility(const isph_sim *s, int i, int j) { return 2 / (s->rho[i] + s->rho[j]); }
void isph_porous_drag(isph_sim *s, isph_real dt) { (void)s, (void)dt; }
isph_real isph_porous_clear(const isph_sim *s, int i) {
  (void)s, (void)i;
  return 1;
}

#endif
