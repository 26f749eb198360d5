/* Kernel tests: normalisation, lattice identities, derivatives against finite
 * differences, F = (1/r) dW/dr and its limit at r = 0, zero beyond support. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>

#include "kernel.h"

static const isph_kernel_kind kinds[3] = {ISPH_KERNEL_WENDLAND_C2, ISPH_KERNEL_CUBIC, ISPH_KERNEL_QUINTIC};
/* h / particle spacing: 1.2-1.5 is the usual range for the cubic and Wendland kernels. */
static const double ratios[3] = {1.2, 1.3, 1.5};
#define DX 0.01 /* particle spacing [m] */
/* The quadrature lattice for the integral identities is FINE times finer than
 * the particle spacing: at the particle spacing itself the lattice sums are
 * not 1 and -2 to 1e-3 (Wendland: 1.8% off at h/dx = 1.2, its position
 * divergence 7% off; printed by the tests below). */
#define FINE 4

/* |got - want| <= tol, else print both and fail. */
static void near(double got, double want, double tol, const char *what, const isph_kernel *k, double r) {
  if (!(fabs(got - want) <= tol)) {
    print_error("%s (%s, h=%g, r/h=%.9g): got %.17g, want %.17g, |diff| %.3g > tol %.3g\n", what,
                isph_params_choice(ISPH_CHOICE_KERNEL, k->kind), (double)k->h, r / (double)k->h, got, want, fabs(got - want), tol);
    fail();
  }
}

/* Largest |w'(q)| sampled, times sigma/h: the scale of dW/dr. */
static double dwdr_scale(const isph_kernel *k) {
  double m = 0;
  int i;
  for (i = 0; i <= 3000; i++) {
    double d = fabs((double)isph_kernel_dwdr(k, (isph_real)(k->support * i / 3000.0)));
    if (d > m) m = d;
  }
  return m;
}

static void test_init_and_names(void **state) {
  int a;
  (void)state;
  for (a = 0; a < 3; a++) {
    isph_kernel k;
    isph_kernel_init(&k, kinds[a], (isph_real)0.013);
    assert_int_equal(k.kind, kinds[a]);
    near(k.inv_h * k.h, 1, 4 * ISPH_REAL_EPS, "h * inv_h", &k, 0); /* two roundings */
    near(k.support, isph_kernel_support_factor(kinds[a]) * k.h, 0, "support", &k, 0);
    assert_true(k.sigma > 0);
  }
  assert_true(isph_kernel_support_factor(ISPH_KERNEL_WENDLAND_C2) == 2);
  assert_true(isph_kernel_support_factor(ISPH_KERNEL_CUBIC) == 2);
  assert_true(isph_kernel_support_factor(ISPH_KERNEL_QUINTIC) == 3);
  assert_string_equal(isph_params_choice(ISPH_CHOICE_KERNEL, ISPH_KERNEL_WENDLAND_C2), "wendland");
  assert_string_equal(isph_params_choice(ISPH_CHOICE_KERNEL, ISPH_KERNEL_CUBIC), "cubic");
  assert_string_equal(isph_params_choice(ISPH_CHOICE_KERNEL, ISPH_KERNEL_QUINTIC), "quintic");
  assert_string_equal(isph_params_choice(ISPH_CHOICE_KERNEL, (isph_kernel_kind)7), "unknown");
}

/* Sum over lattice points (a d, b d) of W (what = 0) or of
 * -(r . grad W) = -F r^2 (what = 1, the position divergence div r), times d^2. */
static double lattice_sum(const isph_kernel *k, double d, int what) {
  int m = (int)(k->support / d) + 2, a, b;
  double s = 0;
  for (a = -m; a <= m; a++)
    for (b = -m; b <= m; b++) {
      isph_real x = (isph_real)(a * d), y = (isph_real)(b * d), gx, gy;
      if (what == 0) {
        s += (double)isph_kernel_w(k, isph_sqrt(x * x + y * y)) * d * d;
      } else {
        isph_kernel_grad(k, x, y, &gx, &gy);
        s -= (double)(x * gx + y * gy) * d * d;
      }
    }
  return s;
}

/* (a) integral of W = 1. Tolerance 1e-3 (brief); the quadrature error of a
 * lattice with h/d >= 4.8 is below 2e-5 for all three kernels, and the float
 * rounding of ~1000 terms adds < 1e-4. */
static void test_integral_is_one(void **state) {
  int a, b;
  (void)state;
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++) {
      isph_kernel k;
      isph_kernel_init(&k, kinds[a], (isph_real)(ratios[b] * DX));
      near(lattice_sum(&k, DX / FINE, 0), 1, 1e-3, "integral of W", &k, 0);
      print_message("  %-8s h/dx=%.1f  sum W dV - 1: lattice dx/%d %+.2e, particle lattice dx %+.2e\n",
                    isph_params_choice(ISPH_CHOICE_KERNEL, k.kind), ratios[b], FINE, lattice_sum(&k, DX / FINE, 0) - 1,
                    lattice_sum(&k, DX, 0) - 1);
    }
}

/* (f) position divergence div r = -sum_j V_j r_ij . grad_i W_ij = d = 2
 * (free-surface detection, src/pairs.c). Tolerance 1e-3, same reasons as (a). */
static void test_position_divergence(void **state) {
  int a, b;
  (void)state;
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++) {
      isph_kernel k;
      isph_kernel_init(&k, kinds[a], (isph_real)(ratios[b] * DX));
      near(lattice_sum(&k, DX / FINE, 1), 2, 1e-3, "div r", &k, 0);
      print_message("  %-8s h/dx=%.1f  div r - 2: lattice dx/%d %+.2e, particle lattice dx %+.2e\n",
                    isph_params_choice(ISPH_CHOICE_KERNEL, k.kind), ratios[b], FINE, lattice_sum(&k, DX / FINE, 1) - 2,
                    lattice_sum(&k, DX, 1) - 2);
    }
}

/* (b) sum_j V_j grad_i W_ij = 0 for a particle at a point of a full lattice
 * of spacing DX whose origin (0.37, 0.21) is off zero, so the separations
 * carry rounding. Tolerance relative to one term at r = dx: 1e-10 (brief) or,
 * if larger, N terms x 4 roundings x (1 + |x_i|/dx) eps, the rounding of the
 * separations x_i - x_j (float: about 1e-4). */
static void test_gradient_sum_vanishes(void **state) {
  const isph_real x0 = (isph_real)0.37, y0 = (isph_real)0.21, v = (isph_real)(DX * DX);
  int a, b, i, j;
  (void)state;
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++) {
      isph_kernel k;
      isph_real sx = 0, sy = 0, gx, gy;
      int m, terms = 0;
      double term, tol;
      isph_kernel_init(&k, kinds[a], (isph_real)(ratios[b] * DX));
      m = (int)(k.support / DX) + 2;
      for (i = -m; i <= m; i++)
        for (j = -m; j <= m; j++) {
          isph_real xj = x0 + (isph_real)(i * DX), yj = y0 + (isph_real)(j * DX);
          isph_kernel_grad(&k, x0 - xj, y0 - yj, &gx, &gy);
          if (gx != 0 || gy != 0) terms++;
          sx += v * gx;
          sy += v * gy;
        }
      term = fabs((double)(v * isph_kernel_f(&k, (isph_real)DX)) * DX);
      tol = terms * 4 * (1 + 0.37 / DX) * ISPH_REAL_EPS;
      if (tol < 1e-10) tol = 1e-10;
      assert_true(terms > 8);
      near(sx / term, 0, tol, "sum V grad W, x", &k, 0);
      near(sy / term, 0, tol, "sum V grad W, y", &k, 0);
    }
}

/* (c) dW/dr against the central difference (W(r+e) - W(r-e)) / (2e) at r/h
 * from 2e/h past the support, breakpoints included. Error: truncation
 * e^2/6 |W'''| + rounding eps |W| / e. Double: e = 1e-5 h, tolerance 1e-6 of
 * max|dW/dr|. Float: e = 1e-2 h (near the optimum eps^(1/3) h), tolerance
 * 3e-3 of max|dW/dr| (the rounding term, about 1e-5 |W|/h / 1e-2, and the
 * truncation, 2e-5 |W'''|, are each below 1e-3 of the scale). */
#if ISPH_REAL_FLOAT
#define FD_STEP 1e-2
#define FD_TOL 3e-3
#else
#define FD_STEP 1e-5
#define FD_TOL 1e-6
#endif

static void check_fd(const isph_kernel *k, double q, double scale) {
  isph_real r = (isph_real)(q * k->h), e = (isph_real)(FD_STEP * k->h);
  isph_real rp = r + e, rm = r - e;
  double fd = ((double)isph_kernel_w(k, rp) - (double)isph_kernel_w(k, rm)) / ((double)rp - (double)rm);
  near((double)isph_kernel_dwdr(k, r), fd, FD_TOL * scale, "dW/dr vs central difference", k, (double)r);
}

static void test_derivative_matches_difference(void **state) {
  int a, i;
  (void)state;
  for (a = 0; a < 3; a++) {
    isph_kernel k;
    double scale, qmax;
    isph_kernel_init(&k, kinds[a], (isph_real)(1.3 * DX));
    scale = dwdr_scale(&k);
    qmax = (double)isph_kernel_support_factor(kinds[a]) + 0.2;
    for (i = 0; i < 1000; i++) check_fd(&k, 2 * FD_STEP + (qmax - 2 * FD_STEP) * i / 999.0, scale);
    check_fd(&k, 1, scale);
    check_fd(&k, 2, scale);
    if (kinds[a] == ISPH_KERNEL_QUINTIC) check_fd(&k, 3, scale);
  }
}

/* (d) F(r) r = dW/dr for r > 0: the two are computed by different
 * polynomials, each with about 8 roundings: tolerance 32 eps of max|dW/dr|.
 * F(0) is the limit: F(q h) - F(0) = O(q) with slope below 1.5 |F(0)| per
 * unit q (Wendland 7.5/5, cubic 2.25/3, quintic 0), so at q = 1e-6 (double)
 * or 1e-3 (float) the tolerance is 2 q |F(0)| plus 16 eps. */
#if ISPH_REAL_FLOAT
#define Q_TINY 1e-3
#else
#define Q_TINY 1e-6
#endif

static void test_f_is_dwdr_over_r(void **state) {
  int a, i;
  (void)state;
  for (a = 0; a < 3; a++) {
    isph_kernel k;
    double scale, f0;
    isph_kernel_init(&k, kinds[a], (isph_real)(1.3 * DX));
    scale = dwdr_scale(&k);
    for (i = 1; i <= 2000; i++) {
      isph_real r = (isph_real)(k.support * i / 2000.0);
      near((double)(isph_kernel_f(&k, r) * r), (double)isph_kernel_dwdr(&k, r), 32 * ISPH_REAL_EPS * scale,
           "F(r) r vs dW/dr", &k, (double)r);
    }
    f0 = (double)isph_kernel_f(&k, 0);
    assert_true(f0 < 0 && isph_finite(f0));
    near((double)isph_kernel_f(&k, (isph_real)(Q_TINY * k.h)), f0,
         (2 * Q_TINY + 16 * ISPH_REAL_EPS) * fabs(f0), "F(tiny r) vs F(0)", &k, Q_TINY * k.h);
  }
}

/* F(0) = W''(0), independently of the F polynomials: W is even in r, so
 * 2 (W(e) - W(0)) / e^2 = W''(0) (1 + O(e/h)); the O term is below e/h for
 * the three kernels (Wendland 0.8 e/h, cubic 0.5 e/h, quintic O(e^2)),
 * rounding adds 2.2 eps h^2/e^2. Double e = 1e-4 h, float e = 2e-2 h. */
#if ISPH_REAL_FLOAT
#define E_CURV 2e-2
#else
#define E_CURV 1e-4
#endif

static void test_f0_is_curvature(void **state) {
  int a;
  (void)state;
  for (a = 0; a < 3; a++) {
    isph_kernel k;
    isph_real e;
    double curv, f0, tol = 1.5 * (E_CURV + 3 * ISPH_REAL_EPS / (E_CURV * E_CURV));
    isph_kernel_init(&k, kinds[a], (isph_real)(1.3 * DX));
    e = (isph_real)(E_CURV * k.h);
    curv = 2 * ((double)isph_kernel_w(&k, e) - (double)isph_kernel_w(&k, 0)) / ((double)e * (double)e);
    f0 = (double)isph_kernel_f(&k, 0);
    near(curv / f0, 1, tol, "F(0) vs W''(0)", &k, 0);
  }
}

/* (e) W, dW/dr, F and grad W are exactly zero at and beyond the support. */
static void test_zero_beyond_support(void **state) {
  int a, i;
  (void)state;
  for (a = 0; a < 3; a++) {
    isph_kernel k;
    isph_kernel_init(&k, kinds[a], (isph_real)(1.3 * DX));
    for (i = 0; i <= 300; i++) {
      isph_real r = k.support * (isph_real)(1 + i * 0.01), gx = 1, gy = 1;
      assert_true(isph_kernel_w(&k, r) == 0);
      assert_true(isph_kernel_dwdr(&k, r) == 0);
      assert_true(isph_kernel_f(&k, r) == 0);
      isph_kernel_grad(&k, r * (isph_real)0.6, r * (isph_real)0.8001, &gx, &gy);
      assert_true(gx == 0 && gy == 0);
    }
    /* and positive just inside it */
    assert_true(isph_kernel_w(&k, k.support * (isph_real)0.99) > 0);
    assert_true(isph_kernel_dwdr(&k, k.support * (isph_real)0.99) < 0);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_init_and_names),
      cmocka_unit_test(test_integral_is_one),
      cmocka_unit_test(test_position_divergence),
      cmocka_unit_test(test_gradient_sum_vanishes),
      cmocka_unit_test(test_derivative_matches_difference),
      cmocka_unit_test(test_f_is_dwdr_over_r),
      cmocka_unit_test(test_f0_is_curvature),
      cmocka_unit_test(test_zero_beyond_support),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
