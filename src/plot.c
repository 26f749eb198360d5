/* What every part of the plot writer shares (src/plot.h): the palette of
 * series colours and the logarithm of the log axes. */
#include "plot.h"

#include <math.h>

static const isph_colour palette[8] = {0x1F77B4UL, 0xD62728UL, 0x2CA02CUL, 0x9467BDUL,
                                       0xFF7F0EUL, 0x8C564BUL, 0xE377C2UL, 0x7F7F7FUL};

isph_colour isph_plot_colour(int k) { return palette[(k % 8 + 8) % 8]; }

double isph_plot_log10(double v) {
  static const double ln10 = 2.302585092994045684;
  double m = v, z, z2, term, sum = 0;
  int e = 0, k;
  if (!(v > 0) || v > 1e308) return v > 0 ? 308.3 : -400;
  while (m >= 10) {
    m /= 10;
    e++;
  }
  while (m < 1) {
    m *= 10;
    e--;
  }
  for (k = 0; k < 4; k++) m = sqrt(m); /* m^(1/16) in [1, 1.155): the series below converges fast */
  z = (m - 1) / (m + 1);               /* ln m = 2 (z + z^3/3 + z^5/5 + ...) */
  z2 = z * z;
  term = z;
  for (k = 1; k < 60; k += 2) {
    sum += term / k;
    term *= z2;
    if (term < 1e-20) break;
  }
  return e + 16 * 2 * sum / ln10;
}
