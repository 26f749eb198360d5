/* Axis ticks at round numbers (1, 2 or 5 times a power of ten) and the
 * numbers printed beside them, computed with + - * / and integers only and
 * printed digit by digit, so that a labelled picture has the same bits on
 * every platform and C library. */
#ifndef ISPH_TICKS_H
#define ISPH_TICKS_H

#include <stddef.h>

#define ISPH_NUMBER_MAX 16 /* bytes of a printed number, NUL included */

typedef struct isph_ticks {
  long long k0;  /* ticks at k step, k = k0 .. k0 + n - 1 */
  int n;
  int mant, e10; /* step = mant 10^e10, mant in {1, 2, 5} */
  double step;
} isph_ticks;

/* 10^e for |e| <= 300 (products of tens; the negative powers one division). */
double isph_pow10i(int e);
/* Ticks inside [lo, hi] (lo < hi, finite) at the largest round step that
 * gives at least min_ticks of them (at least 2 when the range allows). */
void isph_ticks_linear(double lo, double hi, int min_ticks, isph_ticks *t);
/* [*lo, *hi] rounded out to the round step of isph_ticks_linear, and the
 * ticks of the rounded range. */
void isph_ticks_widen(double *lo, double *hi, int min_ticks, isph_ticks *t);
/* The value of tick k (0 .. n-1). */
double isph_ticks_value(const isph_ticks *t, int k);
/* The label of tick k, with as many decimals as the step needs ("0.05",
 * "2500", "1e-6" beyond 1e5 or below 1e-3). */
void isph_ticks_label(const isph_ticks *t, int k, char buf[ISPH_NUMBER_MAX]);
/* v to `sig` significant digits (1..6), trailing zeros dropped ("2.86e+3"
 * style beyond 1e5 or below 1e-3, "-0.0123" within); "nan", "inf", "-inf". */
void isph_number_format(double v, int sig, char buf[ISPH_NUMBER_MAX]);
/* N 10^e with `decimals` digits after the point (plain notation), or in
 * exponent notation when `expo` is set. */
void isph_number_scaled(long long N, int e, int decimals, int expo, char buf[ISPH_NUMBER_MAX]);

#endif
