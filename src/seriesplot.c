/* The figures of isph plot (src/seriesplot.h). */
#include "seriesplot.h"

#include <string.h>

#include "plot.h"
#include "pngz.h"
#include "port.h"

#define FIG_W 720
#define PANEL_H 400

static int starts(const char *s, const char *p) { return strncmp(s, p, strlen(p)) == 0; }

const char *isph_series_unit(const char *c) {
  if (!strcmp(c, "t") || !strcmp(c, "dt") || starts(c, "dt_")) return "s";
  if (!strcmp(c, "front_x") || starts(c, "level_") || starts(c, "x_") || starts(c, "y_")) return "m";
  if (strstr(c, "energy") || starts(c, "work_") || starts(c, "e_")) return "J/m";
  if (starts(c, "p_")) return "Pa";
  if (!strcmp(c, "mass") || !strcmp(c, "mass_out")) return "kg/m";
  if (!strcmp(c, "max_speed")) return "m/s";
  if (!strcmp(c, "step") || starts(c, "cg_") || !strcmp(c, "max_div") || !strcmp(c, "mean_div") ||
      starts(c, "n_") || !strcmp(c, "wall_clamps") || !strcmp(c, "shift_capped"))
    return "-";
  return "";
}

static void copy(char *dst, size_t n, const char *src) {
  size_t k = 0;
  while (src[k] && k + 1 < n) {
    dst[k] = src[k];
    k++;
  }
  dst[k] = '\0';
}

static void label(char *dst, size_t n, const char *what, const char *unit) {
  char b[96];
  if (unit && unit[0]) {
    size_t k = 0;
    copy(b, sizeof b, what);
    k = strlen(b);
    if (k + strlen(unit) + 4 < sizeof b) {
      b[k++] = ' ';
      b[k++] = '[';
      copy(b + k, sizeof b - k, unit);
      k = strlen(b);
      b[k++] = ']';
      b[k] = '\0';
    }
    copy(dst, n, b);
  } else {
    copy(dst, n, what);
  }
}

static isph_series_figure *add_figure(isph_series_figure *figs, int *n, const char *name) {
  isph_series_figure *f = &figs[(*n)++];
  memset(f, 0, sizeof *f);
  copy(f->name, sizeof f->name, name);
  f->npanels = 1;
  return f;
}

static void add_col(isph_series_panel *p, int c) {
  if (p->ncols < ISPH_SERIES_MAX_Y) p->cols[p->ncols++] = c;
}

/* Every column whose name starts with (or, contains set, holds) the text. */
static int add_matching(isph_series_panel *p, const isph_csv_header *h, const char *text, int contains) {
  int k, n = 0;
  for (k = 0; k < h->ncols; k++)
    if (contains ? strstr(h->names[k], text) != NULL : starts(h->names[k], text)) {
      add_col(p, k);
      n++;
    }
  return n;
}

/* The e_* columns (include/isph/ledger.h: the step's change of KE + PE,
 * sub-step by sub-step) summed from the start, and the change of KE + PE
 * they add up to (draw leaves out the entries that are 0 in every row). */
static void ledger(const isph_csv_header *h, isph_series_figure *figs, int *n) {
  isph_series_figure *f;
  if (isph_csv_column(h, "kinetic_energy") < 0 || isph_csv_column(h, "potential_energy") < 0) return;
  f = add_figure(figs, n, "plot_ledger");
  copy(f->panel[0].title, sizeof f->panel[0].title, "energy ledger: each sub-step's work, summed from the start");
  label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "energy", "J/m");
  if (add_matching(&f->panel[0], h, "e_", 0) == 0) {
    (*n)--;
    return;
  }
  add_col(&f->panel[0], ISPH_SERIES_CHANGE);
  f->panel[0].running = 1;
}

static void standard(const isph_csv_header *h, int nrefs, isph_series_figure *figs, int *n) {
  isph_series_figure *f;
  int c;
  if ((c = isph_csv_column(h, "front_x")) >= 0) {
    f = add_figure(figs, n, "plot_front");
    copy(f->panel[0].title, sizeof f->panel[0].title, "front position");
    label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "front x", "m");
    add_col(&f->panel[0], c);
    f->refs = nrefs > 0;
  }
  f = add_figure(figs, n, "plot_energy");
  copy(f->panel[0].title, sizeof f->panel[0].title, "energy (per metre of depth)");
  label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "energy", "J/m");
  if (add_matching(&f->panel[0], h, "energy", 1) == 0) (*n)--;
  else if (isph_csv_column(h, "kinetic_energy") >= 0 && isph_csv_column(h, "potential_energy") >= 0)
    add_col(&f->panel[0], ISPH_SERIES_SUM);
  ledger(h, figs, n);
  if ((c = isph_csv_column(h, "cg_iters")) >= 0) {
    int r = isph_csv_column(h, "cg_residual");
    f = add_figure(figs, n, "plot_cg");
    copy(f->panel[0].title, sizeof f->panel[0].title, "pressure solver (CG)");
    label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "iterations per step", "-");
    add_col(&f->panel[0], c);
    if (r >= 0) {
      f->npanels = 2;
      copy(f->panel[1].title, sizeof f->panel[1].title, "relative residual at the end of each solve");
      label(f->panel[1].ylabel, sizeof f->panel[1].ylabel, "residual", "-");
      add_col(&f->panel[1], r);
      f->panel[1].logy = 1;
    }
  }
  if ((c = isph_csv_column(h, "dt")) >= 0) {
    f = add_figure(figs, n, "plot_dt");
    copy(f->panel[0].title, sizeof f->panel[0].title, "time step");
    label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "dt", "s");
    add_col(&f->panel[0], c);
    add_matching(&f->panel[0], h, "dt_", 0);
    f->panel[0].logy = -1;
  }
  f = add_figure(figs, n, "plot_probes");
  copy(f->panel[0].title, sizeof f->panel[0].title, "pressure probes");
  label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "pressure", "Pa");
  if (add_matching(&f->panel[0], h, "p_probe", 0) == 0) (*n)--;
  f = add_figure(figs, n, "plot_gauges");
  copy(f->panel[0].title, sizeof f->panel[0].title, "water-level gauges");
  label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "water level", "m");
  if (add_matching(&f->panel[0], h, "level_gauge", 0) == 0) (*n)--;
}

isph_status isph_series_figures(const isph_csv_header *h, const char *ylist, int nrefs, isph_series_figure *figs,
                                int *nfigs, isph_error *err) {
  *nfigs = 0;
  if (!ylist) {
    standard(h, nrefs, figs, nfigs);
    if (*nfigs == 0)
      return isph_error_set(err, ISPH_E_INPUT,
                            "plot: the table has none of the columns front_x, *energy*, cg_iters, dt, p_probeN, "
                            "level_gaugeN (name some with --y)");
    return ISPH_OK;
  }
  {
    isph_series_figure *f = add_figure(figs, nfigs, "plot");
    const char *unit = NULL, *q = ylist;
    char name[ISPH_CSV_NAME_MAX], stem[64];
    int same = 1;
    copy(stem, sizeof stem, "plot");
    while (*q) {
      size_t k = 0;
      int c;
      while (*q && *q != ',') {
        if (k + 1 < sizeof name) name[k++] = *q;
        q++;
      }
      name[k] = '\0';
      if (*q == ',') q++;
      if (!k) continue;
      c = isph_csv_column(h, name);
      if (c < 0) return isph_error_set(err, ISPH_E_INPUT, "plot: no column '%s' in the table", name);
      if (f->panel[0].ncols == ISPH_SERIES_MAX_Y)
        return isph_error_set(err, ISPH_E_INPUT, "plot: more than ISPH_SERIES_MAX_Y=%d columns", ISPH_SERIES_MAX_Y);
      add_col(&f->panel[0], c);
      if (!unit) unit = isph_series_unit(name);
      else if (strcmp(unit, isph_series_unit(name)) != 0) same = 0;
      if (strlen(stem) + strlen(name) + 2 < sizeof stem) {
        strcat(stem, "_");
        strcat(stem, name);
      }
    }
    if (f->panel[0].ncols == 0) return isph_error_set(err, ISPH_E_INPUT, "plot: --y names no column");
    copy(f->name, sizeof f->name, stem);
    copy(f->panel[0].title, sizeof f->panel[0].title, f->panel[0].ncols == 1 ? h->names[f->panel[0].cols[0]] : "series");
    if (f->panel[0].ncols == 1) label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, h->names[f->panel[0].cols[0]], unit);
    else label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "value", same ? unit : "");
    f->panel[0].logy = -1;
    f->refs = nrefs > 0;
  }
  return ISPH_OK;
}

void isph_series_size(const isph_series_figure *f, int *width, int *height) {
  *width = FIG_W;
  *height = PANEL_H * (f->npanels > 1 ? 2 : 1);
}

size_t isph_series_png_bytes(const isph_series_figure *f) {
  int w, h;
  isph_series_size(f, &w, &h);
  return (size_t)w * (size_t)h * 3u + isph_pngz_work_bytes(w);
}

/* ---- drawing ------------------------------------------------------------------ */

static int derived(int c) { return c == ISPH_SERIES_SUM || c == ISPH_SERIES_CHANGE; }

/* kinetic + potential of each row into out, less e0 (ISPH_SERIES_CHANGE:
 * the first row's E less that row's e_* entries, the state before the
 * first step); 0 when the table lacks the columns. */
static int mechanical(const isph_series_table *t, int change, double *out) {
  int kc = isph_csv_column(t->h, "kinetic_energy"), pc = isph_csv_column(t->h, "potential_energy"), k;
  const double *ke, *pe;
  double e0 = 0;
  long i;
  if (kc < 0 || pc < 0) return 0;
  ke = t->data + (size_t)kc * (size_t)t->rows;
  pe = t->data + (size_t)pc * (size_t)t->rows;
  if (change && t->rows > 0) {
    e0 = ke[0] + pe[0];
    for (k = 0; k < t->h->ncols; k++)
      if (starts(t->h->names[k], "e_")) e0 -= t->data[(size_t)k * (size_t)t->rows];
  }
  for (i = 0; i < t->rows; i++) out[i] = ke[i] + pe[i] - e0;
  return 1;
}

/* Column c of the table, or a derived one, as a panel draws it: times scale
 * (0: 1), as its running sum when running (table columns only). The
 * table's own column when it is drawn as it is, else the scratch slot
 * (< ISPH_SERIES_SCRATCH) filled; NULL when there is no such column or no
 * scratch for it. */
static const double *column(const isph_series_table *t, int c, int running, double scale, int slot) {
  double *out, sum = 0;
  long i;
  if (c >= t->h->ncols || (c < 0 && !derived(c))) return NULL;
  if (c >= 0 && !running && (scale == 0 || scale == 1)) return t->data + (size_t)c * (size_t)t->rows;
  if (!t->scratch) return NULL;
  out = t->scratch + (size_t)slot * (size_t)t->rows;
  if (derived(c)) {
    if (!mechanical(t, c == ISPH_SERIES_CHANGE, out)) return NULL;
  } else {
    memcpy(out, t->data + (size_t)c * (size_t)t->rows, sizeof(double) * (size_t)t->rows);
    for (i = 0; running && i < t->rows; i++) out[i] = sum += out[i];
  }
  for (i = 0; scale != 0 && scale != 1 && i < t->rows; i++) out[i] *= scale;
  return out;
}

/* A table column that is 0 in every row (a ledger entry of a model the
 * scene does not use). */
static int all_zero(const isph_series_table *t, int c) {
  const double *y = t->data + (size_t)c * (size_t)t->rows;
  long i;
  for (i = 0; i < t->rows; i++)
    if (y[i] != 0) return 0;
  return 1;
}

/* A table column with no number in any row: a column of names (series.csv's
 * dt_limit, the limit that bound the step) or an empty one; nothing to draw
 * and no legend entry. */
static int no_number(const isph_series_table *t, int c) {
  const double *y = t->data + (size_t)c * (size_t)t->rows;
  long i;
  for (i = 0; i < t->rows; i++)
    if (y[i] == y[i]) return 0;
  return 1;
}

const double *isph_series_values(const isph_series_table *t, const isph_series_panel *p, int k) {
  return k >= 0 && k < p->ncols ? column(t, p->cols[k], p->running, p->yscale, k) : NULL;
}

/* Log when asked, or (auto) when the values are positive and span 1000 or more. */
static int log_axis(const isph_series_panel *p, const isph_series_table *t) {
  double lo = 0, hi = 0;
  int k, any = 0;
  long i;
  if (p->logy >= 0) return p->logy;
  for (k = 0; k < p->ncols; k++) {
    const double *y = isph_series_values(t, p, k);
    for (i = 0; y && i < t->rows; i++) {
      if (!(y[i] == y[i])) continue;
      if (!(y[i] > 0)) return 0;
      if (!any || y[i] < lo) lo = y[i];
      if (!any || y[i] > hi) hi = y[i];
      any = 1;
    }
  }
  return any && hi >= 1000 * lo;
}

static void draw(isph_plot_surface *s, const isph_series_figure *f, const isph_series_plot *pl) {
  const isph_series_table *t = pl->table;
  const double *x = column(t, pl->xcol, 0, pl->xscale, ISPH_SERIES_MAX_Y);
  char xlabel[80], title[2][128];
  int k, q;
  if (pl->xlabel) copy(xlabel, sizeof xlabel, pl->xlabel);
  else label(xlabel, sizeof xlabel, t->h->names[pl->xcol], isph_series_unit(t->h->names[pl->xcol]));
  for (q = 0; q < f->npanels; q++) {
    const isph_series_panel *sp = &f->panel[q];
    isph_plot_series ser[ISPH_SERIES_MAX_Y + ISPH_SERIES_MAX_REFS];
    isph_plot_panel p;
    int n = 0;
    memset(&p, 0, sizeof p);
    title[q][0] = '\0';
    if (pl->caption) copy(title[q], sizeof title[q], pl->caption);
    copy(title[q] + strlen(title[q]), sizeof title[q] - strlen(title[q]), sp->title);
    for (k = 0; k < sp->ncols; k++) {
      int c = sp->cols[k];
      if (sp->running && c >= 0 && all_zero(t, c)) continue; /* a ledger entry of a model not in the scene */
      if (c >= 0 && no_number(t, c)) continue;
      memset(&ser[n], 0, sizeof ser[n]);
      ser[n].name = c == ISPH_SERIES_SUM      ? "kinetic + potential"
                    : c == ISPH_SERIES_CHANGE ? "change of kinetic + potential"
                                              : t->h->names[c];
      ser[n].x = x;
      ser[n].y = isph_series_values(t, sp, k);
      ser[n].n = (int)t->rows;
      ser[n].colour = derived(c) ? 0x000000UL : isph_plot_colour(n);
      ser[n].style = derived(c) ? ISPH_PLOT_DASHED : ISPH_PLOT_LINE;
      if (ser[n].y && x) n++;
    }
    for (k = 0; q == 0 && f->refs && k < pl->nrefs; k++) {
      memset(&ser[n], 0, sizeof ser[n]);
      ser[n].name = pl->refs[k].label;
      ser[n].x = pl->refs[k].x;
      ser[n].y = pl->refs[k].y;
      ser[n].n = (int)pl->refs[k].n;
      ser[n].colour = k == 0 ? 0x000000UL : isph_plot_colour(sp->ncols + k);
      ser[n].style = ISPH_PLOT_DOTS;
      ser[n].width = 3.5;
      n++;
    }
    p.x = 0;
    p.y = (double)(q * PANEL_H);
    p.w = FIG_W;
    p.h = PANEL_H;
    p.title = title[q];
    p.xa.label = xlabel;
    p.ya.label = sp->ylabel;
    p.ya.log = log_axis(sp, t);
    p.series = ser;
    p.nseries = n;
    p.legend = 1;
    isph_plot_panel_draw(s, &p);
  }
}

void isph_series_svg(isph_writer *w, const isph_series_figure *f, const isph_series_plot *pl) {
  isph_plot_surface s;
  int width, height;
  isph_series_size(f, &width, &height);
  isph_plot_svg_begin(&s, w, width, height);
  draw(&s, f, pl);
  isph_plot_svg_end(&s);
}

isph_status isph_series_png(isph_writer *w, const isph_series_figure *f, const isph_series_plot *pl, void *buf,
                            size_t bytes, isph_error *err) {
  isph_plot_surface s;
  int width, height;
  size_t pix;
  isph_series_size(f, &width, &height);
  pix = (size_t)width * (size_t)height * 3u;
  if (!buf || bytes < isph_series_png_bytes(f))
    return isph_error_set(err, ISPH_E_CAPACITY, "plot: the %d x %d PNG needs a buffer of %lu bytes, got %lu", width,
                          height, (unsigned long)isph_series_png_bytes(f), buf ? (unsigned long)bytes : 0UL);
  isph_plot_raster_begin(&s, (unsigned char *)buf, width, height);
  draw(&s, f, pl);
  return isph_pngz_write(w, (unsigned char *)buf, width, height, (unsigned char *)buf + pix, bytes - pix, err);
}
