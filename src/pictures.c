/* The public entry to the pictures of an output folder (isph/pictures.h):
 * the tables and reference curves read (src/csvread.h) into the caller's
 * memory, the figures chosen and drawn (src/seriesplot.h), the animation
 * assembled (src/apng.h). */
#include "isph/pictures.h"

#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "apng.h"
#include "csvread.h"
#include "port.h"
#include "seriesplot.h"
#include "writer.h"

#define PATH_LEN 512
#define LABEL_LEN 128

isph_status isph_animation_write(const char *dir, const char *name, double delay, int *nframes, isph_error *err) {
  return isph_apng_from_index(dir, name ? name : ISPH_APNG_NAME, delay, nframes, err);
}

static void fmt(char *buf, size_t n, const char *f, ...) {
  va_list ap;
  va_start(ap, f);
  isph_port_vformat(buf, n, f, ap);
  va_end(ap);
}

/* A reference "FILE:COLUMN[:XSCALE[:YSCALE[:LABEL]]]", parsed. */
typedef struct ref_spec {
  char file[PATH_LEN], column[ISPH_CSV_NAME_MAX], label[LABEL_LEN];
  double xscale, yscale;
  long rows; /* the file's data rows */
  int col;   /* COLUMN's index */
} ref_spec;

static int number(const char *s, double *v) {
  char *end;
  if (!*s) return 1;
  *v = strtod(s, &end);
  return *end == '\0' && *v == *v;
}

static isph_status parse_ref(const char *spec, ref_spec *r, isph_error *err) {
  const char *part[5], *p = spec, *base;
  size_t len[5];
  char num[64];
  int n = 0, k;
  while (n < 5) { /* the last field, LABEL, may hold colons */
    const char *c = n < 4 ? strchr(p, ':') : NULL;
    part[n] = p;
    len[n] = c ? (size_t)(c - p) : strlen(p);
    n++;
    if (!c) break;
    p = c + 1;
  }
  if (n < 2 || len[0] == 0 || len[1] == 0 || len[0] >= PATH_LEN || len[1] >= ISPH_CSV_NAME_MAX)
    return isph_error_set(err, ISPH_E_ARG, "plot: a reference is FILE:COLUMN[:XSCALE[:YSCALE[:LABEL]]], got '%s'",
                          spec);
  memcpy(r->file, part[0], len[0]);
  r->file[len[0]] = '\0';
  memcpy(r->column, part[1], len[1]);
  r->column[len[1]] = '\0';
  r->xscale = r->yscale = 1;
  for (k = 2; k < 4 && k < n; k++) {
    double *v = k == 2 ? &r->xscale : &r->yscale;
    fmt(num, sizeof num, "%.*s", (int)(len[k] < 63 ? len[k] : 63), part[k]);
    if (!number(num, v))
      return isph_error_set(err, ISPH_E_ARG, "plot: reference '%s': %s '%s' is not a number", spec,
                            k == 2 ? "XSCALE" : "YSCALE", num);
  }
  base = strrchr(r->file, '/');
  base = base ? base + 1 : r->file;
  if (n == 5 && len[4] > 0) fmt(r->label, sizeof r->label, "%s", part[4]);
  else fmt(r->label, sizeof r->label, "%.*s: %s", (int)strcspn(base, "."), base, r->column);
  return ISPH_OK;
}

/* Everything a request reads, before the memory is given. */
typedef struct plan {
  char table[PATH_LEN + 16];
  isph_csv_header h, scratch;
  int xcol;
  ref_spec refs[ISPH_PLOT_MAX_REFS];
  isph_series_figure figs[ISPH_SERIES_MAX_FIGS];
  int nfigs;
  size_t table_bytes, ref_bytes[ISPH_PLOT_MAX_REFS], png_bytes, total;
} plan;

static size_t round8(size_t n) { return (n + 7u) & ~(size_t)7u; }

static isph_status make_plan(const isph_plot_request *r, plan *pl, isph_error *err) {
  int k;
  isph_status st;
  if (!r || !r->dir || r->nrefs < 0 || r->nrefs > ISPH_PLOT_MAX_REFS)
    return isph_error_set(err, ISPH_E_ARG, "plot: no folder, or more than ISPH_PLOT_MAX_REFS=%d references",
                          ISPH_PLOT_MAX_REFS);
  memset(pl, 0, sizeof *pl);
  fmt(pl->table, sizeof pl->table, "%s/series.csv", r->dir);
  st = isph_csv_scan(pl->table, &pl->h, err);
  if (st) return st;
  pl->xcol = isph_csv_column(&pl->h, r->xcol ? r->xcol : "t");
  if (pl->xcol < 0)
    return isph_error_set(err, ISPH_E_INPUT, "plot: no column '%s' for the x axis in %s", r->xcol ? r->xcol : "t",
                          pl->table);
  for (k = 0; k < r->nrefs; k++) {
    ref_spec *f = &pl->refs[k];
    isph_csv_header *h = &pl->scratch; /* one reference at a time */
    st = parse_ref(r->refs[k], f, err);
    if (!st) st = isph_csv_scan(f->file, h, err);
    if (st) return st;
    f->col = isph_csv_column(h, f->column);
    f->rows = h->rows > 0 ? h->rows : 1;
    if (f->col < 0)
      return isph_error_set(err, ISPH_E_INPUT, "plot: reference %s has no column '%s' (its first is '%s')", f->file,
                            f->column, h->names[0]);
    pl->ref_bytes[k] = round8(sizeof(double) * 2u * (size_t)f->rows);
  }
  if (r->yscale != 0 && !r->ycols)
    return isph_error_set(err, ISPH_E_ARG, "plot: a y scale needs the columns it scales (--y)");
  if (!(r->xscale == r->xscale && r->yscale == r->yscale))
    return isph_error_set(err, ISPH_E_ARG, "plot: a scale is not a number");
  st = isph_series_figures(&pl->h, r->ycols, r->nrefs, pl->figs, &pl->nfigs, err);
  if (st) return st;
  if (r->ycols) { /* the one figure of the named columns */
    isph_series_panel *p = &pl->figs[0].panel[0];
    p->yscale = r->yscale;
    if (r->ylabel) fmt(p->ylabel, sizeof p->ylabel, "%s", r->ylabel);
    else if (r->yscale != 0 && r->yscale != 1)
      fmt(p->ylabel, sizeof p->ylabel, "%s x %g", p->ncols == 1 ? pl->h.names[p->cols[0]] : "value", r->yscale);
    if (r->title) fmt(p->title, sizeof p->title, "%s", r->title);
  }
  /* the table, the scratch columns, the limit of each step, the references, the PNG buffer */
  pl->table_bytes = round8(sizeof(double) * (size_t)(pl->h.rows > 0 ? pl->h.rows : 1) *
                           (size_t)(pl->h.ncols + ISPH_SERIES_SCRATCH + 1));
  pl->total = 8 + pl->table_bytes;
  for (k = 0; k < r->nrefs; k++) pl->total += pl->ref_bytes[k];
  for (k = 0; k < pl->nfigs; k++)
    if (isph_series_png_bytes(&pl->figs[k]) > pl->png_bytes) pl->png_bytes = isph_series_png_bytes(&pl->figs[k]);
  if (r->png) pl->total += pl->png_bytes;
  return ISPH_OK;
}

isph_status isph_plots_bytes(const isph_plot_request *r, size_t *bytes, isph_error *err) {
  plan pl; /* about 11 KB of stack: a host's command line is its caller */
  isph_status st = make_plan(r, &pl, err);
  *bytes = st ? 0 : pl.total;
  return st;
}

static isph_status write_one(const isph_plot_request *r, const isph_series_figure *f, const isph_series_plot *sp,
                             int png, void *buf, size_t bytes, isph_error *err) {
  char name[PATH_LEN + 96];
  isph_writer w;
  isph_status st;
  fmt(name, sizeof name, "%s/%s.%s", r->out ? r->out : r->dir, f->name, png ? "png" : "svg");
  st = isph_writer_open(&w, name, err);
  if (st) return st;
  if (png) {
    st = isph_series_png(&w, f, sp, buf, bytes, err);
  } else {
    isph_series_svg(&w, f, sp);
  }
  if (st) {
    isph_writer_close(&w, NULL);
    return st;
  }
  st = isph_writer_close(&w, err);
  if (!st && !r->quiet) {
    char line[PATH_LEN + 128];
    fmt(line, sizeof line, "isph: %s", name);
    isph_port_log(ISPH_LOG_INFO, line);
  }
  return st;
}

static void gaps(double *v, long from, long to) {
  long i;
  for (i = from; i < to; i++) v[i] = strtod("nan", NULL);
}

/* The words of the table's dt_limit column (the limit that bound each step,
 * "+landing" cut off) into words, each row's index into code (rows of the
 * table): the table's limits, when it has the column. */
static isph_status read_limits(const plan *pl, isph_series_table *t, isph_csv_words *words, double *code,
                               isph_error *err) {
  int c = isph_csv_column(&pl->h, "dt_limit");
  long got;
  isph_status st;
  t->limits = NULL;
  t->limit_code = NULL;
  if (c < 0) return ISPH_OK;
  st = isph_csv_read_words(pl->table, c, "+", words, code, pl->h.rows, &got, err);
  if (st) return st;
  gaps(code, got, pl->h.rows);
  t->limits = words;
  t->limit_code = code;
  return ISPH_OK;
}

isph_status isph_plots_write(const isph_plot_request *r, void *buf, size_t bytes, int *nfiles, isph_error *err) {
  plan pl;
  char caption[80], xname[ISPH_CSV_NAME_MAX + 32];
  isph_series_ref refs[ISPH_PLOT_MAX_REFS];
  isph_series_table t;
  isph_csv_words limits;
  isph_series_plot sp;
  unsigned char *p;
  int cols[ISPH_CSV_MAX_COLS], k, n = 0;
  long got;
  isph_status st = make_plan(r, &pl, err);
  if (nfiles) *nfiles = 0;
  if (st) return st;
  if (!buf || bytes < pl.total)
    return isph_error_set(err, ISPH_E_CAPACITY, "plot: the plots need %lu bytes of memory, got %lu (isph_plots_bytes)",
                          (unsigned long)pl.total, buf ? (unsigned long)bytes : 0UL);
  p = (unsigned char *)buf;
  p += (8u - (unsigned)((uintptr_t)p & 7u)) & 7u;
  for (k = 0; k < pl.h.ncols; k++) cols[k] = k;
  t.h = &pl.h;
  t.data = (const double *)(void *)p;
  t.rows = pl.h.rows;
  t.scratch = (double *)(void *)p + (size_t)pl.h.ncols * (size_t)(pl.h.rows > 0 ? pl.h.rows : 1);
  st = isph_csv_read(pl.table, cols, pl.h.ncols, (double *)(void *)p, pl.h.rows, &got, err);
  if (st) return st;
  for (k = 0; k < pl.h.ncols; k++) /* rows gone since the scan (none, unless the file was replaced): gaps */
    gaps((double *)(void *)p + (size_t)k * (size_t)pl.h.rows, got, pl.h.rows);
  st = read_limits(&pl, &t, &limits, t.scratch + (size_t)ISPH_SERIES_SCRATCH * (size_t)(pl.h.rows > 0 ? pl.h.rows : 1),
                   err);
  if (st) return st;
  p += pl.table_bytes;
  for (k = 0; !st && k < r->nrefs; k++) {
    ref_spec *f = &pl.refs[k];
    double *xy = (double *)(void *)p;
    int rc[2];
    long i, m = f->rows;
    rc[0] = 0;
    rc[1] = f->col;
    st = isph_csv_read(f->file, rc, 2, xy, m, &got, err);
    for (i = 0; i < got; i++) {
      xy[i] *= f->xscale;
      xy[m + i] *= f->yscale;
    }
    refs[k].label = f->label;
    refs[k].x = xy;
    refs[k].y = xy + m;
    refs[k].n = got;
    p += pl.ref_bytes[k];
  }
  sp.table = &t;
  sp.xcol = pl.xcol;
  sp.refs = refs;
  sp.nrefs = r->nrefs;
  sp.caption = NULL;
  sp.xscale = r->xscale;
  sp.xlabel = r->xlabel;
  if (!r->xlabel && r->xscale != 0 && r->xscale != 1) {
    fmt(xname, sizeof xname, "%s x %g", pl.h.names[pl.xcol], r->xscale);
    sp.xlabel = xname;
  }
  {
    /* the folder's name before each title ("dam_break: front position") */
    const char *end = r->dir + strlen(r->dir), *base;
    while (end > r->dir && end[-1] == '/') end--;
    base = end;
    while (base > r->dir && base[-1] != '/') base--;
    if (end > base) {
      fmt(caption, sizeof caption, "%.*s: ", (int)(end - base < 60 ? end - base : 60), base);
      sp.caption = caption;
    }
  }
  for (k = 0; !st && k < pl.nfigs; k++) {
    if (r->svg && !(st = write_one(r, &pl.figs[k], &sp, 0, NULL, 0, err))) n++;
    if (!st && r->png && !(st = write_one(r, &pl.figs[k], &sp, 1, p, pl.png_bytes, err))) n++;
  }
  if (nfiles) *nfiles = n;
  return st;
}
