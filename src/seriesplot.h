/* The figures of isph plot: the columns of a run's series.csv against time
 * (or another column), with units from the column names, in SVG and PNG
 * (src/plot.h), optionally with reference data overlaid as dots.
 *
 * Without a column list the standard figures are those the table has
 * columns for: the front (front_x), the energy (every column whose name holds
 * "energy", and kinetic + potential), the energy ledger (each e_* column
 * summed from the start, the entries that stay 0 left out, against the
 * change of kinetic + potential since the start: include/isph/ledger.h), the
 * CG solver (iterations; relative residual on a log axis), the time step (dt
 * and any dt_* column, with a marker on the dt curve coloured by the limit
 * that bound the step, from series.csv's dt_limit column, and a legend entry
 * per limit), the pressure probes (p_probeN) and the water-level gauges
 * (level_gaugeN). A column with no number in any row (a column of names,
 * such as dt_limit) is not drawn as a line. With a list (isph plot --y a,b)
 * one figure of those columns. The caller owns the table and the buffers; nothing here
 * allocates. src/seriesplot.c chooses the figures, src/seriesdraw.c draws
 * them. */
#ifndef ISPH_SERIESPLOT_H
#define ISPH_SERIESPLOT_H

#include "csvread.h"
#include "writer.h"

#define ISPH_SERIES_MAX_Y 16    /* columns in one panel */
#define ISPH_SERIES_MAX_FIGS 8  /* figures of one call */
#define ISPH_SERIES_MAX_REFS 8  /* reference curves */
#define ISPH_SERIES_SCRATCH (ISPH_SERIES_MAX_Y + 1) /* derived columns of one panel, and the x column */
#define ISPH_SERIES_SUM (-2)    /* a column entry meaning kinetic_energy + potential_energy */
/* a column entry meaning the change of kinetic_energy + potential_energy
 * since the start: E - E0, E0 the first row's E less that row's e_* entries
 * (the state before the first step) */
#define ISPH_SERIES_CHANGE (-3)
#define ISPH_SERIES_LIMIT_GAP 6 /* px: the least distance along t between two markers of one limit */

typedef struct isph_series_panel {
  char title[80];
  char ylabel[80];
  int cols[ISPH_SERIES_MAX_Y]; /* column indices (or ISPH_SERIES_SUM) */
  int ncols;
  int logy; /* 1 log, 0 linear, -1 log when the values are positive and span 3 decades or more */
  int running; /* 1: each column drawn as its running sum from the first row (the ledger's per-step entries) */
  double yscale; /* the columns are drawn times this (0: 1) */
  int limits;    /* 1: markers on the first column's curve, one colour per word of the table's limits */
} isph_series_panel;

typedef struct isph_series_figure {
  char name[64]; /* file stem: "plot_front" */
  int npanels;   /* 1 or 2, stacked */
  isph_series_panel panel[2];
  int refs;      /* the reference curves go on the first panel */
} isph_series_figure;

typedef struct isph_series_table {
  const isph_csv_header *h;
  const double *data; /* column c's rows at data + c * rows (every column of h) */
  long rows;
  double *scratch;    /* ISPH_SERIES_SCRATCH x rows doubles for derived columns (kinetic + potential, running
                       * sums), or NULL: none drawn */
  const isph_csv_words *limits; /* the words of the dt_limit column ("courant" for "courant+landing": the
                                 * limit, whether or not the step was shortened to land on an output time),
                                 * or NULL: no markers */
  const double *limit_code;     /* rows: each row's index in limits (NaN: none), or NULL */
} isph_series_table;

typedef struct isph_series_ref {
  const char *label; /* legend entry */
  const double *x, *y;
  long n;
} isph_series_ref;

typedef struct isph_series_plot {
  const isph_series_table *table;
  int xcol;                  /* the column on the x axis (t) */
  const isph_series_ref *refs;
  int nrefs;
  const char *caption;       /* put before each title ("dam_break: "), or NULL */
  const char *xlabel;        /* the x axis's label, or NULL: the column's name and unit */
  double xscale;             /* the x column is drawn times this (0: 1) */
} isph_series_plot;

/* The unit of a series.csv column from its name ("s", "m", "J/m", "Pa",
 * "-"), "" when unknown. */
const char *isph_series_unit(const char *column);
/* The figures for the table: the standard ones, or (ylist non-NULL, "a,b")
 * one figure of those columns; refs (nrefs > 0) go on the list's figure, or
 * on the front figure. ISPH_E_INPUT naming a column the table lacks, or when
 * the table has none of the standard columns. */
isph_status isph_series_figures(const isph_csv_header *h, const char *ylist, int nrefs, isph_series_figure *figs,
                                int *nfigs, isph_error *err);
/* The values panel p draws for its k-th column (rows of them): the table's
 * column, or kinetic + potential, their change since the start, a running
 * sum, scaled; in t's scratch slot k when derived. NULL when the table
 * lacks the column or there is no scratch. */
const double *isph_series_values(const isph_series_table *t, const isph_series_panel *p, int k);
/* src into dst (n bytes), cut to fit. */
void isph_series_copy(char *dst, size_t n, const char *src);
/* "what [unit]" into dst (n bytes), or what alone when unit is NULL or "". */
void isph_series_label(char *dst, size_t n, const char *what, const char *unit);
/* src/seriesdraw.c: the picture size of a figure [px]. */
void isph_series_size(const isph_series_figure *f, int *width, int *height);
/* Bytes of the buffer isph_series_png needs (pixels and PNG work memory). */
size_t isph_series_png_bytes(const isph_series_figure *f);
void isph_series_svg(isph_writer *w, const isph_series_figure *f, const isph_series_plot *pl);
isph_status isph_series_png(isph_writer *w, const isph_series_figure *f, const isph_series_plot *pl, void *buf,
                            size_t bytes, isph_error *err);

#endif
