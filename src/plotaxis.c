/* The axes of a plot panel (src/plotparts.h): the range over the data,
 * widened to round ticks (or whole decades on a log axis), the pixel of a
 * value, the grid, ticks and labels. */
#include "plotparts.h"

#define GRID 0xDDDDDDUL

static double floor_d(double v) {
  long long k = (long long)v;
  if ((double)k > v) k--;
  return (double)k;
}

isph_plot_box isph_plot_inner(const isph_plot_panel *p) {
  isph_plot_box b;
  b.x0 = p->x + ISPH_PLOT_ML;
  b.y0 = p->y + ISPH_PLOT_MT;
  b.w = p->w - ISPH_PLOT_ML - ISPH_PLOT_MR;
  b.h = p->h - ISPH_PLOT_MT - ISPH_PLOT_MB;
  return b;
}

int isph_plot_usable(const isph_plot_scale *a, double v) { return v == v && v - v == 0 && (!a->log || v > 0); }

double isph_plot_coord(const isph_plot_scale *a, double v) {
  double u = a->log ? isph_plot_log10(v) : v;
  return a->p0 + (a->p1 - a->p0) * (u - a->lo) / (a->hi - a->lo);
}

/* The range of an axis over the data of every series (axis 0: x, 1: y) and the levels. */
void isph_plot_scale_fit(isph_plot_scale *a, const isph_plot_axis *spec, const isph_plot_panel *p, int which) {
  double lo = 0, hi = 0;
  int any = 0, k, i;
  a->log = spec->log;
  if (spec->lo < spec->hi) {
    lo = spec->lo;
    hi = spec->hi;
    any = 1;
  } else {
    for (k = 0; k < p->nseries; k++) {
      const isph_plot_series *s = &p->series[k];
      for (i = 0; i < s->n; i++) {
        double v = which ? s->y[i] : s->x[i], o = which ? s->x[i] : s->y[i];
        if (!isph_plot_usable(a, v) || !(o == o && o - o == 0)) continue;
        if (!any || v < lo) lo = v;
        if (!any || v > hi) hi = v;
        any = 1;
      }
    }
    for (k = 0; which && k < p->nlevels; k++)
      if (isph_plot_usable(a, p->levels[k])) {
        if (!any || p->levels[k] < lo) lo = p->levels[k];
        if (!any || p->levels[k] > hi) hi = p->levels[k];
        any = 1;
      }
  }
  if (!any) lo = a->log ? 1 : 0, hi = a->log ? 10 : 1;
  if (a->log) {
    double l0 = isph_plot_log10(lo), l1 = isph_plot_log10(hi);
    a->lo = floor_d(l0 + 1e-9); /* whole decades around the data, a rounding of log10 forgiven */
    a->hi = -floor_d(-l1 + 1e-9);
    if (a->hi <= a->lo) a->hi = a->lo + 1;
    return;
  }
  if (!(hi > lo)) { /* one value: a range around it */
    double d = lo < 0 ? -lo : lo;
    d = d > 0 ? 0.1 * d : 1;
    lo -= d;
    hi += d;
  }
  if (spec->lo < spec->hi) {
    isph_ticks_linear(lo, hi, 4, &a->t);
  } else {
    isph_ticks_widen(&lo, &hi, 4, &a->t);
  }
  a->lo = lo;
  a->hi = hi;
}

/* Tick positions and labels: round values, or every decade of a log axis. */
static int tick_count(const isph_plot_scale *a) { return a->log ? (int)(a->hi - a->lo + 0.5) + 1 : a->t.n; }

static double tick_at(const isph_plot_scale *a, int k, char label[ISPH_NUMBER_MAX]) {
  if (a->log) {
    int d = (int)(a->lo + (a->lo < 0 ? -0.5 : 0.5)) + k;
    isph_number_scaled(1, d, 0, 1, label);
    return a->p0 + (a->p1 - a->p0) * ((double)d - a->lo) / (a->hi - a->lo);
  }
  isph_ticks_label(&a->t, k, label);
  return isph_plot_coord(a, isph_ticks_value(&a->t, k));
}

/* Light lines at 2..9 times each decade of a log axis of 4 decades or fewer. */
static void minor_grid(isph_plot_surface *s, const isph_plot_scale *a, int vertical, double from, double to) {
  static const double log_m[8] = {0.30103, 0.47712, 0.60206, 0.69897, 0.77815, 0.84510, 0.90309, 0.95424};
  double d;
  int m;
  if (!a->log || a->hi - a->lo > 4.5) return;
  for (d = a->lo; d < a->hi - 0.5; d += 1)
    for (m = 0; m < 8; m++) {
      double c = a->p0 + (a->p1 - a->p0) * (d + log_m[m] - a->lo) / (a->hi - a->lo);
      if (vertical) isph_plot_line(s, c, from, c, to, 0xEEEEEEUL, 1, 0);
      else isph_plot_line(s, from, c, to, c, 0xEEEEEEUL, 1, 0);
    }
}

void isph_plot_axes_draw(isph_plot_surface *s, const isph_plot_panel *p, const isph_plot_scale *ax,
                         const isph_plot_scale *ay) {
  isph_plot_box box = isph_plot_inner(p);
  double x0 = box.x0, y0 = box.y0, pw = box.w, ph = box.h;
  char b[ISPH_NUMBER_MAX];
  int k, n = tick_count(ax), every = n > 12 ? (n + 11) / 12 : 1;
  minor_grid(s, ax, 1, y0, y0 + ph);
  minor_grid(s, ay, 0, x0, x0 + pw);
  for (k = 0; k < n; k++) {
    double X = tick_at(ax, k, b);
    isph_plot_line(s, X, y0, X, y0 + ph, GRID, 1, 0);
    isph_plot_line(s, X, y0 + ph, X, y0 + ph + 4, ISPH_PLOT_INK, 1, 0);
    if (k % every == 0) isph_plot_text(s, X, y0 + ph + 16, 1, 0, 0, ISPH_PLOT_INK, b);
  }
  n = tick_count(ay);
  every = n > 10 ? (n + 9) / 10 : 1;
  for (k = 0; k < n; k++) {
    double Y = tick_at(ay, k, b);
    isph_plot_line(s, x0, Y, x0 + pw, Y, GRID, 1, 0);
    isph_plot_line(s, x0 - 4, Y, x0, Y, ISPH_PLOT_INK, 1, 0);
    if (k % every == 0) isph_plot_text(s, x0 - 6, Y + 4, 2, 0, 0, ISPH_PLOT_INK, b);
  }
  isph_plot_rect(s, x0, y0, pw, ph, ISPH_PLOT_INK, 0);
  if (p->title) isph_plot_text(s, x0 + pw / 2, p->y + 17, 1, 0, 1, ISPH_PLOT_INK, p->title);
  if (p->xa.label) isph_plot_text(s, x0 + pw / 2, p->y + p->h - 8, 1, 0, 0, ISPH_PLOT_INK, p->xa.label);
  if (p->ya.label) isph_plot_text(s, p->x + 14, y0 + ph / 2, 1, 1, 0, ISPH_PLOT_INK, p->ya.label);
}
