/* Porous media: the Darcy-Forchheimer resistance of the seed's eq. (3)
 * (README "Method"; tests/measured/porous.md) and the porosity of the
 * particles, from the zones' field (porosity.h).
 *
 * A scene is porous when it has porous.N zones; only then are the porosity
 * eta_i and the drag factors carved (sim.c). Particles carry the Darcy
 * velocity u_d (seed eq. 1b), move with the seepage velocity u_d / eta and
 * have the representative volume V = m / (eta rho) (isph_sim_volume). */
#ifndef ISPH_POROUS_H
#define ISPH_POROUS_H

#include "simdata.h"

/* Linear and quadratic drag coefficients of the Darcy velocity at porosity
 * eta in zone k (seed eq. 3, written for the Darcy velocity: with the seepage
 * velocity u = u_d / eta, nu eta^2 u / K = (nu eta / K) u_d):
 *   R/rho = -(lin + quad |u_d|) u_d,  lin = nu eta / K,  quad = F_ch eta / sqrt(K),
 *   K = eta^n d50^2 / (alpha (1 - eta)^2) (n = 2 seed, 3 Kozeny-Carman),
 *   F_ch = 1.75 / sqrt(150 eta^3).
 * Both are 0 at eta = 1 or zone < 0. */
void isph_porous_drag_coefs(const isph_params *p, int zone, isph_real eta, isph_real *lin, isph_real *quad);

/* Permeability K [m^2] of zone k at porosity eta (0 < eta < 1). */
isph_real isph_porous_permeability(const isph_params *p, int zone, isph_real eta);

/* eta_i of every particle at its position (walls: 1, their volume is m / rho;
 * isph_porosity_fill). Nothing when the scene has no porous zone. */
void isph_porous_update(isph_sim *s);

/* Semi-implicit resistance (u /= 1 + dt c, as Basilisk's darcy.h, folded
 * into the projection):
 * d_i = 1 / (1 + dt c_i), c_i = lin_i + quad_i |u_d,i^n|, and u* *= d_i.
 * The PPE mobility and the pressure correction carry the same factor
 * (ppe.c, pgrad.c), so u^{n+1} = d_i (u* - dt (eta/rho) grad P): the whole
 * step is implicit in the drag, stable for any permeability, and a steady
 * seepage obeys Darcy-Forchheimer exactly. */
void isph_porous_drag(isph_sim *s, isph_real dt);

/* PPE pair coefficient kbar_ij = 2 k_i k_j / (k_i + k_j), the harmonic mean
 * of the mobilities k = eta d / rho (Cleary & Monaghan 1999's mean: it keeps
 * the normal flux continuous across the diffuse interface); a wall j takes k_i. */
isph_real isph_porous_pair_mobility(const isph_sim *s, int i, int j);

/* Fraction of pure fluid at particle i, 1 - f_k = (eta_i - eta_k)/(1 - eta_k):
 * the smooth blend that switches the SPS closure off inside the zones. */
isph_real isph_porous_clear(const isph_sim *s, int i);

#endif
