/* Miscible two-fluid building blocks: scalar transport against the erf
 * solution, and the pressure-gradient operators' consistency and momentum
 * conservation (src/scalar.c, src/pgrad.c). Tolerances and their sources beside each
 * assertion. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <cmocka.h>

#include "physics.h"
#include "testutil.h"

/* erf table of cases/ref/analytic_diffusion_erf.csv: C(eta), eta = x/(2 sqrt(D t)), C1 = 1 left */
static double erf_table(const double *tab, int n, double eta) {
  int k;
  if (eta <= tab[0]) return tab[1];
  for (k = 0; k + 1 < n; k++)
    if (eta <= tab[2 * (k + 1)])
      return tab[2 * k + 1] + (tab[2 * k + 3] - tab[2 * k + 1]) * (eta - tab[2 * k]) / (tab[2 * k + 2] - tab[2 * k]);
  return tab[2 * n - 1];
}

static double solute(const isph_sim *s) {
  double sum = 0;
  int i;
  for (i = 0; i < s->n_fluid; i++) sum += (double)s->m[i] * s->c[i];
  return sum;
}

/* cases/diffusion.case: a band 0.25 < x < 0.75 of C = 1 diffusing with Gamma = 1e-3 m^2/s to t = 1 s. */
static void test_diffusion_erf(void **state) {
  double tab[2 * 80], e2 = 0, r2 = 0, m0, L;
  int n = tu_read_csv("analytic_diffusion_erf.csv", 2, tab, NULL, 80), i;
  isph_params p;
  isph_sim *s;
  (void)state;
  assert_true(n > 10);
  assert_int_equal(tu_load_case("cases/diffusion.case", NULL, 0, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  m0 = solute(s);
  assert_int_equal(tu_run_until(s, 1.0), 0);
  L = 2 * sqrt((double)p.diffusivity * s->t);
  for (i = 0; i < s->n_fluid; i++) {
    double x = s->x[i], ce = erf_table(tab, n, (x - 0.75) / L) - erf_table(tab, n, (x - 0.25) / L);
    e2 += (s->c[i] - ce) * (s->c[i] - ce);
    r2 += ce * ce;
  }
  printf("  diffusion: %ld steps, L2 error %.4f, solute drift %.3e\n", s->step, sqrt(e2 / r2),
         fabs(solute(s) - m0) / m0);
  /* issue 4: L2 error below 2 % against the erf solution */
  assert_true(sqrt(e2 / r2) < 0.02);
  /* conservative form: sum m C kept to round-off (a few hundred steps of
   * sums of ~1e3 terms: 1e-12 in double, 1e-4 in float) */
  assert_true(fabs(solute(s) - m0) / m0 < (ISPH_REAL_FLOAT ? 1e-4 : 1e-12));
  tu_sim_free(s);
}

/* A doubly periodic, jittered lattice with random densities and pressures:
 * the operators' properties must hold on any particle set. */
static isph_sim *jittered(double jitter, int random_fields) {
  static const char *sets[] = {"free_surface=none", "shift.enabled=no"};
  isph_params p;
  isph_sim *s;
  uint64_t r = 88172645463325252ULL;
  isph_error err;
  int i;
  (void)sets;
  assert_int_equal(tu_load_case("cases/diffusion.case", NULL, 0, &p), 0);
  p.n_scalar = 0;
  s = tu_sim_new(&p);
  assert_non_null(s);
  for (i = 0; i < s->n; i++) {
    double a, b;
    a = tu_uniform(&r);
    b = tu_uniform(&r);
    s->x[i] += (isph_real)(jitter * p.dx * a);
    s->y[i] += (isph_real)(jitter * p.dx * b);
    if (random_fields) {
      s->rho[i] = (isph_real)(1000 + 10 * (a + 0.5));
      s->p[i] = (isph_real)(1000 * (b + 0.5));
    }
  }
  assert_int_equal(isph_grid_build(&s->grid, s->n, s->x, s->y, &err), ISPH_OK);
  isph_pairs_update(s);
  return s;
}

static void test_conservative_operators(void **state) {
  static const char *names[] = {"symmetric", "sum", "hu_adams", "density_weighted"};
  static const int kinds[] = {ISPH_PGRAD_SYMMETRIC, ISPH_PGRAD_SUM, ISPH_PGRAD_HU_ADAMS,
                              ISPH_PGRAD_DENSITY_WEIGHTED};
  isph_sim *s = jittered(0.2, 1);
  isph_real *ax = tu_alloc(sizeof *ax * (size_t)s->n_fluid), *ay = tu_alloc(sizeof *ay * (size_t)s->n_fluid);
  int k, i;
  (void)state;
  for (k = 0; k < 4; k++) {
    double mx = 0, my = 0, scale = 0;
    s->prm.pressure_gradient = kinds[k];
    isph_pgrad_accel(s, ISPH_R(1e-3), ax, ay);
    for (i = 0; i < s->n_fluid; i++) {
      mx += (double)s->m[i] * ax[i];
      my += (double)s->m[i] * ay[i];
      scale += fabs((double)s->m[i] * ax[i]) + fabs((double)s->m[i] * ay[i]);
    }
    printf("  %-17s |sum m a| / sum |m a| = %.2e\n", names[k], (fabs(mx) + fabs(my)) / scale);
    /* pairwise antisymmetric forces: zero to round-off (1e-12 double, 1e-4 float) */
    assert_true((fabs(mx) + fabs(my)) / scale < (ISPH_REAL_FLOAT ? 1e-4 : 1e-12));
  }
  tu_free(ax);
  tu_free(ay);
  tu_sim_free(s);
}

/* Shifting with shift.correct_velocity = 0 moves the particles and leaves
 * every velocity, and so sum m u, as it was (src/shift.c); the Taylor
 * correction, on, changes sum m u: the reason the lock exchanges leave it off.
 * With shift.energy_bound (the default) the corrections are scaled so that
 * together they add no kinetic energy; here it is off, to see the raw
 * correction, and test_shift_energy checks the bound. */
static void test_shift_momentum(void **state) {
  isph_sim *s = jittered(0.2, 0);
  isph_real *u0 = tu_alloc(sizeof *u0 * (size_t)s->n_fluid), *x0 = tu_alloc(sizeof *x0 * (size_t)s->n_fluid);
  uint64_t r = 2463534242ULL;
  double moved = 0, drift[2] = {0, 0}, scale[2] = {0, 0};
  int i, on;
  (void)state;
  for (on = 0; on < 2; on++) {
    double p0 = 0;
    for (i = 0; i < s->n_fluid; i++) { /* a random flow of 0.1 m/s */
      s->u[i] = (isph_real)(0.1 * tu_uniform(&r));
      s->v[i] = (isph_real)(0.1 * tu_uniform(&r));
      u0[i] = s->u[i];
      x0[i] = s->x[i];
      p0 += (double)s->m[i] * s->u[i];
      scale[on] += fabs((double)s->m[i] * s->u[i]);
    }
    s->prm.shift_correct_u = on;
    s->prm.shift_energy_bound = 0;
    isph_shift_apply(s, ISPH_R(1e-3));
    for (i = 0; i < s->n_fluid; i++) {
      if (!on) assert_true(s->u[i] == u0[i]); /* bit for bit */
      drift[on] += (double)s->m[i] * s->u[i];
      moved += fabs((double)(s->x[i] - x0[i]));
    }
    drift[on] = fabs(drift[on] - p0);
  }
  printf("  shifting: |d sum m u| / sum m |u| = %.1e without the velocity correction, %.1e with it\n",
         drift[0] / scale[0], drift[1] / scale[1]);
  assert_true(moved > 0);       /* the particles were shifted */
  assert_true(drift[0] == 0);   /* no correction: the momentum is untouched */
  assert_true(drift[1] > 1e-6 * scale[1]); /* the correction is not conservative (6e-6 measured) */
  tu_free(u0);
  tu_free(x0);
  tu_sim_free(s);
}

/* shift.energy_bound: on the same random flows the velocity's Taylor
 * corrections, raw, make kinetic energy (the |du|^2 term), and scaled by the
 * bound they do not: sum m |u|^2 / 2 after <= before, to round-off; the
 * shifts' mass-weighted mean is zero (shift.keep_centre), so the potential
 * energy is unchanged to round-off. */
static void test_shift_energy(void **state) {
  uint64_t r = 88172645463325252ULL;
  double gain[2] = {0, 0};
  int trial, bound;
  (void)state;
  for (trial = 0; trial < 20; trial++)
    for (bound = 0; bound < 2; bound++) {
      isph_sim *s = jittered(0.2, 0);
      double ke0 = 0, ke1 = 0, cx0 = 0, cy0 = 0, cx1 = 0, cy1 = 0, mass = 0;
      uint64_t rr = r + (uint64_t)trial;
      int i;
      for (i = 0; i < s->n_fluid; i++) {
        s->u[i] = (isph_real)(0.1 * tu_uniform(&rr));
        s->v[i] = (isph_real)(0.1 * tu_uniform(&rr));
        ke0 += (double)s->m[i] * ((double)s->u[i] * s->u[i] + (double)s->v[i] * s->v[i]) / 2;
        cx0 += (double)s->m[i] * s->x[i];
        cy0 += (double)s->m[i] * s->y[i];
        mass += (double)s->m[i];
      }
      s->prm.shift_correct_u = 1;
      s->prm.shift_energy_bound = bound;
      isph_shift_apply(s, ISPH_R(1e-3));
      for (i = 0; i < s->n_fluid; i++) {
        ke1 += (double)s->m[i] * ((double)s->u[i] * s->u[i] + (double)s->v[i] * s->v[i]) / 2;
        cx1 += (double)s->m[i] * s->x[i];
        cy1 += (double)s->m[i] * s->y[i];
      }
      if ((ke1 - ke0) / ke0 > gain[bound]) gain[bound] = (ke1 - ke0) / ke0;
      /* the centre of mass: a periodic box wraps no particle here (jittered() keeps them inside) */
      /* to the rounding of the positions: 1e-16 m of 0.5 m in double, 6e-8 of it in float (7e-11 m measured) */
      TU_CHECK_LE(fabs(cy1 - cy0) / mass, ISPH_REAL_FLOAT ? 1e-9 : 1e-12, "centre of mass moved by shifting, y [m]");
      TU_CHECK_LE(fabs(cx1 - cx0) / mass, ISPH_REAL_FLOAT ? 1e-9 : 1e-12, "centre of mass moved by shifting, x [m]");
      tu_sim_free(s);
    }
  printf("  shifting's velocity correction: largest KE gain %.2e raw, %.2e bounded (relative)\n", gain[0], gain[1]);
  assert_true(gain[0] > 1e-9);                        /* raw: it does make energy on these flows */
  TU_CHECK_LE(gain[1], 1e-12, "KE gain with shift.energy_bound (relative)");
}

/* A linear pressure P = 100 x at uniform density, away from the periodic seam of x. */
static double linear_error(int kind, double jitter) {
  isph_sim *s = jittered(jitter, 0);
  isph_real *ax = tu_alloc(sizeof *ax * (size_t)s->n_fluid), *ay = tu_alloc(sizeof *ay * (size_t)s->n_fluid);
  double worst = 0;
  int i;
  for (i = 0; i < s->n; i++) s->p[i] = 100 * s->x[i]; /* y is periodic too: no y slope */
  s->prm.pressure_gradient = kind;
  isph_pgrad_accel(s, ISPH_R(1e-3), ax, ay);
  for (i = 0; i < s->n_fluid; i++) {
    double ex = -100 / (double)s->rho[i], e;
    if (s->x[i] < 0.3 || s->x[i] > 0.7) continue; /* the seam of x is 0.3 m away */
    e = sqrt((ax[i] - ex) * (ax[i] - ex) + (double)ay[i] * ay[i]) / fabs(ex);
    if (e > worst) worst = e;
  }
  tu_free(ax);
  tu_free(ay);
  tu_sim_free(s);
  return worst;
}

static void test_linear_pressure(void **state) {
  double kgc = linear_error(ISPH_PGRAD_DIFFERENCE_KGC, 0.2), g2 = linear_error(ISPH_PGRAD_DIFFERENCE, 0);
  (void)state;
  printf("  difference_kgc, 20 %% jitter: worst relative error %.2e\n", kgc);
  printf("  difference, regular lattice: worst relative error %.2e\n", g2);
  /* KGC: exact for linear fields on any particle set (Bonet & Lok 1999), to
   * round-off (1e-9 double, 1e-3 float) */
  assert_true(kgc < (ISPH_REAL_FLOAT ? 1e-3 : 1e-9));
  /* plain G2 on the regular Wendland lattice, h/dx = 1.3: the lattice
   * quadrature of sum V grad W (x) r is 2.6 % short of I (div r = 1.948,
   * tests/unit/test_kernel.c): 3 % */
  assert_true(g2 < 0.03);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_diffusion_erf),
      cmocka_unit_test(test_conservative_operators),
      cmocka_unit_test(test_linear_pressure),
      cmocka_unit_test(test_shift_momentum),
      cmocka_unit_test(test_shift_energy),
  };
  /* config.h: a build without the model has nothing to test here */
  return TU_RUN_GROUP_IF(ISPH_WITH_MULTIFLUID, "the two-fluid model is compiled out of this build (ISPH_WITH_MULTIFLUID=0)", tests);
}
