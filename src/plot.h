/* Plots of x-y data on one of two surfaces with the same layout: SVG text
 * through a writer, or an RGB raster (src/canvas.h, the bitmap font) that
 * becomes a PNG. A panel has linear or logarithmic (whole decades) axes with
 * round ticks, a title, axis labels with units, its series as lines or as
 * dots (a ring marks chosen points), dashed labelled levels, and a legend in
 * the corner the data leave freest. This is the writer of the README figures
 * (make tradeoff's error-against-cost panels, the series of isph plot).
 * Lines of many points are thinned to the first, lowest, highest and last
 * point of each pixel column, so a long series makes a small file that looks
 * the same. Logarithms use sqrt and + - * / only. Nothing here allocates.
 * src/plotpanel.c draws a panel from its axes (src/plotaxis.c), series
 * (src/plotseries.c) and the primitives of the surfaces (src/plotsurface.c),
 * which share src/plotparts.h; src/plot.c holds the palette and log10. */
#ifndef ISPH_PLOT_H
#define ISPH_PLOT_H

#include "canvas.h"
#include "writer.h"

#define ISPH_PLOT_LINE 0   /* a line through the points (broken at non-finite ones) */
#define ISPH_PLOT_DOTS 1   /* a dot per point */
#define ISPH_PLOT_DASHED 2 /* a dashed line */

typedef struct isph_plot_series {
  const char *name;  /* legend entry, NULL or "": none */
  const double *x, *y;
  int n;
  isph_colour colour;
  int style;         /* ISPH_PLOT_* */
  double width;      /* line width or dot radius [px], 0: the default (1.5 / 3) */
  const int *ring;   /* DOTS: ring[i] != 0 draws point i larger with a black ring, or NULL */
  const double *select; /* DOTS: only the points i with select[i] == selected are drawn (NULL: all) */
  double selected;
  double gap;        /* DOTS: a point less than gap px right of the last one drawn is left out (0: none) */
} isph_plot_series;

typedef struct isph_plot_axis {
  const char *label; /* "t [s]" */
  int log;           /* decades (points <= 0 are left out) */
  double lo, hi;     /* lo < hi: this range; else the data's, widened to round ticks */
} isph_plot_axis;

typedef struct isph_plot_panel {
  double x, y, w, h; /* the panel's box in the picture [px] */
  const char *title;
  isph_plot_axis xa, ya;
  const isph_plot_series *series;
  int nseries;
  const double *levels; /* dashed horizontal lines at these y, labelled level_labels[k] */
  const char *const *level_labels;
  int nlevels;
  int legend; /* 1: a legend of the named series inside the panel */
} isph_plot_panel;

typedef struct isph_plot_surface {
  isph_writer *svg; /* SVG text, or NULL for the raster */
  isph_canvas cv;
  int width, height;
} isph_plot_surface;

/* The palette of series colours (k mod 8; matplotlib's "tab10" order). */
isph_colour isph_plot_colour(int k);

/* An SVG document of width x height pixels on w, white background. */
void isph_plot_svg_begin(isph_plot_surface *s, isph_writer *w, int width, int height);
void isph_plot_svg_end(isph_plot_surface *s);
/* A raster of width x height x 3 bytes, painted white. */
void isph_plot_raster_begin(isph_plot_surface *s, unsigned char *rgb, int width, int height);

void isph_plot_panel_draw(isph_plot_surface *s, const isph_plot_panel *p);

/* Primitives, in picture pixels (y down). anchor: 0 start, 1 middle, 2 end;
 * y is the text's baseline; up turns it to read from bottom to top. */
void isph_plot_text(isph_plot_surface *s, double x, double y, int anchor, int up, int bold, isph_colour c,
                    const char *text);
/* Estimated width of the text [px] (the raster's exact). */
double isph_plot_text_width(const isph_plot_surface *s, const char *text);
void isph_plot_line(isph_plot_surface *s, double x1, double y1, double x2, double y2, isph_colour c, double width,
                    int dashed);
void isph_plot_dot(isph_plot_surface *s, double x, double y, double r, isph_colour fill, int ring);

/* log10 of v > 0 with sqrt and + - * / only (about 1e-12). */
double isph_plot_log10(double v);

#endif
