/* Round ticks and exact number printing (src/ticks.h). */
#include "ticks.h"

double isph_pow10i(int e) {
  double p = 1;
  int k, a = e < 0 ? -e : e;
  if (a > 300) a = 300;
  for (k = 0; k < a; k++) p *= 10;
  return e < 0 ? 1 / p : p;
}

/* floor(v) for |v| < 2^62 without libm. */
static long long floor_ll(double v) {
  long long k;
  if (v > 4e18) return 4000000000000000000LL;
  if (v < -4e18) return -4000000000000000000LL;
  k = (long long)v;
  if ((double)k > v) k--;
  return k;
}

static long long ceil_ll(double v) { return -floor_ll(-v); }

void isph_ticks_linear(double lo, double hi, int min_ticks, isph_ticks *t) {
  static const int mants[3] = {5, 2, 1};
  double span = hi - lo;
  int e, m;
  if (min_ticks < 2) min_ticks = 2;
  if (!(span > 0) || span > 1e300) { /* nothing to divide: one tick at lo */
    t->k0 = 0;
    t->n = 1;
    t->mant = 1;
    t->e10 = 0;
    t->step = lo;
    return;
  }
  /* the largest power of ten not above the span, then the largest round step with enough ticks */
  e = 0;
  while (isph_pow10i(e) > span && e > -300) e--;
  while (isph_pow10i(e + 1) <= span && e < 300) e++;
  for (;; e--) {
    for (m = 0; m < 3; m++) {
      double step = mants[m] * isph_pow10i(e);
      long long k0 = ceil_ll(lo / step), k1 = floor_ll(hi / step);
      if (k1 - k0 + 1 >= min_ticks || e < -300) {
        t->k0 = k0;
        t->n = (int)(k1 - k0 + 1 < 1000 ? k1 - k0 + 1 : 1000);
        t->mant = mants[m];
        t->e10 = e;
        t->step = step;
        return;
      }
    }
  }
}

double isph_ticks_value(const isph_ticks *t, int k) {
  if (t->n == 1 && t->k0 == 0 && t->mant == 1 && t->e10 == 0 && t->step != 1) return t->step;
  /* N / 10^-e rather than N * 10^e: one rounding, so 6 x 0.1 gives the double nearest 0.6 */
  if (t->e10 < 0) return (double)((t->k0 + k) * t->mant) / isph_pow10i(-t->e10);
  return (double)((t->k0 + k) * t->mant) * isph_pow10i(t->e10);
}

void isph_ticks_widen(double *lo, double *hi, int min_ticks, isph_ticks *t) {
  long long k0, k1;
  isph_ticks_linear(*lo, *hi, min_ticks, t);
  if (!(*hi > *lo) || t->step <= 0) return;
  k0 = floor_ll(*lo / t->step);
  k1 = ceil_ll(*hi / t->step);
  if (k1 - k0 + 1 > 1000) return;
  t->k0 = k0;
  t->n = (int)(k1 - k0 + 1);
  *lo = isph_ticks_value(t, 0);
  *hi = isph_ticks_value(t, t->n - 1);
}

/* Decimal digits of n > 0 into d (most significant first); their count. */
static int digits(unsigned long long n, char d[24]) {
  char r[24];
  int k = 0, i;
  do {
    r[k++] = (char)('0' + (int)(n % 10));
    n /= 10;
  } while (n > 0 && k < 23);
  for (i = 0; i < k; i++) d[i] = r[k - 1 - i];
  return k;
}

static void put_int(char *buf, int *at, int v) {
  char d[24];
  int n, i;
  if (v < 0) {
    buf[(*at)++] = '-';
    v = -v;
  } else {
    buf[(*at)++] = '+';
  }
  n = digits((unsigned long long)v, d);
  for (i = 0; i < n; i++) buf[(*at)++] = d[i];
}

void isph_number_scaled(long long N, int e, int decimals, int expo, char buf[ISPH_NUMBER_MAX]) {
  char d[24];
  int at = 0, n, i, point;
  unsigned long long a = N < 0 ? (unsigned long long)(-(N + 1)) + 1u : (unsigned long long)N;
  if (N < 0) buf[at++] = '-';
  n = digits(a, d);
  if (expo && a != 0) { /* d0.d1d2... e(e + n - 1), trailing zeros dropped */
    int last = n - 1;
    while (last > 0 && d[last] == '0') last--;
    buf[at++] = d[0];
    if (last > 0) buf[at++] = '.';
    for (i = 1; i <= last && at < ISPH_NUMBER_MAX - 6; i++) buf[at++] = d[i];
    buf[at++] = 'e';
    put_int(buf, &at, e + n - 1);
    buf[at] = '\0';
    return;
  }
  if (e >= 0) { /* N followed by e zeros, then the decimals */
    for (i = 0; i < n && at < ISPH_NUMBER_MAX - 2; i++) buf[at++] = d[i];
    for (i = 0; i < e && a != 0 && at < ISPH_NUMBER_MAX - 2; i++) buf[at++] = '0';
    if (decimals > 0 && at < ISPH_NUMBER_MAX - 2) buf[at++] = '.';
    for (i = 0; i < decimals && at < ISPH_NUMBER_MAX - 1; i++) buf[at++] = '0';
    buf[at] = '\0';
    return;
  }
  /* the point sits -e digits from the right of N; then pad to `decimals` */
  point = n + e; /* digits before the point */
  if (point <= 0) {
    buf[at++] = '0';
    buf[at++] = '.';
    for (i = 0; i < -point && at < ISPH_NUMBER_MAX - 1; i++) buf[at++] = '0';
    for (i = 0; i < n && at < ISPH_NUMBER_MAX - 1; i++) buf[at++] = d[i];
  } else {
    for (i = 0; i < point && at < ISPH_NUMBER_MAX - 1; i++) buf[at++] = d[i];
    buf[at++] = '.';
    for (i = point; i < n && at < ISPH_NUMBER_MAX - 1; i++) buf[at++] = d[i];
  }
  for (i = -e; i < decimals && at < ISPH_NUMBER_MAX - 1; i++) buf[at++] = '0';
  buf[at] = '\0';
}

void isph_ticks_label(const isph_ticks *t, int k, char buf[ISPH_NUMBER_MAX]) {
  long long N = (t->k0 + k) * t->mant, a0 = t->k0 * t->mant, a1 = (t->k0 + t->n - 1) * t->mant, big;
  int top = t->e10; /* magnitude of the largest label of the axis */
  if (t->n == 1 && t->k0 == 0 && t->mant == 1 && t->e10 == 0) {
    isph_number_format(t->step, 3, buf);
    return;
  }
  a0 = a0 < 0 ? -a0 : a0;
  a1 = a1 < 0 ? -a1 : a1;
  for (big = a0 > a1 ? a0 : a1; big >= 10; big /= 10) top++;
  if (top >= 5 || t->e10 < -3) { /* the whole axis in exponent notation */
    isph_number_scaled(N, t->e10, 0, 1, buf);
    if (N == 0) buf[0] = '0', buf[1] = '\0';
    return;
  }
  isph_number_scaled(N, t->e10, t->e10 < 0 ? -t->e10 : 0, 0, buf);
}

void isph_number_format(double v, int sig, char buf[ISPH_NUMBER_MAX]) {
  double a = v < 0 ? -v : v, unit;
  long long N, lim;
  int e = 0, k;
  if (v != v) {
    buf[0] = 'n', buf[1] = 'a', buf[2] = 'n', buf[3] = '\0';
    return;
  }
  if (a > 1e300) {
    k = 0;
    if (v < 0) buf[k++] = '-';
    buf[k++] = 'i', buf[k++] = 'n', buf[k++] = 'f', buf[k] = '\0';
    return;
  }
  if (sig < 1) sig = 1;
  if (sig > 6) sig = 6;
  if (a == 0) {
    buf[0] = '0', buf[1] = '\0';
    return;
  }
  while (isph_pow10i(e) > a && e > -300) e--;
  while (isph_pow10i(e + 1) <= a && e < 300) e++;
  /* N = a / 10^(e - sig + 1), rounded half up: sig digits */
  unit = isph_pow10i(e - sig + 1);
  N = floor_ll(a / unit + 0.5);
  lim = (long long)(isph_pow10i(sig) + 0.5);
  if (N >= lim) { /* 9.995 -> 10.0 */
    N /= 10;
    e++;
  }
  while (N % 10 == 0 && N > 0 && e - sig + 1 < 0) { /* trailing zeros after the point */
    N /= 10;
    sig--;
  }
  isph_number_scaled(v < 0 ? -N : N, e - sig + 1, 0, e >= 5 || e < -3, buf);
}
