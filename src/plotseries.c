/* The series of a plot panel (src/plotparts.h): lines thinned to the
 * first, lowest, highest and last point of each pixel column, dots (a
 * selection of them, at least a gap apart), and the dashed levels. */
#include "plotparts.h"

#define LEVEL 0x888888UL

/* The points of one pixel column: the first, the lowest, the highest and
 * the last, drawn in their order. */
typedef struct column {
  int col, n;
  int idx[4];
  double x[4], y[4];
} column;

static void column_flush(column *c, isph_plot_pen *p) {
  int order[4], k, j, m = 0;
  for (k = 0; k < c->n; k++) {
    int dup = 0;
    for (j = 0; j < m; j++) dup |= c->idx[order[j]] == c->idx[k];
    if (!dup) order[m++] = k;
  }
  for (k = 1; k < m; k++) /* by index */
    for (j = k; j > 0 && c->idx[order[j - 1]] > c->idx[order[j]]; j--) {
      int t = order[j];
      order[j] = order[j - 1];
      order[j - 1] = t;
    }
  for (k = 0; k < m; k++) isph_plot_pen_to(p, c->x[order[k]], c->y[order[k]]);
  c->n = 0;
}

static void column_add(column *c, isph_plot_pen *p, int i, double X, double Y) {
  int col = (int)(X >= 0 ? X : X - 1);
  if (c->n > 0 && col != c->col) column_flush(c, p);
  if (c->n == 0) { /* first = lowest = highest = last */
    int k;
    c->col = col;
    c->n = 4;
    for (k = 0; k < 4; k++) c->idx[k] = i, c->x[k] = X, c->y[k] = Y;
    return;
  }
  if (Y < c->y[1]) c->idx[1] = i, c->x[1] = X, c->y[1] = Y;
  if (Y > c->y[2]) c->idx[2] = i, c->x[2] = X, c->y[2] = Y;
  c->idx[3] = i, c->x[3] = X, c->y[3] = Y;
}

/* Point i of a series can be placed on the axes, and (a dot series) is one of those selected. */
int isph_plot_point_drawn(const isph_plot_scale *ax, const isph_plot_scale *ay, const isph_plot_series *ser, int i) {
  if (!isph_plot_usable(ax, ser->x[i]) || !isph_plot_usable(ay, ser->y[i])) return 0;
  return ser->style != ISPH_PLOT_DOTS || !ser->select || ser->select[i] == ser->selected;
}

static double clampd(double v, double a, double b) { return v < a ? a : v > b ? b : v; }

void isph_plot_series_draw(isph_plot_surface *s, const isph_plot_panel *p, const isph_plot_scale *ax,
                           const isph_plot_scale *ay, const isph_plot_series *ser) {
  isph_plot_box b = isph_plot_inner(p);
  double x0 = b.x0, y0 = b.y0, pw = b.w, ph = b.h;
  int i;
  if (ser->style == ISPH_PLOT_DOTS) {
    double r = ser->width > 0 ? ser->width : 3, last = 0;
    int any = 0;
    for (i = 0; i < ser->n; i++) {
      double X, Y;
      if (!isph_plot_point_drawn(ax, ay, ser, i)) continue;
      X = isph_plot_coord(ax, ser->x[i]);
      Y = isph_plot_coord(ay, ser->y[i]);
      if (X < x0 - 1 || X > x0 + pw + 1 || Y < y0 - 1 || Y > y0 + ph + 1) continue;
      if (any && ser->gap > 0 && X >= last && X < last + ser->gap) continue;
      isph_plot_dot(s, X, Y, ser->ring && ser->ring[i] ? r + 2 : r, ser->colour, ser->ring && ser->ring[i]);
      last = X;
      any = 1;
    }
  } else {
    isph_plot_pen pn;
    column c;
    pn.s = s;
    pn.ser = ser;
    pn.open = 0;
    pn.phase = 0;
    pn.lx = pn.ly = 0;
    c.n = 0;
    for (i = 0; i < ser->n; i++) {
      if (!isph_plot_usable(ax, ser->x[i]) || !isph_plot_usable(ay, ser->y[i])) { /* a gap */
        if (c.n) column_flush(&c, &pn);
        isph_plot_pen_up(&pn);
        continue;
      }
      column_add(&c, &pn, i, clampd(isph_plot_coord(ax, ser->x[i]), x0, x0 + pw),
                 clampd(isph_plot_coord(ay, ser->y[i]), y0, y0 + ph));
    }
    if (c.n) column_flush(&c, &pn);
    isph_plot_pen_up(&pn);
  }
}

void isph_plot_levels_draw(isph_plot_surface *s, const isph_plot_panel *p, const isph_plot_scale *ay) {
  isph_plot_box b = isph_plot_inner(p);
  double x0 = b.x0, pw = b.w;
  int k;
  for (k = 0; k < p->nlevels; k++) {
    double Y;
    if (!isph_plot_usable(ay, p->levels[k])) continue;
    Y = isph_plot_coord(ay, p->levels[k]);
    isph_plot_line(s, x0, Y, x0 + pw, Y, LEVEL, 1, 1);
    if (p->level_labels && p->level_labels[k])
      isph_plot_text(s, x0 + pw - 3, Y - 3, 2, 0, 0, 0x555555UL, p->level_labels[k]);
  }
}
