/* A run's folder stays consistent whatever stops the run (src/loop.c,
 * src/restart.c, src/series.c, src/lock.c): killed at any byte it has
 * written, the folder lists only complete frames, series.csv reaches the
 * last of them, and a restart from that frame gives the bits of the run
 * that was never stopped; a second run into a locked folder is refused, a
 * lock a killed run left is taken over; a restart cuts series.csv back with
 * a notice and takes away the frames an earlier run wrote after the state;
 * the state at an output time does not depend on where the run stops.
 * Through the fake port (files in memory; its kill keeps the files as a
 * process killed at that byte leaves them). */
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

static isph_run_state rs; /* large: not on the stack */

static isph_sim *load(const char *path, const char *const *sets, int nsets) {
  isph_params p;
  if (tu_load_case(path, sets, nsets, &p) != 0) return NULL;
  return tu_sim_new(&p);
}

static isph_run_options options(const char *dir, int restart) {
  isph_run_options o;
  memset(&o, 0, sizeof o);
  o.dir = dir;
  o.formats = ISPH_OUT_BIN | ISPH_OUT_VTK;
  o.quiet = 1;
  o.series = 1;
  o.restart = restart;
  return o;
}


/* A captured file as a NUL-terminated heap copy (free it). */
static char *text_of(const fake_file *f) {
  char *t = malloc(f ? f->len + 1 : 1);
  if (f) memcpy(t, f->data, f->len);
  t[f ? f->len : 0] = '\0';
  return t;
}

static void expect_text(const char *text, const char *part) {
  if (!strstr(text, part)) fail_msg("'%s' lacks '%s'", text, part);
}

/* ---- the folder's consistency ------------------------------------------------------- */

/* The step of the last complete row of dir/series.csv (0: none). */
static long last_series_step(const char *dir) {
  char *t = text_of(fake_port_file_in(dir, "series.csv")), *line, *end;
  long last = 0;
  for (line = t; (end = strchr(line, '\n')) != NULL; line = end + 1) {
    char *p = line;
    int k;
    *end = '\0';
    for (k = 0; k < 2 && p; k++) p = strchr(p, ',') ? strchr(p, ',') + 1 : NULL;
    if (p && line != t) last = strtol(p, NULL, 10);
  }
  free(t);
  return last;
}

/* Every frame dir/frames.csv lists is complete (its .bin verifies, its
 * .vtp is closed and frames.pvd names it), and series.csv reaches the last
 * of them. Returns the frames listed; *last gets the last one's .bin name. */
static int check_folder(const char *dir, char *last, size_t n) {
  char *index = text_of(fake_port_file_in(dir, "frames.csv")), *pvd = text_of(fake_port_file_in(dir, "frames.pvd")), *line, *end;
  int frames = 0;
  long step = 0;
  last[0] = '\0';
  for (line = index; (end = strchr(line, '\n')) != NULL; line = end + 1) {
    char stem[64], name[FAKE_NAME_MAX];
    const char *comma;
    isph_state_info info;
    isph_error err;
    *end = '\0';
    if (line == index) continue; /* header */
    comma = strrchr(line, ',');
    assert_non_null(comma);
    snprintf(stem, sizeof stem, "%.*s", (int)(strlen(comma + 1) - 4), comma + 1);
    snprintf(name, sizeof name, "%s/%s.bin", dir, stem);
    if (isph_state_verify(name, &info, &err) != ISPH_OK) fail_msg("listed frame %s: %s", name, err.message);
    if (!fake_port_file_has(fake_port_file_in(dir, comma + 1), "</VTKFile>")) fail_msg("listed frame %s.vtp is not complete", stem);
    if (!strstr(pvd, comma + 1)) fail_msg("frames.pvd does not list %s", comma + 1);
    snprintf(last, n, "%s", name);
    step = info.step;
    frames++;
  }
  if (frames) expect_text(pvd, "</VTKFile>");
  if (frames && last_series_step(dir) < step)
    fail_msg("series.csv of %s ends at step %ld, before the last frame listed (step %ld)", dir, last_series_step(dir),
             step);
  free(index);
  free(pvd);
  return frames;
}

/* ---- killed at any byte ---------------------------------------------------------------- */

#define KILL_STEPS 24
static const char *const kill_sets[] = {"time.output_every=0.01", "time.max_steps=24"};

/* Run or continue into dir: from the last frame listed there, or from the
 * start when none is. A kill after `kill_at` bytes (-1: none). */
static isph_status run_from_last(const char *dir, long kill_at, uint64_t *fingerprint) {
  isph_sim *s = load("cases/dam_break_small.case", kill_sets, 2);
  char last[FAKE_NAME_MAX];
  isph_run_options o;
  isph_error err;
  isph_status st;
  assert_non_null(s);
  o = options(dir, 0);
  if (check_folder(dir, last, sizeof last) > 0) {
    assert_int_equal(isph_state_read(s, last, &err), ISPH_OK);
    o.restart = 1;
  }
  fake_port_crash_after(kill_at);
  st = isph_run(s, &o, &rs, &err);
  if (st) print_error("isph_run: %s\n", err.message);
  *fingerprint = isph_state_fingerprint(s);
  tu_sim_free(s);
  return st;
}

/* Killed at ten points of a run, each killed run then killed again at a
 * point of its restart, and continued: the folder is consistent after each
 * kill, and the end has the bits, series.csv and index of the run that was
 * never stopped. */
static void test_killed_anywhere(void **state) {
  uint64_t straight, h;
  fake_file ref_series, ref_index;
  long total;
  int k;
  (void)state;
  fake_port_reset();
  assert_int_equal(run_from_last("ref", -1, &straight), ISPH_OK);
  total = fake_port_bytes_written();
  ref_series = *fake_port_file_in("ref", "series.csv");
  ref_index = *fake_port_file_in("ref", "frames.csv");
  ref_series.data = malloc(ref_series.len);
  memcpy(ref_series.data, fake_port_file_in("ref", "series.csv")->data, ref_series.len);
  ref_index.data = malloc(ref_index.len);
  memcpy(ref_index.data, fake_port_file_in("ref", "frames.csv")->data, ref_index.len);
  for (k = 1; k <= 10; k++) {
    char last[FAKE_NAME_MAX];
    long at = total * k / 11, again = total * (11 - k) / 23;
    int listed, relisted;
    fake_port_reset();
    assert_int_equal(run_from_last("k", at, &h), ISPH_OK); /* killed: runs on blind */
    assert_true(fake_port_killed());
    listed = check_folder("k", last, sizeof last);
    assert_non_null(fake_port_file_in("k", "isph.lock")); /* left by the killed run */
    assert_int_equal(run_from_last("k", again, &h), ISPH_OK); /* the restart, killed too */
    relisted = check_folder("k", last, sizeof last);
    assert_true(relisted >= listed); /* a killed restart loses nothing the run before had kept */
    assert_int_equal(run_from_last("k", -1, &h), ISPH_OK);
    printf("  killed at byte %ld of %ld (%d frames listed), its restart at byte %ld (%d): %016llx\n", at, total,
           listed, again, relisted, (unsigned long long)h);
    assert_true(h == straight);
    assert_true(fake_file_same(fake_port_file_in("k", "series.csv"), &ref_series));
    assert_true(fake_file_same(fake_port_file_in("k", "frames.csv"), &ref_index));
    assert_null(fake_port_file_in("k", "isph.lock")); /* removed at the end */
    expect_text(fake_port_log_text(), "taken over");
  }
  free(ref_series.data);
  free(ref_index.data);
  fake_port_reset();
}

/* ---- the lock ------------------------------------------------------------------------ */

static void test_lock(void **state) {
  isph_sim *s = load("cases/dam_break_small.case", kill_sets, 2);
  isph_run_options o = options("l", 0);
  isph_error err;
  (void)state;
  fake_port_reset();
  /* a running process holds it: refused, nothing written */
  fake_port_put_file("l/isph.lock", "pid 4242\n", 9);
  fake_port_set_alive(4242, 1);
  assert_int_equal(isph_run(s, &o, &rs, &err), ISPH_E_LOCKED);
  printf("  %s\n", err.message);
  expect_text(err.message, "process 4242");
  expect_text(err.message, "l/isph.lock");
  assert_null(fake_port_file_in("l", "series.csv"));
  assert_null(fake_port_file_in("l", "frames.csv"));
  assert_true(fake_port_file_has(fake_port_file_in("l", "isph.lock"), "pid 4242"));
  /* that process ended without removing it: taken over with a notice, removed at the end */
  fake_port_set_alive(4242, 0);
  assert_int_equal(isph_run(s, &o, &rs, &err), ISPH_OK);
  expect_text(fake_port_log_text(), "left by process 4242, which is not running");
  assert_null(fake_port_file_in("l", "isph.lock"));
  assert_non_null(fake_port_file_in("l", "series.csv"));
  /* an empty lock (a run killed as it made it) is taken over too */
  fake_port_put_file("l/isph.lock", "", 0);
  s->prm.max_steps = 26;
  assert_int_equal(isph_run(s, &o, &rs, &err), ISPH_OK);
  expect_text(fake_port_log_text(), "holds no process id");
  /* the fingerprint command writes nothing and takes no lock */
  fake_port_put_file("l/isph.lock", "pid 4242\n", 9);
  fake_port_set_alive(4242, 1);
  o.formats = 0;
  o.series = 0;
  s->prm.max_steps = 27;
  assert_int_equal(isph_run(s, &o, &rs, &err), ISPH_OK);
  tu_sim_free(s);
  fake_port_reset();
}

/* ---- restart bookkeeping -------------------------------------------------------------- */

/* series.csv synced before each frame is listed; a restart from an earlier
 * frame cuts series.csv back with a notice (the rows cut in series.csv.prev)
 * and removes the files of the frames after the state; a new run into the
 * folder removes the frames of the earlier run it does not rewrite. */
static void test_restart_bookkeeping(void **state) {
  isph_sim *a = load("cases/dam_break_small.case", kill_sets, 2), *b = NULL;
  isph_run_options o = options("r", 0);
  isph_error err;
  (void)state;
  fake_port_reset();
  assert_int_equal(isph_run(a, &o, &rs, &err), ISPH_OK);
  printf("  %d frames, series.csv synced %d times\n", rs.nframes, fake_port_syncs("r/series.csv"));
  assert_true(fake_port_syncs("r/series.csv") >= rs.nframes);
  assert_non_null(fake_port_file_in("r", "frame_000004.bin"));
  /* from frame 2 */
  b = load("cases/dam_break_small.case", kill_sets, 2);
  assert_int_equal(isph_state_read(b, "r/frame_000002.bin", &err), ISPH_OK);
  b->prm.max_steps = b->step; /* nothing to run: only the bookkeeping */
  o.restart = 1;
  assert_int_equal(isph_run(b, &o, &rs, &err), ISPH_OK);
  printf("%s", fake_port_log_text());
  expect_text(fake_port_log_text(), "r/series.csv cut back to the restart's step");
  expect_text(fake_port_log_text(), "moved to r/series.csv.prev");
  expect_text(fake_port_log_text(), "removed the files of");
  assert_null(fake_port_file_in("r", "frame_000004.bin"));
  assert_null(fake_port_file_in("r", "frame_000004.vtp"));
  assert_non_null(fake_port_file_in("r", "frame_000002.bin"));
  assert_int_equal(rs.nframes, 3);
  assert_int_equal(last_series_step("r"), b->step);
  assert_true(last_series_step("r") < a->step);
  /* from frame 2 into a new folder: frames.csv numbers its row as the file is numbered */
  o.dir = "n";
  b->prm.max_steps = KILL_STEPS;
  assert_int_equal(isph_run(b, &o, &rs, &err), ISPH_OK);
  {
    char *t = text_of(fake_port_file_in("n", "frames.csv"));
    printf("  n/frames.csv:\n%s", t);
    expect_text(t, "\n2,");
    expect_text(t, ",frame_000002.vtp\n");
    free(t);
  }
  /* a new run of fewer frames into r: the earlier run's later frames go */
  tu_sim_free(a);
  a = load("cases/dam_break_small.case", kill_sets, 2);
  a->prm.max_steps = 1; /* the start and step 1 */
  o.dir = "r";
  o.restart = 0;
  assert_int_equal(isph_run(a, &o, &rs, &err), ISPH_OK);
  assert_int_equal(rs.nframes, 2);
  assert_null(fake_port_file_in("r", "frame_000002.bin"));
  assert_null(fake_port_file_in("r", "frame_000003.vtp"));
  tu_sim_free(a);
  tu_sim_free(b);
  fake_port_reset();
}

/* A restart from a state past the run's end is refused; at the end, a notice. */
static void test_restart_past_end(void **state) {
  isph_sim *s = load("cases/dam_break_small.case", kill_sets, 2);
  isph_run_options o = options("p", 1);
  isph_error err;
  (void)state;
  fake_port_reset();
  assert_int_equal(tu_run_until(s, 0.03), 0);
  s->prm.max_steps = s->step - 1;
  assert_int_equal(isph_run(s, &o, &rs, &err), ISPH_E_INPUT);
  printf("  %s\n", err.message);
  expect_text(err.message, "past time.max_steps");
  s->prm.max_steps = 0;
  s->prm.t_end = ISPH_R(0.02);
  assert_int_equal(isph_run(s, &o, &rs, &err), ISPH_E_INPUT);
  printf("  %s\n", err.message);
  expect_text(err.message, "past time.end");
  assert_null(fake_port_file_in("p", "series.csv")); /* refused before anything was written */
  s->prm.t_end = (isph_real)s->t;
  assert_int_equal(isph_run(s, &o, &rs, &err), ISPH_OK);
  expect_text(fake_port_log_text(), "at the run's end already");
  tu_sim_free(s);
  fake_port_reset();
}

/* A full disk leaves no NAME.tmp behind. */
static void test_no_tmp_left(void **state) {
  isph_run_options o = options("t", 0);
  isph_error err;
  long cut;
  int left = 0;
  (void)state;
  o.formats |= ISPH_OUT_CSV;
  for (cut = 3000; cut < 400000; cut = cut * 3) {
    isph_sim *s = load("cases/dam_break_small.case", kill_sets, 2);
    const char *first;
    fake_port_reset();
    fake_port_fail_after(cut);
    assert_int_equal(isph_run(s, &o, &rs, &err), ISPH_E_IO);
    left += fake_port_files_ending(".tmp", &first);
    if (first) print_error("left behind: %s\n", first);
    tu_sim_free(s);
  }
  assert_int_equal(left, 0);
  fake_port_reset();
}

/* ---- output times --------------------------------------------------------------------- */

/* run(0 -> T1) + restart(T1 -> T2) == run(0 -> T2) bit for bit when T1 is
 * an output time: the steps land on every output time the same way whether
 * the run stops there or goes on; the frames are at the output times
 * exactly. */
static void check_landing(const char *path, const char *every, const char *t1, const char *t2) {
  const char *sets1[2] = {every, t1}, *sets2[2] = {every, t2};
  isph_sim *a = load(path, sets1, 2), *b = load(path, sets2, 2), *c = load(path, sets2, 2);
  isph_run_options oa = options("a", 0), ob = options("b", 0);
  isph_error err;
  char last[FAKE_NAME_MAX];
  int k;
  assert_non_null(a);
  assert_non_null(b);
  assert_non_null(c);
  fake_port_reset();
  assert_int_equal(isph_run(a, &oa, &rs, &err), ISPH_OK);
  assert_true(a->t == (double)a->prm.t_end); /* landed on T1 */
  check_folder("a", last, sizeof last);
  assert_int_equal(isph_state_read(c, last, &err), ISPH_OK);
  oa.restart = 1;
  assert_int_equal(isph_run(c, &oa, &rs, &err), ISPH_OK);
  assert_int_equal(isph_run(b, &ob, &rs, &err), ISPH_OK);
  for (k = 0; k < rs.nframes; k++) /* the output times, exactly */
    assert_true(rs.frame_t[k] == (double)k * (double)b->prm.output_every);
  printf("  %s: %s, %s: %ld + %ld steps %016llx, %ld steps straight %016llx\n", path, every, t1, a->step,
         c->step - a->step, (unsigned long long)isph_state_fingerprint(c), b->step,
         (unsigned long long)isph_state_fingerprint(b));
  assert_int_equal(c->step, b->step);
  assert_true(isph_state_fingerprint(c) == isph_state_fingerprint(b));
  assert_true(fake_file_same(fake_port_file_in("a", "series.csv"), fake_port_file_in("b", "series.csv")));
  tu_sim_free(a);
  tu_sim_free(b);
  tu_sim_free(c);
  fake_port_reset();
}

static void test_landing_dam_break(void **state) {
  (void)state;
  check_landing("cases/dam_break.case", "time.output_every=0.02", "time.end=0.02", "time.end=0.04");
}

static void test_landing_lock_exchange(void **state) {
  (void)state;
#if ISPH_WITH_MULTIFLUID
  check_landing("cases/lock_exchange.case", "time.output_every=0.05", "time.end=0.05", "time.end=0.1");
#endif
}

/* ---- which limit bound each step: series.csv's dt_limit ---------------------------- */

/* The dt_limit words of dir/series.csv's rows, one per row, each at most
 * 31 characters, into words[]; the rows read. The column is found by its
 * name in the header. */
static int series_words(const char *dir, char words[][32], int max) {
  char *t = text_of(fake_port_file_in(dir, "series.csv")), *line = t, *end;
  int col = -1, rows = 0, k;
  end = strchr(line, '\n');
  assert_non_null(end);
  *end = '\0';
  {
    char *p = line;
    for (k = 0; p; k++) {
      char *comma = strchr(p, ',');
      size_t len = comma ? (size_t)(comma - p) : strlen(p);
      if (len == 8 && strncmp(p, "dt_limit", 8) == 0) col = k;
      p = comma ? comma + 1 : NULL;
    }
  }
  assert_int_equal(col, 14); /* after front_x, before the ledger: t, dt and step keep their columns */
  for (line = end + 1; rows < max && (end = strchr(line, '\n')) != NULL; line = end + 1) {
    char *p = line, *comma;
    *end = '\0';
    for (k = 0; k < col && p; k++) p = strchr(p, ',') ? strchr(p, ',') + 1 : NULL;
    assert_non_null(p);
    comma = strchr(p, ',');
    if (comma) *comma = '\0';
    snprintf(words[rows++], 32, "%s", p);
  }
  free(t);
  return rows;
}

/* Scenes whose binding limit is known: fluid.nu = 100 m^2/s, the viscous
 * limit time.visc_factor h^2 / nu = 2.8e-8 s far below every other (and the
 * 710000 steps to the first output time shorten it by less than 0.1 %); the
 * still tank, gravity's force limit at the first step (no acceleration yet)
 * and then the pressure wave of the bed row (test_failures' time.dt_min
 * failure names it too), with output times only at time.end; with frames
 * every 0.1 s (about 120 steps to each) some steps are shortened by 0.1 % or
 * more to land on them. */
static void test_series_dt_limit(void **state) {
  const char *nu[] = {"fluid.nu=100", "time.max_steps=5"};
  const char *still[] = {"time.output_every=0", "time.max_steps=30"}, *framed[] = {"time.max_steps=30"};
  isph_sim *s = load("cases/dam_break.case", nu, 2), *h = load("cases/hydrostatic.case", still, 2);
  isph_sim *g = load("cases/hydrostatic.case", framed, 1);
  isph_run_options o = options("dl", 0);
  isph_error err;
  char words[40][32];
  int n, k, landing = 0;
  (void)state;
  fake_port_reset();
  o.formats = ISPH_OUT_BIN;
  assert_int_equal(isph_run(s, &o, &rs, &err), ISPH_OK);
  n = series_words("dl", words, 40);
  assert_int_equal(n, 5);
  for (k = 0; k < n; k++) assert_string_equal(words[k], "viscous");
  assert_int_equal(isph_run(h, &o, &rs, &err), ISPH_OK);
  n = series_words("dl", words, 40);
  assert_int_equal(n, 30);
  assert_true(strncmp(words[0], "force", 5) == 0);
  for (k = 1; k < n; k++) assert_string_equal(words[k], "pressure_wave");
  assert_int_equal(isph_run(g, &o, &rs, &err), ISPH_OK);
  n = series_words("dl", words, 40);
  assert_int_equal(n, 30);
  for (k = 1; k < n; k++) {
    assert_true(strncmp(words[k], "pressure_wave", 13) == 0);
    landing += strcmp(words[k], "pressure_wave+landing") == 0;
  }
  printf("  fluid.nu = 100: viscous x 5; the still tank: %s, then pressure_wave x 29 (+landing in %d of 29 with "
         "frames every 0.1 s)\n",
         words[0], landing);
  assert_true(landing > 0);
  tu_sim_free(s);
  tu_sim_free(h);
  tu_sim_free(g);
  fake_port_reset();
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_killed_anywhere),   cmocka_unit_test(test_lock),
      cmocka_unit_test(test_restart_bookkeeping), cmocka_unit_test(test_restart_past_end),
      cmocka_unit_test(test_no_tmp_left),       cmocka_unit_test(test_landing_dam_break),
      cmocka_unit_test(test_landing_lock_exchange), cmocka_unit_test(test_series_dt_limit),
  };
  int rc = cmocka_run_group_tests(tests, NULL, NULL);
  fake_port_reset();
  return rc;
}
