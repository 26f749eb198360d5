/* A case: the parameters read from a case file (the defaults, the file,
 * then the command line's --set overrides) and checked as a whole, the
 * checks that involve several keys reporting the line of the last of them
 * the file set (isph/params.h). */
#include "isph/params.h"

#include <stddef.h>

#include <string.h>

#include "kernel.h"
#include "keys.h"
#include "outfile.h"
#include "scene.h"
#include "writer.h"

void isph_params_defaults(isph_params *p) {
  int n;
  const isph_key *k = isph_params_keys(&n);
  isph_case_defaults(k, n, p);
}

isph_real isph_params_h(const isph_params *p) { return p->h_over_dx * p->dx; }

/* Where the checks report: the file, and the line each key was set on. */
typedef struct where {
  const char *file;
  const int *lines; /* isph_case_parse's line of every key, or NULL (then line 0) */
  isph_error *err;
} where;

/* The line the file set `key` on (entry N of a numbered key: N >= 1), 0 when
 * it did not set it (a default, or --set). */
static int line(const where *w, const char *key, int entry) {
  int nkeys;
  const isph_key *keys = isph_params_keys(&nkeys);
  return isph_case_line(keys, nkeys, w->lines, key, entry);
}

/* The later of two lines: the last of two keys set. */
static int last(int a, int b) { return a > b ? a : b; }

static int inside(const isph_real box[4], const isph_real r[4]) {
  return r[0] >= box[0] && r[1] >= box[1] && r[2] <= box[2] && r[3] <= box[3];
}

/* Rectangles (fluid.N or wall.N): not empty, inside the domain. */
static isph_status check_boxes(const isph_params *p, const where *w, const char *key, const isph_real (*r)[4],
                               int n) {
  int i;
  for (i = 0; i < n; i++) {
    if (r[i][2] <= r[i][0] || r[i][3] <= r[i][1])
      return isph_error_at(w->err, ISPH_E_INPUT, w->file, line(w, key, i + 1),
                           "%s.%d is empty (need x1 > x0 and y1 > y0)", key, i + 1);
    if (!inside(p->domain, r[i]))
      return isph_error_at(w->err, ISPH_E_INPUT, w->file, last(line(w, key, i + 1), line(w, "domain", 0)),
                           "%s.%d is not inside the domain", key, i + 1);
  }
  return ISPH_OK;
}

/* Pressure probes and level gauges read the fluid where they are: one
 * outside the domain would read 0 for the whole run. */
static isph_status check_probes(const isph_params *p, const where *w) {
  int k;
  for (k = 0; k < p->n_probe; k++) {
    isph_real x = p->probe[k][0], y = p->probe[k][1];
    if (!(x >= p->domain[0] && x <= p->domain[2] && y >= p->domain[1] && y <= p->domain[3]))
      return isph_error_at(w->err, ISPH_E_INPUT, w->file, last(line(w, "probe", k + 1), line(w, "domain", 0)),
                           "probe.%d = %g %g m is outside the domain [%g, %g] x [%g, %g] m (it would read 0)", k + 1,
                           (double)x, (double)y, (double)p->domain[0], (double)p->domain[2], (double)p->domain[1],
                           (double)p->domain[3]);
  }
  for (k = 0; k < p->n_gauge; k++) {
    isph_real x = p->gauge[k][0];
    if (!(x >= p->domain[0] && x <= p->domain[2]))
      return isph_error_at(w->err, ISPH_E_INPUT, w->file, last(line(w, "gauge", k + 1), line(w, "domain", 0)),
                           "gauge.%d at x = %g m is outside the domain's [%g, %g] m (it would read the floor)", k + 1,
                           (double)x, (double)p->domain[0], (double)p->domain[2]);
  }
  return ISPH_OK;
}

static isph_status check_discs(const isph_params *p, const where *w) {
  int i;
  for (i = 0; i < p->n_disc; i++) {
    const isph_real *d = p->disc[i];
    const isph_real box[4] = {d[0] - d[2], d[1] - d[2], d[0] + d[2], d[1] + d[2]};
    if (!(d[2] > 0))
      return isph_error_at(w->err, ISPH_E_INPUT, w->file, line(w, "disc", i + 1),
                           "disc.%d: radius %g must be positive", i + 1, (double)d[2]);
    if (!inside(p->domain, box))
      return isph_error_at(w->err, ISPH_E_INPUT, w->file, last(line(w, "disc", i + 1), line(w, "domain", 0)),
                           "disc.%d is not inside the domain", i + 1);
  }
  if (p->init_flow == ISPH_INIT_STRAIN && p->n_disc == 0)
    return isph_error_at(w->err, ISPH_E_INPUT, w->file, line(w, "init.flow", 0),
                         "init.flow = strain is centred on disc.1: give disc.1 = xc yc R");
  return ISPH_OK;
}

static isph_status check_porous(const isph_params *p, const where *w) {
  int i, first = line(w, "porous", 1);
  for (i = 0; i < p->n_porous; i++) {
    const isph_real *z = p->porous[i];
    int at = line(w, "porous", i + 1);
    if (z[2] <= z[0] || z[3] <= z[1])
      return isph_error_at(w->err, ISPH_E_INPUT, w->file, at, "porous.%d is empty (need x1 > x0 and y1 > y0)",
                           i + 1);
    if (!(z[4] > 0 && z[4] <= 1))
      return isph_error_at(w->err, ISPH_E_INPUT, w->file, at, "porous.%d: porosity %g must be in (0, 1]", i + 1,
                           (double)z[4]);
    if (!(z[5] > 0) || !(z[6] > 0))
      return isph_error_at(w->err, ISPH_E_INPUT, w->file, at,
                           "porous.%d: d50 (%g m) and alpha (%g) must be positive", i + 1, (double)z[5],
                           (double)z[6]);
  }
  if (p->n_porous > 0 && p->pressure_gradient != ISPH_PGRAD_DIFFERENCE &&
      p->pressure_gradient != ISPH_PGRAD_DIFFERENCE_KGC && p->pressure_gradient != ISPH_PGRAD_DENSITY_WEIGHTED)
    return isph_error_at(w->err, ISPH_E_INPUT, w->file, last(first, line(w, "solver.pressure_gradient", 0)),
                         "porous.1: solver.pressure_gradient must be difference, difference_kgc or "
                         "density_weighted in a porous scene (the others carry no porosity)");
#if !ISPH_WITH_POROUS
  if (p->n_porous > 0)
    return isph_error_at(w->err, ISPH_E_INPUT, w->file, first,
                         "porous.1: this build has no porous model (rebuild with -DISPH_WITH_POROUS=1)");
#endif
  return ISPH_OK;
}

/* A scene that asks for a model this build was compiled without (config.h
 * ISPH_WITH_*) is refused, naming the key and the switch. */
static isph_status check_models(const isph_params *p, const where *w) {
#if !ISPH_WITH_MULTIFLUID
  if (p->n_scalar > 0)
    return isph_error_at(w->err, ISPH_E_INPUT, w->file, line(w, "scalar", 1),
                         "scalar.1: the two-fluid (concentration) model is compiled out of this build "
                         "(ISPH_WITH_MULTIFLUID=0); rebuild without -DISPH_WITH_MULTIFLUID=0 or remove the "
                         "scalar.N regions");
#endif
#if !ISPH_WITH_SPS
  if (p->sps)
    return isph_error_at(w->err, ISPH_E_INPUT, w->file, line(w, "sps.enabled", 0),
                         "sps.enabled: the SPS turbulence model is compiled out of this build (ISPH_WITH_SPS=0); "
                         "rebuild without -DISPH_WITH_SPS=0 or set sps.enabled = no");
#endif
  (void)p;
  (void)w;
  return ISPH_OK;
}

/* The domain against the resolution and the kernel, and the time-step bounds. */
static isph_status check_domain(const isph_params *p, const where *w) {
  isph_real radius = isph_params_h(p) * isph_kernel_support_factor((isph_kernel_kind)p->kernel);
  int a, resolution = last(line(w, "domain", 0), line(w, "dx", 0));
  if (p->domain[2] <= p->domain[0] || p->domain[3] <= p->domain[1])
    return isph_error_at(w->err, ISPH_E_INPUT, w->file, line(w, "domain", 0),
                         "domain is empty (need x1 > x0 and y1 > y0)");
  if (p->n_fluid == 0 && p->n_disc == 0)
    return isph_error_at(w->err, ISPH_E_INPUT, w->file, 0,
                         "no fluid: give at least one fluid.1 = x0 y0 x1 y1 or disc.1 = xc yc R");
  for (a = 0; a < 2; a++) /* the scene's lattice is counted in int (sim.c): found by tests/support/fuzz_case.c */
    if ((double)(p->domain[a + 2] - p->domain[a]) / (double)p->dx > 1e9)
      return isph_error_at(w->err, ISPH_E_INPUT, w->file, resolution,
                           "domain spans %g spacings on %c: at most 1e9 (a larger dx or a smaller domain)",
                           (double)(p->domain[a + 2] - p->domain[a]) / (double)p->dx, a ? 'y' : 'x');
  for (a = 0; a < 2; a++)
    if (p->periodic[a] && p->domain[a + 2] - p->domain[a] < 3 * radius)
      return isph_error_at(w->err, ISPH_E_INPUT, w->file,
                           last(last(line(w, a ? "periodic_y" : "periodic_x", 0), resolution),
                                last(line(w, "h_over_dx", 0), line(w, "kernel", 0))),
                           "periodic_%c: the domain must span at least 3 kernel supports (%g m)", a ? 'y' : 'x',
                           (double)(3 * radius));
  if (p->dt_min >= p->dt_max)
    return isph_error_at(w->err, ISPH_E_INPUT, w->file, last(line(w, "time.dt_min", 0), line(w, "time.dt_max", 0)),
                         "time.dt_min must be below time.dt_max");
  return ISPH_OK;
}

/* One region's reason in the message of a scene without fluid. */
static void empty_reason(const isph_params *p, int k, const isph_scene_empty *e, char *buf, size_t n) {
  char name[24];
  if (k < p->n_fluid) isph_outfile_format(name, sizeof name, "fluid.%d", k + 1);
  else isph_outfile_format(name, sizeof name, "disc.%d", k - p->n_fluid + 1);
  if (e->points == 0)
    isph_outfile_format(buf, n, "%s holds no point of the dx = %g m lattice (empty lattice)", name, (double)p->dx);
  else if (e->outside == 0)
    isph_outfile_format(buf, n, "%s: its %ld lattice point(s) are all inside walls (covered by walls)", name,
                        e->points);
  else
    isph_outfile_format(buf, n, "%s: its %ld lattice point(s) are %s outside the domain's lattice", name, e->points,
                        e->walled ? "inside walls or" : "all");
}

/* A scene whose fluid regions lay out no fluid particle at all: refused,
 * naming each region and why (an empty lattice, covered by walls, outside
 * the domain), at the line of the first of them. */
static isph_status check_fluid_made(const isph_params *p, const where *w) {
  char msg[ISPH_MSG_MAX], part[160];
  size_t used;
  int k, nreg = p->n_fluid + p->n_disc, first = 0;
  isph_scene_empty e;
  for (k = 0; k < nreg; k++)
    if (!isph_scene_region_empty(p, k, &e)) return ISPH_OK;
  isph_outfile_format(msg, sizeof msg, "no fluid particle in the scene:");
  for (k = 0; k < nreg; k++) {
    int at = k < p->n_fluid ? line(w, "fluid", k + 1) : line(w, "disc", k - p->n_fluid + 1);
    if (!first || (at && at < first)) first = at;
    isph_scene_region_empty(p, k, &e);
    empty_reason(p, k, &e, part, sizeof part);
    used = strlen(msg);
    if (used + strlen(part) + 8 >= sizeof msg) {
      isph_outfile_format(msg + used, sizeof msg - used, " ...");
      break;
    }
    isph_outfile_format(msg + used, sizeof msg - used, "%s %s", k ? ";" : "", part);
  }
  return isph_error_at(w->err, ISPH_E_INPUT, w->file, first, "%s", msg);
}

isph_status isph_params_check(const isph_params *p, const char *file, const int *lines, isph_error *err) {
  where w;
  isph_status st;
  w.file = file;
  w.lines = lines;
  w.err = err;
  st = check_models(p, &w);
  if (!st) st = check_domain(p, &w);
  if (!st) st = check_boxes(p, &w, "fluid", (const isph_real(*)[4])p->fluid, p->n_fluid);
  if (!st) st = check_discs(p, &w);
  if (!st) st = check_porous(p, &w);
  if (!st) st = check_boxes(p, &w, "wall", (const isph_real(*)[4])p->wall, p->n_wall);
  if (!st) st = check_probes(p, &w);
  if (!st) st = check_fluid_made(p, &w);
  return st;
}

isph_status isph_params_load(isph_params *p, int *lines, const char *text, size_t len, const char *file,
                             const char *const *sets, int nsets, isph_error *err) {
  int nkeys, k;
  const isph_key *keys = isph_params_keys(&nkeys);
  isph_status st;
  if (!p || !lines || (nsets > 0 && !sets))
    return isph_error_set(err, ISPH_E_ARG, "isph_params_load: NULL parameters, lines or overrides");
  isph_params_defaults(p);
  st = isph_case_parse(keys, nkeys, p, lines, text, len, file, err);
  for (k = 0; !st && k < nsets; k++) st = isph_case_set(keys, nkeys, p, sets[k], err);
  if (!st) st = isph_params_check(p, file, lines, err);
  return st;
}

isph_status isph_params_write_defaults(const char *sink, isph_error *err) {
  int nkeys;
  const isph_key *keys = isph_params_keys(&nkeys);
  isph_writer w;
  isph_status st = isph_writer_open(&w, sink, err);
  if (st) return st;
  isph_case_write_defaults(keys, nkeys, &w);
  return isph_writer_close(&w, err);
}
