/* The dam-break speed benchmark (make bench-dambreak): the CG preconditioners
 * of both projections on the dry-bed dam break of cases/dam_break.case at
 * several resolutions, the geometry rescaled with dx as in make tradeoff
 * (walls three layers thick), each run for a fixed simulated time with each
 * preconditioner asked for, in the same process. First the compact PPE
 * (src/ppe.c; solver.projection = compact, preconditioners --pc), then the
 * case's own scheme, the exact projection (src/projection.c; preconditioners
 * --exact-pc, rows "x-amg", "x-ssor", "x-jacobi"; --exact 0 leaves them out),
 * the scheme that make run runs.
 * Prints per run the particles, the steps, the mean CG iterations per step,
 * the wall time per simulated second, the time per particle-step and the
 * arena bytes per particle; then, per resolution and projection, the ratio
 * of the baseline's (the last preconditioner listed) wall time to each
 * other's. For an AMG run also the hierarchy of the last step and the cost
 * of one set-up and one V-cycle on its matrix (median of 7 repetitions).
 *
 *   dambreak_bench [--sizes 40,105,210] [--until 0.25,0.05,0.01] [--steps N]
 *                  [--pc amg,ssor] [--exact 1] [--exact-pc amg,jacobi]
 *                  [--set KEY=VALUE]... [--restart FILE]
 *
 * --sizes: particles across the column (a = 0.146 m); --until: simulated
 * time per size (the last one repeats); --steps: a fixed step count instead;
 * --restart: start from a binary frame of a run of the same case and size
 * (one size only), the time counted from the frame's. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isph/state.h"
#include "physics.h"
#include "port.h"
#include "testutil.h"

#define MAX_SIZES 8
#define MAX_PCS ISPH_PRECOND_COUNT
#define MAX_SETS 48
#define SET_LEN 160
#define COLUMN 0.146 /* a [m] */
#define PC_EXACT 16 /* added to a preconditioner: the exact projection (src/projection.c) */

typedef struct bench_args {
  int nsizes, npcs, nxpcs, nsets, steps, exact;
  int sizes[MAX_SIZES];
  double until[MAX_SIZES];
  int pcs[MAX_PCS], xpcs[MAX_PCS];
  const char *sets[MAX_SETS];
  const char *restart;
} bench_args;

typedef struct run_result {
  double wall, sim_time;
  long steps, iterations;
} run_result;

/* solver.preconditioner's name of value k (src/keys.c), "x-" before it for the exact projection. */
static const char *pc_name(int k) {
  static char names[ISPH_PRECOND_COUNT][16];
  if (k < PC_EXACT) return isph_params_choice(ISPH_CHOICE_PRECONDITIONER, k);
  snprintf(names[k - PC_EXACT], sizeof names[0], "x-%s", isph_params_choice(ISPH_CHOICE_PRECONDITIONER, k - PC_EXACT));
  return names[k - PC_EXACT];
}

static int pc_index(const char *name) {
  int k;
  for (k = 0; k < ISPH_PRECOND_COUNT; k++)
    if (!strcmp(name, pc_name(k))) return k;
  return -1;
}

static int parse_list(const char *s, double *out, int max) {
  int n = 0;
  char *end;
  while (*s && n < max) {
    out[n++] = strtod(s, &end);
    if (end == s) return -1;
    s = *end == ',' ? end + 1 : end;
    if (*end && *end != ',') return -1;
  }
  return n;
}

static int usage(void) {
  fprintf(stderr, "usage: dambreak_bench [--sizes 40,105,210] [--until 0.25,0.05,0.01] [--steps N] "
                  "[--pc amg,ssor] [--exact 1] [--exact-pc amg,jacobi] [--set KEY=VALUE]... [--restart FILE]\n");
  return 2;
}

/* A comma-separated list of preconditioner names into pcs (offset added); its length, -1 if bad. */
static int parse_pcs(const char *s, int *pcs, int offset) {
  char name[16];
  int n = 0;
  while (*s && n < MAX_PCS) {
    size_t len = strcspn(s, ",");
    if (len >= sizeof name) return -1;
    memcpy(name, s, len);
    name[len] = 0;
    if ((pcs[n] = pc_index(name)) < 0) return -1;
    pcs[n++] += offset;
    s += len + (s[len] == ',');
  }
  return n;
}

static int parse(int argc, char **argv, bench_args *b) {
  double v[MAX_SIZES];
  int i, k, n;
  memset(b, 0, sizeof *b);
  b->nsizes = 3;
  b->sizes[0] = 40, b->sizes[1] = 105, b->sizes[2] = 210;
  b->until[0] = 0.25, b->until[1] = 0.05, b->until[2] = 0.01;
  b->npcs = 2;
  b->pcs[0] = ISPH_PRECOND_AMG, b->pcs[1] = ISPH_PRECOND_SSOR;
  b->exact = 1;
  b->nxpcs = 2;
  b->xpcs[0] = PC_EXACT + ISPH_PRECOND_AMG, b->xpcs[1] = PC_EXACT + ISPH_PRECOND_JACOBI;
  for (i = 1; i < argc; i++) {
    const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
    if (!val) return usage();
    i++;
    if (!strcmp(a, "--sizes")) {
      n = parse_list(val, v, MAX_SIZES);
      if (n <= 0) return usage();
      for (k = 0; k < n; k++) b->sizes[k] = (int)v[k];
      for (k = n; k < b->nsizes; k++) b->until[k] = b->until[b->nsizes - 1];
      b->nsizes = n;
    } else if (!strcmp(a, "--until")) {
      n = parse_list(val, v, MAX_SIZES);
      if (n <= 0) return usage();
      for (k = 0; k < MAX_SIZES; k++) b->until[k] = v[k < n ? k : n - 1];
    } else if (!strcmp(a, "--steps")) {
      b->steps = atoi(val);
    } else if (!strcmp(a, "--exact")) {
      b->exact = atoi(val);
    } else if (!strcmp(a, "--pc")) {
      if ((b->npcs = parse_pcs(val, b->pcs, 0)) <= 0) return usage();
    } else if (!strcmp(a, "--exact-pc")) {
      if ((b->nxpcs = parse_pcs(val, b->xpcs, PC_EXACT)) <= 0) return usage();
    } else if (!strcmp(a, "--set")) {
      if (b->nsets == MAX_SETS) return usage();
      b->sets[b->nsets++] = val;
    } else if (!strcmp(a, "--restart")) {
      b->restart = val;
    } else {
      return usage();
    }
  }
  if (b->restart && b->nsizes != 1) return usage();
  return 0;
}

/* The case keys of the dam break at `across` particles across the column
 * (tests/support/tradeoff_cases.c geometry), the compact projection and the
 * preconditioner (or the exact projection), and the user's. */
static int overrides(const bench_args *b, int across, int pc, char sets[][SET_LEN]) {
  const double dx = COLUMN / across, w = 3 * dx, tank = 4 * COLUMN;
  int k = 0, i;
  snprintf(sets[k++], SET_LEN, "dx=%.17g", dx);
  snprintf(sets[k++], SET_LEN, "domain=%.17g %.17g %.17g 0.6", -w, -w, tank + w);
  snprintf(sets[k++], SET_LEN, "wall.1=%.17g %.17g %.17g 0", -w, -w, tank + w);
  snprintf(sets[k++], SET_LEN, "wall.2=%.17g 0 0 0.40", -w);
  snprintf(sets[k++], SET_LEN, "wall.3=%.17g 0 %.17g 0.40", tank, tank + w);
  snprintf(sets[k++], SET_LEN, "solver.projection=%s", pc >= PC_EXACT ? "exact" : "compact");
  snprintf(sets[k++], SET_LEN, "solver.preconditioner=%s", pc_name(pc % PC_EXACT));
  for (i = 0; i < b->nsets; i++) snprintf(sets[k++], SET_LEN, "%s", b->sets[i]);
  return k;
}

static int cmp(const void *x, const void *y) {
  double a = *(const double *)x, c = *(const double *)y;
  return a < c ? -1 : a > c;
}

/* The AMG hierarchy of the last step, and one set-up and one V-cycle on its
 * matrix (the compact PPE's, or the exact projection's surrogate on every
 * particle) timed (median of 7). */
static void amg_report(isph_sim *s) {
  isph_csr A;
  isph_error err;
  double ts[7], tv[7];
  int r, l;
  A.n = s->prm.projection == ISPH_PROJ_EXACT ? s->n : s->n_fluid;
  A.ncols = s->n;
  A.row = s->grid.row;
  A.col = s->grid.col;
  A.val = s->mat;
  for (r = 0; r < 7; r++) {
    double t0 = isph_port_clock();
    isph_amg_setup(&s->amg, &A, s->cg.inv_diag, &err);
    ts[r] = isph_port_clock() - t0;
    t0 = isph_port_clock();
    isph_amg_apply(&s->amg, s->rhs, s->cg.z);
    tv[r] = isph_port_clock() - t0;
  }
  qsort(ts, 7, sizeof ts[0], cmp);
  qsort(tv, 7, sizeof tv[0], cmp);
  printf("    amg: levels");
  for (l = 0; l < s->amg.levels; l++) {
    const isph_amg_level *L = &s->amg.lev[l];
    printf(" %d (%ld", L->n, L->A.row[L->n] - L->A.row[0]);
    if (l + 1 < s->amg.levels) printf(", P %ld", L->p_row[L->n]);
    printf(")");
  }
  printf("; complexity %.2f; %s%s; set-up %.0f us (%.3f us/row), V-cycle %.0f us (%.3f us/row)\n",
         (double)s->amg.nnz_total / (double)(A.row[A.n] - A.row[0]), s->amg.dense ? "dense coarsest" : "smoothed coarsest",
         s->amg.truncated ? ", TRUNCATED" : "", 1e6 * ts[3], 1e6 * ts[3] / A.n, 1e6 * tv[3], 1e6 * tv[3] / A.n);
}

static int run(const bench_args *b, int size, int pc, run_result *res) {
  char sets[MAX_SETS + 8][SET_LEN];
  const char *ptr[MAX_SETS + 8];
  isph_params p;
  isph_sim *s;
  isph_error err;
  size_t bytes;
  double t0, t_start, t_end;
  long it0, step0;
  int k, nsets = overrides(b, size, pc, sets);
  for (k = 0; k < nsets; k++) ptr[k] = sets[k];
  if (tu_load_case("cases/dam_break.case", ptr, nsets, &p)) return 1;
  if (isph_sim_bytes(&p, &bytes, &err)) return 1;
  s = tu_sim_new(&p);
  if (!s) return 1;
  if (b->restart && isph_state_read(s, b->restart, &err)) {
    fprintf(stderr, "dambreak_bench: %s: %s\n", b->restart, err.message);
    return 1;
  }
  t_start = s->t;
  t_end = t_start;
  for (k = 0; k < b->nsizes; k++)
    if (b->sizes[k] == size) t_end = t_start + b->until[k];
  it0 = s->stats.cg_iterations_total;
  step0 = s->step;
  t0 = isph_port_clock();
  while (b->steps ? s->step - step0 < b->steps : s->t < t_end - 1e-12) {
    if (isph_step(s, &err)) {
      fprintf(stderr, "dambreak_bench: a/%d %s: step %ld (t = %g s) failed: %s\n", size, pc_name(pc), s->step,
              s->t, err.message);
      tu_sim_free(s);
      return 1;
    }
  }
  res->wall = isph_port_clock() - t0;
  res->steps = s->step - step0;
  res->iterations = s->stats.cg_iterations_total - it0;
  res->sim_time = s->t - t_start;
  printf("a/%-4d %8d %7d %-8s %7.4f %6ld %8.2f %9.2f %10.1f %9.3f %8.0f\n", size, s->n, s->n_fluid, pc_name(pc),
         res->sim_time, res->steps, res->wall, (double)res->iterations / (double)res->steps,
         res->wall / res->sim_time, 1e6 * res->wall / ((double)s->n * (double)res->steps),
         (double)bytes / s->n);
  if (pc % PC_EXACT == ISPH_PRECOND_AMG) amg_report(s);
  fflush(stdout);
  tu_sim_free(s);
  return 0;
}

/* One run per preconditioner of the list, then the baseline's (the last) ratios to the others. */
static int runs(const bench_args *b, int size, const int *pcs, int npcs) {
  run_result res[MAX_PCS];
  int k;
  for (k = 0; k < npcs; k++)
    if (run(b, size, pcs[k], &res[k])) return 1;
  for (k = 0; k + 1 < npcs; k++)
    printf("a/%-4d %s / %s: wall %.3f, per simulated second %.3f, CG iterations %.3f\n", size,
           pc_name(pcs[npcs - 1]), pc_name(pcs[k]), res[npcs - 1].wall / res[k].wall,
           (res[npcs - 1].wall / res[npcs - 1].sim_time) / (res[k].wall / res[k].sim_time),
           ((double)res[npcs - 1].iterations / res[npcs - 1].steps) / ((double)res[k].iterations / res[k].steps));
  return 0;
}

int main(int argc, char **argv) {
  bench_args b;
  int i;
  if (parse(argc, argv, &b)) return 2;
  printf("dam break of cases/dam_break.case, geometry rescaled with dx: the CG preconditioners of the compact\n"
         "PPE (solver.projection = compact), then 'x-': those of the case's exact projection\n");
  printf("%-6s %8s %7s %-8s %7s %6s %8s %9s %10s %9s %8s\n", "size", "parts", "fluid", "precond", "sim_s", "steps",
         "wall_s", "cg/step", "wall/sim_s", "us/pt-st", "B/part");
  for (i = 0; i < b.nsizes; i++) {
    if (runs(&b, b.sizes[i], b.pcs, b.npcs)) return 1;
    if (b.exact && runs(&b, b.sizes[i], b.xpcs, b.nxpcs)) return 1;
  }
  return 0;
}
