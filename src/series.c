/* series.csv, one row per step (series.h). */
#include "series.h"

#include "out_csv.h"
#include "outfile.h"
#include "physics.h"
#include "restart.h"
#include "simdata.h"

#define SERIES_FIXED 14

double isph_series_probe_pressure(const isph_sim *s, isph_real px, isph_real py) {
  isph_real sw = 0, sp = 0;
  int i;
  for (i = 0; i < s->n_fluid; i++) {
    isph_real dx, dy, w;
    isph_grid_delta(&s->grid, px, py, s->x[i], s->y[i], &dx, &dy);
    w = isph_kernel_w(&s->kern, isph_sqrt(dx * dx + dy * dy));
    sw += w;
    sp += w * s->p[i];
  }
  return sw > 0 ? (double)(sp / sw) : 0.0;
}

/* Water level at x = gx: the top of the highest fluid particle within one
 * spacing of the gauge line (its centre plus half a spacing). */
static double gauge_level(const isph_sim *s, isph_real gx) {
  isph_real top = s->prm.domain[1], half = s->prm.dx / 2;
  int i;
  for (i = 0; i < s->n_fluid; i++)
    if (isph_fabs(s->x[i] - gx) <= s->prm.dx && s->y[i] + half > top) top = s->y[i] + half;
  return (double)top;
}

/* The rightmost fluid particle; in a two-fluid scene the rightmost with
 * C > 1/2 (the head of the dense current of a lock exchange). */
static double front_x(const isph_sim *s) {
  isph_real f = s->prm.domain[0];
  int i;
  for (i = 0; i < s->n_fluid; i++)
    if (s->x[i] > f && (!s->c || s->c[i] > ISPH_R(0.5))) f = s->x[i];
  return (double)f;
}

static isph_status series_header(isph_writer *w, const isph_sim *s, isph_error *err) {
  static const char *fixed[SERIES_FIXED] = {"t", "dt", "step", "cg_iters", "cg_residual", "max_div",
                                            "mean_div", "kinetic_energy", "potential_energy", "mass", "max_speed",
                                            "n_surface", "wall_clamps", "front_x"};
  char extra[2 * ISPH_MAX_PROBES][16];
  const char *names[SERIES_FIXED + 1 + ISPH_LEDGER_N + 4 + 2 * ISPH_MAX_PROBES];
  int k, n = 0;
  for (k = 0; k < SERIES_FIXED; k++) names[n++] = fixed[k];
  names[n++] = "dt_limit";
  for (k = 0; k < ISPH_LEDGER_N; k++) names[n++] = isph_ledger_names[k];
  names[n++] = "shift_capped";
  names[n++] = "n_out";
  names[n++] = "mass_out";
  names[n++] = "energy_out";
  for (k = 0; k < s->prm.n_probe; k++) {
    isph_outfile_format(extra[k], sizeof extra[k], "p_probe%d", k + 1);
    names[n++] = extra[k];
  }
  for (k = 0; k < s->prm.n_gauge; k++) {
    isph_outfile_format(extra[ISPH_MAX_PROBES + k], sizeof extra[0], "level_gauge%d", k + 1);
    names[n++] = extra[ISPH_MAX_PROBES + k];
  }
  return isph_csv_write_header(w, names, n, err);
}

isph_status isph_series_row(isph_writer *w, const isph_sim *s, isph_error *err) {
  double v[SERIES_FIXED + ISPH_LEDGER_N + 4 + 2 * ISPH_MAX_PROBES];
  const isph_stats *st = &s->stats;
  int k, n = 0;
  v[n++] = s->t;
  v[n++] = (double)s->dt;
  v[n++] = (double)s->step;
  v[n++] = st->cg_iterations;
  v[n++] = (double)st->cg_residual;
  v[n++] = (double)st->max_div;
  v[n++] = (double)st->mean_div;
  v[n++] = (double)st->kinetic_energy;
  v[n++] = (double)st->potential_energy;
  v[n++] = (double)st->mass;
  v[n++] = (double)st->max_speed;
  v[n++] = st->n_surface;
  v[n++] = st->wall_clamps;
  v[n++] = front_x(s);
  /* the dt_limit word goes in at SERIES_FIXED, after front_x */
  isph_ledger_values(&st->ledger, v + n);
  n += ISPH_LEDGER_N;
  v[n++] = st->shift_capped;
  v[n++] = (double)st->n_out;
  v[n++] = st->mass_out;
  v[n++] = st->energy_out;
  for (k = 0; k < s->prm.n_probe; k++)
    v[n++] = isph_series_probe_pressure(s, s->prm.probe[k][0], s->prm.probe[k][1]);
  for (k = 0; k < s->prm.n_gauge; k++) v[n++] = gauge_level(s, s->prm.gauge[k][0]);
  return isph_csv_write_row_word(w, v, n, SERIES_FIXED, isph_dt_limit_word(s), err);
}

isph_status isph_series_open(const isph_sim *s, const isph_run_options *o, isph_writer *w, char *name,
                             isph_error *err) {
  int found = 0;
  isph_status st;
  isph_outfile_path(name, o, "series.csv");
  if (o->restart) {
    st = isph_restart_cut_series(s, name, series_header, &found, err);
    if (st) return st;
  }
  if (found) return isph_writer_append(w, name, err); /* cut back to the state: the rows go on */
  st = isph_writer_open(w, name, err);
  if (!st) st = series_header(w, s, err);
  if (st) isph_writer_close(w, NULL);
  return st;
}
