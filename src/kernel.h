/* SPH smoothing kernels in 2D: W(r,h), dW/dr, and the gradient factor
 * F(r) = (1/r) dW/dr, so that grad_i W_ij = F(r_ij) * (r_i - r_j).
 * Forms and 2D normalisations after PySPH pysph/base/kernels.py (kernel.c). */
#ifndef ISPH_KERNEL_H
#define ISPH_KERNEL_H

#include "isph/params.h" /* isph_kernel_kind */
#include "isph/real.h"

typedef struct isph_kernel {
  isph_kernel_kind kind;
  isph_real h;       /* smoothing length [m] */
  isph_real inv_h;   /* 1/h [1/m] */
  isph_real sigma;   /* 2D normalisation [1/m^2] */
  isph_real support; /* support radius [m]: 2h or 3h */
} isph_kernel;

/* Set up kernel k of the given kind and smoothing length h > 0. */
void isph_kernel_init(isph_kernel *k, isph_kernel_kind kind, isph_real h);
/* Support radius in units of h (2 or 3). */
isph_real isph_kernel_support_factor(isph_kernel_kind kind);

/* W(r) [1/m^2], r >= 0; exactly zero at and beyond the support. */
isph_real isph_kernel_w(const isph_kernel *k, isph_real r);
/* dW/dr [1/m^3], r >= 0; exactly zero at and beyond the support. */
isph_real isph_kernel_dwdr(const isph_kernel *k, isph_real r);
/* F(r) = (1/r) dW/dr [1/m^4]; at r = 0 its finite limit W''(0) (a polynomial
 * in q = r/h, no division by r); exactly zero at and beyond the support. */
isph_real isph_kernel_f(const isph_kernel *k, isph_real r);
/* grad_i W for the separation (dx, dy) = r_i - r_j: g = F(r) (dx, dy). */
void isph_kernel_grad(const isph_kernel *k, isph_real dx, isph_real dy, isph_real *gx, isph_real *gy);

#endif
