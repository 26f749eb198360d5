/* The parts of a plot panel (src/plot.h) that its files share, private to
 * them: src/plotsurface.c (the SVG and raster primitives, the polyline
 * pen), src/plotaxis.c (the range, ticks and grid of an axis),
 * src/plotseries.c (a series as a thinned line or as dots, the levels) and
 * src/plotpanel.c (the panel: its axes, series and legend). */
#ifndef ISPH_PLOTPARTS_H
#define ISPH_PLOTPARTS_H

#include "plot.h"
#include "ticks.h"

#define ISPH_PLOT_ML 62 /* panel margins [px]: left (tick labels, axis label) */
#define ISPH_PLOT_MR 14
#define ISPH_PLOT_MT 26 /* title */
#define ISPH_PLOT_MB 42 /* tick labels, axis label */
#define ISPH_PLOT_INK 0x000000UL

/* The plotting area of a panel: its box less the margins [px]. */
typedef struct isph_plot_box {
  double x0, y0, w, h;
} isph_plot_box;

/* An axis as drawn: its range in axis units and the pixels it spans. */
typedef struct isph_plot_scale {
  int log;
  double lo, hi; /* in axis units (log10 for a log axis) */
  double p0, p1; /* pixels of lo and hi */
  isph_ticks t;  /* linear ticks; a log axis ticks whole decades */
} isph_plot_scale;

/* src/plotaxis.c: the plotting area of p. */
isph_plot_box isph_plot_inner(const isph_plot_panel *p);
/* src/plotaxis.c: v is finite (and > 0 on a log axis). */
int isph_plot_usable(const isph_plot_scale *a, double v);
/* src/plotaxis.c: the pixel of v. */
double isph_plot_coord(const isph_plot_scale *a, double v);
/* src/plotaxis.c: the range of axis a over the data of every series of p
 * (which 0: x, 1: y) and its levels, or spec's own, with its ticks. */
void isph_plot_scale_fit(isph_plot_scale *a, const isph_plot_axis *spec, const isph_plot_panel *p, int which);
/* src/plotaxis.c: the grid, ticks and their labels, the frame, the title
 * and the axis labels of p. */
void isph_plot_axes_draw(isph_plot_surface *s, const isph_plot_panel *p, const isph_plot_scale *ax,
                         const isph_plot_scale *ay);

/* src/plotsurface.c: a rectangle outlined in stroke, filled white or not. */
void isph_plot_rect(isph_plot_surface *s, double x, double y, double w, double h, isph_colour stroke, int fill_white);
/* src/plotsurface.c: the series' line width [px] (its own, or 1.5). */
double isph_plot_line_width(const isph_plot_series *ser);

/* A polyline pen: SVG <polyline> elements, or raster segments. */
typedef struct isph_plot_pen {
  isph_plot_surface *s;
  const isph_plot_series *ser;
  int open, phase;
  double lx, ly;
} isph_plot_pen;

/* src/plotsurface.c: the line on to (x, y), or its start when the pen is up. */
void isph_plot_pen_to(isph_plot_pen *p, double x, double y);
/* src/plotsurface.c: the line ends here. */
void isph_plot_pen_up(isph_plot_pen *p);

/* src/plotseries.c: point i of ser can be placed on the axes, and (a dot
 * series) is one of those selected. */
int isph_plot_point_drawn(const isph_plot_scale *ax, const isph_plot_scale *ay, const isph_plot_series *ser, int i);
/* src/plotseries.c: the series as a line thinned to four points a pixel
 * column, or as dots. */
void isph_plot_series_draw(isph_plot_surface *s, const isph_plot_panel *p, const isph_plot_scale *ax,
                           const isph_plot_scale *ay, const isph_plot_series *ser);
/* src/plotseries.c: the dashed, labelled levels of p. */
void isph_plot_levels_draw(isph_plot_surface *s, const isph_plot_panel *p, const isph_plot_scale *ay);

#endif
