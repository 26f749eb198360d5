/* A plot panel (src/plot.h): its axes (src/plotaxis.c), levels and series
 * (src/plotseries.c), and the legend in the corner the data leave freest. */
#include "plotparts.h"

static int named(const isph_plot_series *s) { return s->name && s->name[0]; }

/* Data points inside the box (pixels): how much a legend there would hide. */
static long hidden(const isph_plot_panel *p, const isph_plot_scale *ax, const isph_plot_scale *ay, double bx, double by,
                   double bw, double bh) {
  long n = 0;
  int k, i;
  for (k = 0; k < p->nseries; k++)
    for (i = 0; i < p->series[k].n; i++) {
      const isph_plot_series *s = &p->series[k];
      double X, Y;
      if (!isph_plot_point_drawn(ax, ay, s, i)) continue;
      X = isph_plot_coord(ax, s->x[i]);
      Y = isph_plot_coord(ay, s->y[i]);
      n += X >= bx - 6 && X <= bx + bw + 6 && Y >= by - 6 && Y <= by + bh + 6; /* a dot's radius around it */
    }
  return n;
}

static void draw_legend(isph_plot_surface *s, const isph_plot_panel *p, const isph_plot_scale *ax,
                        const isph_plot_scale *ay) {
  isph_plot_box b = isph_plot_inner(p);
  double x0 = b.x0, y0 = b.y0, pw = b.w, ph = b.h, w = 0, h, bx = 0, by = 0;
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
  isph_plot_rect(s, bx, by, w, h, 0x999999UL, 1);
  n = 0;
  for (k = 0; k < p->nseries; k++) {
    const isph_plot_series *ser = &p->series[k];
    double Y = by + 4 + 16.0 * n + 8;
    if (!named(ser)) continue;
    if (ser->style == ISPH_PLOT_DOTS)
      isph_plot_dot(s, bx + 16, Y, ser->width > 0 ? ser->width : 3, ser->colour, 0);
    else
      isph_plot_line(s, bx + 6, Y, bx + 26, Y, ser->colour, isph_plot_line_width(ser), ser->style == ISPH_PLOT_DASHED);
    isph_plot_text(s, bx + 32, Y + 4, 0, 0, 0, ISPH_PLOT_INK, ser->name);
    n++;
  }
}

void isph_plot_panel_draw(isph_plot_surface *s, const isph_plot_panel *p) {
  isph_plot_scale ax, ay;
  int k;
  isph_plot_scale_fit(&ax, &p->xa, p, 0);
  isph_plot_scale_fit(&ay, &p->ya, p, 1);
  ax.p0 = p->x + ISPH_PLOT_ML;
  ax.p1 = p->x + p->w - ISPH_PLOT_MR;
  ay.p0 = p->y + p->h - ISPH_PLOT_MB;
  ay.p1 = p->y + ISPH_PLOT_MT;
  if (s->svg) isph_writer_printf(s->svg, "<g>\n");
  isph_plot_axes_draw(s, p, &ax, &ay);
  isph_plot_levels_draw(s, p, &ay);
  for (k = 0; k < p->nseries; k++) isph_plot_series_draw(s, p, &ax, &ay, &p->series[k]);
  if (p->legend) draw_legend(s, p, &ax, &ay);
  if (s->svg) isph_writer_printf(s->svg, "</g>\n");
}
