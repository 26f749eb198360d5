/* Log-log scatter panels (error against cost) with the Pareto front marked,
 * for make tradeoff: points and front on the plot writer of the library
 * (src/plot.h), which draws them as SVG (or as a raster). */
#ifndef ISPH_SVGPLOT_H
#define ISPH_SVGPLOT_H

#include "plot.h"

/* Errors within this relative distance count as equal on the front (the
 * same run at another CG tolerance differs in the last digits only). */
#define SVG_ERR_EQUAL 1e-3

/* Mark the Pareto front of n points (minimise both cost and err): front[i] =
 * 1 unless another point is cheaper with an error no larger (within
 * SVG_ERR_EQUAL), or no dearer with a smaller error (beyond it). Points with
 * a NaN or non-positive value are never on it. Returns the number of front
 * points. */
int svg_pareto(const double *cost, const double *err, int n, int *front);

typedef struct svg_point {
  double x, y;  /* data (> 0; log axes) */
  int group;    /* colour index 0..7 */
  int front;    /* 1: on the Pareto front (ringed, joined by a staircase) */
} svg_point;

/* One panel at (x0, y0), w x h pixels: log-log axes spanning the data by
 * whole decades, title, axis labels, the points, the front as a staircase,
 * and dashed horizontal lines at the levels[nlevels] (labelled in %). */
void svg_panel(isph_plot_surface *s, double x0, double y0, double w, double h, const char *title, const char *xlabel,
               const char *ylabel, const svg_point *pt, int n, const double *levels, int nlevels);
/* A legend row of coloured dots with names[ngroups] at (x0, y0). */
void svg_legend(isph_plot_surface *s, double x0, double y0, const char *const *names, int ngroups);

#endif
