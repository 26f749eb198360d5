/* Plots (src/plot.c, src/seriesplot.c) and the CSV reader they use
 * (src/csvread.c): tables with comments, CRLF and bad fields; the standard
 * figures of a series.csv and their units; the energy ledger's running sums
 * against the change of KE + PE; SVG that parses as XML (Python's
 * ElementTree) with one polyline per series, the legend, the axis labels and
 * the reference dots; a PNG plot that decodes (Python's zlib) with the
 * series' colour on its line; long series thinned to a small file; the
 * logarithm the log axes use; the public request, with a column scaled to
 * a reference's units; the time step marked by the limit that bound it
 * (series.csv's dt_limit column of words). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csvread.h"
#include "fake_port.h"
#include "isph/pictures.h"
#include "plot.h"
#include "refdecode.h"
#include "seriesplot.h"

static void put(const char *name, const char *text) { fake_port_put_file(name, text, strlen(text)); }

/* The file as a NUL-terminated copy (free it). */
static char *text_of(const char *name) {
  const fake_file *f = fake_port_file(name);
  char *t;
  assert_non_null(f);
  t = malloc(f->len + 1);
  assert_non_null(t);
  memcpy(t, f->data, f->len);
  t[f->len] = '\0';
  return t;
}

static int count(const char *text, const char *part) {
  int n = 0;
  const char *p;
  for (p = text; (p = strstr(p, part)) != NULL; p++) n++;
  return n;
}

static void test_log10(void **state) {
  double v, worst = 0;
  (void)state;
  for (v = 1.234e-300; v < 1e300; v *= 7.77) {
    double d = fabs(isph_plot_log10(v) - log10(v));
    if (d > worst) worst = d;
  }
  printf("  |isph_plot_log10 - log10| over 1e-300 .. 1e300: at most %.2g\n", worst);
  assert_true(worst < 1e-11);
  assert_true(isph_plot_log10(1000) > 3 - 1e-12 && isph_plot_log10(1000) < 3 + 1e-12);
}

static void test_csv(void **state) {
  isph_csv_header h;
  isph_error err;
  double out[3 * 4];
  int cols[3];
  long got;
  (void)state;
  fake_port_reset();
  put("ref.csv", "# a comment\n# another, with commas\nT, Z ,extra\r\n0.5,1.25,x\r\n\n1,2\n1.5,oops,3\n2,4,5\n");
  assert_int_equal(isph_csv_scan("ref.csv", &h, &err), ISPH_OK);
  assert_int_equal(h.ncols, 3);
  assert_string_equal(h.names[1], "Z");
  assert_int_equal(h.rows, 4);
  assert_int_equal(h.first_line, 3);
  assert_int_equal(isph_csv_column(&h, "extra"), 2);
  assert_int_equal(isph_csv_column(&h, "Y"), -1);
  cols[0] = 0, cols[1] = 1, cols[2] = 2;
  assert_int_equal(isph_csv_read("ref.csv", cols, 3, out, 4, &got, &err), ISPH_OK);
  assert_int_equal(got, 4);
  assert_true(out[0] == 0.5 && out[3] == 2 && out[4] == 1.25 && out[7] == 4);
  assert_true(isnan(out[6]));               /* "oops" */
  assert_true(isnan(out[8]) && isnan(out[9])); /* "x", and a missing field */
  assert_true(out[10] == 3 && out[11] == 5);
  { /* a column of words: "+landing" cut, spaces trimmed, an empty field and a missing one NaN */
    isph_csv_words w;
    double code[6];
    put("w.csv", "t,dt_limit\n1,courant+landing\n2, viscous \n3,\n4,courant\n5\n6,viscous+landing\n");
    assert_int_equal(isph_csv_read_words("w.csv", 1, "+", &w, code, 6, &got, &err), ISPH_OK);
    assert_int_equal(got, 6);
    assert_int_equal(w.n, 2);
    assert_string_equal(w.word[0], "courant");
    assert_string_equal(w.word[1], "viscous");
    assert_true(code[0] == 0 && code[1] == 1 && isnan(code[2]) && code[3] == 0 && isnan(code[4]) && code[5] == 1);
    assert_int_equal(isph_csv_read_words("w.csv", 1, NULL, &w, code, 6, &got, &err), ISPH_OK);
    assert_int_equal(w.n, 4); /* whole fields: courant+landing, viscous, courant, viscous+landing */
    assert_false(w.more);
  }
  put("bad.csv", "# only comments\n");
  assert_int_equal(isph_csv_scan("bad.csv", &h, &err), ISPH_E_INPUT);
  printf("  %s:%d: %s\n", err.file, err.line, err.message);
  assert_int_equal(isph_csv_scan("none.csv", &h, &err), ISPH_E_IO);
  fake_port_reset();
}

#define ROWS 200
static const char *columns = "t,dt,step,cg_iters,cg_residual,max_div,mean_div,kinetic_energy,potential_energy,mass,"
                             "max_speed,n_surface,wall_clamps,front_x,p_probe1,level_gauge1,level_gauge2";
static isph_csv_header head;
static double data[17 * ROWS], scratch[ISPH_SERIES_SCRATCH * ROWS];
static isph_series_table table;

static void series(void) {
  char text[512];
  char *f[32];
  int k, n;
  long i;
  memset(&head, 0, sizeof head);
  snprintf(text, sizeof text, "%s", columns);
  n = isph_csv_split(text, f, 32);
  head.ncols = n;
  for (k = 0; k < n; k++) snprintf(head.names[k], ISPH_CSV_NAME_MAX, "%s", f[k]);
  head.rows = ROWS;
  for (i = 0; i < ROWS; i++) {
    double t = 0.25 * (i + 1) / ROWS;
    for (k = 0; k < n; k++) data[k * ROWS + i] = 1 + k + t;
    data[0 * ROWS + i] = t;
    data[4 * ROWS + i] = 1e-9 * (1 + 8 * (double)(i % 7) / 7); /* residual 1e-9 .. 9e-9 */
    data[13 * ROWS + i] = 0.146 + 2 * t * t;                  /* front */
  }
  table.h = &head;
  table.data = data;
  table.rows = ROWS;
  table.scratch = scratch;
}

static void test_figures(void **state) {
  isph_series_figure figs[ISPH_SERIES_MAX_FIGS];
  isph_error err;
  int n, k;
  static const char *names[] = {"plot_front", "plot_energy", "plot_cg", "plot_dt", "plot_probes", "plot_gauges"};
  (void)state;
  series();
  assert_int_equal(isph_series_figures(&head, NULL, 1, figs, &n, &err), ISPH_OK);
  assert_int_equal(n, 6);
  for (k = 0; k < n; k++) assert_string_equal(figs[k].name, names[k]);
  assert_true(figs[0].refs && !figs[1].refs);
  assert_int_equal(figs[1].panel[0].ncols, 3); /* kinetic, potential, and their sum */
  assert_int_equal(figs[1].panel[0].cols[2], ISPH_SERIES_SUM);
  assert_int_equal(figs[2].npanels, 2);
  assert_int_equal(figs[2].panel[1].logy, 1);
  assert_int_equal(figs[5].panel[0].ncols, 2);
  assert_string_equal(figs[0].panel[0].ylabel, "front x [m]");
  assert_string_equal(isph_series_unit("kinetic_energy"), "J/m");
  assert_string_equal(isph_series_unit("energy_viscous"), "J/m"); /* ledger columns */
  assert_string_equal(isph_series_unit("p_probe3"), "Pa");
  assert_string_equal(isph_series_unit("level_gauge2"), "m");
  assert_string_equal(isph_series_unit("dt"), "s");
  assert_string_equal(isph_series_unit("what"), "");
  assert_int_equal(isph_series_figures(&head, "front_x,level_gauge1", 0, figs, &n, &err), ISPH_OK);
  assert_int_equal(n, 1);
  assert_string_equal(figs[0].name, "plot_front_x_level_gauge1");
  assert_string_equal(figs[0].panel[0].ylabel, "value [m]");
  assert_int_equal(isph_series_figures(&head, "front_x,nope", 0, figs, &n, &err), ISPH_E_INPUT);
  printf("  %s\n", err.message);
  assert_non_null(strstr(err.message, "'nope'"));
}

static double ref_t[5] = {0.05, 0.1, 0.15, 0.2, 0.3}, ref_x[5] = {0.15, 0.17, 0.2, 0.23, 0.33};

static void plot_files(const isph_series_figure *f, char **svg, const fake_file **png) {
  isph_series_ref ref = {"Martin & Moyce (1952)", ref_t, ref_x, 5};
  isph_series_plot pl;
  isph_writer w;
  isph_error err;
  size_t bytes = isph_series_png_bytes(f);
  void *buf = malloc(bytes);
  assert_non_null(buf);
  memset(&pl, 0, sizeof pl);
  pl.table = &table;
  pl.xcol = 0;
  pl.refs = &ref;
  pl.nrefs = 1;
  pl.caption = "test: ";
  fake_port_reset();
  assert_int_equal(isph_writer_open(&w, "p.svg", &err), ISPH_OK);
  isph_series_svg(&w, f, &pl);
  assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
  assert_int_equal(isph_writer_open(&w, "p.png", &err), ISPH_OK);
  assert_int_equal(isph_series_png(&w, f, &pl, buf, bytes, &err), ISPH_OK);
  assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
  free(buf);
  *svg = text_of("p.svg");
  *png = fake_port_file("p.png");
}

static void test_svg_and_png(void **state) {
  isph_series_figure figs[ISPH_SERIES_MAX_FIGS];
  isph_error err;
  const fake_file *png;
  char *svg, msg[512];
  int n;
  (void)state;
  series();
  assert_int_equal(isph_series_figures(&head, NULL, 1, figs, &n, &err), ISPH_OK);
  plot_files(&figs[0], &svg, &png); /* the front with the reference */
  assert_int_equal(count(svg, "<polyline"), 1);
  assert_int_equal(count(svg, "<circle"), 5 + 1); /* the reference's points and its legend dot */
  assert_non_null(strstr(svg, ">t [s]</text>"));
  assert_non_null(strstr(svg, ">front x [m]</text>"));
  assert_non_null(strstr(svg, ">front_x</text>"));
  assert_non_null(strstr(svg, ">Martin &amp; Moyce (1952)</text>"));
  assert_non_null(strstr(svg, ">test: front position</text>"));
  if (ref_have_python()) {
    unsigned char *px;
    size_t len, k;
    int w, h, frames, line = 0, dots = 0;
    assert_int_equal(ref_svg_count(svg, strlen(svg), "polyline", msg, sizeof msg), 1);
    assert_int_equal(ref_svg_count(svg, strlen(svg), "circle", msg, sizeof msg), 6);
    assert_int_equal(ref_png(png->data, png->len, &px, &len, &w, &h, &frames, NULL, 0, msg, sizeof msg), 0);
    assert_true(w == 720 && h == 400 && frames == 1);
    for (k = 0; k < len; k += 3) {
      unsigned long c = ((unsigned long)px[k] << 16) | ((unsigned long)px[k + 1] << 8) | px[k + 2];
      line += c == isph_plot_colour(0);
      dots += c == 0;
    }
    printf("  front plot: %lu-byte SVG, %lu-byte PNG, %d pixels of the line's colour\n", (unsigned long)strlen(svg),
           (unsigned long)png->len, line);
    assert_true(line > 600); /* two pixels wide across most of the 644-pixel plot */
    assert_true(dots > 5 * 20);
    free(px);
  } else {
    printf("  python3 with zlib is not installed: not decoded (.ci/run installs it)\n");
  }
  free(svg);
  plot_files(&figs[2], &svg, &png); /* CG: two panels, the residual on decades */
  assert_int_equal(count(svg, "<g>"), 2);
  assert_non_null(strstr(svg, ">1e-9</text>"));
  assert_non_null(strstr(svg, ">1e-8</text>"));
  free(svg);
  plot_files(&figs[1], &svg, &png); /* energy: the sum dashed */
  assert_int_equal(count(svg, "<polyline"), 3);
  assert_non_null(strstr(svg, ">kinetic + potential</text>"));
  assert_non_null(strstr(svg, "stroke-dasharray"));
  free(svg);
  fake_port_reset();
}

/* The ledger figure: each e_* column summed from the start (those 0 in
 * every row not drawn), against the change of KE + PE, which starts from
 * the state before the first row's step (the first row's E less its
 * entries): here E0 = 10 J/m and the entries add up to the change, so the
 * dashed curve is the sum of the drawn ones. */
static void test_ledger(void **state) {
  static double d[6 * ROWS], scr[ISPH_SERIES_SCRATCH * ROWS];
  static const char *names[6] = {"t", "kinetic_energy", "potential_energy", "e_viscous", "e_sps", "e_projection"};
  isph_csv_header h;
  isph_series_table t;
  isph_series_figure figs[ISPH_SERIES_MAX_FIGS];
  isph_series_plot pl;
  isph_writer w;
  isph_error err;
  const double *vis, *proj, *change;
  double e = 10;
  char *svg;
  int n, k;
  long i;
  (void)state;
  memset(&h, 0, sizeof h);
  h.ncols = 6;
  h.rows = ROWS;
  for (k = 0; k < 6; k++) snprintf(h.names[k], ISPH_CSV_NAME_MAX, "%s", names[k]);
  for (i = 0; i < ROWS; i++) {
    d[i] = 0.001 * (i + 1);
    d[3 * ROWS + i] = -0.01;                       /* e_viscous */
    d[4 * ROWS + i] = 0;                           /* e_sps: no SPS in the scene */
    d[5 * ROWS + i] = i % 2 ? 0.004 : -0.02;       /* e_projection */
    e += d[3 * ROWS + i] + d[5 * ROWS + i];
    d[1 * ROWS + i] = 0.25 * e;                    /* KE */
    d[2 * ROWS + i] = 0.75 * e;                    /* PE */
  }
  memset(&t, 0, sizeof t);
  t.h = &h;
  t.data = d;
  t.rows = ROWS;
  t.scratch = scr;
  assert_int_equal(isph_series_figures(&h, NULL, 0, figs, &n, &err), ISPH_OK);
  assert_int_equal(n, 2); /* energy, ledger */
  assert_string_equal(figs[1].name, "plot_ledger");
  assert_int_equal(figs[1].panel[0].ncols, 4);
  assert_int_equal(figs[1].panel[0].cols[3], ISPH_SERIES_CHANGE);
  assert_true(figs[1].panel[0].running);
  vis = isph_series_values(&t, &figs[1].panel[0], 0);
  proj = isph_series_values(&t, &figs[1].panel[0], 2);
  change = isph_series_values(&t, &figs[1].panel[0], 3);
  assert_non_null(vis);
  assert_non_null(proj);
  assert_non_null(change);
  assert_true(fabs(vis[ROWS - 1] - -0.01 * ROWS) < 1e-12);
  assert_true(fabs(proj[ROWS - 1] - (-0.02 + 0.004) * ROWS / 2) < 1e-12);
  for (i = 0; i < ROWS; i++) /* round-off of the sums of 200 terms of 1e-2 */
    if (!(fabs(change[i] - (vis[i] + proj[i])) < 1e-12)) fail_msg("row %ld: change %g, entries %g", i, change[i], vis[i] + proj[i]);
  printf("  ledger: change of KE + PE %.4f J/m after %d rows = e_viscous %.4f + e_projection %.4f\n", change[ROWS - 1],
         ROWS, vis[ROWS - 1], proj[ROWS - 1]);
  memset(&pl, 0, sizeof pl);
  pl.table = &t;
  fake_port_reset();
  assert_int_equal(isph_writer_open(&w, "l.svg", &err), ISPH_OK);
  isph_series_svg(&w, &figs[1], &pl);
  assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
  svg = text_of("l.svg");
  assert_int_equal(count(svg, "<polyline"), 3); /* e_sps is 0 in every row: left out */
  assert_non_null(strstr(svg, ">e_projection</text>"));
  assert_null(strstr(svg, ">e_sps</text>"));
  assert_non_null(strstr(svg, ">change of kinetic + potential</text>"));
  assert_non_null(strstr(svg, ">energy [J/m]</text>"));
  free(svg);
  fake_port_reset();
}

/* 200000 points on a 644-pixel axis: at most four a column are written. */
static void test_thinning(void **state) {
  static double x[200000], y[200000];
  isph_plot_series s;
  isph_plot_panel p;
  isph_plot_surface surf;
  isph_writer w;
  isph_error err;
  char *svg;
  int i;
  (void)state;
  for (i = 0; i < 200000; i++) {
    x[i] = i;
    y[i] = (i % 101) * 0.01 + (i / 1000) * 0.1;
  }
  memset(&s, 0, sizeof s);
  s.x = x;
  s.y = y;
  s.n = 200000;
  s.colour = isph_plot_colour(1);
  memset(&p, 0, sizeof p);
  p.w = 720;
  p.h = 400;
  p.series = &s;
  p.nseries = 1;
  fake_port_reset();
  assert_int_equal(isph_writer_open(&w, "big.svg", &err), ISPH_OK);
  isph_plot_svg_begin(&surf, &w, 720, 400);
  isph_plot_panel_draw(&surf, &p);
  isph_plot_svg_end(&surf);
  assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
  svg = text_of("big.svg");
  printf("  200000 points: %lu-byte SVG, %d points drawn\n", (unsigned long)strlen(svg), count(svg, ",") );
  assert_true(count(svg, ",") < 4 * 650 + 50);
  assert_true(strlen(svg) < 60000);
  free(svg);
  fake_port_reset();
}

/* The public entry (isph/pictures.h): a folder's series.csv and a reference
 * file through the port, the memory it asks for, the files it writes. */
static void test_request(void **state) {
  static const char *want[] = {"d/plot_front.svg", "d/plot_front.png", "d/plot_energy.svg", "d/plot_cg.png",
                               "d/plot_gauges.svg"};
  char text[8192];
  isph_plot_request r;
  isph_error err;
  size_t bytes, k;
  void *buf;
  int n, at, i;
  (void)state;
  fake_port_reset();
  at = snprintf(text, sizeof text, "%s\n", columns);
  for (i = 1; i <= 20 && at < (int)sizeof text - 200; i++)
    at += snprintf(text + at, sizeof text - at, "%g,1e-4,%d,40,1e-9,0,0,%g,%g,1,1,0,0,%g,100,0.2,0.1\n", 0.01 * i, i,
                   0.1 * i, 60 - 0.1 * i, 0.146 + 0.01 * i);
  put("d/series.csv", text);
  put("mm.csv", "# Martin & Moyce\nT,Z\n1,1.5\n2,2.3\n");
  memset(&r, 0, sizeof r);
  r.dir = "d";
  r.refs[0] = "mm.csv:Z:0.08626:0.146:Martin & Moyce (1952), a = 2.25 in";
  r.nrefs = 1;
  r.svg = r.png = 1;
  r.quiet = 1;
  assert_int_equal(isph_plots_bytes(&r, &bytes, &err), ISPH_OK);
  buf = malloc(bytes);
  assert_non_null(buf);
  assert_int_equal(isph_plots_write(&r, buf, bytes - 1, &n, &err), ISPH_E_CAPACITY);
  assert_int_equal(isph_plots_write(&r, buf, bytes, &n, &err), ISPH_OK);
  printf("  d/: %d files from %lu bytes of memory\n", n, (unsigned long)bytes);
  assert_int_equal(n, 12); /* front, energy, cg, dt, probes, gauges: svg and png each (no e_* columns: no ledger) */
  for (k = 0; k < sizeof want / sizeof want[0]; k++) assert_non_null(fake_port_file(want[k]));
  assert_true(fake_port_file_has(fake_port_file("d/plot_front.svg"), "Martin &amp; Moyce (1952), a = 2.25 in"));
  assert_true(fake_port_file_has(fake_port_file("d/plot_front.svg"), ">d: front position<"));
  /* one column in a reference's units: x and y scaled, the axes and the title named */
  r.ycols = "p_probe1";
  r.xscale = 4.0435;
  r.yscale = 1.0 / 5886;
  r.xlabel = "t sqrt(g/H)";
  r.ylabel = "P / (rho g H)";
  r.title = "far-wall pressure";
  r.svg = 1;
  r.png = 0;
  assert_int_equal(isph_plots_bytes(&r, &bytes, &err), ISPH_OK);
  assert_int_equal(isph_plots_write(&r, buf, bytes, &n, &err), ISPH_OK);
  assert_int_equal(n, 1);
  assert_true(fake_port_file_has(fake_port_file("d/plot_p_probe1.svg"), ">t sqrt(g/H)<"));
  assert_true(fake_port_file_has(fake_port_file("d/plot_p_probe1.svg"), ">P / (rho g H)<"));
  assert_true(fake_port_file_has(fake_port_file("d/plot_p_probe1.svg"), ">d: far-wall pressure<"));
  r.ycols = NULL;
  assert_int_equal(isph_plots_bytes(&r, &bytes, &err), ISPH_E_ARG); /* a y scale without --y */
  printf("  %s\n", err.message);
  r.xscale = r.yscale = 0;
  r.xlabel = r.ylabel = r.title = NULL;
  r.refs[0] = "mm.csv:Z:x0.1";
  assert_int_equal(isph_plots_bytes(&r, &bytes, &err), ISPH_E_ARG);
  printf("  %s\n", err.message);
  r.refs[0] = "mm.csv:Y";
  assert_int_equal(isph_plots_bytes(&r, &bytes, &err), ISPH_E_INPUT);
  printf("  %s\n", err.message);
  r.nrefs = 0;
  r.xcol = "time";
  assert_int_equal(isph_plots_bytes(&r, &bytes, &err), ISPH_E_INPUT);
  r.xcol = NULL;
  /* a column of names (dt_limit: the limit that bound the step) after the numbers, and one inside them:
   * read as NaN, the figures the same, the names column drawn nowhere (no legend entry) */
  at = snprintf(text, sizeof text, "t,dt,dt_limit,cg_iters,front_x,kinetic_energy,potential_energy,dt_cfl\n");
  for (i = 1; i <= 20 && at < (int)sizeof text - 200; i++)
    at += snprintf(text + at, sizeof text - at, "%g,1e-4,%s,40,%g,%g,%g,2e-4\n", 0.01 * i, i % 3 ? "cfl" : "viscous",
                   0.146 + 0.01 * i, 0.1 * i, 60 - 0.1 * i);
  put("e/series.csv", text);
  r.dir = "e";
  assert_int_equal(isph_plots_bytes(&r, &bytes, &err), ISPH_OK);
  assert_int_equal(isph_plots_write(&r, buf, bytes, &n, &err), ISPH_OK);
  assert_int_equal(n, 4); /* front, energy, cg, dt: svg only */
  assert_true(fake_port_file_has(fake_port_file("e/plot_dt.svg"), ">dt_cfl<"));
  assert_false(fake_port_file_has(fake_port_file("e/plot_dt.svg"), "dt_limit"));
  assert_true(fake_port_file_has(fake_port_file("e/plot_front.svg"), ">front x [m]<"));
  r.dir = "none";
  assert_int_equal(isph_plots_bytes(&r, &bytes, &err), ISPH_E_IO);
  free(buf);
  fake_port_reset();
}

/* The circles of the SVG filled with colour c: their count; those whose
 * centre ("cx,cy") is a point of the first polyline (the dt curve) in *on. */
static int circles_of(const char *svg, isph_colour c, int *on) {
  char fill[32], at[64];
  const char *p = svg, *line = strstr(svg, "<polyline"), *end = line ? strstr(line, "/>") : NULL;
  int n = 0;
  snprintf(fill, sizeof fill, "fill=\"#%06lx\"", (unsigned long)c);
  *on = 0;
  while ((p = strstr(p, "<circle")) != NULL) {
    const char *close = strstr(p, "/>");
    double cx, cy;
    assert_non_null(close);
    if (sscanf(p, "<circle cx=\"%lf\" cy=\"%lf\"", &cx, &cy) == 2 && strstr(p, fill) && strstr(p, fill) < close) {
      const char *q;
      n++;
      snprintf(at, sizeof at, "%.1f,%.1f", cx, cy);
      for (q = line; q && (q = strstr(q, at)) != NULL && q < end; q++)
        if ((q[-1] == ' ' || q[-1] == '"') && (q[strlen(at)] == ' ' || q[strlen(at)] == '"')) {
          (*on)++;
          break;
        }
    }
    p = close;
  }
  return n;
}

/* The plots of r->dir written; its plot_dt.svg as text (free it). */
static char *plot_dt(const isph_plot_request *r) {
  char name[64];
  isph_error err;
  size_t bytes;
  void *buf;
  int n;
  assert_int_equal(isph_plots_bytes(r, &bytes, &err), ISPH_OK);
  buf = malloc(bytes);
  assert_non_null(buf);
  assert_int_equal(isph_plots_write(r, buf, bytes, &n, &err), ISPH_OK);
  free(buf);
  snprintf(name, sizeof name, "%s/plot_dt.svg", r->dir);
  return text_of(name);
}

/* The time-step figure marks the limit that bound each step (series.csv's
 * dt_limit; "+landing", the step shortened to land on an output time, is
 * the same limit): one legend entry per limit present, named, and a dot of
 * the limit's colour on the dt curve at each step it bound (20 steps, 32 px
 * apart: none thinned), in the SVG that parses as XML and in the PNG; a
 * long series keeps one dot per ISPH_SERIES_LIMIT_GAP pixels. */
static void test_limits(void **state) {
  /* the limits in order of first appearance: pressure_wave rows 1-3, courant the others, viscous every 5th */
  static const char *word[3] = {"pressure_wave", "courant", "viscous"};
  const int expect[3] = {3, 13, 4};
  char *text = malloc(200000), *svg, msg[512];
  isph_plot_request r;
  int at, i, k, n, on;
  (void)state;
  assert_non_null(text);
  fake_port_reset();
  at = snprintf(text, 200000, "t,dt,step,dt_limit,front_x\n");
  for (i = 1; i <= 20; i++)
    at += snprintf(text + at, 200000 - at, "%g,%g,%d,%s,%g\n", 0.01 * i, 1e-4 * (1 + i % 4), i,
                   i <= 3 ? "pressure_wave+landing" : i % 5 == 0 ? "viscous" : i % 2 ? "courant+landing" : "courant",
                   0.146 + 0.01 * i);
  put("L/series.csv", text);
  memset(&r, 0, sizeof r);
  r.dir = "L";
  r.svg = r.png = 1;
  r.quiet = 1;
  svg = plot_dt(&r);
  assert_non_null(strstr(svg, ">L: time step, marked by the limit that bound it</text>"));
  for (k = 0; k < 3; k++) {
    char name[64];
    snprintf(name, sizeof name, ">limit: %s</text>", word[k]);
    assert_int_equal(count(svg, name), 1);
    n = circles_of(svg, isph_plot_colour(1 + k), &on); /* after the dt line's colour 0 */
    printf("  limit %-13s: %2d dots of its colour, %2d on the dt curve (%d steps)\n", word[k], n, on, expect[k]);
    assert_int_equal(n, expect[k] + 1); /* a dot a step, and the legend's */
    assert_int_equal(on, expect[k]);
  }
  assert_int_equal(count(svg, ">limit: "), 3);
  assert_null(strstr(svg, "landing"));
  assert_null(strstr(svg, ">dt_limit<")); /* the column of names is no line */
  assert_int_equal(count(svg, "<circle"), 20 + 3);
  if (ref_have_python()) {
    const fake_file *png = fake_port_file("L/plot_dt.png");
    unsigned char *px;
    size_t len, j;
    int w, h, frames, seen[3] = {0, 0, 0};
    assert_int_equal(ref_svg_count(svg, strlen(svg), "circle", msg, sizeof msg), 20 + 3);
    assert_int_equal(ref_svg_count(svg, strlen(svg), "polyline", msg, sizeof msg), 1);
    assert_non_null(png);
    assert_int_equal(ref_png(png->data, png->len, &px, &len, &w, &h, &frames, NULL, 0, msg, sizeof msg), 0);
    for (j = 0; j < len; j += 3) {
      unsigned long c = ((unsigned long)px[j] << 16) | ((unsigned long)px[j + 1] << 8) | px[j + 2];
      for (k = 0; k < 3; k++) seen[k] += c == isph_plot_colour(1 + k);
    }
    printf("  PNG: %d, %d, %d pixels of the three limits' colours\n", seen[0], seen[1], seen[2]);
    for (k = 0; k < 3; k++) assert_true(seen[k] >= 9 * (expect[k] + 1)); /* a disc of radius 2.5 px covers ~20 */
    free(px);
  }
  free(svg);
  /* 3000 steps, all bound by the Courant limit, over the 644-pixel axis: a dot each 6 px or more, not 3000 */
  at = snprintf(text, 200000, "t,dt,dt_limit\n");
  for (i = 1; i <= 3000; i++) at += snprintf(text + at, 200000 - at, "%g,1e-4,courant+landing\n", 1e-4 * i);
  put("M/series.csv", text);
  r.dir = "M";
  r.png = 0;
  svg = plot_dt(&r);
  n = circles_of(svg, isph_plot_colour(1), &on);
  printf("  3000 steps of one limit: %d dots (%d on the curve), %lu-byte SVG\n", n, on, (unsigned long)strlen(svg));
  assert_true(n - 1 <= 644 / ISPH_SERIES_LIMIT_GAP + 1 && n - 1 >= 644 / (ISPH_SERIES_LIMIT_GAP + 1));
  assert_int_equal(count(svg, ">limit: courant</text>"), 1);
  free(svg);
  free(text);
  fake_port_reset();
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_log10), cmocka_unit_test(test_csv),
                                     cmocka_unit_test(test_figures), cmocka_unit_test(test_svg_and_png),
                                     cmocka_unit_test(test_ledger), cmocka_unit_test(test_thinning),
                                     cmocka_unit_test(test_request), cmocka_unit_test(test_limits)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
