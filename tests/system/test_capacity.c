/* Every capacity path: each pool shrunk below what a case needs stops with
 * ISPH_E_CAPACITY and a message naming that pool (and the key or macro that
 * raises it), and nothing is written past its end (guard bytes after the
 * arena; run under the sanitizer build, make test EXTRA_CFLAGS=-fsanitize=...,
 * an overflow of the heap arena is a report). Pools: the arena pieces of
 * the scene (particles, pairs, PPE matrix, CG work, grid), the neighbour
 * pool at run time, ISPH_MAX_PARTICLES, ISPH_MAX_CELLS, and the run's output
 * buffers (PNG image, frame index, path, snapshot), plus output failures
 * (a sink that fails after N bytes, an open that fails). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "fake_port.h"
#include "isph/run.h"
#include "isph/state.h"
#include "physics.h"
#include "testutil.h"

#define GUARD 256
#define GUARD_BYTE 0xA5

static isph_run_state rs; /* large: not on the stack */

static void expect_text(const char *text, const char *part) {
  if (!strstr(text, part)) fail_msg("'%s' lacks '%s'", text, part);
}

static isph_params load(const char *path, const char *const *sets, int nsets) {
  isph_params p;
  if (tu_load_case(path, sets, nsets, &p) != 0) fail_msg("cannot load %s", path);
  return p;
}

/* A heap buffer of bytes + GUARD, the guard filled with GUARD_BYTE. */
static unsigned char *guarded(size_t bytes) {
  unsigned char *b = tu_alloc(bytes + GUARD);
  memset(b + bytes, GUARD_BYTE, GUARD);
  return b;
}

static void expect_guard(const unsigned char *b, size_t bytes) {
  int k;
  for (k = 0; k < GUARD; k++)
    if (b[bytes + k] != GUARD_BYTE) fail_msg("byte %d past the %lu-byte arena was written", k, (unsigned long)bytes);
}

/* ---- the arena: each piece of the plan ------------------------------------ */

/* For every piece: a buffer that ends 8 bytes inside it fails, naming it. */
static void test_arena_every_piece(void **state) {
  static isph_plan pl; /* large: not on the stack */
  isph_params p = load("cases/hydrostatic.case", NULL, 0);
  isph_sim *s;
  size_t total, before = 0;
  isph_error err;
  int k, named = 0;
  (void)state;
  assert_int_equal(isph_sim_plan(&p, &pl, &err), ISPH_OK);
  total = pl.total;
  for (k = 0; k < pl.narrays; k++) {
    size_t bytes = before + pl.array[k].bytes - 8;
    unsigned char *b;
    if (pl.array[k].bytes < 8) { /* cannot end inside it */
      before += pl.array[k].bytes;
      continue;
    }
    b = guarded(bytes);
    assert_int_equal(isph_sim_init(&s, &p, b, bytes, &err), ISPH_E_CAPACITY);
    expect_text(err.message, pl.array[k].what);
    expect_text(err.message, "arena full");
    expect_guard(b, bytes);
    tu_free(b);
    named++;
    before += pl.array[k].bytes;
  }
  assert_true(before == total);
  printf("  %d arena pieces (%lu bytes), each one's shortfall named; last: %s\n", named, (unsigned long)total,
         pl.array[pl.narrays - 1].what);
  assert_true(named >= 30);
  {
    /* bytes - 8: the last piece, the neighbour pool, with the key that sizes it */
    unsigned char *b = guarded(total - 8);
    assert_int_equal(isph_sim_init(&s, &p, b, total - 8, &err), ISPH_E_CAPACITY);
    expect_text(err.message, "neighbour pool");
    expect_text(err.message, "capacity.neighbours");
    tu_free(b);
    b = guarded(total);
    assert_int_equal(isph_sim_init(&s, &p, b, total, &err), ISPH_OK);
    expect_guard(b, total);
    tu_free(b);
  }
}

/* ---- the neighbour pool at run time ----------------------------------------- */

static void test_neighbour_pool_in_run(void **state) {
  const char *sets[] = {"capacity.neighbours=12"};
  isph_params p = load("cases/dam_break.case", sets, 1);
  isph_sim *s;
  isph_run_options o;
  size_t bytes;
  unsigned char *b;
  isph_error err;
  (void)state;
  assert_int_equal(isph_sim_bytes(&p, &bytes, &err), ISPH_OK);
  b = guarded(bytes);
  assert_int_equal(isph_sim_init(&s, &p, b, bytes, &err), ISPH_OK);
  memset(&o, 0, sizeof o);
  o.dir = "cap";
  o.formats = ISPH_OUT_BIN;
  o.quiet = 1;
  fake_port_reset();
  assert_int_equal(isph_run(s, &o, &rs, &err), ISPH_E_CAPACITY);
  printf("  %s\n", err.message);
  expect_text(err.message, "neighbour pool full");
  expect_text(err.message, "capacity.neighbours");
  expect_text(err.message, "step 1 ");
  assert_non_null(fake_port_file("cap/frame_failed.bin"));
  assert_int_equal(s->step, 0);
  expect_guard(b, bytes);
  tu_free(b);
}

/* The pool's split (isph_sim_plan, isph info): capacity.neighbours entries
 * per fluid particle (0: pi (R/dx)^2 = 22.9 plus 20 %: 28), capacity.wall_neighbours
 * per wall particle (the dam break's case: 10; 0: a third of the fluid's with the
 * compact projection, two thirds with the exact), the pair cache the fluid rows'
 * part of it with the compact projection and all of it with the exact one,
 * and the bytes of each. */
static void test_neighbour_capacities(void **state) {
  static isph_plan pl; /* large: not on the stack */
  const char *compact[] = {"solver.projection=compact", "capacity.wall_neighbours=0"};
  const char *exact[] = {"capacity.wall_neighbours=0"};
  isph_params p = load("cases/dam_break.case", NULL, 0);
  isph_error err;
  (void)state;
  assert_int_equal(isph_sim_plan(&p, &pl, &err), ISPH_OK);
  assert_int_equal(pl.n_fluid, 3200);
  assert_int_equal(pl.n_wall, 2472);
  assert_int_equal(pl.row_fluid, 28);
  assert_int_equal(pl.row_wall, 10);
  assert_true(pl.mean_neighbours > 22.8 && pl.mean_neighbours < 23); /* pi 2.7^2 = 22.90 */
  assert_true(pl.wall_rows_wet == 1);
  assert_true(pl.pool == 28L * 3200 + 10L * 2472 && pl.pairs == pl.pool);
  assert_true(pl.sized[ISPH_PLAN_POOL] == isph_arena_round((size_t)pl.pool * sizeof(int)));
  assert_true(pl.sized[ISPH_PLAN_PAIRS] == 4 * isph_arena_round((size_t)pl.pairs * sizeof(isph_real)));
  p = load("cases/dam_break.case", exact, 1);
  assert_int_equal(isph_sim_plan(&p, &pl, &err), ISPH_OK);
  assert_int_equal(pl.row_wall, 19);
  p = load("cases/dam_break.case", compact, 2);
  assert_int_equal(isph_sim_plan(&p, &pl, &err), ISPH_OK);
  assert_int_equal(pl.row_wall, 10);
  assert_true(pl.wall_rows_wet == 0);
  assert_true(pl.pool == 28L * 3200 + 10L * 2472 && pl.pairs == 28L * 3200);
}

/* The compact projection's pair cache holds the fluid rows only: fluid rows
 * past capacity.neighbours fail at the first search, with room in the pool
 * to spare, naming the fluid rows' need and the key. */
static void test_fluid_rows_in_run(void **state) {
  const char *sets[] = {"solver.projection=compact", "capacity.neighbours=18", "capacity.wall_neighbours=100"};
  isph_params p = load("cases/dam_break.case", sets, 3);
  isph_sim *s = tu_sim_new(&p);
  isph_error err;
  (void)state;
  assert_non_null(s);
  assert_int_equal(isph_step(s, &err), ISPH_E_CAPACITY);
  printf("  %s\n", err.message);
  expect_text(err.message, "the fluid rows need");
  expect_text(err.message, "> 57600 entries");
  expect_text(err.message, "capacity.neighbours");
  tu_sim_free(s);
}

/* ---- particles and cells ------------------------------------------------------ */

static void test_max_particles(void **state) {
  /* past the lattice guard: refused before counting */
  const char *huge[] = {"domain=0 0 100 100", "dx=0.001", "fluid.1=0 0 100 100", "wall.1=0 0 0.1 0.1",
                        "wall.2=0 0 0.1 0.1", "wall.3=0 0 0.1 0.1", "gauge.1=1", "gauge.2=1", "probe.1=1 1"};
  /* 5e6 particles counted: more than ISPH_MAX_PARTICLES = 4e6 */
  const char *big[] = {"domain=0 0 5 1", "dx=0.001", "fluid.1=0 0 5 1", "wall.1=0 0 0.1 0.1",
                       "wall.2=0 0 0.1 0.1", "wall.3=0 0 0.1 0.1", "gauge.1=1", "gauge.2=1", "probe.1=1 1"};
  isph_params p;
  isph_error err;
  size_t bytes;
  int nf, nw;
  (void)state;
  p = load("cases/dam_break.case", huge, 9);
  assert_int_equal(isph_sim_count(&p, &nf, &nw, &err), ISPH_E_CAPACITY);
  expect_text(err.message, "ISPH_MAX_PARTICLES");
  expect_text(err.message, "particle pool full");
  assert_int_equal(isph_sim_bytes(&p, &bytes, &err), ISPH_E_CAPACITY);
#if ISPH_MAX_PARTICLES < 5000000
  p = load("cases/dam_break.case", big, 9);
  assert_int_equal(isph_sim_count(&p, &nf, &nw, &err), ISPH_E_CAPACITY);
  printf("  %s\n", err.message);
  expect_text(err.message, "need 5000000 > ISPH_MAX_PARTICLES");
#else
  (void)big;
#endif
}

static void test_max_cells(void **state) {
  /* one row of particles 14 km long: 1.4e7 lattice points (under the
   * particle guard), 8.2e6 cells of the 1.7 dx search radius > ISPH_MAX_CELLS */
  const char *sets[] = {"domain=0 0 14000 0.001", "dx=0.001", "h_over_dx=0.8", "fluid.1=0 0 0.01 0.001",
                        "wall.1=0.01 0 0.02 0.001", "wall.2=0.01 0 0.02 0.001", "wall.3=0.01 0 0.02 0.001",
                        "gauge.1=0", "gauge.2=0", "probe.1=0 0"};
  isph_params p = load("cases/dam_break.case", sets, 10);
  isph_error err;
  size_t bytes;
  (void)state;
#if ISPH_MAX_CELLS <= 8000000
  assert_int_equal(isph_sim_bytes(&p, &bytes, &err), ISPH_E_CAPACITY);
  printf("  %s\n", err.message);
  expect_text(err.message, "ISPH_MAX_CELLS");
#else
  (void)p;
  (void)err;
  (void)bytes;
#endif
}

/* ---- the run's own buffers ------------------------------------------------------ */

typedef struct small_run {
  isph_sim *s;
  isph_run_options o;
} small_run;

static small_run small(void) {
  small_run r;
  isph_params p = load("cases/poiseuille.case", NULL, 0);
  p.max_steps = 3;
  r.s = tu_sim_new(&p);
  assert_non_null(r.s);
  memset(&r.o, 0, sizeof r.o);
  r.o.dir = "small";
  r.o.formats = ISPH_OUT_BIN | ISPH_OUT_CSV | ISPH_OUT_VTK;
  r.o.quiet = 1;
  r.o.series = 1;
  return r;
}

/* Refused before any step and before any file. */
static void expect_refused(small_run *r, const char *part) {
  isph_error err;
  fake_port_reset();
  assert_int_equal(isph_run(r->s, &r->o, &rs, &err), ISPH_E_CAPACITY);
  printf("  %s\n", err.message);
  expect_text(err.message, part);
  assert_int_equal(r->s->step, 0);
  assert_null(fake_port_file("small/series.csv"));
  assert_null(fake_port_file("small/frame_000000.bin.tmp"));
}

static void test_png_buffer(void **state) {
  small_run r = small();
  int w, h;
  (void)state;
  isph_run_image_size(&r.s->prm, &w, &h);
  r.o.formats |= ISPH_OUT_PNG;
  expect_refused(&r, "PNG image buffer"); /* none */
  r.o.image_bytes = (unsigned long)w * h * 3 - 1;
  r.o.image = tu_alloc(r.o.image_bytes);
  expect_refused(&r, "PNG image buffer"); /* one byte short */
  tu_free(r.o.image);
  r.o.image_bytes++;
  r.o.image = guarded(r.o.image_bytes);
  {
    isph_error err;
    fake_port_reset();
    assert_int_equal(isph_run(r.s, &r.o, &rs, &err), ISPH_OK);
    assert_non_null(fake_port_file("small/frame_000001.png"));
    expect_guard(r.o.image, r.o.image_bytes);
  }
  tu_free(r.o.image);
  tu_sim_free(r.s);
}

static void test_snapshot_buffer(void **state) {
  small_run r = small();
  (void)state;
  r.o.backup_bytes = isph_state_snapshot_bytes(r.s) - 1;
  r.o.backup = tu_alloc(r.o.backup_bytes);
  expect_refused(&r, "last-good-state buffer");
  tu_free(r.o.backup);
  tu_sim_free(r.s);
}

static void test_path_buffer(void **state) {
  small_run r = small();
  char dir[ISPH_RUN_PATH_MAX];
  (void)state;
  memset(dir, 'd', sizeof dir - 1);
  dir[sizeof dir - 1] = '\0';
  dir[ISPH_RUN_PATH_MAX - 31] = '\0'; /* 481 bytes: no room left for "/frame_000000.bin.tmp" */
  r.o.dir = dir;
  expect_refused(&r, "output folder name");
  tu_sim_free(r.s);
}

static void test_frame_index_before_run(void **state) {
  small_run r = small();
  (void)state;
  r.s->prm.max_steps = 0;
  r.s->prm.output_every = r.s->prm.t_end / (ISPH_MAX_FRAMES + 10);
  expect_refused(&r, "ISPH_MAX_FRAMES");
  tu_sim_free(r.s);
}

/* An index continued by a restart, already full: the first frame the run
 * adds overflows it (the frame's own files are written, not listed). */
static void test_frame_index_during_run(void **state) {
  small_run r = small();
  size_t cap = (size_t)ISPH_MAX_FRAMES * 32 + 32, len = 0;
  char *text = tu_alloc(cap);
  isph_error err;
  int k;
  (void)state;
  len += (size_t)sprintf(text + len, "frame,t,file\n");
  for (k = 0; k < ISPH_MAX_FRAMES; k++) len += (size_t)sprintf(text + len, "%d,0,frame_%06d.vtp\n", k, k);
  fake_port_reset();
  fake_port_put_file("small/frames.csv", text, len);
  r.o.restart = 1; /* the sim is at t = 0: every row is kept */
  assert_int_equal(isph_run(r.s, &r.o, &rs, &err), ISPH_E_CAPACITY);
  printf("  %s\n", err.message);
  expect_text(err.message, "frame index full");
  expect_text(err.message, "ISPH_MAX_FRAMES");
  assert_int_equal(rs.nframes, ISPH_MAX_FRAMES);
  assert_int_equal(r.s->step, 3);
  assert_non_null(fake_port_file("small/frame_failed.bin"));
  /* one row more than the index holds, at resume */
  tu_sim_free(r.s);
  r = small();
  len += (size_t)sprintf(text + len, "%d,0,frame_%06d.vtp\n", k, k);
  fake_port_reset();
  fake_port_put_file("small/frames.csv", text, len);
  r.o.restart = 1;
  assert_int_equal(isph_run(r.s, &r.o, &rs, &err), ISPH_E_CAPACITY);
  assert_int_equal(r.s->step, 0);
  tu_free(text);
  tu_sim_free(r.s);
}

/* ---- output failures -------------------------------------------------------------- */

/* A small run of `steps` steps in the given formats. */
static small_run sized(int formats, int steps) {
  small_run r = small();
  r.s->prm.max_steps = steps;
  r.o.formats = formats;
  return r;
}

/* The bytes such a run writes (the final files). */
static long run_bytes(int formats, int steps) {
  small_run r = sized(formats, steps);
  isph_error err;
  long total = 0;
  const char *names[] = {"series.csv", "frames.csv", "frames.pvd", "frame_000000.bin", "frame_000000.csv",
                         "frame_000000.vtp", "frame_000001.bin", "frame_000001.csv", "frame_000001.vtp"};
  size_t k;
  fake_port_reset();
  assert_int_equal(isph_run(r.s, &r.o, &rs, &err), ISPH_OK);
  for (k = 0; k < sizeof names / sizeof names[0]; k++) {
    char full[64];
    snprintf(full, sizeof full, "small/%s", names[k]);
    if (fake_port_file(full)) total += (long)fake_port_file(full)->len;
  }
  tu_sim_free(r.s);
  return total;
}

/* A sink that fails after N bytes (a full disk), for N across the whole
 * run: ISPH_E_IO naming the file, and the run stops at that point (the
 * series is checked after every row, so a full disk stops the run within
 * ISPH_WRITER_BUF bytes of series, not at its end). */
static void check_fail_after(int formats, int steps, int *series, int *frames) {
  long total = run_bytes(formats, steps), n;
  int k;
  for (k = 0; k < 25; k++) {
    small_run r = sized(formats, steps);
    isph_error err;
    n = total * k / 25;
    fake_port_reset();
    fake_port_fail_after(n);
    assert_int_equal(isph_run(r.s, &r.o, &rs, &err), ISPH_E_IO);
    expect_text(err.message, "small/");
    if (strstr(err.message, "series.csv")) {
      (*series)++;
      /* at most the steps asked: a failure in the series' last flush, at
       * close, comes after the last step */
      assert_true(r.s->step <= steps);
    }
    if (strstr(err.message, "frame_")) (*frames)++;
    assert_int_equal(rs.fail_step, r.s->step);
    tu_sim_free(r.s);
  }
  printf("  25 failure points over %ld bytes (%d steps)\n", total, steps);
}

static void test_sink_fails_after(void **state) {
  int series = 0, frames = 0;
  (void)state;
  check_fail_after(ISPH_OUT_BIN | ISPH_OUT_CSV | ISPH_OUT_VTK, 3, &series, &frames);
  check_fail_after(ISPH_OUT_BIN, 80, &series, &frames);
  printf("  failures named series.csv %d times, a frame file %d times\n", series, frames);
  assert_true(series > 0 && frames > 0);
  fake_port_reset();
}

static void test_open_fails(void **state) {
  small_run r = small();
  isph_error err;
  (void)state;
  fake_port_reset();
  fake_port_fail_open(1);
  assert_int_equal(isph_run(r.s, &r.o, &rs, &err), ISPH_E_IO);
  printf("  %s\n", err.message);
  /* the folder's lock is the first file: it names it, with the port's reason */
  expect_text(err.message, "cannot create the output folder's lock 'small/isph.lock': fake: opens fail");
  assert_int_equal(r.s->step, 0);
  assert_null(fake_port_file("small/series.csv"));
  fake_port_reset();
  tu_sim_free(r.s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_arena_every_piece),    cmocka_unit_test(test_neighbour_pool_in_run),
      cmocka_unit_test(test_neighbour_capacities), cmocka_unit_test(test_fluid_rows_in_run),
      cmocka_unit_test(test_max_particles),        cmocka_unit_test(test_max_cells),
      cmocka_unit_test(test_png_buffer),           cmocka_unit_test(test_snapshot_buffer),
      cmocka_unit_test(test_path_buffer),          cmocka_unit_test(test_frame_index_before_run),
      cmocka_unit_test(test_frame_index_during_run), cmocka_unit_test(test_sink_fails_after),
      cmocka_unit_test(test_open_fails),
  };
  int rc = cmocka_run_group_tests(tests, NULL, NULL);
  fake_port_reset();
  return rc;
}
