/* The figures of isph plot: which, of which columns, with which labels
 * (src/seriesplot.h; src/seriesdraw.c draws them). */
#include "seriesplot.h"

#include <string.h>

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

void isph_series_copy(char *dst, size_t n, const char *src) {
  size_t k = 0;
  while (src[k] && k + 1 < n) {
    dst[k] = src[k];
    k++;
  }
  dst[k] = '\0';
}

void isph_series_label(char *dst, size_t n, const char *what, const char *unit) {
  char b[96];
  if (unit && unit[0]) {
    size_t k = 0;
    isph_series_copy(b, sizeof b, what);
    k = strlen(b);
    if (k + strlen(unit) + 4 < sizeof b) {
      b[k++] = ' ';
      b[k++] = '[';
      isph_series_copy(b + k, sizeof b - k, unit);
      k = strlen(b);
      b[k++] = ']';
      b[k] = '\0';
    }
    isph_series_copy(dst, n, b);
  } else {
    isph_series_copy(dst, n, what);
  }
}

static isph_series_figure *add_figure(isph_series_figure *figs, int *n, const char *name) {
  isph_series_figure *f = &figs[(*n)++];
  memset(f, 0, sizeof *f);
  isph_series_copy(f->name, sizeof f->name, name);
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
  isph_series_copy(f->panel[0].title, sizeof f->panel[0].title,
                   "energy ledger: each sub-step's work, summed from the start");
  isph_series_label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "energy", "J/m");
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
    isph_series_copy(f->panel[0].title, sizeof f->panel[0].title, "front position");
    isph_series_label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "front x", "m");
    add_col(&f->panel[0], c);
    f->refs = nrefs > 0;
  }
  f = add_figure(figs, n, "plot_energy");
  isph_series_copy(f->panel[0].title, sizeof f->panel[0].title, "energy (per metre of depth)");
  isph_series_label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "energy", "J/m");
  if (add_matching(&f->panel[0], h, "energy", 1) == 0) (*n)--;
  else if (isph_csv_column(h, "kinetic_energy") >= 0 && isph_csv_column(h, "potential_energy") >= 0)
    add_col(&f->panel[0], ISPH_SERIES_SUM);
  ledger(h, figs, n);
  if ((c = isph_csv_column(h, "cg_iters")) >= 0) {
    int r = isph_csv_column(h, "cg_residual");
    f = add_figure(figs, n, "plot_cg");
    isph_series_copy(f->panel[0].title, sizeof f->panel[0].title, "pressure solver (CG)");
    isph_series_label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "iterations per step", "-");
    add_col(&f->panel[0], c);
    if (r >= 0) {
      f->npanels = 2;
      isph_series_copy(f->panel[1].title, sizeof f->panel[1].title, "relative residual at the end of each solve");
      isph_series_label(f->panel[1].ylabel, sizeof f->panel[1].ylabel, "residual", "-");
      add_col(&f->panel[1], r);
      f->panel[1].logy = 1;
    }
  }
  if ((c = isph_csv_column(h, "dt")) >= 0) {
    f = add_figure(figs, n, "plot_dt");
    f->panel[0].limits = isph_csv_column(h, "dt_limit") >= 0;
    isph_series_copy(f->panel[0].title, sizeof f->panel[0].title,
                     f->panel[0].limits ? "time step, marked by the limit that bound it" : "time step");
    isph_series_label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "dt", "s");
    add_col(&f->panel[0], c);
    add_matching(&f->panel[0], h, "dt_", 0);
    f->panel[0].logy = -1;
  }
  f = add_figure(figs, n, "plot_probes");
  isph_series_copy(f->panel[0].title, sizeof f->panel[0].title, "pressure probes");
  isph_series_label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "pressure", "Pa");
  if (add_matching(&f->panel[0], h, "p_probe", 0) == 0) (*n)--;
  f = add_figure(figs, n, "plot_gauges");
  isph_series_copy(f->panel[0].title, sizeof f->panel[0].title, "water-level gauges");
  isph_series_label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "water level", "m");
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
    isph_series_copy(stem, sizeof stem, "plot");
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
    isph_series_copy(f->name, sizeof f->name, stem);
    isph_series_copy(f->panel[0].title, sizeof f->panel[0].title,
                     f->panel[0].ncols == 1 ? h->names[f->panel[0].cols[0]] : "series");
    if (f->panel[0].ncols == 1)
      isph_series_label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, h->names[f->panel[0].cols[0]], unit);
    else isph_series_label(f->panel[0].ylabel, sizeof f->panel[0].ylabel, "value", same ? unit : "");
    f->panel[0].logy = -1;
    f->refs = nrefs > 0;
  }
  return ISPH_OK;
}
