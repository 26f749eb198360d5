/* The figures of isph plot drawn on the plot writer (src/seriesplot.h,
 * src/plot.h): each panel's columns as lines, the references as dots. */
#include "seriesplot.h"

#include <string.h>

#include "plot.h"
#include "pngz.h"

#define FIG_W 720
#define PANEL_H 400

void isph_series_size(const isph_series_figure *f, int *width, int *height) {
  *width = FIG_W;
  *height = PANEL_H * (f->npanels > 1 ? 2 : 1);
}

size_t isph_series_png_bytes(const isph_series_figure *f) {
  int w, h;
  isph_series_size(f, &w, &h);
  return (size_t)w * (size_t)h * 3u + isph_pngz_work_bytes(w);
}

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
      if (strncmp(t->h->names[k], "e_", 2) == 0) e0 -= t->data[(size_t)k * (size_t)t->rows];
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

/* The panel's table columns and derived ones as lines into ser: their count. */
static int column_lines(const isph_series_table *t, const isph_series_panel *sp, const double *x,
                        isph_plot_series *ser) {
  int k, n = 0;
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
  return n;
}

/* The markers of the limit that bound each step, on the curve of the
 * panel's first column, into ser (after the n0 lines, whose colours they
 * follow): one dot series per limit word, named "limit: WORD" (names holds
 * the text), at most one dot per ISPH_SERIES_LIMIT_GAP pixels each. Their
 * count. */
static int limit_marks(const isph_series_table *t, const isph_series_panel *sp, const double *x, int n0,
                       isph_plot_series *ser, char (*names)[ISPH_CSV_NAME_MAX + 8]) {
  const double *y = sp->ncols > 0 ? isph_series_values(t, sp, 0) : NULL;
  int g;
  if (!sp->limits || !t->limits || !t->limit_code || !x || !y) return 0;
  for (g = 0; g < t->limits->n; g++) {
    isph_series_copy(names[g], sizeof names[g], "limit: ");
    isph_series_copy(names[g] + 7, sizeof names[g] - 7, t->limits->word[g]);
    memset(&ser[g], 0, sizeof ser[g]);
    ser[g].name = names[g];
    ser[g].x = x;
    ser[g].y = y;
    ser[g].n = (int)t->rows;
    ser[g].colour = isph_plot_colour(n0 + g);
    ser[g].style = ISPH_PLOT_DOTS;
    ser[g].width = 2.5;
    ser[g].select = t->limit_code;
    ser[g].selected = g;
    ser[g].gap = ISPH_SERIES_LIMIT_GAP;
  }
  return t->limits->n;
}

/* The reference curves as dots into ser: their count. */
static int reference_dots(const isph_series_plot *pl, const isph_series_panel *sp, isph_plot_series *ser) {
  int k;
  for (k = 0; k < pl->nrefs; k++) {
    memset(&ser[k], 0, sizeof ser[k]);
    ser[k].name = pl->refs[k].label;
    ser[k].x = pl->refs[k].x;
    ser[k].y = pl->refs[k].y;
    ser[k].n = (int)pl->refs[k].n;
    ser[k].colour = k == 0 ? 0x000000UL : isph_plot_colour(sp->ncols + k);
    ser[k].style = ISPH_PLOT_DOTS;
    ser[k].width = 3.5;
  }
  return pl->nrefs;
}

static void draw(isph_plot_surface *s, const isph_series_figure *f, const isph_series_plot *pl) {
  const isph_series_table *t = pl->table;
  const double *x = column(t, pl->xcol, 0, pl->xscale, ISPH_SERIES_MAX_Y);
  char xlabel[80], title[2][128], limit_names[ISPH_CSV_MAX_WORDS][ISPH_CSV_NAME_MAX + 8];
  int q;
  if (pl->xlabel) isph_series_copy(xlabel, sizeof xlabel, pl->xlabel);
  else isph_series_label(xlabel, sizeof xlabel, t->h->names[pl->xcol], isph_series_unit(t->h->names[pl->xcol]));
  for (q = 0; q < f->npanels; q++) {
    const isph_series_panel *sp = &f->panel[q];
    isph_plot_series ser[ISPH_SERIES_MAX_Y + ISPH_CSV_MAX_WORDS + ISPH_SERIES_MAX_REFS];
    isph_plot_panel p;
    int n;
    memset(&p, 0, sizeof p);
    title[q][0] = '\0';
    if (pl->caption) isph_series_copy(title[q], sizeof title[q], pl->caption);
    isph_series_copy(title[q] + strlen(title[q]), sizeof title[q] - strlen(title[q]), sp->title);
    n = column_lines(t, sp, x, ser);
    n += limit_marks(t, sp, x, n, ser + n, limit_names);
    if (q == 0 && f->refs) n += reference_dots(pl, sp, ser + n);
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
