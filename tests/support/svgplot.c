/* Log-log scatter panels with a Pareto front (tests/support/svgplot.h) on the
 * library's plot writer (src/plot.c). */
#include "svgplot.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int usable(double c, double e) { return c > 0 && e > 0 && c == c && e == e; }

int svg_pareto(const double *cost, const double *err, int n, int *front) {
  int i, j, count = 0;
  for (i = 0; i < n; i++) {
    front[i] = usable(cost[i], err[i]);
    for (j = 0; front[i] && j < n; j++)
      if (j != i && usable(cost[j], err[j]) &&
          ((cost[j] < cost[i] && err[j] <= err[i] * (1 + SVG_ERR_EQUAL)) ||
           (cost[j] <= cost[i] && err[j] < err[i] / (1 + SVG_ERR_EQUAL))))
        front[i] = 0;
    count += front[i];
  }
  return count;
}

static int by_x(const void *a, const void *b) {
  const svg_point *p = a, *q = b;
  return p->x < q->x ? -1 : p->x > q->x;
}

void svg_panel(isph_plot_surface *s, double x0, double y0, double w, double h, const char *title, const char *xlabel,
               const char *ylabel, const svg_point *pt, int n, const double *levels, int nlevels) {
  size_t m = (size_t)(n > 0 ? n : 1);
  double *x = malloc(8 * m * sizeof *x), *y = x + 2 * m, *sx = y + 2 * m, *sy = sx + 2 * m;
  int *ring = malloc(m * sizeof *ring), *group = malloc(m * sizeof *group);
  svg_point *fr = malloc(m * sizeof *fr);
  isph_plot_series ser[9];
  isph_plot_panel p;
  char (*lab)[24] = malloc((size_t)(nlevels > 0 ? nlevels : 1) * sizeof *lab);
  const char **labels = malloc((size_t)(nlevels > 0 ? nlevels : 1) * sizeof *labels);
  int i, g, k = 0, nf = 0, ns = 0;
  if (!x || !ring || !group || !fr || !lab || !labels) abort();
  memset(ser, 0, sizeof ser);
  for (g = 0; g < 8; g++) { /* one dot series per group, ringed on the front */
    int first = k;
    for (i = 0; i < n; i++)
      if ((pt[i].group & 7) == g) {
        x[k] = pt[i].x;
        y[k] = pt[i].y;
        ring[k] = pt[i].front;
        k++;
      }
    if (k == first) continue;
    ser[ns].x = x + first;
    ser[ns].y = y + first;
    ser[ns].ring = ring + first;
    ser[ns].n = k - first;
    ser[ns].colour = isph_plot_colour(g);
    ser[ns].style = ISPH_PLOT_DOTS;
    ns++;
  }
  for (i = 0; i < n; i++) /* the staircase: what the cost buys, from cheap to dear */
    if (pt[i].front && pt[i].x > 0 && pt[i].y > 0) fr[nf++] = pt[i];
  qsort(fr, (size_t)nf, sizeof *fr, by_x);
  for (i = 0, k = 0; i < nf; i++) {
    if (i > 0) sx[k] = fr[i].x, sy[k] = fr[i - 1].y, k++;
    sx[k] = fr[i].x, sy[k] = fr[i].y, k++;
  }
  if (k > 0) {
    ser[ns].x = sx;
    ser[ns].y = sy;
    ser[ns].n = k;
    ser[ns].colour = 0x000000UL;
    ser[ns].style = ISPH_PLOT_LINE;
    ser[ns].width = 1.5;
    ns++;
  }
  for (i = 0; i < nlevels; i++) {
    snprintf(lab[i], sizeof lab[i], "%g %%", 100 * levels[i]);
    labels[i] = lab[i];
  }
  memset(&p, 0, sizeof p);
  p.x = x0;
  p.y = y0;
  p.w = w;
  p.h = h;
  p.title = title;
  p.xa.label = xlabel;
  p.xa.log = 1;
  p.ya.label = ylabel;
  p.ya.log = 1;
  p.series = ser;
  p.nseries = ns;
  p.levels = levels;
  p.level_labels = labels;
  p.nlevels = nlevels;
  isph_plot_panel_draw(s, &p);
  free(x);
  free(ring);
  free(group);
  free(fr);
  free(lab);
  free(labels);
}

void svg_legend(isph_plot_surface *s, double x0, double y0, const char *const *names, int ngroups) {
  double x = x0;
  int g;
  for (g = 0; g < ngroups; g++) {
    isph_plot_dot(s, x, y0 - 4, 4, isph_plot_colour(g), 0);
    isph_plot_text(s, x + 8, y0, 0, 0, 0, 0x000000UL, names[g]);
    x += 16 + isph_plot_text_width(s, names[g]);
  }
  isph_plot_dot(s, x, y0 - 4, 5, 0xFFFFFFUL, 1);
  isph_plot_text(s, x + 9, y0, 0, 0, 0, 0x000000UL, "Pareto front (black staircase)");
}
