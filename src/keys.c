/* The case-file keys of isph_params: names, defaults, ranges, units and
 * help (the table the case reader, casefile.c, is driven by), and the names
 * and descriptions of the enumerated values. */
#include "keys.h"

#include <stddef.h>

/* ---- the enumerations ---------------------------------------------------------
 * The case-file names of each enumeration in the order of its values
 * (params.h): one list gives the key table's choices ("a|b|c", joined by
 * CHOICESn, which takes exactly n names) and the name table, and the static
 * checks hold the name and description tables to the enumeration's COUNT. */
#define KERNEL_NAMES "wendland", "cubic", "quintic"
#define PRECOND_NAMES "jacobi", "ssor", "amg"
#define FS_NAMES "implicit", "explicit", "none"
#define PGRAD_NAMES "difference", "symmetric", "difference_kgc", "sum", "hu_adams", "density_weighted"
#define PERM_NAMES "seed", "kozeny_carman"
#define DRAG_NAMES "pointwise", "blended"
#define INIT_NAMES "rest", "taylor_green", "strain"
#define PNG_NAMES "pressure", "speed", "concentration", "velocity_x", "velocity_y"
#define EXTENT_NAMES "scene", "domain"
#define MAP_NAMES "auto", "sequential", "diverging"
#define PROJ_NAMES "compact", "exact"

#define CHOICES2(...) JOIN2_(__VA_ARGS__)
#define CHOICES3(...) JOIN3_(__VA_ARGS__)
#define CHOICES5(...) JOIN5_(__VA_ARGS__)
#define CHOICES6(...) JOIN6_(__VA_ARGS__)
#define JOIN2_(a, b) a "|" b
#define JOIN3_(a, b, c) a "|" b "|" c
#define JOIN5_(a, b, c, d, e) a "|" b "|" c "|" d "|" e
#define JOIN6_(a, b, c, d, e, f) a "|" b "|" c "|" d "|" e "|" f

static const char *const kernel_names[] = {KERNEL_NAMES};
static const char *const kernel_texts[] = {"Wendland C2", "cubic spline (Monaghan 1992)",
                                           "quintic spline (Morris 1997)"};
static const char *const precond_names[] = {PRECOND_NAMES};
static const char *const precond_texts[] = {"Jacobi (the diagonal)", "SSOR (symmetric successive over-relaxation)",
                                            "AMG (smoothed-aggregation multigrid V-cycle)"};
static const char *const fs_names[] = {FS_NAMES};
static const char *const fs_texts[] = {"implicit (virtual linear-pressure completion)", "explicit (P = 0 rows)",
                                       "none (closed box, zero-mean pressure)"};
static const char *const pgrad_names[] = {PGRAD_NAMES};
static const char *const pgrad_texts[] = {"difference (G2)",
                                          "symmetric (G1)",
                                          "difference with kernel-gradient correction (G2+KGC)",
                                          "sum (G3)",
                                          "Hu & Adams density-weighted (G5)",
                                          "modified density-weighted (G6)"};
static const char *const perm_names[] = {PERM_NAMES};
static const char *const perm_texts[] = {"seed eta^2", "Kozeny-Carman eta^3"};
static const char *const drag_names[] = {DRAG_NAMES};
static const char *const drag_texts[] = {"pointwise", "blended with the zone indicator"};
static const char *const init_names[] = {INIT_NAMES};
static const char *const init_texts[] = {"at rest", "Taylor-Green vortex", "pure strain about disc.1"};
static const char *const png_names[] = {PNG_NAMES};
static const char *const png_texts[] = {"pressure", "speed", "concentration", "velocity u", "velocity v"};
static const char *const extent_names[] = {EXTENT_NAMES};
static const char *const extent_texts[] = {"the walls' and the fluid's extent", "the whole domain"};
static const char *const map_names[] = {MAP_NAMES};
static const char *const map_texts[] = {"viridis, or cool-warm for signed fields", "viridis",
                                        "cool-warm, symmetric about 0"};
static const char *const proj_names[] = {PROJ_NAMES};
static const char *const proj_texts[] = {"compact Laplacian (ppe.c)", "exact, D G with G the adjoint of D (projection.c)"};

#define COUNT_OF(a) (sizeof(a) / sizeof((a)[0]))
#define CHECK_TABLES(names, texts, count)                       \
  ISPH_STATIC_ASSERT(COUNT_OF(names) == (count), names##_count); \
  ISPH_STATIC_ASSERT(COUNT_OF(texts) == (count), texts##_count)
CHECK_TABLES(kernel_names, kernel_texts, ISPH_KERNEL_COUNT);
CHECK_TABLES(precond_names, precond_texts, ISPH_PRECOND_COUNT);
CHECK_TABLES(fs_names, fs_texts, ISPH_FS_COUNT);
CHECK_TABLES(pgrad_names, pgrad_texts, ISPH_PGRAD_COUNT);
CHECK_TABLES(perm_names, perm_texts, ISPH_PERM_COUNT);
CHECK_TABLES(drag_names, drag_texts, ISPH_DRAG_COUNT);
CHECK_TABLES(init_names, init_texts, ISPH_INIT_COUNT);
CHECK_TABLES(png_names, png_texts, ISPH_PNG_FIELD_COUNT);
CHECK_TABLES(proj_names, proj_texts, ISPH_PROJ_COUNT);
CHECK_TABLES(extent_names, extent_texts, ISPH_PNG_EXTENT_COUNT);
CHECK_TABLES(map_names, map_texts, ISPH_PNG_MAP_COUNT);

typedef struct choice_table {
  const char *const *names, *const *texts;
  int count;
} choice_table;

static const choice_table choices[] = {
    {kernel_names, kernel_texts, ISPH_KERNEL_COUNT},    {precond_names, precond_texts, ISPH_PRECOND_COUNT},
    {fs_names, fs_texts, ISPH_FS_COUNT},                {pgrad_names, pgrad_texts, ISPH_PGRAD_COUNT},
    {perm_names, perm_texts, ISPH_PERM_COUNT},          {drag_names, drag_texts, ISPH_DRAG_COUNT},
    {init_names, init_texts, ISPH_INIT_COUNT},          {png_names, png_texts, ISPH_PNG_FIELD_COUNT},
    {proj_names, proj_texts, ISPH_PROJ_COUNT},          {extent_names, extent_texts, ISPH_PNG_EXTENT_COUNT},
    {map_names, map_texts, ISPH_PNG_MAP_COUNT},
};
ISPH_STATIC_ASSERT(COUNT_OF(choices) == ISPH_CHOICE_COUNT, choices_count);

/* The key's table when value is one of its values, else NULL. */
static const choice_table *table(isph_choice key, int value) {
  if ((unsigned)key >= (unsigned)ISPH_CHOICE_COUNT || value < 0 || value >= choices[key].count) return NULL;
  return &choices[key];
}

const char *isph_params_choice(isph_choice key, int value) {
  const choice_table *c = table(key, value);
  return c ? c->names[value] : "unknown";
}

const char *isph_params_choice_text(isph_choice key, int value) {
  const choice_table *c = table(key, value);
  return c ? c->texts[value] : "unknown";
}

/* ---- the key table --------------------------------------------------------------- */

#define P(field) offsetof(isph_params, field)
#define REAL(name, field, def, lo, hi, unit, help) \
  { name, ISPH_KEY_REAL, P(field), 1, 0, 0, 0, {def, 0, 0, 0}, lo, hi, NULL, unit, help }
#define INT(name, field, def, lo, hi, unit, help) \
  { name, ISPH_KEY_INT, P(field), 1, 0, 0, 0, {def, 0, 0, 0}, lo, hi, NULL, unit, help }
#define BOOL(name, field, def, help) \
  { name, ISPH_KEY_BOOL, P(field), 1, 0, 0, 0, {def, 0, 0, 0}, 0, 1, NULL, "-", help }
#define ENUM(name, field, def, choices, help) \
  { name, ISPH_KEY_ENUM, P(field), 1, 0, 0, 0, {def, 0, 0, 0}, 0, 0, choices, "-", help }
#define VEC2(name, field, d0, d1, lo, hi, unit, help) \
  { name, ISPH_KEY_REALS, P(field), 2, 0, 0, 0, {d0, d1, 0, 0}, lo, hi, NULL, unit, help }
#define RECTS(name, field, cnt, unit, help)                                                        \
  { name, ISPH_KEY_REALS, P(field), 4, ISPH_MAX_RECTS, sizeof(isph_real[4]), P(cnt), {0, 0, 0, 0}, \
    -1e6, 1e6, NULL, unit, help }
#define POINTS(name, field, cnt, k, unit, help)                                                    \
  { name, ISPH_KEY_REALS, P(field), k, ISPH_MAX_PROBES, sizeof(isph_real[k]), P(cnt), {0, 0, 0, 0}, \
    -1e6, 1e6, NULL, unit, help }

static const isph_key keys[] = {
    {"domain", ISPH_KEY_REALS, P(domain), 4, 0, 0, 0, {0, 0, 1, 1}, -1e6, 1e6, NULL, "m",
     "box x0 y0 x1 y1 that particles must stay inside"},
    BOOL("periodic_x", periodic[0], 0, "the x axis wraps around"),
    BOOL("periodic_y", periodic[1], 0, "the y axis wraps around"),
    REAL("dx", dx, 0.01, 1e-7, 100, "m", "initial particle spacing"),
    ENUM("kernel", kernel, ISPH_KERNEL_WENDLAND_C2, CHOICES3(KERNEL_NAMES), "smoothing kernel (src/kernel.c)"),
    REAL("h_over_dx", h_over_dx, 1.3, 0.8, 3.0, "-", "smoothing length over spacing"),

    REAL("fluid.rho", rho, 1000, 1e-3, 1e5, "kg/m^3", "fluid density"),
    REAL("fluid.nu", nu, 1e-6, 0, 100, "m^2/s", "kinematic viscosity"),
    VEC2("fluid.gravity", gravity, 0, -9.81, -1e3, 1e3, "m/s^2", "gravity"),
    VEC2("fluid.body_force", body_force, 0, 0, -1e3, 1e3, "m/s^2", "extra body acceleration"),

    REAL("time.end", t_end, 1.0, 0, 1e7, "s", "end time"),
    REAL("time.output_every", output_every, 0.1, 0, 1e7, "s", "interval between frames (0: first and last)"),
    INT("time.max_steps", max_steps, 0, 0, 2000000000, "-", "stop after this many steps (0: no limit)"),
    REAL("time.cfl", cfl, 0.2, 1e-3, 1.0, "-", "dt <= cfl h / max|u|"),
    REAL("time.visc_factor", visc_factor, 0.125, 1e-3, 1.0, "-", "dt <= visc_factor h^2 / nu"),
    REAL("time.force_factor", force_factor, 0.25, 1e-3, 1.0, "-", "dt <= force_factor sqrt(h / max|a|)"),
    REAL("time.pressure_factor", pressure_factor, 0.25, 1e-3, 2.0, "-",
         "dt <= pressure_factor h / sqrt(max|P| / rho): the pressure-wave limit of the explicit position update"),
    REAL("time.dt_max", dt_max, 1e-2, 1e-12, 1e3, "s", "largest time step"),
    REAL("time.dt_min", dt_min, 1e-9, 0, 1e3, "s", "smallest time step: below it the run stops"),
    REAL("time.settle", settle, 0, 0, 1e7, "s",
         "start-up settling: while t < settle each step damps the velocity, u /= 1 + 10 dt / settle (0: off)"),

    REAL("solver.tolerance", cg_tolerance, 1e-8, 1e-14, 0.1, "-", "CG relative residual"),
    INT("solver.max_iterations", cg_max_iterations, 2000, 1, 1000000, "-", "CG iteration cap"),
    ENUM("solver.preconditioner", preconditioner, ISPH_PRECOND_AMG, CHOICES3(PRECOND_NAMES),
         "CG preconditioner of the pressure solve: the diagonal, symmetric successive over-relaxation (src/cg.c), "
         "or a smoothed-aggregation multigrid V-cycle (src/amg.h); the exact projection's SSOR and AMG work on its "
         "compact surrogate (src/projection_pc.c)"),
    REAL("solver.ssor_omega", ssor_omega, 1.7, 0.1, 1.99, "-", "relaxation factor of the SSOR preconditioner"),
    REAL("solver.amg_strength", amg_strength, 0.08, 0, 0.9, "-",
         "AMG strength threshold theta: a_ij couples i and j when a_ij^2 > theta^2 a_ii a_jj"),
    ENUM("solver.free_surface", free_surface, ISPH_FS_IMPLICIT, CHOICES3(FS_NAMES),
         "free-surface pressure treatment: virtual particles complete a truncated support (implicit), or "
         "P = 0 where div r < fs_threshold (explicit)"),
    REAL("solver.fs_threshold", fs_threshold, 1.5, 0.1, 2.0, "-",
         "position divergence below which a particle is on the free surface"),
    REAL("solver.fs_implicit_limit", fs_implicit_limit, 1.8, 0.1, 2.5, "-",
         "implicit completion is applied where the position divergence is below this"),
    ENUM("solver.pressure_gradient", pressure_gradient, ISPH_PGRAD_DIFFERENCE_KGC, CHOICES6(PGRAD_NAMES),
         "pressure-gradient operator of the compact projection (src/pgrad.c: G2, G1, G2 + kernel-gradient "
         "correction, G3, G5, G6)"),

    REAL("solver.volume_relaxation", volume_relaxation, 0.05, 0, 1, "-",
         "gamma of the volume-conservation source gamma (phi - phi0) / (phi0 dt tau), tau the flow's own time "
         "step (0: pure divergence-free)"),
    INT("solver.min_fluid_neighbours", min_fluid_neighbours, 4, 0, 64, "-",
        "a fluid particle with fewer fluid neighbours in its support is a drop: its pressure is 0"),
    ENUM("solver.projection", projection, ISPH_PROJ_COMPACT, CHOICES2(PROJ_NAMES),
         "pressure projection: compact Laplacian (ppe.c), or D G with G the adjoint of D (projection.c)"),
    REAL("solver.stabilisation", stabilisation, 0.05, 0, 10, "-",
         "eps of the compact Laplacian added to the exact projection's D G"),
    BOOL("shift.enabled", shifting, 1, "Fickian particle shifting (Lind et al. 2012)"),
    REAL("shift.coef", shift_coef, 2.0, 0, 100, "-", "A in D = A h |u| dt (Skillen et al. 2013)"),
    REAL("shift.rest", shift_rest, 0, 0, 1, "-",
         "D0/h^2: shifting also at rest, D = A h |u| dt + D0 (Lind et al. 2012 use D0 = 0.5 h^2)"),
    REAL("shift.max", shift_max, 0.05, 0, 0.5, "dx", "largest shift per step, in spacings"),
    BOOL("shift.correct_velocity", shift_correct_u, 1,
         "Taylor-correct u after the shift (Xu et al. 2009); off, shifting leaves every velocity and the momentum alone"),

    BOOL("shift.energy_bound", shift_energy_bound, 1,
         "scale the velocity's Taylor corrections by one factor so that together they add no kinetic energy"),
    BOOL("shift.keep_centre", shift_keep_centre, 1,
         "take the mass-weighted mean out of the shifts: shifting leaves the centre of mass (and PE) alone"),
    REAL("run.max_out_fraction", max_out_fraction, 0.01, 0, 1, "-",
         "the run stops once the fluid mass taken out (spray: particles that left the domain, turned "
         "non-finite or jumped) passes this fraction of the initial mass"),
    REAL("run.max_jump", max_jump, 0.5, 0.01, 10, "supports",
         "a fluid particle that moves more than this many kernel supports in one step is taken out"),

    RECTS("fluid", fluid, n_fluid, "m", "x0 y0 x1 y1: rectangle filled with fluid particles"),
    {"disc", ISPH_KEY_REALS, P(disc), 3, ISPH_MAX_RECTS, sizeof(isph_real[3]), P(n_disc), {0, 0, 0, 0}, -1e6, 1e6,
     NULL, "m", "xc yc R: disc filled with fluid particles (the lattice points inside it)"},
    RECTS("wall", wall, n_wall, "m", "x0 y0 x1 y1: solid rectangle filled with wall particles"),
    RECTS("scalar", scalar, n_scalar, "m", "x0 y0 x1 y1: concentration C = 1 here at t = 0 (makes the scene two-fluid)"),
    {"porous", ISPH_KEY_REALS, P(porous), ISPH_POROUS_NCOMP, ISPH_MAX_RECTS,
     sizeof(isph_real[ISPH_POROUS_NCOMP]), P(n_porous), {0, 0, 0, 0}, -1e6, 1e6, "x0|y0|x1|y1|porosity|d50|alpha;ISPH_MAX_RECTS", "m (rectangle, d50)",
     "porous zone: rectangle [m], porosity eta in (0, 1], mean grain diameter d50 [m], alpha of the "
     "permeability law [-] (makes the scene porous)"},
    POINTS("probe", probe, n_probe, 2, "m", "x y: pressure probe"),
    POINTS("gauge", gauge, n_gauge, 1, "m", "x: water-level gauge"),

    REAL("scalar.rho", scalar_rho, 1000, 1e-3, 1e5, "kg/m^3", "density of the fluid at concentration C = 1"),
    REAL("scalar.width", scalar_width, 0, 0, 1, "m",
         "initial C ramps from 1 to 0 over this width across the edges of scalar.N that face other fluid (0: a step)"),
    REAL("scalar.diffusivity", diffusivity, 0, 0, 10, "m^2/s", "molecular diffusivity of C (seed eq. 2)"),
    REAL("scalar.schmidt_t", schmidt_t, 1.0, 0.01, 100, "-", "turbulent Schmidt number (eddy diffusivity nu_t / Sc_t)"),
    REAL("porous.width", porous_width, 2.0, 0, 20, "h",
         "width of the smoothed porosity transition across a zone's edge, in smoothing lengths (0: a step)"),
    ENUM("porous.permeability", permeability, ISPH_PERM_SEED, CHOICES2(PERM_NAMES),
         "permeability law: K = eta^n d50^2 / (alpha (1 - eta)^2) with n = 2 (seed eq. 3) or 3 (Kozeny-Carman)"),
    BOOL("porous.forchheimer", forchheimer, 1,
         "quadratic Forchheimer drag F_ch eta |u_d| u_d / sqrt(K), F_ch = 1.75 / sqrt(150 eta^3) (seed eq. 3)"),
    ENUM("porous.drag", porous_drag, ISPH_DRAG_BLENDED, CHOICES2(DRAG_NAMES),
         "drag across a zone's edge: from the smoothed porosity pointwise, or the zone's drag times its indicator"),
    BOOL("sps.enabled", sps, 0, "Smagorinsky sub-particle-scale turbulence (seed eqs. 4-8)"),
    REAL("sps.cs", sps_cs, 0.15, 0, 1, "-", "Smagorinsky constant C_s"),
    REAL("sps.cv", sps_cv, 0.08, 0, 1, "-", "C_nu of the SPS kinetic energy"),
    REAL("sps.ce", sps_ce, 1.0, 1e-3, 10, "-", "C_epsilon of the SPS kinetic energy"),
    ENUM("init.flow", init_flow, ISPH_INIT_REST, CHOICES3(INIT_NAMES),
         "initial velocity field (strain: u = -U (x - xc) / R, v = U (y - yc) / R about disc.1)"),
    REAL("init.speed", init_speed, 1.0, 0, 1e3, "m/s", "velocity scale U of init.flow"),

    INT("capacity.neighbours", neighbours, ISPH_NEIGHBOURS_PER_PARTICLE, 0, 1024, "-",
        "neighbour-pool entries per fluid particle (mean, self included; 0: pi (R/dx)^2 for the search radius R "
        "plus ISPH_NEIGHBOURS_HEADROOM percent)"),
    INT("capacity.wall_neighbours", wall_neighbours, ISPH_WALL_NEIGHBOURS_PER_PARTICLE, 0, 1024, "-",
        "neighbour-pool entries per wall particle (mean; a wall row holds its fluid neighbours, or with the exact "
        "projection every neighbour of a wall next to fluid; 0: a third of capacity.neighbours, two thirds with the "
        "exact projection)"),
    INT("output.png_width", png_width, 640, 16, 8192, "pixels", "PNG snapshot width"),
    ENUM("output.png_field", png_field, ISPH_PNG_PRESSURE, CHOICES5(PNG_NAMES),
         "what the PNG snapshot colours (concentration: 0..1, 0 in one-fluid scenes)"),
    BOOL("output.png_labels", png_labels, 1, "PNG frames with axes in metres, time and step, and a colour bar with numbers"),
    ENUM("output.png_extent", png_extent, ISPH_PNG_EXTENT_SCENE, CHOICES2(EXTENT_NAMES),
         "PNG frames show the walls' and the fluid's extent (the whole domain in a scene without walls), or the domain"),
    ENUM("output.png_map", png_map, ISPH_PNG_MAP_AUTO, CHOICES3(MAP_NAMES),
         "colour map: viridis, or cool-warm symmetric about 0 (auto: cool-warm for velocity_x, velocity_y, and the "
         "pressure of a closed box, solver.free_surface = none)"),
    VEC2("output.png_range", png_range, 0, 0, -1e9, 1e9, "field's unit",
         "colour range lo hi of the PNG frames (lo = hi: each frame's own, its fluid's values without the 0.5 % at "
         "each end)"),
    BOOL("output.animation", animation, 1,
         "after a run with PNG frames, DIR/animation.png: the frames listed in frames.csv as one animated PNG"),
    REAL("output.animation_delay", animation_delay, 0.2, 0.01, 60, "s", "time each frame of the animation is shown"),
};

/* The numbered keys: fluid, disc, wall, scalar and porous (ISPH_MAX_RECTS
 * entries each), probe and gauge (ISPH_MAX_PROBES each); every other key is
 * set once, and ISPH_PARAMS_LINES (params.h) counts one line slot per key. */
ISPH_STATIC_ASSERT(COUNT_OF(keys) == ISPH_PARAMS_SINGLE_KEYS + 7, single_keys);

const isph_key *isph_params_keys(int *nkeys) {
  *nkeys = (int)(sizeof keys / sizeof keys[0]);
  return keys;
}
