/* The measurements of `make compare` (tests/tools/compare.c), apart from the driver
 * so that tests/unit/test_compare.c checks them. Definitions:
 * tests/measured/operators.md. Sums are in double, in index order. */
#ifndef ISPH_COMPARE_METRICS_H
#define ISPH_COMPARE_METRICS_H

#include "simdata.h"

/* Lowest bottom of the fluid.N rectangles: the bed [m]. */
double cmp_bed(const isph_params *p);
/* Depth H: highest top minus lowest bottom of the fluid.N rectangles [m]. */
double cmp_depth(const isph_params *p);
/* Reduced gravity g' = |g| |rho_2 - rho_1| / min(rho_1, rho_2) [m/s^2],
 * rho_1 = fluid.rho, rho_2 = scalar.rho (the Boussinesq g' of the lock-exchange
 * theory, referred to the light fluid as in cases/lock_exchange.case). */
double cmp_reduced_gravity(const isph_params *p);

/* Gate of a lock exchange: the right edge of scalar.1, which must be a lock of
 * heavier fluid (scalar.rho > fluid.rho) reaching the left end of the fluid.
 * 0 and *x_gate, or -1 and a message in why[0..nwhy) when the scene is not one. */
int cmp_lock_gate(const isph_params *p, double *x_gate, char *why, int nwhy);
/* Dense front: the largest x of a fluid particle of the heavy fluid (C >= 1/2)
 * with its centre in the lower half of the depth, y < bed + H/2, so that the
 * light current along the surface and anything thrown up near it do not count
 * [m]; -HUGE_VAL when there is none. */
double cmp_front_x(const isph_sim *s, double bed, double H);
/* Light front: the smallest x of a fluid particle of the light fluid (C < 1/2)
 * in the upper half, y >= bed + H/2 [m]; HUGE_VAL when there is none. */
double cmp_surface_front_x(const isph_sim *s, double bed, double H);
/* Front speed over the slumping phase from the distance d[k] the front has
 * gone past the gate at time t[k]: the window opens at the first sample with
 * d >= from_H * H and closes at the first with d >= to_H * H; U is the
 * least-squares slope of d(t) over every sample t[k] in [t_open, t_close].
 * Returns 0 with *U, *t_open, *t_close; -1 when the front never closed the
 * window or the window holds fewer than 3 samples (*t_open is then NaN
 * unless the window opened). */
int cmp_front_speed(const double *t, const double *d, int n, double H, double from_H, double to_H, double *U,
                    double *t_open, double *t_close);

/* Linear momentum of the fluid, sum m u [kg/s per m depth]. */
void cmp_momentum(const isph_sim *s, double P[2]);
/* External force on the fluid, sum m (g + f) [N per m depth]. */
void cmp_external_force(const isph_sim *s, double F[2]);
/* Momentum scale: sum m |u| [kg/s per m depth] (of the initial state). */
double cmp_momentum_scale(const isph_sim *s);
/* Drift |P - P0 - t F| / scale (Euclidean norm of the 2-vector). */
double cmp_momentum_drift(const double P[2], const double P0[2], const double F[2], double t, double scale);

#endif
