/* The pressure-gradient operators on a tank at rest (cases/hydrostatic.case):
 * the exact hydrostatic pressure on the initial lattice, P = 0 on the flagged
 * surface row and rho g (y_s - y) below it, u* = g dt, and the acceleration
 * error |a_P + g| / g of each operator by particle class. A still tank stays
 * still only where that error is zero; this is why the default operator is
 * the difference form with the kernel-gradient correction (tests/measured/operators.md).
 *
 *   class     particles
 *   bulk      full support (div r >= 1.9), no wall neighbour
 *   wall      a wall particle in the support
 *   surface   flagged free surface (P = 0)
 *   band      below the surface row, support cut by the surface (div r < 1.9)
 *
 * Expected (and asserted): G2+KGC is exact in every class (round-off); the
 * uncorrected operators G1, G2, G3 and G5 miss, in the bulk, the lattice's
 * first moment: sum_j V_j (r_j - r_i) (x) grad W_ij = -(div r / 2) I with
 * div r = 1.948 for the Wendland kernel at h/dx = 1.3 (sim.lap_scale), an
 * error of 1 - div r / 2 = 2.6 % of g; on the surface row they see half a
 * support and give about g/2 (the row falls at half gravity). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>

#include "physics.h"
#include "testutil.h"

enum { BULK, WALL, SURFACE, BAND, NCLASS };

typedef struct rest_error {
  double worst[NCLASS]; /* max |a_P + g| / g */
  double lattice;       /* 1 - div r / 2 of the full lattice */
} rest_error;

static int has_wall(const isph_sim *s, int i) {
  long k;
  for (k = s->grid.row[i]; k < s->grid.row[i + 1]; k++)
    if (s->grid.col[k] >= s->n_fluid) return 1;
  return 0;
}

static rest_error measure(const char *op) {
  const double g = 9.81, dt = 1e-3;
  char set[64];
  const char *sets[2];
  isph_params p;
  isph_sim *s;
  isph_error err;
  rest_error e = {{0, 0, 0, 0}, 0};
  double ytop = -1e9;
  int i;
  snprintf(set, sizeof set, "solver.pressure_gradient=%s", op);
  sets[0] = set;
  sets[1] = "solver.free_surface=explicit"; /* the operators against P = 0 on the surface row */
  assert_int_equal(tu_load_case("cases/hydrostatic.case", sets, 2, &p), 0);
  s = tu_sim_new(&p);
  assert_non_null(s);
  assert_int_equal(isph_grid_build(&s->grid, s->n, s->x, s->y, &err), ISPH_OK);
  isph_pairs_update(s);
  for (i = 0; i < s->n_fluid; i++)
    if (s->y[i] > ytop) ytop = s->y[i];
  for (i = 0; i < s->n_fluid; i++) {
    s->p[i] = s->surface[i] ? 0 : (isph_real)(s->rho[i] * g * (ytop - s->y[i]));
    s->u[i] = s->v[i] = 0;
    s->us[i] = 0;
    s->vs[i] = (isph_real)(-g * dt);
    s->gpx[i] = 0; /* the previous step's gradient, continued along the walls */
    s->gpy[i] = (isph_real)(-s->rho[i] * g);
  }
  isph_pgrad_accel(s, (isph_real)dt, s->ax, s->ay);
  for (i = 0; i < s->n_fluid; i++) {
    int c = s->surface[i] ? SURFACE : has_wall(s, i) ? WALL : s->divr[i] < 1.9 ? BAND : BULK;
    double ex = s->ax[i], ey = s->ay[i] - g, d = sqrt(ex * ex + ey * ey) / g;
    if (d > e.worst[c]) e.worst[c] = d;
  }
  e.lattice = 1 - 1 / (double)s->lap_scale; /* 1 - div r / 2: sim.lap_scale = 2 / div r */
  tu_sim_free(s);
  return e;
}

/* round-off of a sum of ~30 terms of size g in the working precision */
#define ROUNDOFF (ISPH_REAL_FLOAT ? 2e-5 : 1e-11)

static void test_kgc_exact_at_rest(void **state) {
  rest_error e = measure("difference_kgc");
  (void)state;
  printf("  difference_kgc: bulk %.2e, wall %.2e, surface %.2e, band %.2e of g\n", e.worst[BULK],
         e.worst[WALL], e.worst[SURFACE], e.worst[BAND]);
  /* L_i makes the fluid sum exact for a linear P on any support (Bonet & Lok 1999) */
  assert_true(e.worst[BULK] < ROUNDOFF);
  assert_true(e.worst[WALL] < ROUNDOFF);
  assert_true(e.worst[SURFACE] < ROUNDOFF);
  assert_true(e.worst[BAND] < ROUNDOFF);
}

static void test_uncorrected_miss_the_lattice_moment(void **state) {
  static const char *ops[] = {"difference", "symmetric", "sum", "hu_adams"};
  size_t k;
  (void)state;
  for (k = 0; k < sizeof ops / sizeof ops[0]; k++) {
    rest_error e = measure(ops[k]);
    printf("  %-14s bulk %.4f (lattice 1 - div r/2 = %.4f), wall %.4f, surface %.3f, band %.4f of g\n",
           ops[k], e.worst[BULK], e.lattice, e.worst[WALL], e.worst[SURFACE], e.worst[BAND]);
    /* bulk: exactly the lattice moment's deficit (to round-off) */
    assert_true(fabs(e.worst[BULK] - e.lattice) < 1e3 * ROUNDOFF);
    /* surface row: half a support, about g/2 (0.45-0.55 brackets the half) */
    assert_true(e.worst[SURFACE] > 0.45 && e.worst[SURFACE] < 0.55);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_kgc_exact_at_rest),
      cmocka_unit_test(test_uncorrected_miss_the_lattice_moment),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
