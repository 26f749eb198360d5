/* The porosity field of the porous zones (seed eq. 1b; the field itself is
 * porosity.c's: eta = 1 - max_k f_k (1 - eta_k), f_k a product of cubic
 * smoothsteps over porous.width h across the zone's edges): a
 * function of the case's parameters and of position only, so the scene's
 * set-up (sim.c: the masses of the particles in a zone) and the porous
 * model (porous.c) both use it without depending on each other. */
#ifndef ISPH_POROSITY_H
#define ISPH_POROSITY_H

#include "isph/params.h"

/* Porosity at (x, y), eta = 1 - max_k f_k (1 - eta_k), with the smooth
 * indicator of zone k f_k = S(ax0) S(ax1) S(ay0) S(ay1), S the cubic
 * smoothstep of the signed distance to each edge over porous.width * h
 * (centred on the edge; a step when the width is 0). *zone gets the zone
 * that sets eta there, -1 outside every zone (zone may be NULL). */
isph_real isph_porosity_at(const isph_params *p, isph_real h, isph_real x, isph_real y, int *zone);

/* eta[i] of each of the n particles at (x[i], y[i]): the field for the
 * first n_fluid (fluid), 1 for the walls (their volume is m / rho). */
void isph_porosity_fill(const isph_params *p, isph_real h, int n, int n_fluid, const isph_real *x,
                        const isph_real *y, isph_real *eta);

#endif
