/* make tradeoff: the speed/accuracy study (issue 6).
 *
 * Runs Poiseuille, Taylor-Green, the hydrostatic tank and the dam break at
 * three resolutions and three CG tolerances (the finest tank and dam break at
 * 1e-8 only: 14000-15000 particles, a minute or two each), and at the two coarser
 * resolutions with the cubic and quintic kernels and with every time-step
 * limit halved and doubled (case keys overridden as --set does). Writes
 * DIR/tradeoff.csv (one row per run), DIR/tradeoff.svg (error against wall
 * time per case, Pareto front marked) and DIR/recommended.md (the cheapest
 * setting reaching 10 %, 3 % and 1 % per case, also printed), and prints the
 * observed convergence order of each case.
 *
 *   tradeoff [-o DIR] [--case NAME] [--quick] [--series] [--list | --one C I | --collect]
 *
 * The runs are independent: --list prints them ("C I", case index and run
 * index), --one C I runs one and keeps its result in DIR/runs/C_I.txt, and
 * --collect writes the tables from those files, so that GNU parallel can run
 * them on several cores or hosts (tests/tradeoff.mk: make tradeoff JOBS=N or
 * SSHLOGINFILE=FILE). Wall times are then each run's own, measured beside the
 * others that share the machine.
 *
 * --quick: the two coarser resolutions only (a check that it all runs);
 * --series: the resolution series at tolerance 1e-8 only (the slopes). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isph/real.h"
#include "svgplot.h"
#include "tradeoff_cases.h"

#define MAX_RUNS 32
#define NGROUPS 5

static const char *group_name[NGROUPS] = {"Wendland, CG tolerance 1e-3 / 1e-5 / 1e-8", "cubic", "quintic (h = dx)",
                                          "dt limits x 0.5", "dt limits x 2"};
static const int levels_across[TO_NCASES][3] = {{10, 20, 40}, {25, 50, 100}, {20, 40, 80}, {20, 40, 80}};
static const double targets[3] = {0.10, 0.03, 0.01};
static const char *short_metric[TO_NCASES] = {"L2 error of u, steady", "L1 velocity error, t = 1 s",
                                              "bed pressure error, t = 1 s", "worst surge-front error"};

typedef struct run {
  to_setting st;
  int group;
  to_result r;
  int front;
} run;

static int plan(int c, int quick, int series, run *runs) {
  static const double tols[3] = {1e-3, 1e-5, 1e-8};
  int n = 0, a, t, nres = quick ? 2 : 3;
  for (a = 0; a < nres; a++)
    for (t = series || (a == 2 && c >= 2) ? 2 : 0; t < 3; t++) { /* the finest tank and dam break:
                                                                  * tolerance 1e-8 only (time) */
      to_setting s = {0, 0, 0, 1};
      s.across = levels_across[c][a];
      s.tol = tols[t];
      runs[n].st = s;
      runs[n++].group = 0;
    }
  for (a = 0; !series && a < 2; a++) {
    to_setting s = {0, 0, 1e-8, 1};
    s.across = levels_across[c][a];
    s.kernel = 1;
    runs[n].st = s;
    runs[n++].group = 1;
    s.kernel = 2;
    runs[n].st = s;
    runs[n++].group = 2;
    s.kernel = 0;
    s.dtf = 0.5;
    runs[n].st = s;
    runs[n++].group = 3;
    s.dtf = 2;
    runs[n].st = s;
    runs[n++].group = 4;
  }
  return n;
}

static void label(const run *u, char *buf, size_t len) {
  snprintf(buf, len, "%d across, %s, tol %.0e, dt x %g", u->st.across, to_kernel_name(u->st.kernel), u->st.tol,
           u->st.dtf);
}

static void csv_row(FILE *f, const to_case *c, const run *u) {
  fprintf(f, "%s,%d,%.6g,%s,%.1f,%.0e,%g,%s,%.6g,%.4f,%ld,%d,%.2f,%lu,%d,\"%s\"\n", c->name, u->st.across, u->r.dx,
          to_kernel_name(u->st.kernel), u->st.kernel == 2 ? 1.0 : 1.3, u->st.tol, u->st.dtf, u->r.ok ? "ok" : "failed",
          u->r.error, u->r.wall, u->r.steps, u->r.particles, u->r.cg_mean, (unsigned long)u->r.bytes, u->front,
          u->r.ok ? "" : u->r.message);
}

/* DIR/runs/C_I.txt: a run's result, one number a line (%.17g), the message last. */
static int save_result(const char *dir, int c, int i, const to_result *r) {
  char path[512];
  FILE *f;
  snprintf(path, sizeof path, "%s/runs/%d_%d.txt", dir, c, i);
  if (!(f = fopen(path, "w"))) return 1;
  fprintf(f, "%d\n%.17g\n%.17g\n%ld\n%.17g\n%lu\n%d\n%.17g\n%s\n", r->ok, r->error, r->wall, r->steps, r->cg_mean,
          (unsigned long)r->bytes, r->particles, r->dx, r->message);
  return fclose(f) != 0;
}

static void load_result(const char *dir, int c, int i, to_result *r) {
  char path[512];
  unsigned long bytes = 0;
  FILE *f;
  memset(r, 0, sizeof *r);
  snprintf(path, sizeof path, "%s/runs/%d_%d.txt", dir, c, i);
  if (!(f = fopen(path, "r")) || fscanf(f, "%d %lg %lg %ld %lg %lu %d %lg ", &r->ok, &r->error, &r->wall, &r->steps,
                                        &r->cg_mean, &bytes, &r->particles, &r->dx) != 8) {
    r->ok = 0;
    r->error = NAN;
    snprintf(r->message, sizeof r->message, "no result in %.300s (the run did not finish)", path);
    if (f) fclose(f);
    return;
  }
  r->bytes = bytes;
  if (!fgets(r->message, sizeof r->message, f)) r->message[0] = '\0';
  r->message[strcspn(r->message, "\n")] = '\0';
  fclose(f);
}

/* The cheapest run (wall time) of the case with error <= target, or -1. */
static int cheapest(const run *runs, int n, double target) {
  int i, best = -1;
  for (i = 0; i < n; i++)
    if (runs[i].r.ok && runs[i].r.error <= target && (best < 0 || runs[i].r.wall < runs[best].r.wall)) best = i;
  return best;
}

int main(int argc, char **argv) {
  static run runs[TO_NCASES][MAX_RUNS];
  int nruns[TO_NCASES] = {0, 0, 0, 0}, quick = 0, series = 0, c, i, a, list = 0, collect = 0, one_c = -1, one_i = -1;
  const char *dir = "out/tradeoff", *only = NULL;
  char path[512], buf[160];
  FILE *csv, *md;
  isph_writer svg;
  isph_plot_surface surface;
  isph_error werr;
  double slope[TO_NCASES];
  for (a = 1; a < argc; a++) {
    if (!strcmp(argv[a], "--quick")) quick = 1;
    else if (!strcmp(argv[a], "--series")) series = 1;
    else if (!strcmp(argv[a], "-o") && a + 1 < argc) dir = argv[++a];
    else if (!strcmp(argv[a], "--case") && a + 1 < argc) only = argv[++a];
    else if (!strcmp(argv[a], "--list")) list = 1;
    else if (!strcmp(argv[a], "--collect")) collect = 1;
    else if (!strcmp(argv[a], "--one") && a + 2 < argc) {
      one_c = atoi(argv[++a]);
      one_i = atoi(argv[++a]);
    } else {
      fprintf(stderr, "usage: tradeoff [-o DIR] [--case NAME] [--quick] [--series] [--list | --one C I | --collect]\n");
      return 2;
    }
  }
  if (list) { /* the independent runs, one line each */
    for (c = 0; c < TO_NCASES; c++)
      if (!only || !strcmp(only, to_cases[c].name))
        for (i = 0, nruns[c] = plan(c, quick, series, runs[c]); i < nruns[c]; i++) printf("%d %d\n", c, i);
    return 0;
  }
  snprintf(path, sizeof path, "mkdir -p '%s/runs'", dir);
  if (system(path) != 0) return 1;
  if (one_c >= 0) { /* one run, its result kept for --collect */
    if (one_c >= TO_NCASES || one_i < 0 || one_i >= (nruns[one_c] = plan(one_c, quick, series, runs[one_c]))) return 2;
    to_run(&to_cases[one_c], &runs[one_c][one_i].st, &runs[one_c][one_i].r);
    return save_result(dir, one_c, one_i, &runs[one_c][one_i].r);
  }
  printf("%-13s %-42s %7s %10s %8s %6s %7s %10s\n", "case", "setting", "parts", "error", "wall_s", "steps",
         "cg/step", "bytes");
  for (c = 0; c < TO_NCASES; c++) {
    const to_case *k = &to_cases[c];
    if (only && strcmp(only, k->name)) continue;
    nruns[c] = plan(c, quick, series, runs[c]);
    for (i = 0; i < nruns[c]; i++) {
      run *u = &runs[c][i];
      if (collect) load_result(dir, c, i, &u->r);
      else to_run(k, &u->st, &u->r);
      label(u, buf, sizeof buf);
      printf("%-13s %-42s %7d %10.4g %8.2f %6ld %7.1f %10lu%s%s\n", k->name, buf, u->r.particles, u->r.error,
             u->r.wall, u->r.steps, u->r.cg_mean, (unsigned long)u->r.bytes, u->r.ok ? "" : "  FAILED: ",
             u->r.ok ? "" : u->r.message);
      fflush(stdout);
    }
  }

  /* Pareto fronts, CSV */
  snprintf(path, sizeof path, "%s/tradeoff.csv", dir);
  if (!(csv = fopen(path, "w"))) return 1;
  fprintf(csv, "case,across,dx,kernel,h_over_dx,cg_tolerance,dt_factor,status,error,wall_s,steps,particles,"
               "cg_mean,peak_bytes,pareto,failure\n");
  for (c = 0; c < TO_NCASES; c++) {
    double cost[MAX_RUNS], err[MAX_RUNS];
    int front[MAX_RUNS];
    for (i = 0; i < nruns[c]; i++) {
      cost[i] = runs[c][i].r.ok ? runs[c][i].r.wall : NAN;
      err[i] = runs[c][i].r.ok ? runs[c][i].r.error : NAN;
    }
    svg_pareto(cost, err, nruns[c], front);
    for (i = 0; i < nruns[c]; i++) {
      runs[c][i].front = front[i];
      csv_row(csv, &to_cases[c], &runs[c][i]);
    }
  }
  if (fclose(csv)) return 1;

  /* the picture: one panel per case */
  snprintf(path, sizeof path, "%s/tradeoff.svg", dir);
  if (isph_writer_open(&svg, path, &werr) != ISPH_OK) return 1;
  isph_plot_svg_begin(&surface, &svg, 960, 760);
  for (c = 0; c < TO_NCASES; c++) {
    svg_point pt[MAX_RUNS];
    char title[160];
    for (i = 0; i < nruns[c]; i++) {
      pt[i].x = runs[c][i].r.ok ? runs[c][i].r.wall : 0;
      pt[i].y = runs[c][i].r.ok ? runs[c][i].r.error : 0;
      pt[i].group = runs[c][i].group;
      pt[i].front = runs[c][i].front;
    }
    snprintf(title, sizeof title, "%s: %s", to_cases[c].name, short_metric[c]);
    svg_panel(&surface, (c % 2) * 480.0, (c / 2) * 360.0, 480, 360, title, "wall time of the run [s]", "relative error",
              pt, nruns[c], targets, 3);
  }
  svg_legend(&surface, 20, 745, group_name, NGROUPS);
  isph_plot_svg_end(&surface);
  if (isph_writer_close(&svg, &werr) != ISPH_OK) return 1;

  /* convergence: error against dx over the three resolutions (Wendland, tol 1e-8, dt x 1) */
  printf("\nconvergence (Wendland, tol 1e-8, dt x 1): error against particle spacing\n");
  for (c = 0; c < TO_NCASES; c++) {
    double dx[3], e[3];
    int m = 0;
    slope[c] = NAN;
    for (i = 0; i < nruns[c]; i++) {
      const run *u = &runs[c][i];
      if (u->group == 0 && u->st.tol == 1e-8 && u->r.ok) {
        dx[m] = u->r.dx;
        e[m++] = u->r.error;
      }
    }
    if (m < 2) continue;
    slope[c] = to_slope(dx, e, m);
    printf("  %-13s", to_cases[c].name);
    for (i = 0; i < m; i++) printf("  dx %.4g: %.4g", dx[i], e[i]);
    printf("  -> slope %.2f\n", slope[c]);
  }

  /* the recommended settings */
  snprintf(path, sizeof path, "%s/recommended.md", dir);
  if (!(md = fopen(path, "w"))) return 1;
  for (a = 0; a < 2; a++) {
    FILE *f = a ? md : stdout;
    fprintf(f, "\n| case | error measured | target | cheapest setting | error | wall time | steps | CG/step | "
               "arena |\n|---|---|---|---|---|---|---|---|---|\n");
    for (c = 0; c < TO_NCASES; c++) {
      int t;
      if (!nruns[c]) continue;
      for (t = 0; t < 3; t++) {
        int b = cheapest(runs[c], nruns[c], targets[t]);
        fprintf(f, "| %s | %s | %g %% | ", to_cases[c].name, t ? "" : to_cases[c].metric, 100 * targets[t]);
        if (b < 0) {
          b = cheapest(runs[c], nruns[c], 1e300);
          for (i = 0; i < nruns[c]; i++)
            if (runs[c][i].r.ok && runs[c][i].r.error < runs[c][b].r.error) b = i;
          fprintf(f, "not reached (best %.3g %%) | | | | | |\n", b < 0 ? NAN : 100 * runs[c][b].r.error);
          continue;
        }
        label(&runs[c][b], buf, sizeof buf);
        fprintf(f, "%s | %.2f %% | %.2f s | %ld | %.0f | %.2f MB |\n", buf, 100 * runs[c][b].r.error,
                runs[c][b].r.wall, runs[c][b].r.steps, runs[c][b].r.cg_mean, (double)runs[c][b].r.bytes / 1e6);
      }
    }
  }
  if (fclose(md)) return 1;
  printf("\nwrote %s/tradeoff.csv, %s/tradeoff.svg, %s/recommended.md (%s build)\n", dir, dir, dir, ISPH_REAL_NAME);
  return 0;
}
