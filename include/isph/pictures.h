/* Pictures of a run's output folder, for the command line and for programs
 * (isph plot DIR, isph animate DIR): plots of its series.csv as SVG and PNG
 * files, and the animation of its PNG frames. Files are read and written
 * through the port's sources and sinks; the caller owns the memory: a set
 * of plots needs isph_plots_bytes of it, the animation none. (The frames
 * themselves come from isph_run, sized by isph_run_image_bytes.) */
#ifndef ISPH_PICTURES_H
#define ISPH_PICTURES_H

#include <stddef.h>

#include "isph/status.h"

#define ISPH_PLOT_MAX_REFS 8 /* reference curves on one plot */

typedef struct isph_plot_request {
  const char *dir;   /* the run's output folder, whose series.csv is plotted */
  const char *out;   /* the folder the plots go to (NULL: dir) */
  const char *ycols; /* "a,b": one plot of these columns (plot_a_b); NULL: the standard plots */
  const char *xcol;  /* the column on the x axis (NULL: "t") */
  /* reference curves, "FILE:COLUMN[:XSCALE[:YSCALE[:LABEL]]]": COLUMN of the
   * CSV FILE against its first column, both scaled, as dots (on the ycols
   * plot, else on the front plot), the legend LABEL or "FILE: COLUMN" */
  const char *refs[ISPH_PLOT_MAX_REFS];
  int nrefs;
  /* the table's x column drawn times xscale, the ycols times yscale (0: 1;
   * yscale with ycols only), to compare in a reference's units (t sqrt(g/H),
   * P / (rho g H)); the axes then read xlabel, ylabel (NULL: the column's
   * name, "x SCALE"), and title names the ycols figure (NULL: its columns) */
  double xscale, yscale;
  const char *xlabel, *ylabel, *title;
  int svg, png;      /* the files to write: NAME.svg, NAME.png */
  int quiet;         /* no log line per file written */
} isph_plot_request;

/* The bytes of memory isph_plots_write needs for the request (the tables,
 * the reference curves, the PNG raster and compressor). ISPH_E_ARG for a
 * malformed reference, ISPH_E_IO for a table that cannot be read,
 * ISPH_E_INPUT (file and line) for one that is not a table, a column the
 * table lacks, or a table with none of the standard columns. */
isph_status isph_plots_bytes(const isph_plot_request *r, size_t *bytes, isph_error *err);
/* Write the plots, with buf of isph_plots_bytes bytes (any alignment);
 * *nfiles (if not NULL) receives the files written. ISPH_E_IO when a file
 * cannot be written. */
isph_status isph_plots_write(const isph_plot_request *r, void *buf, size_t bytes, int *nfiles, isph_error *err);

/* dir/name (NULL: animation.png): the PNG frames dir/frames.csv lists as one
 * animated PNG, delay seconds a frame (src/apng.h). ISPH_E_INPUT when the
 * index is missing or lists no frame, or a frame is missing, damaged or of
 * another size; ISPH_E_IO when the file cannot be written. */
isph_status isph_animation_write(const char *dir, const char *name, double delay, int *nframes, isph_error *err);

#endif
