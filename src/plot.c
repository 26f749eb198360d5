/* Panels on SVG or raster surfaces (src/plot.h). */
#include "plot.h"

#include <math.h>
#include <string.h>

#include "font.h"
#include "ticks.h"

#define ML 62 /* panel margins [px]: left (tick labels, axis label) */
#define MR 14
#define MT 26 /* title */
#define MB 42 /* tick labels, axis label */
#define SVG_CHAR 6.6 /* mean advance of a 12 px sans-serif character [px] */
#define GRID 0xDDDDDDUL
#define INK 0x000000UL
#define LEVEL 0x888888UL

static const isph_colour palette[8] = {0x1F77B4UL, 0xD62728UL, 0x2CA02CUL, 0x9467BDUL,
                                       0xFF7F0EUL, 0x8C564BUL, 0xE377C2UL, 0x7F7F7FUL};

isph_colour isph_plot_colour(int k) { return palette[(k % 8 + 8) % 8]; }

/* ---- log10 ---------------------------------------------------------------------- */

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

/* ---- surfaces ---------------------------------------------------------------------- */

static void hex(char b[8], isph_colour c) {
  static const char d[] = "0123456789abcdef";
  int k;
  b[0] = '#';
  for (k = 0; k < 6; k++) b[1 + k] = d[(c >> (20 - 4 * k)) & 15u];
  b[7] = '\0';
}

void isph_plot_svg_begin(isph_plot_surface *s, isph_writer *w, int width, int height) {
  s->svg = w;
  s->cv.rgb = NULL;
  s->width = width;
  s->height = height;
  isph_writer_printf(w,
                     "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                     "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\" "
                     "font-family=\"sans-serif\" font-size=\"12\">\n"
                     "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                     width, height, width, height);
}

void isph_plot_svg_end(isph_plot_surface *s) { isph_writer_printf(s->svg, "</svg>\n"); }

void isph_plot_raster_begin(isph_plot_surface *s, unsigned char *rgb, int width, int height) {
  s->svg = NULL;
  s->cv.rgb = rgb;
  s->cv.width = width;
  s->cv.height = height;
  s->width = width;
  s->height = height;
  isph_canvas_fill(&s->cv, 0xFFFFFFUL);
}

static int px(double v) { return v >= 0 ? (int)(v + 0.5) : -(int)(-v + 0.5); }

static void escaped(isph_writer *w, const char *t) {
  for (; *t; t++) {
    if (*t == '&') isph_writer_printf(w, "&amp;");
    else if (*t == '<') isph_writer_printf(w, "&lt;");
    else if (*t == '>') isph_writer_printf(w, "&gt;");
    else isph_writer_bytes(w, t, 1);
  }
}

double isph_plot_text_width(const isph_plot_surface *s, const char *text) {
  return s->svg ? SVG_CHAR * (double)strlen(text) : (double)isph_font_width(text, 1);
}

void isph_plot_text(isph_plot_surface *s, double x, double y, int anchor, int up, int bold, isph_colour c,
                    const char *text) {
  if (s->svg) {
    static const char *anchors[3] = {"start", "middle", "end"};
    char col[8];
    hex(col, c);
    if (up)
      isph_writer_printf(s->svg, "<text transform=\"translate(%.1f,%.1f) rotate(-90)\" text-anchor=\"%s\"", x, y,
                         anchors[anchor]);
    else
      isph_writer_printf(s->svg, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\"", x, y, anchors[anchor]);
    if (bold) isph_writer_printf(s->svg, " font-weight=\"bold\"");
    if (c != INK) isph_writer_printf(s->svg, " fill=\"%s\"", col);
    isph_writer_printf(s->svg, ">");
    escaped(s->svg, text);
    isph_writer_printf(s->svg, "</text>\n");
  } else { /* (no bold face in the bitmap font) */
    int w = isph_font_width(text, 1), shift = anchor == 0 ? 0 : anchor == 1 ? w / 2 : w;
    if (up) /* the baseline is the line x; the text reads upward from y (start) */
      isph_font_draw(&s->cv, px(x) - ISPH_FONT_ASCENT, px(y) - w + shift, text, 1, 1, c);
    else
      isph_font_draw(&s->cv, px(x) - shift, px(y) - ISPH_FONT_ASCENT, text, 1, 0, c);
  }
}

static int raster_width(double w) { return w <= 1.2 ? 1 : w <= 2.5 ? 2 : 3; }

void isph_plot_line(isph_plot_surface *s, double x1, double y1, double x2, double y2, isph_colour c, double width,
                    int dashed) {
  if (s->svg) {
    char col[8];
    hex(col, c);
    isph_writer_printf(s->svg,
                       "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"%g\"%s/>\n",
                       x1, y1, x2, y2, col, width, dashed ? " stroke-dasharray=\"4 3\"" : "");
  } else {
    isph_canvas_line(&s->cv, px(x1), px(y1), px(x2), px(y2), raster_width(width), dashed ? 4 : 0, NULL, c);
  }
}

void isph_plot_dot(isph_plot_surface *s, double x, double y, double r, isph_colour fill, int ring) {
  if (s->svg) {
    char col[8];
    hex(col, fill);
    isph_writer_printf(s->svg, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%g\" fill=\"%s\" fill-opacity=\"0.8\"%s/>\n", x, y,
                       r, col, ring ? " stroke=\"black\" stroke-width=\"1.5\"" : "");
  } else {
    long cx = (long)(x * ISPH_CANVAS_ONE), cy = (long)(y * ISPH_CANVAS_ONE);
    if (ring) isph_canvas_disc(&s->cv, cx, cy, (long)((r + 1.5) * ISPH_CANVAS_ONE), INK);
    isph_canvas_disc(&s->cv, cx, cy, (long)(r * ISPH_CANVAS_ONE), fill);
  }
}

static void rect(isph_plot_surface *s, double x, double y, double w, double h, isph_colour stroke, int fill_white) {
  if (s->svg) {
    char col[8];
    hex(col, stroke);
    isph_writer_printf(s->svg, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\" stroke=\"%s\"/>\n",
                       x, y, w, h, fill_white ? "white" : "none", col);
  } else {
    if (fill_white) isph_canvas_rect(&s->cv, px(x), px(y), px(x + w), px(y + h), 0xFFFFFFUL);
    isph_canvas_frame(&s->cv, px(x), px(y), px(x + w), px(y + h), stroke);
  }
}

/* ---- axes ---------------------------------------------------------------------------- */

typedef struct axis {
  int log;
  double lo, hi; /* in axis units (log10 for a log axis) */
  double p0, p1; /* pixels of lo and hi */
  isph_ticks t;  /* linear ticks; a log axis ticks whole decades */
} axis;

static double floor_d(double v) {
  long long k = (long long)v;
  if ((double)k > v) k--;
  return (double)k;
}

static int usable(const axis *a, double v) { return v == v && v - v == 0 && (!a->log || v > 0); }

static double coord(const axis *a, double v) {
  double u = a->log ? isph_plot_log10(v) : v;
  return a->p0 + (a->p1 - a->p0) * (u - a->lo) / (a->hi - a->lo);
}

/* The range of an axis over the data of every series (axis 0: x, 1: y) and the levels. */
static void axis_range(axis *a, const isph_plot_axis *spec, const isph_plot_panel *p, int which) {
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
        if (!usable(a, v) || !(o == o && o - o == 0)) continue;
        if (!any || v < lo) lo = v;
        if (!any || v > hi) hi = v;
        any = 1;
      }
    }
    for (k = 0; which && k < p->nlevels; k++)
      if (usable(a, p->levels[k])) {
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
static int tick_count(const axis *a) { return a->log ? (int)(a->hi - a->lo + 0.5) + 1 : a->t.n; }

static double tick_at(const axis *a, int k, char label[ISPH_NUMBER_MAX]) {
  if (a->log) {
    int d = (int)(a->lo + (a->lo < 0 ? -0.5 : 0.5)) + k;
    isph_number_scaled(1, d, 0, 1, label);
    return a->p0 + (a->p1 - a->p0) * ((double)d - a->lo) / (a->hi - a->lo);
  }
  isph_ticks_label(&a->t, k, label);
  return coord(a, isph_ticks_value(&a->t, k));
}

/* Light lines at 2..9 times each decade of a log axis of 4 decades or fewer. */
static void minor_grid(isph_plot_surface *s, const axis *a, int vertical, double from, double to) {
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

static void draw_axes(isph_plot_surface *s, const isph_plot_panel *p, const axis *ax, const axis *ay) {
  double x0 = p->x + ML, y0 = p->y + MT, pw = p->w - ML - MR, ph = p->h - MT - MB;
  char b[ISPH_NUMBER_MAX];
  int k, n = tick_count(ax), every = n > 12 ? (n + 11) / 12 : 1;
  minor_grid(s, ax, 1, y0, y0 + ph);
  minor_grid(s, ay, 0, x0, x0 + pw);
  for (k = 0; k < n; k++) {
    double X = tick_at(ax, k, b);
    isph_plot_line(s, X, y0, X, y0 + ph, GRID, 1, 0);
    isph_plot_line(s, X, y0 + ph, X, y0 + ph + 4, INK, 1, 0);
    if (k % every == 0) isph_plot_text(s, X, y0 + ph + 16, 1, 0, 0, INK, b);
  }
  n = tick_count(ay);
  every = n > 10 ? (n + 9) / 10 : 1;
  for (k = 0; k < n; k++) {
    double Y = tick_at(ay, k, b);
    isph_plot_line(s, x0, Y, x0 + pw, Y, GRID, 1, 0);
    isph_plot_line(s, x0 - 4, Y, x0, Y, INK, 1, 0);
    if (k % every == 0) isph_plot_text(s, x0 - 6, Y + 4, 2, 0, 0, INK, b);
  }
  rect(s, x0, y0, pw, ph, INK, 0);
  if (p->title) isph_plot_text(s, x0 + pw / 2, p->y + 17, 1, 0, 1, INK, p->title);
  if (p->xa.label) isph_plot_text(s, x0 + pw / 2, p->y + p->h - 8, 1, 0, 0, INK, p->xa.label);
  if (p->ya.label) isph_plot_text(s, p->x + 14, y0 + ph / 2, 1, 1, 0, INK, p->ya.label);
}

/* ---- series ---------------------------------------------------------------------------- */

/* A polyline pen: SVG <polyline> elements, or raster segments. */
typedef struct pen {
  isph_plot_surface *s;
  const isph_plot_series *ser;
  int open, phase;
  double lx, ly;
} pen;

static double line_width(const isph_plot_series *ser) { return ser->width > 0 ? ser->width : 1.5; }

static void pen_up(pen *p) {
  if (p->open && p->s->svg) isph_writer_printf(p->s->svg, "\"/>\n");
  p->open = 0;
}

static void pen_to(pen *p, double x, double y) {
  if (!p->open) {
    if (p->s->svg) {
      char col[8];
      hex(col, p->ser->colour);
      isph_writer_printf(p->s->svg, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"%g\"%s points=\"", col,
                         line_width(p->ser), p->ser->style == ISPH_PLOT_DASHED ? " stroke-dasharray=\"6 4\"" : "");
      isph_writer_printf(p->s->svg, "%.1f,%.1f", x, y);
    }
    p->open = 1;
  } else if (p->s->svg) {
    isph_writer_printf(p->s->svg, " %.1f,%.1f", x, y);
  } else { /* the dash pattern runs on across the segments */
    isph_canvas_line(&p->s->cv, px(p->lx), px(p->ly), px(x), px(y), raster_width(line_width(p->ser)),
                     p->ser->style == ISPH_PLOT_DASHED ? 5 : 0, &p->phase, p->ser->colour);
  }
  p->lx = x;
  p->ly = y;
}

/* The points of one pixel column: the first, the lowest, the highest and
 * the last, drawn in their order. */
typedef struct column {
  int col, n;
  int idx[4];
  double x[4], y[4];
} column;

static void column_flush(column *c, pen *p) {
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
  for (k = 0; k < m; k++) pen_to(p, c->x[order[k]], c->y[order[k]]);
  c->n = 0;
}

static void column_add(column *c, pen *p, int i, double X, double Y) {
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
static int dot_usable(const axis *ax, const axis *ay, const isph_plot_series *ser, int i) {
  if (!usable(ax, ser->x[i]) || !usable(ay, ser->y[i])) return 0;
  return ser->style != ISPH_PLOT_DOTS || !ser->select || ser->select[i] == ser->selected;
}

static double clampd(double v, double a, double b) { return v < a ? a : v > b ? b : v; }

static void draw_series(isph_plot_surface *s, const isph_plot_panel *p, const axis *ax, const axis *ay,
                        const isph_plot_series *ser) {
  double x0 = p->x + ML, y0 = p->y + MT, pw = p->w - ML - MR, ph = p->h - MT - MB;
  int i;
  if (ser->style == ISPH_PLOT_DOTS) {
    double r = ser->width > 0 ? ser->width : 3, last = 0;
    int any = 0;
    for (i = 0; i < ser->n; i++) {
      double X, Y;
      if (!dot_usable(ax, ay, ser, i)) continue;
      X = coord(ax, ser->x[i]);
      Y = coord(ay, ser->y[i]);
      if (X < x0 - 1 || X > x0 + pw + 1 || Y < y0 - 1 || Y > y0 + ph + 1) continue;
      if (any && ser->gap > 0 && X >= last && X < last + ser->gap) continue;
      isph_plot_dot(s, X, Y, ser->ring && ser->ring[i] ? r + 2 : r, ser->colour, ser->ring && ser->ring[i]);
      last = X;
      any = 1;
    }
  } else {
    pen pn;
    column c;
    pn.s = s;
    pn.ser = ser;
    pn.open = 0;
    pn.phase = 0;
    pn.lx = pn.ly = 0;
    c.n = 0;
    for (i = 0; i < ser->n; i++) {
      if (!usable(ax, ser->x[i]) || !usable(ay, ser->y[i])) { /* a gap */
        if (c.n) column_flush(&c, &pn);
        pen_up(&pn);
        continue;
      }
      column_add(&c, &pn, i, clampd(coord(ax, ser->x[i]), x0, x0 + pw), clampd(coord(ay, ser->y[i]), y0, y0 + ph));
    }
    if (c.n) column_flush(&c, &pn);
    pen_up(&pn);
  }
}

static void draw_levels(isph_plot_surface *s, const isph_plot_panel *p, const axis *ay) {
  double x0 = p->x + ML, pw = p->w - ML - MR;
  int k;
  for (k = 0; k < p->nlevels; k++) {
    double Y;
    if (!usable(ay, p->levels[k])) continue;
    Y = coord(ay, p->levels[k]);
    isph_plot_line(s, x0, Y, x0 + pw, Y, LEVEL, 1, 1);
    if (p->level_labels && p->level_labels[k])
      isph_plot_text(s, x0 + pw - 3, Y - 3, 2, 0, 0, 0x555555UL, p->level_labels[k]);
  }
}

/* ---- legend ------------------------------------------------------------------------------ */

static int named(const isph_plot_series *s) { return s->name && s->name[0]; }

/* Data points inside the box (pixels): how much a legend there would hide. */
static long hidden(const isph_plot_panel *p, const axis *ax, const axis *ay, double bx, double by, double bw, double bh) {
  long n = 0;
  int k, i;
  for (k = 0; k < p->nseries; k++)
    for (i = 0; i < p->series[k].n; i++) {
      const isph_plot_series *s = &p->series[k];
      double X, Y;
      if (!dot_usable(ax, ay, s, i)) continue;
      X = coord(ax, s->x[i]);
      Y = coord(ay, s->y[i]);
      n += X >= bx - 6 && X <= bx + bw + 6 && Y >= by - 6 && Y <= by + bh + 6; /* a dot's radius around it */
    }
  return n;
}

static void draw_legend(isph_plot_surface *s, const isph_plot_panel *p, const axis *ax, const axis *ay) {
  double x0 = p->x + ML, y0 = p->y + MT, pw = p->w - ML - MR, ph = p->h - MT - MB, w = 0, h, bx = 0, by = 0;
  long best = -1;
  int k, n = 0, corner;
  for (k = 0; k < p->nseries; k++)
    if (named(&p->series[k])) {
      double tw = isph_plot_text_width(s, p->series[k].name);
      if (tw > w) w = tw;
      n++;
    }
  if (n == 0) return;
  w += 36;
  h = 16.0 * n + 8;
  for (corner = 0; corner < 4; corner++) { /* top right, top left, bottom right, bottom left */
    double cx = corner % 2 == 0 ? x0 + pw - 8 - w : x0 + 8, cy = corner < 2 ? y0 + 8 : y0 + ph - 8 - h;
    long hid = hidden(p, ax, ay, cx, cy, w, h);
    if (best < 0 || hid < best) {
      best = hid;
      bx = cx;
      by = cy;
    }
  }
  rect(s, bx, by, w, h, 0x999999UL, 1);
  n = 0;
  for (k = 0; k < p->nseries; k++) {
    const isph_plot_series *ser = &p->series[k];
    double Y = by + 4 + 16.0 * n + 8;
    if (!named(ser)) continue;
    if (ser->style == ISPH_PLOT_DOTS)
      isph_plot_dot(s, bx + 16, Y, ser->width > 0 ? ser->width : 3, ser->colour, 0);
    else
      isph_plot_line(s, bx + 6, Y, bx + 26, Y, ser->colour, line_width(ser), ser->style == ISPH_PLOT_DASHED);
    isph_plot_text(s, bx + 32, Y + 4, 0, 0, 0, INK, ser->name);
    n++;
  }
}

void isph_plot_panel_draw(isph_plot_surface *s, const isph_plot_panel *p) {
  axis ax, ay;
  int k;
  axis_range(&ax, &p->xa, p, 0);
  axis_range(&ay, &p->ya, p, 1);
  ax.p0 = p->x + ML;
  ax.p1 = p->x + p->w - MR;
  ay.p0 = p->y + p->h - MB;
  ay.p1 = p->y + MT;
  if (s->svg) isph_writer_printf(s->svg, "<g>\n");
  draw_axes(s, p, &ax, &ay);
  draw_levels(s, p, &ay);
  for (k = 0; k < p->nseries; k++) draw_series(s, p, &ax, &ay, &p->series[k]);
  if (p->legend) draw_legend(s, p, &ax, &ay);
  if (s->svg) isph_writer_printf(s->svg, "</g>\n");
}
