/* SPH smoothing kernels in 2D (forms and normalisations after PySPH
 * pysph/base/kernels.py). With q = r/h and W(r) = sigma w(q):
 *
 *   Wendland C2 (Wendland 1995):      w = (1 - q/2)^4 (2q + 1),           q < 2
 *   cubic spline (Monaghan 1992):     w = 1 - 3/2 q^2 + 3/4 q^3,          q < 1
 *                                       = 1/4 (2 - q)^3,                   1 <= q < 2
 *   quintic spline (Morris 1997):     w = (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5, each term
 *                                       only where its base is positive, q < 3
 *
 * dW/dr = sigma/h w'(q) and F = (1/r) dW/dr = sigma/h^2 w'(q)/q. Where a piece
 * reaches q = 0, w'(q)/q is expanded as a polynomial, so F has no division and
 * its limit at r = 0 is the polynomial's constant term; the other pieces have
 * q >= 1 and divide by q safely. Only + - * / are used (no pow). */
#include "kernel.h"

/* 2D normalisations sigma times h^2: Wendland C2 7 / (4 pi), cubic spline
 * 10 / (7 pi), quintic spline 7 / (478 pi). */
#define NORM_WENDLAND (ISPH_R(7.0) / (ISPH_R(4.0) * ISPH_PI))
#define NORM_CUBIC (ISPH_R(10.0) / (ISPH_R(7.0) * ISPH_PI))
#define NORM_QUINTIC (ISPH_R(7.0) / (ISPH_R(478.0) * ISPH_PI))

isph_real isph_kernel_support_factor(isph_kernel_kind kind) {
  switch (kind) {
  case ISPH_KERNEL_WENDLAND_C2: return ISPH_R(2.0);
  case ISPH_KERNEL_CUBIC: return ISPH_R(2.0);
  case ISPH_KERNEL_QUINTIC: return ISPH_R(3.0);
  default: return ISPH_R(0.0);
  }
}

static isph_real norm(isph_kernel_kind kind) {
  switch (kind) {
  case ISPH_KERNEL_WENDLAND_C2: return NORM_WENDLAND;
  case ISPH_KERNEL_CUBIC: return NORM_CUBIC;
  case ISPH_KERNEL_QUINTIC: return NORM_QUINTIC;
  default: return ISPH_R(0.0);
  }
}

void isph_kernel_init(isph_kernel *k, isph_kernel_kind kind, isph_real h) {
  k->kind = kind;
  k->h = h;
  k->inv_h = ISPH_R(1.0) / h;
  k->sigma = norm(kind) * k->inv_h * k->inv_h;
  k->support = isph_kernel_support_factor(kind) * h;
}

/* t^5 and t^4 of the spline pieces, by squaring. */
static isph_real pow5(isph_real t) {
  isph_real t2 = t * t;
  return t2 * t2 * t;
}

static isph_real pow4(isph_real t) {
  isph_real t2 = t * t;
  return t2 * t2;
}

/* w(q). Quintic, q < 1: the three powers summed and expanded,
 * 66 - 60 q^2 + 30 q^4 - 10 q^5. */
static isph_real shape_w(isph_kernel_kind kind, isph_real q) {
  isph_real t, q2;
  switch (kind) {
  case ISPH_KERNEL_WENDLAND_C2:
    if (q >= 2) return 0;
    t = 1 - ISPH_R(0.5) * q;
    return pow4(t) * (2 * q + 1);
  case ISPH_KERNEL_CUBIC:
    if (q >= 2) return 0;
    if (q < 1) return 1 + q * q * (ISPH_R(0.75) * q - ISPH_R(1.5));
    t = 2 - q;
    return ISPH_R(0.25) * t * t * t;
  case ISPH_KERNEL_QUINTIC:
    if (q >= 3) return 0;
    if (q < 1) {
      q2 = q * q;
      return 66 + q2 * (-60 + q2 * (30 - 10 * q));
    }
    if (q < 2) return pow5(3 - q) - 6 * pow5(2 - q);
    return pow5(3 - q);
  default: return 0;
  }
}

/* w'(q). Wendland: -5 q (1 - q/2)^3. Cubic: q (-3 + 9/4 q), then
 * -3/4 (2 - q)^2. Quintic: -5 [(3-q)^4 - 6 (2-q)^4 + 15 (1-q)^4], for q < 1
 * expanded to q (-120 + 120 q^2 - 50 q^3). */
static isph_real shape_dw(isph_kernel_kind kind, isph_real q) {
  isph_real t;
  switch (kind) {
  case ISPH_KERNEL_WENDLAND_C2:
    if (q >= 2) return 0;
    t = 1 - ISPH_R(0.5) * q;
    return -5 * q * t * t * t;
  case ISPH_KERNEL_CUBIC:
    if (q >= 2) return 0;
    if (q < 1) return q * (ISPH_R(2.25) * q - 3);
    t = 2 - q;
    return ISPH_R(-0.75) * t * t;
  case ISPH_KERNEL_QUINTIC:
    if (q >= 3) return 0;
    if (q < 1) return q * (-120 + q * q * (120 - 50 * q));
    if (q < 2) return -5 * (pow4(3 - q) - 6 * pow4(2 - q));
    return -5 * pow4(3 - q);
  default: return 0;
  }
}

/* w'(q)/q: the polynomials of shape_dw divided by q where they reach q = 0
 * (Wendland -5 (1 - q/2)^3, cubic -3 + 9/4 q, quintic -120 + 120 q^2 - 50 q^3);
 * the outer pieces (q >= 1) divide by q. */
static isph_real shape_f(isph_kernel_kind kind, isph_real q) {
  isph_real t;
  switch (kind) {
  case ISPH_KERNEL_WENDLAND_C2:
    if (q >= 2) return 0;
    t = 1 - ISPH_R(0.5) * q;
    return -5 * t * t * t;
  case ISPH_KERNEL_CUBIC:
    if (q >= 2) return 0;
    if (q < 1) return ISPH_R(2.25) * q - 3;
    t = 2 - q;
    return ISPH_R(-0.75) * t * t / q;
  case ISPH_KERNEL_QUINTIC:
    if (q >= 3) return 0;
    if (q < 1) return -120 + q * q * (120 - 50 * q);
    if (q < 2) return -5 * (pow4(3 - q) - 6 * pow4(2 - q)) / q;
    return -5 * pow4(3 - q) / q;
  default: return 0;
  }
}

/* r >= support returns 0 exactly, also where r inv_h rounds below the support
 * factor (float: 2h (1/h) may give 1.9999999). */
isph_real isph_kernel_w(const isph_kernel *k, isph_real r) {
  if (r >= k->support) return 0;
  return k->sigma * shape_w(k->kind, r * k->inv_h);
}

isph_real isph_kernel_dwdr(const isph_kernel *k, isph_real r) {
  if (r >= k->support) return 0;
  return k->sigma * k->inv_h * shape_dw(k->kind, r * k->inv_h);
}

isph_real isph_kernel_f(const isph_kernel *k, isph_real r) {
  if (r >= k->support) return 0;
  return k->sigma * k->inv_h * k->inv_h * shape_f(k->kind, r * k->inv_h);
}

void isph_kernel_grad(const isph_kernel *k, isph_real dx, isph_real dy, isph_real *gx, isph_real *gy) {
  isph_real f = isph_kernel_f(k, isph_sqrt(dx * dx + dy * dy));
  *gx = f * dx;
  *gy = f * dy;
}
