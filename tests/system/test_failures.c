/* Failures during a run (src/loop.c, src/failure.c): a NaN or infinity in a field, a
 * particle leaving the domain, the time step below time.dt_min, CG without
 * convergence. Each stops isph_run with its status and a message naming the
 * step, the time and (when one is to blame) the particle; frame_failed.bin
 * holds the last good state (the start of the failing step: continuing from
 * it gives the bits of a run that never failed) and
 * frame_failed_particles.vtp the offending particle with its neighbours.
 * Through the fake port. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "failure.h"
#include "fake_port.h"
#include "isph/run.h"
#include "isph/state.h"
#include "physics.h"
#include "testutil.h"

static isph_run_state rs; /* large: not on the stack */


typedef struct fixture {
  isph_sim *s;
  void *backup;
  isph_run_options o;
} fixture;

static fixture make(const char *path, const char *const *sets, int nsets, int with_backup) {
  fixture f;
  isph_params p;
  memset(&f, 0, sizeof f);
  if (tu_load_case(path, sets, nsets, &p) != 0) fail_msg("cannot load %s", path);
  f.s = tu_sim_new(&p);
  assert_non_null(f.s);
  f.o.dir = "out";
  f.o.formats = ISPH_OUT_BIN | ISPH_OUT_CSV;
  f.o.quiet = 1;
  f.o.series = 1;
  if (with_backup) {
    f.o.backup_bytes = isph_state_snapshot_bytes(f.s);
    f.backup = f.o.backup = tu_alloc(f.o.backup_bytes);
  }
  return f;
}

static void done(fixture *f) {
  tu_free(f->backup);
  tu_sim_free(f->s);
}

/* Run to max_steps = steps; the status expected. */
static isph_status run_to(fixture *f, int steps, isph_error *err) {
  f->s->prm.max_steps = steps;
  isph_error_clear(err);
  return isph_run(f->s, &f->o, &rs, err);
}

static void expect_text(const char *text, const char *part) {
  if (!strstr(text, part)) fail_msg("'%s' lacks '%s'", text, part);
}

/* The message names the failing step and its particle; the failure files are there. */
static void expect_where(const isph_error *err, long step, int particle) {
  char want[64];
  printf("  %s\n", err->message);
  snprintf(want, sizeof want, "step %ld", step);
  expect_text(err->message, want);
  expect_text(err->message, "t = ");
  assert_int_equal(rs.fail_step, step);
  if (particle >= 0) {
    snprintf(want, sizeof want, "particle %d", particle);
    expect_text(err->message, want);
    assert_int_equal(rs.bad_particle, particle);
    assert_non_null(fake_port_file("out/frame_failed_particles.vtp"));
  }
  assert_non_null(fake_port_file("out/frame_failed.bin"));
  assert_non_null(fake_port_file("out/frame_failed.csv"));
  assert_true(rs.failed_written);
}

/* frame_failed.bin holds the state of fingerprint h; read into a fresh sim
 * of the case, it gives that state back when it is one a run can continue
 * from (finite values: readable), and is refused naming the value when not
 * (a NaN the test put in, which the failing step started from). */
static void expect_failed_frame(const char *path, const char *const *sets, int nsets, uint64_t h, int readable) {
  fixture g = make(path, sets, nsets, 0);
  const fake_file *f = fake_port_file("out/frame_failed.bin");
  isph_error err;
  assert_non_null(f);
  assert_true(isph_state_image_hash(f->data, f->len) == h);
  if (readable) {
    assert_int_equal(isph_state_read(g.s, "out/frame_failed.bin", &err), ISPH_OK);
    assert_true(isph_state_fingerprint(g.s) == h);
  } else {
    assert_int_equal(isph_state_read(g.s, "out/frame_failed.bin", &err), ISPH_E_INPUT);
    printf("  restart refused: %s\n", err.message);
    expect_text(err.message, "not finite");
  }
  done(&g);
}

/* NaN in a pressure (the CG warm start) at step 6: CG refuses the start,
 * the particle is named, the state goes back to the start of step 6. */
static void test_nan_pressure(void **state) {
  fixture f = make("cases/hydrostatic.case", NULL, 0, 1);
  isph_error err;
  uint64_t good;
  (void)state;
  fake_port_reset();
  assert_int_equal(run_to(&f, 5, &err), ISPH_OK);
  f.s->p[1234] = NAN;
  good = isph_state_fingerprint(f.s);
  assert_int_equal(run_to(&f, 10, &err), ISPH_E_SOLVER);
  expect_where(&err, 6, 1234);
  assert_true(rs.restored);
  assert_int_equal(f.s->step, 5);
  assert_true(isph_state_fingerprint(f.s) == good);
  expect_failed_frame("cases/hydrostatic.case", NULL, 0, good, 0);
  done(&f);
}

/* NaN in a velocity before the first step: the PPE source becomes NaN. */
static void test_nan_velocity(void **state) {
  fixture f = make("cases/dam_break.case", NULL, 0, 1);
  isph_error err;
  (void)state;
  fake_port_reset();
  f.s->u[77] = NAN;
  assert_int_equal(run_to(&f, 5, &err), ISPH_E_SOLVER);
  expect_where(&err, 1, 77);
  expect_text(err.message, "non-finite");
  done(&f);
}

/* An infinite velocity: the time step becomes 0 < time.dt_min. */
static void test_infinite_velocity(void **state) {
  fixture f = make("cases/dam_break.case", NULL, 0, 1);
  isph_error err;
  (void)state;
  fake_port_reset();
  assert_int_equal(run_to(&f, 3, &err), ISPH_OK);
  f.s->v[100] = INFINITY;
  assert_int_equal(run_to(&f, 6, &err), ISPH_E_DT);
  expect_where(&err, 4, 100);
  done(&f);
}

/* A NaN position: the neighbour search finds it outside the box. */
static void test_nan_position(void **state) {
  fixture f = make("cases/hydrostatic.case", NULL, 0, 1);
  isph_error err;
  (void)state;
  fake_port_reset();
  assert_int_equal(run_to(&f, 2, &err), ISPH_OK);
  f.s->y[42] = NAN;
  assert_int_equal(run_to(&f, 6, &err), ISPH_E_DOMAIN);
  expect_where(&err, 3, 42);
  done(&f);
}

/* A particle thrown out through the open top is taken out of the fluid
 * (src/spray.c): the run goes on, the particle is counted in n_out and
 * mass_out, and fluid mass + mass_out is the initial mass. */
static void test_particle_leaves(void **state) {
  fixture f = make("cases/hydrostatic.case", NULL, 0, 1);
  isph_sim *s = f.s;
  isph_error err;
  int i = 9, n0, k;
  double mass0 = 0, mass1 = 0;
  isph_real mi;
  (void)state;
  fake_port_reset();
  assert_int_equal(run_to(&f, 2, &err), ISPH_OK);
  n0 = s->n_fluid;
  mi = s->m[i];
  for (k = 0; k < s->n_fluid; k++) mass0 += (double)s->m[k];
  s->x[i] = ISPH_R(0.1);
  s->y[i] = s->prm.domain[3] - ISPH_R(0.0001); /* just under the top, alone */
  s->u[i] = 0;
  s->v[i] = 5; /* m/s: moves dt * 5 > 0.0001 m in the step (below the 7.2 m/s speed bound of diag.c) */
  assert_int_equal(run_to(&f, 6, &err), ISPH_OK);
  assert_int_equal(s->n_fluid, n0 - 1);
  assert_int_equal(s->stats.n_out, 1);
  assert_true(s->stats.mass_out == (double)mi);
  for (k = 0; k < s->n_fluid; k++) mass1 += (double)s->m[k];
  TU_CHECK_LE(fabs(mass1 + s->stats.mass_out - mass0) / mass0, 1e-14, "fluid mass + mass out - initial mass");
  assert_true(s->stats.energy_out > 0); /* it left high up, with its potential energy */
  done(&f);
}

/* run.max_out_fraction = 0: the first particle taken out stops the run in the
 * step that moved it out, naming the key; the last good state has it inside. */
static void test_spray_limit(void **state) {
  const char *sets[] = {"run.max_out_fraction=0"};
  fixture f = make("cases/hydrostatic.case", sets, 1, 1);
  isph_sim *s = f.s;
  isph_error err;
  int i = 9, n0;
  (void)state;
  fake_port_reset();
  assert_int_equal(run_to(&f, 2, &err), ISPH_OK);
  n0 = s->n_fluid;
  s->x[i] = ISPH_R(0.1);
  s->y[i] = s->prm.domain[3] - ISPH_R(0.0001);
  s->u[i] = 0;
  s->v[i] = 5;
  assert_int_equal(run_to(&f, 6, &err), ISPH_E_DOMAIN);
  expect_where(&err, 3, -1);
  expect_text(err.message, "run.max_out_fraction");
  assert_int_equal(s->step, 2); /* restored, with the particle back in the fluid */
  assert_int_equal(s->n_fluid, n0);
  assert_true(s->y[i] < s->prm.domain[3]);
  expect_text(err.message, "the step was bound by the Courant limit"); /* 5 m/s: time.cfl's advice is right */
  done(&f);
}

/* time.dt_min above the first time step: stops in step 1, from t = 0; the
 * limit (gravity) is the same for every particle, so none is named. */
static void test_dt_floor_at_start(void **state) {
  const char *sets[] = {"time.dt_min=0.006"};
  fixture f = make("cases/dam_break.case", sets, 1, 1);
  isph_error err;
  (void)state;
  fake_port_reset();
  assert_int_equal(run_to(&f, 5, &err), ISPH_E_DT);
  expect_where(&err, 1, -1);
  expect_text(err.message, "from t = 0 s");
  expect_text(err.message, "time.dt_min");
  expect_text(err.message, "the step was bound by the force limit time.force_factor sqrt(h / max|a|)");
  expect_text(err.message, "time.dt_min is too large for the start");
  assert_int_equal(rs.bad_particle, -1);
  done(&f);
}

/* fluid.nu = 100 m^2/s (the top of its range): the viscous limit
 * time.visc_factor h^2 / nu = 2.8e-8 s binds every step, and the run goes on
 * (the PPE's volume source is relaxed over the flow's own step, ppe.c; with
 * it over dt the run failed at step 1 with 'try a time.cfl of 0.2'). A blow-up
 * under that step (one particle thrown at 1e4 m/s, above the speed bound of
 * diag.c) names the viscous limit and never time.cfl; with time.dt_min = 1e-7
 * s the step below it names the viscous limit and fluid.nu. */
static void test_viscous_limit_named(void **state) {
  const char *sets[] = {"fluid.nu=100"}, *floor_sets[] = {"fluid.nu=100", "time.dt_min=1e-7"};
  fixture f = make("cases/dam_break.case", sets, 1, 1), g = make("cases/dam_break.case", floor_sets, 2, 1);
  isph_sim *s = f.s;
  isph_real h = s->kern.h, visc = s->prm.visc_factor * h * h / s->prm.nu;
  isph_error err;
  int i = 2000;
  (void)state;
  fake_port_reset();
  assert_int_equal(run_to(&f, 3, &err), ISPH_OK);
  assert_int_equal(s->dtl.limit, ISPH_DT_LIMIT_VISCOSITY);
  assert_true(s->dtl.value == visc);
  printf("  fluid.nu = 100: 3 steps of %g s, the viscous limit %g s\n", (double)s->dt, (double)visc);
  s->u[i] = 10000; /* m/s: cfl h / 1e4 = 9.5e-8 s, still above the viscous limit */
  assert_int_equal(run_to(&f, 4, &err), ISPH_E_NUMERIC);
  printf("  %s\n", err.message);
  expect_text(err.message, "the viscous limit time.visc_factor h^2 / fluid.nu");
  expect_text(err.message, "the step is not the cause");
  expect_text(err.message, "solver.tolerance");
  assert_null(strstr(err.message, "time.cfl"));
  assert_int_equal(run_to(&g, 3, &err), ISPH_E_DT);
  printf("  %s\n", err.message);
  expect_text(err.message, "the viscous limit time.visc_factor h^2 / fluid.nu");
  expect_text(err.message, "lower fluid.nu (100 m^2/s)");
  done(&f);
  done(&g);
}

/* time.dt_min raised mid-run above the pressure-wave limit: the particle
 * with the largest pressure (the bed) is named. */
static void test_dt_floor_mid_run(void **state) {
  fixture f = make("cases/hydrostatic.case", NULL, 0, 1);
  isph_sim *s = f.s;
  isph_error err;
  isph_real best = 0;
  int i, deepest = -1;
  (void)state;
  fake_port_reset();
  assert_int_equal(run_to(&f, 10, &err), ISPH_OK);
  /* the still tank's binding limit is the pressure one, pf h / sqrt(|P| / rho),
   * smallest on the bed row; computed as dtctl.c does, so that particles whose
   * pressures differ by a rounding but whose limits are equal (float) resolve
   * to the first of them, as in src/dtctl.c:isph_dt_culprit */
  for (i = 0; i < s->n_fluid; i++) {
    isph_real pr = isph_fabs(s->p[i]) / s->rho[i], lim;
    if (!(pr > 0)) continue;
    lim = s->prm.pressure_factor * s->kern.h / isph_sqrt(pr);
    if (deepest < 0 || lim < best) {
      best = lim;
      deepest = i;
    }
  }
  s->prm.dt_min = s->dt * 2; /* below dt_max = 0.01 */
  assert_int_equal(run_to(&f, 20, &err), ISPH_E_DT);
  expect_where(&err, 11, deepest);
  expect_text(err.message, "time-step limit");
  expect_text(err.message, "the pressure-wave limit time.pressure_factor h / sqrt(max|P| / rho)");
  done(&f);
}

/* CG capped at one iteration with a tight tolerance from step 6: stops
 * there; with the cap lifted, the run restored to the start of step 6 goes
 * on to step 30 with the fingerprint of a run that never failed, and so
 * does a fresh sim continued from frame_failed.bin. */
static void test_cg_no_convergence_then_continue(void **state) {
  fixture f = make("cases/dam_break.case", NULL, 0, 1), g = make("cases/dam_break.case", NULL, 0, 0);
  fixture h = make("cases/dam_break.case", NULL, 0, 0);
  isph_error err;
  uint64_t straight, at5;
  (void)state;
  fake_port_reset();
  f.o.dir = g.o.dir = "straight";
  assert_int_equal(run_to(&g, 30, &err), ISPH_OK);
  straight = isph_state_fingerprint(g.s);
  f.o.dir = "out";
  assert_int_equal(run_to(&f, 5, &err), ISPH_OK);
  at5 = isph_state_fingerprint(f.s);
  f.s->prm.cg_max_iterations = 1;
  f.s->prm.cg_tolerance = ISPH_R(1e-14);
  assert_int_equal(run_to(&f, 30, &err), ISPH_E_SOLVER);
  expect_where(&err, 6, rs.bad_particle);
  assert_true(rs.bad_particle >= 0 && rs.bad_particle < f.s->n_fluid);
  expect_text(err.message, "CG did not converge in 1 iterations");
  expect_text(err.message, "largest CG residual");
  assert_true(isph_state_fingerprint(f.s) == at5);
  expect_failed_frame("cases/dam_break.case", NULL, 0, at5, 1);
  /* go on, in the same sim and from the file */
  f.s->prm.cg_max_iterations = g.s->prm.cg_max_iterations;
  f.s->prm.cg_tolerance = g.s->prm.cg_tolerance;
  assert_int_equal(run_to(&f, 30, &err), ISPH_OK);
  assert_true(isph_state_fingerprint(f.s) == straight);
  assert_int_equal(isph_state_read(h.s, "out/frame_failed.bin", &err), ISPH_OK);
  h.o.dir = "again";
  assert_int_equal(run_to(&h, 30, &err), ISPH_OK);
  assert_true(isph_state_fingerprint(h.s) == straight);
  done(&f);
  done(&g);
  done(&h);
}

/* Without a snapshot buffer frame_failed.bin is the state reached, and the
 * log names the last frame written as the good state on disk. */
static void test_without_backup(void **state) {
  fixture f = make("cases/dam_break.case", NULL, 0, 0);
  isph_error err;
  uint64_t at5;
  (void)state;
  fake_port_reset();
  assert_int_equal(run_to(&f, 5, &err), ISPH_OK); /* frames 0 and 5 */
  at5 = isph_state_fingerprint(f.s);
  f.s->prm.cg_max_iterations = 1;
  f.s->prm.cg_tolerance = ISPH_R(1e-14);
  assert_int_equal(run_to(&f, 30, &err), ISPH_E_SOLVER);
  assert_false(rs.restored);
  assert_true(isph_state_fingerprint(f.s) != at5); /* shifted, partly solved */
  {
    const fake_file *ff = fake_port_file("out/frame_failed.bin");
    assert_non_null(ff);
    assert_true(isph_state_image_hash(ff->data, ff->len) == isph_state_fingerprint(f.s));
  }
  expect_text(fake_port_log_text(), "the failing step 6 reached");
  {
    char last[64];
    snprintf(last, sizeof last, "out/%s.bin", rs.last_frame); /* the second run's first frame: step 5 */
    assert_int_equal(rs.nframes, 1);
    assert_int_equal(strncmp(rs.frame_file[0], rs.last_frame, strlen(rs.last_frame)), 0);
    expect_text(fake_port_log_text(), last);
  }
  done(&f);
}

/* The culprit search on its own. */
static void test_culprit(void **state) {
  fixture f = make("cases/hydrostatic.case", NULL, 0, 0);
  isph_sim *s = f.s;
  const char *why;
  (void)state;
  assert_int_equal(isph_run_culprit(s, ISPH_E_NUMERIC, &why), -1);
  assert_int_equal(isph_run_culprit(s, ISPH_E_DOMAIN, &why), -1);
  assert_int_equal(isph_run_culprit(s, ISPH_E_IO, &why), -1);
  assert_string_equal(why, "");
  s->p[s->n - 1] = NAN; /* a wall: found when no fluid particle is bad */
  assert_int_equal(isph_run_culprit(s, ISPH_E_NUMERIC, &why), s->n - 1);
  s->x[300] = INFINITY;
  assert_int_equal(isph_run_culprit(s, ISPH_E_NUMERIC, &why), 300);
  assert_string_equal(why, "first non-finite value");
  s->x[300] = s->prm.domain[0] - 1;
  assert_int_equal(isph_run_culprit(s, ISPH_E_DOMAIN, &why), 300);
  assert_string_equal(why, "outside the domain");
  s->u[7] = 3;
  assert_int_equal(isph_run_culprit(s, ISPH_E_DT, &why), 7); /* cfl h / 3 < the gravity limit */
  done(&f);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_nan_pressure),       cmocka_unit_test(test_nan_velocity),
      cmocka_unit_test(test_infinite_velocity),  cmocka_unit_test(test_nan_position),
      cmocka_unit_test(test_particle_leaves),    cmocka_unit_test(test_spray_limit),
      cmocka_unit_test(test_dt_floor_at_start),  cmocka_unit_test(test_viscous_limit_named),
      cmocka_unit_test(test_dt_floor_mid_run),   cmocka_unit_test(test_cg_no_convergence_then_continue),
      cmocka_unit_test(test_without_backup),     cmocka_unit_test(test_culprit),
  };
  int rc = cmocka_run_group_tests(tests, NULL, NULL);
  fake_port_reset();
  return rc;
}
