/* Porous media (issue 5; seed eqs. 1a, 1b, 3; tests/measured/porous.md):
 * the porosity field and permeability laws, the arrays a scene pays for, G6's
 * momentum conservation across a porous interface, and the validation cases:
 * Brinkman channel (fully porous and porous layer), Darcy column, porous layer
 * at rest, dam break through a porous dam (Liu et al. 1999), the density
 * current through a porous block (its upper layer). Tolerances and
 * their sources beside each assertion. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "physics.h"
#include "porosity.h"
#include "porous.h"
#include "testutil.h"

#if ISPH_WITH_POROUS /* a build with -DISPH_WITH_POROUS=0 has nothing to test here (main) */

static void step_ok(isph_sim *s) {
  isph_error err;
  if (isph_step(s, &err)) fail_msg("step %ld (t = %g s): %s", s->step, s->t, err.message);
}

/* ---- the field, the laws, the memory plan ----------------------------------- */

static void test_porosity_field(void **state) {
  isph_params p;
  isph_real h = ISPH_R(0.01), k;
  int zone;
  (void)state;
  isph_params_defaults(&p);
  p.n_porous = 1;
  p.porous[0][0] = 0;
  p.porous[0][1] = 0;
  p.porous[0][2] = 1;
  p.porous[0][3] = 1;
  p.porous[0][4] = ISPH_R(0.4);
  p.porous[0][5] = ISPH_R(0.01);
  p.porous[0][6] = 150;
  p.porous_width = 2; /* 2 h = 0.02 m */
  /* inside, outside, on an edge (smoothstep(1/2) = 1/2), in a corner (1/4), to round-off
   * (1e-6: float) */
#define NEAR(a, b) (fabs((double)(a) - (double)(b)) < 1e-6)
  assert_true(NEAR(isph_porosity_at(&p, h, ISPH_R(0.5), ISPH_R(0.5), &zone), 0.4) && zone == 0);
  assert_true(isph_porosity_at(&p, h, ISPH_R(1.5), ISPH_R(0.5), &zone) == 1 && zone == -1);
  assert_true(NEAR(isph_porosity_at(&p, h, ISPH_R(1.0), ISPH_R(0.5), NULL), 0.7));
  assert_true(NEAR(isph_porosity_at(&p, h, ISPH_R(0.0), ISPH_R(0.0), NULL), 0.85));
  /* the transition is w = 2h wide: porosity 1 at 1 h outside, the zone's at 1 h inside */
  assert_true(isph_porosity_at(&p, h, ISPH_R(1.0101), ISPH_R(0.5), NULL) == 1);
  assert_true(NEAR(isph_porosity_at(&p, h, ISPH_R(0.9899), ISPH_R(0.5), NULL), 0.4));
  /* width 0: a step */
  p.porous_width = 0;
  assert_true(NEAR(isph_porosity_at(&p, h, ISPH_R(0.999), ISPH_R(0.5), NULL), 0.4));
  assert_true(isph_porosity_at(&p, h, ISPH_R(1.001), ISPH_R(0.5), NULL) == 1);
  /* seed eq. 3: K = eta^2 d^2 / (alpha (1 - eta)^2) = 0.16e-4 / (150 * 0.36) = 2.963e-7 m^2;
   * Kozeny-Carman eta^3: 1.185e-7 m^2 (relative 1e-12 double, 1e-6 float) */
  k = isph_porous_permeability(&p, 0, ISPH_R(0.4));
  assert_true(fabs(k / (0.16e-4 / (150 * 0.36)) - 1) < (ISPH_REAL_FLOAT ? 1e-6 : 1e-12));
  p.permeability = ISPH_PERM_KOZENY_CARMAN;
  k = isph_porous_permeability(&p, 0, ISPH_R(0.4));
  assert_true(fabs(k / (0.4 * 0.16e-4 / (150 * 0.36)) - 1) < (ISPH_REAL_FLOAT ? 1e-6 : 1e-12));
  /* crushed rock d50 = 15.9 mm, eta = 0.49, alpha = 150 (seed law), by hand:
   * K = 1.56e-6 m^2, nu eta / K = 0.31 1/s, F_ch eta / sqrt(K) = 164 1/m (3 figures) */
  p.permeability = ISPH_PERM_SEED;
  p.porous[0][4] = ISPH_R(0.49);
  p.porous[0][5] = ISPH_R(0.0159);
  {
    isph_real lin, quad;
    k = isph_porous_permeability(&p, 0, ISPH_R(0.49));
    isph_porous_drag_coefs(&p, 0, ISPH_R(0.49), &lin, &quad);
    printf("  crushed rock: K = %.4g m^2, nu eta/K = %.4g 1/s, F_ch eta/sqrt(K) = %.4g 1/m\n", (double)k,
           (double)lin, (double)quad);
    assert_true(fabs(k / 1.56e-6 - 1) < 0.005);
    assert_true(fabs(lin / 0.31 - 1) < 0.02);
    assert_true(fabs(quad / 164 - 1) < 0.005);
    /* no drag outside the zones */
    isph_porous_drag_coefs(&p, -1, 1, &lin, &quad);
    assert_true(lin == 0 && quad == 0);
  }
}

/* The plan's arrays of the porous model by name: porosity, drag factor and,
 * with the implicit free surface, the gravity part of its completion. */
static int porous_arrays(const isph_plan *pl) {
  int k, n = 0;
  for (k = 0; k < pl->narrays; k++)
    if (pl->array[k].model == ISPH_MODEL_POROUS) {
      assert_true(strcmp(pl->array[k].what, "porosity") == 0 || strcmp(pl->array[k].what, "drag factor") == 0 ||
                  strcmp(pl->array[k].what, "porous free-surface completion") == 0);
      n++;
    }
  return n;
}

/* A scene pays for the porous arrays only when it has porous zones. */
static void test_arrays_only_with_zones(void **state) {
  static isph_plan plain, porous; /* large: not on the stack */
  isph_params p;
  isph_error err;
  int nf, nw;
  static const char *const implicit_fs[] = {"solver.free_surface=implicit"}; /* as the porous case */
  (void)state;
  assert_int_equal(tu_load_case("cases/hydrostatic.case", implicit_fs, 1, &p), 0);
  assert_int_equal(isph_sim_plan(&p, &plain, &err), ISPH_OK);
  assert_int_equal(porous_arrays(&plain), 0);
  assert_true(plain.model[ISPH_MODEL_POROUS].bytes == 0);
  assert_int_equal(tu_load_case("cases/porous_layer_rest.case", NULL, 0, &p), 0);
  assert_int_equal(isph_sim_plan(&p, &porous, &err), ISPH_OK);
  assert_int_equal(isph_sim_count(&p, &nf, &nw, &err), ISPH_OK);
  assert_int_equal(porous_arrays(&porous), 3);
  /* the same particles: eta for every particle, the drag factor and the completion's
   * gravity part (3 reals) per fluid particle */
  assert_true(porous.total - plain.total >= (size_t)(nf + nw + 4 * nf) * sizeof(isph_real));
  assert_true(porous.total - plain.total < (size_t)(nf + nw + 4 * nf) * sizeof(isph_real) + 3 * ISPH_ALIGN);
  assert_true(porous.total - plain.total == porous.model[ISPH_MODEL_POROUS].bytes);
}

/* G6 (src/pgrad.c): pair weight eta_i eta_j (V_i^2 + V_j^2) Pt_ij is symmetric, so
 * sum m a = 0 also across a porous interface, on a jittered doubly periodic set
 * with random pressures and densities. */
static void test_g6_conservative_across_interface(void **state) {
  static const char *sets[] = {"porous.1=0.3 -1 0.7 1 0.45 0.01 150", "shift.enabled=no",
                               "solver.pressure_gradient=density_weighted"};
  isph_params p;
  isph_sim *s;
  isph_real *ax, *ay;
  uint64_t r = 88172645463325252ULL;
  isph_error err;
  double mx = 0, my = 0, scale = 0;
  int i, inside = 0;
  (void)state;
  assert_int_equal(tu_load_case("cases/diffusion.case", sets, 3, &p), 0);
  p.n_scalar = 0;
  s = tu_sim_new(&p);
  assert_non_null(s);
  for (i = 0; i < s->n; i++) {
    double a, b;
    a = tu_uniform(&r);
    b = tu_uniform(&r);
    s->x[i] += (isph_real)(0.2 * p.dx * a);
    s->y[i] += (isph_real)(0.2 * p.dx * b);
    s->rho[i] = (isph_real)(1000 + 10 * (a + 0.5));
    s->p[i] = (isph_real)(1000 * (b + 0.5));
  }
  isph_porous_update(s);
  for (i = 0; i < s->n_fluid; i++) inside += s->eta[i] < 1;
  assert_true(inside > 0 && inside < s->n_fluid);
  assert_int_equal(isph_grid_build(&s->grid, s->n, s->x, s->y, &err), ISPH_OK);
  isph_pairs_update(s);
  ax = tu_alloc(sizeof *ax * (size_t)s->n_fluid);
  ay = tu_alloc(sizeof *ay * (size_t)s->n_fluid);
  isph_pgrad_accel(s, ISPH_R(1e-3), ax, ay);
  for (i = 0; i < s->n_fluid; i++) {
    mx += (double)s->m[i] * ax[i];
    my += (double)s->m[i] * ay[i];
    scale += fabs((double)s->m[i] * ax[i]) + fabs((double)s->m[i] * ay[i]);
  }
  printf("  G6 with a porous zone: |sum m a| / sum |m a| = %.2e\n", (fabs(mx) + fabs(my)) / scale);
  /* pairwise antisymmetric forces: zero to round-off (1e-12 double, 1e-4 float, as test_multifluid) */
  assert_true((fabs(mx) + fabs(my)) / scale < (ISPH_REAL_FLOAT ? 1e-4 : 1e-12));
  tu_free(ax);
  tu_free(ay);
  tu_sim_free(s);
}

/* ---- Brinkman channel --------------------------------------------------------- */

/* Solve the 4 x 4 system M x = b by Gaussian elimination with partial pivoting. */
static void solve4(double M[4][5], double x[4]) {
  int c, r, k;
  for (c = 0; c < 4; c++) {
    int piv = c;
    for (r = c + 1; r < 4; r++)
      if (fabs(M[r][c]) > fabs(M[piv][c])) piv = r;
    for (k = 0; k < 5; k++) {
      double t = M[c][k];
      M[c][k] = M[piv][k];
      M[piv][k] = t;
    }
    for (r = 0; r < 4; r++)
      if (r != c) {
        double f = M[r][c] / M[c][c];
        for (k = c; k < 5; k++) M[r][k] -= f * M[c][k];
      }
  }
  for (r = 0; r < 4; r++) x[r] = M[r][4] / M[r][r];
}

/* The closed forms named in the reference file's header, u / (G H^2 / mu) at
 * y/H: (a) fully porous, Da [1 - cosh(s (y - 1/2)) / cosh(s/2)]; (b) porous layer
 * 0 < y < 1/2 (Brinkman, mu_e = mu) under clear fluid, u and du/dy continuous:
 * u = Da + A cosh(s y) + B sinh(s y) below, -y^2/2 + C y + D above. */
static double brinkman(int layer, double da, double y) {
  double sq = 1 / sqrt(da), hp = 0.5, M[4][5], c[4];
  if (!layer) return da * (1 - cosh(sq * (y - 0.5)) / cosh(sq / 2));
  memset(M, 0, sizeof M);
  M[0][0] = 1, M[0][4] = -da;                          /* u(0) = 0 */
  M[1][2] = 1, M[1][3] = 1, M[1][4] = 0.5;             /* u(1) = 0 */
  M[2][0] = cosh(sq * hp), M[2][1] = sinh(sq * hp);    /* u continuous */
  M[2][2] = -hp, M[2][3] = -1, M[2][4] = -da - hp * hp / 2;
  M[3][0] = sq * sinh(sq * hp), M[3][1] = sq * cosh(sq * hp); /* du/dy continuous */
  M[3][2] = -1, M[3][4] = -hp;
  solve4(M, c);
  return y < hp ? da + c[0] * cosh(sq * y) + c[1] * sinh(sq * y) : -y * y / 2 + c[2] * y + c[3];
}

/* The closed form against the tabulated rows of the reference file (Da = 0.01). */
static void check_reference_table(const char *label, int layer) {
  static double tab[400 * 4];
  static char labels[400][32];
  int n = tu_read_csv("analytic_porous_channel_Brinkman_BeaversJoseph.csv", 4, tab, labels, 400), r, used = 0;
  assert_true(n > 40);
  for (r = 0; r < n; r++) {
    double da = tab[4 * r + 1], y = tab[4 * r + 2], u = tab[4 * r + 3];
    if (strcmp(labels[r], label) != 0 || fabs(da - 0.01) > 1e-12) continue;
    /* the file gives 7 figures: 1e-6 relative of the peak */
    assert_true(fabs(brinkman(layer, da, y) - u) < 1e-6 * 0.05);
    used++;
  }
  assert_int_equal(used, 21);
}

/* L2 error of the row-averaged Darcy velocity (rows of the initial lattice,
 * the flow is parallel) against the closed form at the rows' centres. */
static double channel_l2(const char *label, int layer, const char *const *sets, int nsets, double t_end) {
  const double H = 1e-3;
  isph_params p;
  isph_sim *s;
  double sum[64], e2 = 0, r2 = 0, U, da, K, eta;
  int cnt[64], i, rows;
  check_reference_table(label, layer);
  assert_int_equal(tu_load_case("cases/brinkman_channel.case", sets, nsets, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  eta = p.porous[0][4];
  K = isph_porous_permeability(&p, 0, p.porous[0][4]);
  /* f + nu u'' - (nu eta / K) u = 0: Da = K / (eta H^2), G = rho f (tests/measured/porous.md) */
  da = K / (eta * H * H);
  U = p.body_force[0] * H * H / p.nu;
  printf("  %s: Da = K / (eta H^2) = %.5f\n", label, da);
  assert_true(fabs(da - 0.01) < 1e-6);
  assert_int_equal(tu_run_until(s, t_end), 0);
  rows = (int)(H / p.dx + 0.5);
  assert_true(rows <= 64);
  memset(sum, 0, sizeof sum);
  memset(cnt, 0, sizeof cnt);
  for (i = 0; i < s->n_fluid; i++) {
    int j = (int)(s->y[i] / p.dx);
    if (j < 0 || j >= rows) continue;
    sum[j] += s->u[i];
    cnt[j]++;
  }
  for (i = 0; i < rows; i++) {
    double y = (i + 0.5) * p.dx / H, ue = brinkman(layer, da, y) * U, um;
    assert_true(cnt[i] > 0);
    um = sum[i] / cnt[i];
    e2 += (um - ue) * (um - ue);
    r2 += ue * ue;
  }
  printf("  %s: %ld steps, %d rows: L2 error %.4f\n", label, s->step, rows, sqrt(e2 / r2));
  tu_sim_free(s);
  return sqrt(e2 / r2);
}

static void test_brinkman_full(void **state) {
  (void)state;
  /* issue 5: L2 below 3 % (fully porous channel, 20 particles across); steady after
   * 0.2 s: the drag relaxes it at nu eta / K = 100 1/s */
  TU_CHECK_LE(channel_l2("brinkman_full", 0, NULL, 0, 0.2), 0.03, "Brinkman, fully porous: L2 error");
}

static void test_brinkman_layer(void **state) {
  static const char *sets[] = {"porous.1=-1 -1 1 0.0005 0.5 0.000866025403784 150"};
  (void)state;
  /* issue 5: L2 below 3 % (porous layer 0 < y < H/2 under clear fluid, the porosity
   * smoothed over 2h across y = H/2); the clear half relaxes on H^2 / (4 nu) = 0.25 s: 1 s */
  TU_CHECK_LE(channel_l2("composite_h0.5", 1, sets, 1, 1.0), 0.03, "Brinkman, porous layer: L2 error");
}

/* ---- Darcy column --------------------------------------------------------------- */

/* Darcy's law for the layered periodic column: u_d = g L / integral(c(y) / eta(y) dy),
 * c the linear drag coefficient of the Darcy velocity (the steady x-averaged
 * momentum balance 0 = eta (g - P'/rho) - c u_d integrated over the period,
 * where P has no net drop). Midpoint rule on 1e5 intervals. */
static double darcy_velocity(const isph_sim *s) {
  const isph_params *p = &s->prm;
  double L = (double)(p->domain[3] - p->domain[1]), sum = 0;
  int k, n = 100000;
  for (k = 0; k < n; k++) {
    isph_real y = (isph_real)(p->domain[1] + (k + 0.5) * L / n), lin, quad, eta;
    int zone;
    eta = isph_porosity_at(p, s->kern.h, ISPH_R(0.0125), y, &zone);
    if (zone >= 0 && p->porous_drag == ISPH_DRAG_BLENDED) { /* the zone's drag times its indicator (porous.c) */
      isph_real ek = p->porous[zone][4];
      isph_porous_drag_coefs(p, zone, ek, &lin, &quad);
      lin *= (1 - eta) / (1 - ek);
    } else {
      isph_porous_drag_coefs(p, zone, eta, &lin, &quad);
    }
    sum += (double)lin / eta * L / n;
  }
  return -(double)p->gravity[1] * L / sum;
}

static void test_darcy_column(void **state) {
  isph_params p;
  isph_sim *s;
  double ud, seep = 0, flux = 0, sharp;
  int samples = 0, i;
  (void)state;
  assert_int_equal(tu_load_case("cases/darcy_column.case", NULL, 0, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  ud = darcy_velocity(s);
  sharp = -(double)p.gravity[1] * 0.1 * isph_porous_permeability(&p, 0, p.porous[0][4]) / ((double)p.nu * 0.04);
  /* the measurement window: steady after a few relaxation times (L K / (nu L_p) = 1.3 ms),
   * and before the particles that cross the plug's faces (at u_d / eta = 0.03 m/s) reach
   * its core 0.04 < y < 0.06 m, 0.3 s */
  while (s->t < 0.3 - 1e-9) {
    step_ok(s);
    if (s->t >= 0.05) {
      double sv = 0, sw = 0, ss = 0;
      int n = 0;
      for (i = 0; i < s->n_fluid; i++) {
        double vol = (double)isph_sim_volume(s, i);
        sv += vol * s->v[i];
        sw += vol;
        if (s->y[i] > 0.04 && s->y[i] < 0.06) {
          ss += s->v[i] / s->eta[i];
          n++;
        }
      }
      flux += -sv / sw;
      seep += -ss / n;
      samples++;
    }
  }
  flux /= samples;
  seep /= samples;
  printf("  Darcy column: u_d by Darcy's law %.5f m/s (sharp plug %.5f), dt c = %.2f\n", ud, sharp,
         (double)(s->dt * p.nu * p.porous[0][4] / isph_porous_permeability(&p, 0, p.porous[0][4])));
  printf("  mean over %d steps, 0.05-0.3 s: flux %.5f m/s, seepage in the plug %.5f m/s (Darcy %.5f)\n",
         samples, flux, seep, ud / p.porous[0][4]);
  /* issue 5: seepage velocity against Darcy's law within 2 % */
  TU_CHECK_LE(fabs(seep / (ud / p.porous[0][4]) - 1), 0.02, "Darcy column: seepage velocity error");
  /* the column's flux (volume-weighted mean u_d) is 5.0 % above Darcy's law: the
   * approximate projection's continuity error on the plug's faces, where the
   * mobility drops by 4 (tests/measured/porous.md); the bound, 6 %, keeps it from growing */
  TU_CHECK_LE(fabs(flux / ud - 1), 0.06, "Darcy column: column flux error");
  tu_sim_free(s);
}

/* ---- porous layer at rest ------------------------------------------------------- */

static void test_porous_layer_rest(void **state) {
  const double H = 0.1, g = 9.81, rho = 1000, settle = 0.5;
  isph_params p;
  isph_sim *s;
  double vmax = 0, pbed;
  int i, flagged = 0, inside = 0;
  (void)state;
  assert_int_equal(tu_load_case("cases/porous_layer_rest.case", NULL, 0, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  while (s->t < p.t_end - 1e-12) {
    step_ok(s);
    if (s->t >= settle && s->stats.max_speed > vmax) vmax = s->stats.max_speed;
    for (i = 0; i < s->n_fluid; i++)
      if (s->eta[i] < 1) {
        inside++;
        flagged += s->surface[i];
      }
  }
  pbed = tu_bed_pressure(s, rho, g);
  printf("  porous layer at rest: %ld steps, bed pressure %.2f Pa (rho g H %.2f)\n", s->step, pbed, rho * g * H);
  /* issue 5: max spurious speed below 1e-3 sqrt(g H) */
  TU_CHECK_LE(vmax, 1e-3 * sqrt(g * H), "max speed after 0.5 s [m/s]");
  /* issue 5: no fluid particle inside a porous zone flagged as free surface, in any step */
  assert_true(inside > 0);
  TU_CHECK_LE(flagged, 0, "particle-steps inside the layer flagged as surface");
  /* as the clear tank (tests/validation/test_validation.c): bed pressure within 0.5 % of rho g H
   * (the implicit free surface completes the porous path too: 0.02 % measured; 2 % was the
   * bound with the explicit one, whose P = 0 row sits on the top particles, dx/2 too low) */
  TU_CHECK_LE(fabs(pbed - rho * g * H) / (rho * g * H), 0.005, "bed pressure error / (rho g H)");
  tu_sim_free(s);
}

/* ---- dam break through a porous dam ----------------------------------------- */

#define SURFACE_BIN 0.02 /* m: bin width of the model's free surface (5 spacings) */
#define SURFACE_FILL 0.35 /* support fill of a particle of the water body (flat surface ~0.5, interior 1) */

/* Fraction of particle i's support disc (radius 2h) covered by its fluid
 * neighbours' volumes, sum_{r_ij < 2h} V_j / (pi (2h)^2), self included: 1 inside
 * the water (also in the dam: V grows as the spacing does), ~0.5 on a flat
 * surface, ~0.1-0.3 for spray and the loose froth a splash leaves above it. */
static double support_fill(const isph_sim *s, int i) {
  const isph_grid *g = &s->grid;
  double sum = 0, r2max = (double)s->kern.support * s->kern.support;
  long k;
  for (k = g->row[i]; k < g->row[i + 1]; k++) {
    int j = g->col[k];
    isph_real dx, dy;
    if (j >= s->n_fluid) continue;
    isph_grid_delta(g, s->x[i], s->y[i], s->x[j], s->y[j], &dx, &dy);
    if ((double)dx * dx + (double)dy * dy < r2max) sum += isph_sim_volume(s, j);
  }
  return sum / (3.14159265358979 * r2max);
}

/* The model's free surface at x: the top of the highest fluid particle, y_i +
 * sqrt(V_i)/2 (its own spacing, larger inside the dam), among those within
 * SURFACE_BIN/2 of x that belong to the water body, support_fill >= fill_min
 * (the experiment's surface is the water body's, not the spray's); 0 (the
 * bed) when no particle qualifies. The neighbour lists are the last step's
 * (a skin covers the move). */
static double surface_at(const isph_sim *s, double x, double fill_min) {
  double top = 0;
  int i;
  for (i = 0; i < s->n_fluid; i++)
    if (fabs(s->x[i] - x) <= SURFACE_BIN / 2 && (fill_min <= 0 || support_fill(s, i) >= fill_min)) {
      double t = s->y[i] + sqrt((double)isph_sim_volume(s, i)) / 2;
      if (t > top) top = t;
    }
  return top;
}

/* RMS free-surface error at each measured time of the reference file, from
 * t_from to t_to; returns the worst (the water body's surface; the surface
 * with every particle is printed beside it). */
static double dam_break_rms(const char *case_file, const char *ref, const char *const *sets, int nsets,
                            double t_from, double t_to, int verbose) {
  static double tab[600 * 3];
  isph_params p;
  isph_sim *s;
  int n = tu_read_csv(ref, 3, tab, NULL, 600), r = 0;
  double worst = 0;
  assert_true(n > 30);
  assert_int_equal(tu_load_case(case_file, sets, nsets, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  while (r < n) {
    double t = tab[3 * r], e2 = 0, a2 = 0;
    int k = 0;
    if (t < t_from - 1e-9 || t > t_to + 1e-9) {
      r++;
      continue;
    }
    s->prm.t_end = (isph_real)t; /* the step that reaches t lands on it (dtctl.c) */
    while (s->t < t - 1e-9) step_ok(s);
    for (; r + k < n && fabs(tab[3 * (r + k)] - t) < 1e-9; k++) {
      double d = surface_at(s, tab[3 * (r + k) + 1], SURFACE_FILL) - tab[3 * (r + k) + 2];
      double da = surface_at(s, tab[3 * (r + k) + 1], 0) - tab[3 * (r + k) + 2];
      e2 += d * d;
      a2 += da * da;
    }
    if (verbose)
      printf("  t = %.2f s: RMS free-surface error %.4f m over %d points (every particle: %.4f m)\n", t,
             sqrt(e2 / k), k, sqrt(a2 / k));
    if (sqrt(e2 / k) > worst) worst = sqrt(e2 / k);
    r += k;
  }
  tu_sim_free(s);
  return worst;
}

static void test_porous_dam_break(void **state) {
  (void)state;
  /* issue 5: RMS free-surface error below 0.015 m at every measured time from 0.4 to 2.0 s
   * (reservoir 0.24 m, the case's alpha and permeability law) */
  TU_CHECK_LE(dam_break_rms("cases/porous_dam_break.case", "porousDam_Liu1999_freesurface_profiles.csv", NULL, 0, 0.4,
                         2.0, 1),
           0.015, "porous dam break: worst RMS, 0.4-2.0 s [m]");
}

/* ---- density current through a porous block ------------------------------------ */

/* cases/density_current_porous.case to 3 s (the dense current reaches the
 * block at 1.6 s and is held at its upstream face): the largest speed of the
 * fluid above the block's top (y > 0.06 m), every step. A parcel driven by
 * the buoyancy of the lock cannot gain more kinetic energy per unit mass than
 * the reduced potential g' H it can release (g' = g (rho_2 - rho_1) / rho_1,
 * H = 0.1 m): speed <= sqrt(2 g' H) = 0.140 m/s. Measured 0.129 m/s with the
 * implicit free surface; with the explicit one the upper layer reached
 * 0.52 m/s by 1 s (tests/measured/porous.md). */
static void test_density_current_upper_layer(void **state) {
  const double g = 9.81, drho = 0.01, H = 0.1, block_top = 0.06;
  isph_params p;
  isph_sim *s;
  double vmax = 0;
  int i;
  (void)state;
  assert_int_equal(tu_load_case("cases/density_current_porous.case", NULL, 0, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  while (s->t < 3 - 1e-9) {
    step_ok(s);
    for (i = 0; i < s->n_fluid; i++)
      if (s->y[i] > block_top) {
        double v = sqrt((double)s->u[i] * s->u[i] + (double)s->v[i] * s->v[i]);
        if (v > vmax) vmax = v;
      }
  }
  printf("  density current, 0-3 s: %ld steps, largest speed above the block %.4f m/s\n", s->step, vmax);
  TU_CHECK_LE(vmax, sqrt(2 * g * drho * H), "largest speed above the block / sqrt(2 g' H) [m/s]");
  tu_sim_free(s);
}

#endif /* ISPH_WITH_POROUS */

/* `test_porous [h035] KEY=VALUE...`: only the dam-break profiles, with these
 * case overrides (the alpha study of tests/measured/porous.md), from 0.4 s to
 * 2.0 s; h035: the 0.35 m reservoir (cases/porous_dam_break_035.case) and its
 * one measured profile. */
int main(int argc, char **argv) {
#if ISPH_WITH_POROUS
  if (argc > 1) {
    int deep = strcmp(argv[1], "h035") == 0;
    double worst =
        dam_break_rms(deep ? "cases/porous_dam_break_035.case" : "cases/porous_dam_break.case",
                      deep ? "porousDam_Lin1998_h035_t155.csv" : "porousDam_Liu1999_freesurface_profiles.csv",
                      (const char *const *)(argv + 1 + deep), argc - 1 - deep, 0.4, 2.0, 1);
    printf("worst RMS %.4f m\n", worst);
    return 0;
  }
#else
  (void)argc;
  (void)argv;
#endif
#if !ISPH_WITH_POROUS
  printf("porous model compiled out (ISPH_WITH_POROUS=0): nothing to test\n");
  return 0;
#else
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_porosity_field),
      cmocka_unit_test(test_arrays_only_with_zones),
      cmocka_unit_test(test_g6_conservative_across_interface),
      cmocka_unit_test(test_brinkman_full),
      cmocka_unit_test(test_brinkman_layer),
      cmocka_unit_test(test_darcy_column),
      cmocka_unit_test(test_porous_layer_rest),
      cmocka_unit_test(test_porous_dam_break),
      cmocka_unit_test(test_density_current_upper_layer),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
#endif
}
