/* isph info: what the case lays out, the models it uses and the memory plan
 * of its one arena, array by array and per model (cli.h). */
#include <stdio.h>

#include "cli.h"

static void models_line(const isph_params *p) {
  printf("models: projection ISPH, %s; free surface %s; pressure gradient %s; shifting %s; SPS turbulence %s\n",
         p->n_scalar > 0 ? "two fluids (concentration transport)" : "one fluid",
         isph_params_choice_text(ISPH_CHOICE_FREE_SURFACE, p->free_surface),
         isph_params_choice_text(ISPH_CHOICE_PRESSURE_GRADIENT, p->pressure_gradient), p->shifting ? "on" : "off",
         p->sps ? "on" : "off");
  if (p->n_porous > 0)
    printf("porous media: %d zone(s), unified Brinkman / Navier-Stokes (Darcy velocity, seepage motion), "
           "porosity smoothed over %g h, permeability %s, Darcy%s drag %s (semi-implicit)\n",
           p->n_porous, (double)p->porous_width, isph_params_choice_text(ISPH_CHOICE_PERMEABILITY, p->permeability),
           p->forchheimer ? "-Forchheimer" : "", isph_params_choice_text(ISPH_CHOICE_POROUS_DRAG, p->porous_drag));
  else
    printf("porous media: none (no porous.N zones)\n");
}

static void model_line(const isph_plan_model *m, size_t total) {
  if (!m->built) printf("  %-34s compiled out (%s=0)\n", m->name, m->macro);
  else if (m->bytes == 0) printf("  %-34s %12s (not used by this scene)\n", m->name, "0 bytes");
  else
    printf("  %-34s %12lu bytes (%.1f %%)\n", m->name, (unsigned long)m->bytes,
           100.0 * (double)m->bytes / (double)total);
}

/* How an automatic capacity.neighbours came about. */
static const char *auto_text(double mean) {
  static char text[96];
  snprintf(text, sizeof text, " = 0: pi (R/dx)^2 = %.1f within the search radius + %d %%", mean,
           ISPH_NEIGHBOURS_HEADROOM);
  return text;
}

/* The AMG hierarchy's bytes among those sized by `sized` (its rows: the
 * fluid ones under the compact PPE, every particle under the exact projection). */
static size_t amg_bytes(const isph_plan *pl, isph_plan_sizing sized) {
  size_t b = 0;
  int k;
  for (k = 0; k < pl->narrays; k++)
    if (pl->array[k].model == ISPH_MODEL_AMG && pl->array[k].sized == sized) b += pl->array[k].bytes;
  return b;
}

/* Bytes per particle by what sizes them, the AMG hierarchy apart. */
static void split_line(const isph_plan *pl, int n) {
  const double per = 1.0 / (double)(n > 0 ? n : 1);
  const size_t amg_f = amg_bytes(pl, ISPH_PLAN_FLUID), amg_p = amg_bytes(pl, ISPH_PLAN_PARTICLES);
  printf("per particle: neighbour pool %.1f, pair cache %.1f, particle arrays %.1f, fluid arrays %.1f, wall "
         "arrays %.1f, AMG %.1f, cells %.1f, fixed %.1f bytes\n",
         per * (double)pl->sized[ISPH_PLAN_POOL], per * (double)pl->sized[ISPH_PLAN_PAIRS],
         per * (double)(pl->sized[ISPH_PLAN_PARTICLES] - amg_p), per * (double)(pl->sized[ISPH_PLAN_FLUID] - amg_f),
         per * (double)pl->sized[ISPH_PLAN_WALLS], per * (double)(amg_f + amg_p),
         per * (double)pl->sized[ISPH_PLAN_CELLS], per * (double)pl->sized[ISPH_PLAN_FIXED]);
}

int cli_info(const cli *c, const isph_params *p, isph_error *err) {
  static isph_plan plan; /* large: not on the stack */
  int n, k, fw, fh;
  if (isph_sim_plan(p, &plan, err) != ISPH_OK) return cli_report(err);
  n = plan.n_fluid + plan.n_wall;
  printf("case %s\n", c->case_file);
  printf("particles: %d (%d fluid, %d wall)\n", n, plan.n_fluid, plan.n_wall);
  printf("kernel: %s, h = %g m (h/dx = %g), dx = %g m\n", isph_params_choice(ISPH_CHOICE_KERNEL, p->kernel),
         (double)isph_params_h(p), (double)p->h_over_dx, (double)p->dx);
  models_line(p);
  printf("precision: %s\n", ISPH_REAL_NAME);
  printf("capacities: neighbours %d per fluid particle (capacity.neighbours%s), %d per wall particle "
         "(capacity.wall_neighbours%s), ISPH_MAX_PARTICLES=%d, ISPH_MAX_CELLS=%d\n",
         plan.row_fluid, p->neighbours > 0 ? "" : auto_text(plan.mean_neighbours), plan.row_wall,
         p->wall_neighbours > 0 ? "" : plan.wall_rows_wet ? " = 0: two thirds of the fluid's" : " = 0: a third of the fluid's",
         ISPH_MAX_PARTICLES, ISPH_MAX_CELLS);
  printf("neighbour pool: %ld entries, %d x %d fluid rows + %d x %d wall rows (a wall row: %s); pair cache: "
         "%ld entries (%s)\n",
         plan.pool, plan.row_fluid, plan.n_fluid, plan.row_wall, plan.n_wall,
         plan.wall_rows_wet ? "all its neighbours where one is fluid, the exact projection's wall unknowns; else itself"
                            : "itself and its fluid neighbours",
         plan.pairs, plan.wall_rows_wet ? "every row" : "the fluid rows");
  printf("memory plan (one arena):\n");
  for (k = 0; k < plan.narrays; k++)
    printf("  %-34s %12lu bytes\n", plan.array[k].what, (unsigned long)plan.array[k].bytes);
  printf("total: %lu bytes (%.2f MiB), %.1f bytes per particle\n", (unsigned long)plan.total,
         (double)plan.total / 1048576.0, (double)plan.total / (double)n);
  split_line(&plan, n);
  printf("bytes per model:\n");
  for (k = 0; k < ISPH_MODEL_COUNT; k++) model_line(&plan.model[k], plan.total);
  isph_run_image_size(p, &fw, &fh);
  printf("PNG frames: %d x %d pixels; isph run gives them a buffer of %lu bytes (the pixels and the\n"
         "PNG compressor's work memory)\n",
         fw, fh, (unsigned long)isph_run_image_bytes(p));
  printf("isph run also keeps a copy of the state from the start of each step, for the last good state\n"
         "of a failed run: %lu bytes (%.1f %% of the arena)\n",
         (unsigned long)plan.snapshot, 100.0 * (double)plan.snapshot / (double)plan.total);
  return 0;
}
