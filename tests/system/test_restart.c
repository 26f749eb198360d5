/* Restarts (src/restart.c, src/frames.c, src/image.c): a run stopped at step k and continued
 * from its frame gives the same bits at step n as an uninterrupted run, for
 * the state, the final frame file and series.csv; the index and the frame
 * numbering go on; damaged or foreign state files are refused; a frame that
 * fails mid-write never replaces a complete one. Everything goes through the
 * fake port (files in memory). */
#include <math.h>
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
#include "writer.h"

static isph_run_state rs; /* large: not on the stack */


static isph_sim *load(const char *path, int max_steps) {
  char steps[48];
  const char *sets[2];
  isph_params p;
  snprintf(steps, sizeof steps, "time.max_steps=%d", max_steps);
  sets[0] = steps;
  sets[1] = "time.output_every=0.02";
  if (tu_load_case(path, sets, 2, &p) != 0) return NULL;
  return tu_sim_new(&p);
}

static isph_run_options options(const char *dir, int formats, void *backup, size_t backup_bytes) {
  isph_run_options o;
  memset(&o, 0, sizeof o);
  o.dir = dir;
  o.formats = formats;
  o.quiet = 1;
  o.series = 1;
  o.backup = backup;
  o.backup_bytes = backup_bytes;
  return o;
}

static isph_status run(isph_sim *s, const isph_run_options *o, isph_error *err) {
  isph_status st = isph_run(s, o, &rs, err);
  if (st) print_error("isph_run: %s\n", err->message);
  return st;
}


/* Rows of a CSV file (lines after the header). */
static int rows(const fake_file *f) {
  size_t i;
  int n = 0;
  for (i = 0; f && i < f->len; i++) n += f->data[i] == '\n';
  return n - 1;
}

/* dir/ and the file column of the last row of dir/frames.csv, without its
 * last `drop` characters. */
static void last_listed(const char *dir, size_t drop, char *out, size_t n) {
  const fake_file *f = fake_port_file_in(dir, "frames.csv");
  size_t i = f->len - 1, end;
  while (i > 0 && f->data[i - 1] != ',') i--;
  end = f->len - 1; /* the newline */
  snprintf(out, n, "%s/%.*s", dir, (int)(end - i - drop), (const char *)f->data + i);
}

/* The file column of the last row of dir/frames.csv with .vtp -> .bin. */
static void last_frame_bin(const char *dir, char *out, size_t n) {
  last_listed(dir, 4, out, n);
  strncat(out, ".bin", n - strlen(out) - 1);
}

/* Straight run to n steps in dir "a"; run to k in "b", read its last frame
 * into a fresh sim and continue to n in "b". */
static void check_split(const char *path, int n, int k) {
  int formats = ISPH_OUT_BIN | ISPH_OUT_VTK;
  isph_sim *a = load(path, n), *b = load(path, k), *c = load(path, n);
  size_t bytes = isph_state_snapshot_bytes(a);
  void *backup = tu_alloc(bytes);
  isph_run_options oa = options("a", formats, backup, bytes), ob = options("b", formats, backup, bytes);
  isph_error err;
  char frame[FAKE_NAME_MAX], fa[FAKE_NAME_MAX], fb[FAKE_NAME_MAX];
  uint64_t straight;
  assert_non_null(a);
  assert_non_null(b);
  assert_non_null(c);
  fake_port_reset();
  assert_int_equal(run(a, &oa, &err), ISPH_OK);
  assert_int_equal(a->step, n);
  straight = isph_state_fingerprint(a);
  assert_int_equal(run(b, &ob, &err), ISPH_OK);
  assert_int_equal(b->step, k);
  last_frame_bin("b", frame, sizeof frame);
  assert_int_equal(isph_state_read(c, frame, &err), ISPH_OK);
  assert_int_equal(c->step, k);
  ob.restart = 1;
  assert_int_equal(run(c, &ob, &err), ISPH_OK);
  printf("  %s: %d steps straight %016llx, %d + %d from %s %016llx\n", path, n, (unsigned long long)straight, k,
         n - k, frame, (unsigned long long)isph_state_fingerprint(c));
  assert_int_equal(c->step, n);
  assert_true(isph_state_fingerprint(c) == straight); /* bit for bit: exact */
  /* the final frames and the whole series are the same bytes */
  last_frame_bin("a", fa, sizeof fa);
  last_frame_bin("b", fb, sizeof fb);
  assert_true(fake_file_same(fake_port_file(fa), fake_port_file(fb)));
  assert_true(fake_file_same(fake_port_file_in("a", "series.csv"), fake_port_file_in("b", "series.csv")));
  assert_int_equal(rows(fake_port_file_in("b", "series.csv")), n);
  /* the index goes on: b lists a's frames plus the one where it stopped */
  assert_int_equal(rows(fake_port_file_in("b", "frames.csv")), rows(fake_port_file_in("a", "frames.csv")) + 1);
  assert_true(fake_port_file_has(fake_port_file_in("b", "frames.pvd"), "</VTKFile>"));
  assert_int_equal(rs.next_frame, rows(fake_port_file_in("b", "frames.csv")));
  tu_free(backup);
  tu_sim_free(a);
  tu_sim_free(b);
  tu_sim_free(c);
}

static void test_split_hydrostatic(void **state) {
  (void)state;
  check_split("cases/hydrostatic.case", 30, 13);
}

static void test_split_dam_break(void **state) {
  (void)state;
  check_split("cases/dam_break.case", 30, 13);
}

/* Porosity is a function of position, not state: a porous scene restarts bit
 * for bit from positions alone (the layer crosses a free surface and walls). */
static void test_split_porous(void **state) {
  (void)state;
#if ISPH_WITH_POROUS
  check_split("cases/porous_layer_rest.case", 30, 13);
#endif
}

/* Restarting from an earlier frame, over an index and a series that go
 * further (and a series whose last line a crash cut short): rows after the
 * state are dropped, the numbering goes on after the frame kept. */
/* Without VTK the index names the frames' CSV (or binary) files: every file
 * it lists exists. */
static void test_index_names_written_files(void **state) {
  static const int formats[] = {ISPH_OUT_CSV, ISPH_OUT_BIN};
  int k;
  (void)state;
  for (k = 0; k < 2; k++) {
    isph_sim *s = load("cases/hydrostatic.case", 3);
    size_t bytes = isph_state_snapshot_bytes(s);
    void *backup = tu_alloc(bytes);
    isph_run_options o = options("idx", formats[k], backup, bytes);
    isph_error err;
    char name[FAKE_NAME_MAX];
    fake_port_reset();
    assert_int_equal(run(s, &o, &err), ISPH_OK);
    assert_non_null(fake_port_file_in("idx", "frames.csv"));
    last_listed("idx", 0, name, sizeof name);
    printf("  formats %d: frames.csv lists %s\n", formats[k], name);
    assert_non_null(fake_port_file(name));
    tu_free(backup);
    tu_sim_free(s);
  }
}

static void test_restart_over_longer_run(void **state) {
  isph_sim *a = load("cases/hydrostatic.case", 20), *b = load("cases/hydrostatic.case", 8);
  isph_sim *c = load("cases/hydrostatic.case", 20);
  isph_run_options o = options("d", ISPH_OUT_BIN, NULL, 0);
  isph_error err;
  const fake_file *series;
  uint64_t straight;
  (void)state;
  fake_port_reset();
  assert_int_equal(run(a, &o, &err), ISPH_OK); /* d: frames 0 and 20, series 1..20 */
  straight = isph_state_fingerprint(a);
  assert_int_equal(rs.nframes, 2);
  o.dir = "e";
  assert_int_equal(run(b, &o, &err), ISPH_OK); /* a state at step 8 (e/frame_000001.bin) */
  assert_int_equal(isph_state_read(c, "e/frame_000001.bin", &err), ISPH_OK);
  {
    /* a crash cut the last row of d/series.csv: "1,2,3" without a newline */
    const fake_file *f = fake_port_file_in("d", "series.csv");
    unsigned char *copy = malloc(f->len + 5);
    memcpy(copy, f->data, f->len);
    memcpy(copy + f->len, "1,2,3", 5);
    fake_port_put_file("d/series.csv", copy, f->len + 5);
    free(copy);
  }
  o.dir = "d";
  o.restart = 1;
  assert_int_equal(run(c, &o, &err), ISPH_OK);
  assert_true(isph_state_fingerprint(c) == straight);
  /* index: frame 0 (t = 0) kept, frame 1 (t at step 20) dropped, the state at step 8 written as frame 1,
   * then step 20 as frame 2 */
  assert_int_equal(rs.nframes, 3);
  assert_string_equal(rs.frame_file[1], "frame_000001.bin"); /* the index names the files written */
  assert_string_equal(rs.frame_file[2], "frame_000002.bin");
  assert_true(rs.frame_t[1] == b->t);
  series = fake_port_file_in("d", "series.csv");
  assert_int_equal(rows(series), 20); /* 1..8 copied, 9..20 new, the cut row gone */
  assert_non_null(fake_port_file_in("d", "series.csv.prev"));
  tu_sim_free(a);
  tu_sim_free(b);
  tu_sim_free(c);
}

/* A state image in memory, as isph_state_write writes it. */
static unsigned char *image(const isph_sim *s, size_t *len) {
  isph_error err;
  unsigned char *copy;
  const fake_file *f;
  assert_int_equal(isph_state_write(s, "img.bin", &err), ISPH_OK);
  f = fake_port_file("img.bin");
  assert_non_null(f);
  assert_int_equal(f->len, isph_state_bytes(s));
  copy = malloc(f->len);
  memcpy(copy, f->data, f->len);
  *len = f->len;
  return copy;
}

static isph_status read_variant(isph_sim *s, const unsigned char *img, size_t len, isph_error *err) {
  isph_status st;
  fake_port_put_file("variant.bin", img, len);
  st = isph_state_read(s, "variant.bin", err);
  if (st) printf("  refused: %s\n", err->message);
  return st;
}

/* Replace the little-endian bytes of a double at off. */
static void put_double(unsigned char *b, size_t off, double v) {
  uint64_t bits;
  int k;
  memcpy(&bits, &v, 8);
  for (k = 0; k < 8; k++) b[off + k] = (unsigned char)(bits >> (8 * k));
}

/* Bytes changed in a file: each is refused by its checksum, naming the file. */
static void test_damaged_states(void **state) {
  isph_sim *h = load("cases/hydrostatic.case", 5), *d = load("cases/dam_break.case", 5);
  size_t len, off_t_ = 8 + 4 * 5 + 8, off_x = off_t_ + 8 + sizeof(isph_real) + 8, off_m, off_kind;
  unsigned char *img, *bad;
  isph_error err;
  (void)state;
  fake_port_reset();
  assert_int_equal(tu_run_until(h, 0.003), 0);
  img = image(h, &len);
  bad = malloc(len + 1);
  /* the image itself reads back to the same fingerprint, its trailer is the fingerprint */
  assert_int_equal(read_variant(h, img, len, &err), ISPH_OK);
  assert_true(isph_state_image_hash(img, len) == isph_state_fingerprint(h));
  /* another case */
  assert_int_equal(read_variant(d, img, len, &err), ISPH_E_INPUT);
  assert_non_null(strstr(err.message, "particles"));
  /* truncated by one byte, and one byte too many */
  assert_int_equal(read_variant(h, img, len - 1, &err), ISPH_E_INPUT);
  assert_non_null(strstr(err.message, "truncated"));
  memcpy(bad, img, len);
  bad[len] = 0;
  assert_int_equal(read_variant(h, bad, len + 1, &err), ISPH_E_INPUT);
  assert_non_null(strstr(err.message, "longer"));
  /* not a state file, another version */
  memcpy(bad, img, len);
  bad[0] = 'X';
  assert_int_equal(read_variant(h, bad, len, &err), ISPH_E_INPUT);
  memcpy(bad, img, len);
  bad[8] = 99;
  assert_int_equal(read_variant(h, bad, len, &err), ISPH_E_INPUT);
  assert_non_null(strstr(err.message, "version"));
  /* a NaN time, a NaN position, one mass set to -5, a kind, a surface flag,
   * the checksum itself: each is a checksum mismatch naming the file */
  off_m = off_x + 6 * (size_t)h->n * sizeof(isph_real);
  off_kind = off_x + 7 * (size_t)h->n * sizeof(isph_real);
  {
    const size_t at[] = {off_t_, off_x + 8 * sizeof(isph_real), off_m + 100 * sizeof(isph_real), off_kind + 5,
                         off_kind + (size_t)h->n + 5, len - 1};
    int k;
    for (k = 0; k < 6; k++) {
      memcpy(bad, img, len);
      if (k == 0) put_double(bad, at[k], NAN);
      else if (k == 1 || k == 2) {
        isph_real v = k == 1 ? (isph_real)NAN : ISPH_R(-5.0);
        memcpy(bad + at[k], &v, sizeof v); /* the image is little-endian, as the host */
      } else bad[at[k]] ^= 3;
      assert_int_equal(read_variant(h, bad, len, &err), ISPH_E_INPUT);
      assert_non_null(strstr(err.message, "checksum mismatch"));
      assert_string_equal(err.file, "variant.bin");
    }
  }
  /* a missing file: the reason */
  assert_int_equal(isph_state_read(h, "no_such.bin", &err), ISPH_E_INPUT);
  assert_non_null(strstr(err.message, "No such file"));
  free(bad);
  free(img);
  tu_sim_free(h);
  tu_sim_free(d);
}

/* A state whose checksum is right but whose values no run can continue
 * from (written so by a program, or frame_failed.bin of a run without a copy
 * of the last good state): refused by the validation, naming the particle
 * and the value; isph_state_verify, without the case, finds what it can. */
static void test_invalid_values(void **state) {
  static const char *const want[] = {"mass -5 is not positive", "x nan is not finite",
                                     "outside the domain", "density 0 is not positive",
                                     "pressure inf is not finite", "surface flag", "kind"};
  isph_sim *h = load("cases/hydrostatic.case", 5);
  size_t bytes = isph_state_snapshot_bytes(h);
  void *good = tu_alloc(bytes);
  isph_error err;
  isph_state_info info;
  int k;
  (void)state;
  fake_port_reset();
  assert_int_equal(tu_run_until(h, 0.003), 0);
  isph_state_snapshot(h, good);
  assert_int_equal(isph_state_write(h, "good.bin", &err), ISPH_OK);
  assert_int_equal(isph_state_verify("good.bin", &info, &err), ISPH_OK);
  assert_int_equal(info.n, h->n);
  assert_int_equal(info.n_fluid, h->n_fluid);
  assert_int_equal(info.step, h->step);
  assert_true(info.t == h->t);
  assert_true(info.checksum == isph_state_fingerprint(h));
  assert_int_equal(info.bytes, isph_state_bytes(h));
  for (k = 0; k < 7; k++) {
    switch (k) {
    case 0: h->m[100] = -5; break;
    case 1: h->x[7] = (isph_real)NAN; break;
    case 2: h->y[9] = h->prm.domain[3] + 1; break;
    case 3: h->rho[h->n - 1] = 0; break;
    case 4: h->p[3] = (isph_real)INFINITY; break;
    case 5: h->surface[11] = 2; break;
    default: h->kind[0] = ISPH_KIND_WALL; break;
    }
    assert_int_equal(isph_state_write(h, "bad.bin", &err), ISPH_OK);
    isph_state_restore(h, good);
    if (k == 6) h->kind[0] = ISPH_KIND_FLUID;
    assert_int_equal(isph_state_read(h, "bad.bin", &err), ISPH_E_INPUT);
    printf("  refused: %s\n", err.message);
    if (!strstr(err.message, want[k])) fail_msg("'%s' lacks '%s'", err.message, want[k]);
    assert_string_equal(err.file, "bad.bin");
    /* alone, without the case: all but the domain */
    if (k == 2) assert_int_equal(isph_state_verify("bad.bin", &info, &err), ISPH_OK);
    else assert_int_equal(isph_state_verify("bad.bin", &info, &err), ISPH_E_INPUT);
    isph_state_restore(h, good);
  }
  tu_free(good);
  tu_sim_free(h);
}

/* The snapshot: restore gives back the fingerprint taken, after steps. */
static void test_snapshot_round_trip(void **state) {
  isph_sim *s = load("cases/dam_break.case", 5);
  size_t bytes = isph_state_snapshot_bytes(s);
  void *buf = tu_alloc(bytes);
  uint64_t before;
  (void)state;
  assert_int_equal(tu_run_until(s, 0.002), 0);
  before = isph_state_fingerprint(s);
  isph_state_snapshot(s, buf);
  assert_int_equal(tu_run_until(s, 0.01), 0);
  assert_true(isph_state_fingerprint(s) != before);
  isph_state_restore(s, buf);
  assert_true(isph_state_fingerprint(s) == before);
  /* size: the counts, the scalars, the stats, 7 n + 4 n_fluid reals and 2 n bytes */
  assert_int_equal(bytes, 2 * sizeof(int) + sizeof(double) + sizeof(long) + sizeof(isph_real) + sizeof(isph_stats) +
                              (7 * (size_t)s->n + 4 * (size_t)s->n_fluid) * sizeof(isph_real) + 2 * (size_t)s->n);
  tu_free(buf);
  tu_sim_free(s);
}

/* A write that fails part-way never leaves a truncated frame or index under
 * its final name: for failures at every point of a short run, each frame
 * .bin present is a whole state and frames.pvd is complete and lists only
 * frames whose .vtp is there. */
static void test_atomic_frames(void **state) {
  isph_sim *s = load("cases/poiseuille.case", 4);
  isph_run_options o = options("f", ISPH_OUT_BIN | ISPH_OUT_VTK | ISPH_OUT_CSV, NULL, 0);
  isph_error err;
  long total, cut;
  int k, checked = 0;
  (void)state;
  s->prm.output_every = 0;
  fake_port_reset();
  assert_int_equal(run(s, &o, &err), ISPH_OK);
  {
    int i;
    char name[32];
    total = 0;
    for (i = 0; i < 2; i++) {
      snprintf(name, sizeof name, "frame_%06d.bin", i);
      assert_non_null(fake_port_file_in("f", name));
    }
    total = (long)(fake_port_file_in("f", "series.csv")->len + 2 * (fake_port_file_in("f", "frame_000000.bin")->len +
                                                       fake_port_file_in("f", "frame_000000.vtp")->len +
                                                       fake_port_file_in("f", "frame_000000.csv")->len));
  }
  for (k = 1; k < 40; k++) {
    isph_sim *t = load("cases/poiseuille.case", 4);
    const fake_file *pvd, *bin;
    isph_status st;
    t->prm.output_every = 0;
    cut = total * k / 40;
    fake_port_reset();
    fake_port_fail_after(cut);
    st = isph_run(t, &o, &rs, &err);
    assert_int_equal(st, ISPH_E_IO);
    assert_non_null(strstr(err.message, "f/")); /* names the file */
    bin = fake_port_file_in("f", "frame_000001.bin");
    if (bin) assert_int_equal(bin->len, isph_state_bytes(t));
    bin = fake_port_file_in("f", "frame_000000.bin");
    if (bin) assert_int_equal(bin->len, isph_state_bytes(t));
    pvd = fake_port_file_in("f", "frames.pvd");
    if (pvd) {
      char *text = malloc(pvd->len + 1);
      memcpy(text, pvd->data, pvd->len);
      text[pvd->len] = '\0';
      assert_non_null(strstr(text, "</VTKFile>"));
      if (strstr(text, "frame_000001.vtp")) assert_non_null(fake_port_file_in("f", "frame_000001.vtp"));
      assert_non_null(fake_port_file_in("f", "frame_000000.vtp"));
      free(text);
      checked++;
    }
    tu_sim_free(t);
  }
  printf("  %d cut points over %ld bytes; %d left a frames.pvd, each complete\n", 39, total, checked);
  assert_true(checked > 0);
  fake_port_reset();
  tu_sim_free(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_split_hydrostatic),     cmocka_unit_test(test_split_dam_break),
      cmocka_unit_test(test_split_porous),
      cmocka_unit_test(test_restart_over_longer_run), cmocka_unit_test(test_damaged_states),
      cmocka_unit_test(test_invalid_values),
      cmocka_unit_test(test_index_names_written_files),
      cmocka_unit_test(test_snapshot_round_trip),   cmocka_unit_test(test_atomic_frames),
  };
  int rc = cmocka_run_group_tests(tests, NULL, NULL);
  fake_port_reset();
  return rc;
}
