/* The fake port every test links: a settable clock, sinks captured in memory
 * byte for byte, rename, append, exclusive create, sync, remove, failure
 * injection (a sink that fails after N bytes, opens that fail, a kill after
 * N bytes), process ids, sources read back in pieces, and a captured log. The
 * posix port is checked by .ci/run through the isph command instead. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fake_port.h"
#include "port.h"
#include "testutil.h"

static int setup(void **state) {
  (void)state;
  fake_port_reset();
  return 0;
}

/* binary test data: the top byte of each draw */
static uint64_t rng = 2463534242u;
static unsigned char next_byte(void) { return (unsigned char)(tu_rng(&rng) >> 56); }

static void check_file(const char *name, const void *want, size_t len) {
  const fake_file *f = fake_port_file(name);
  if (!f) {
    print_error("no captured file \"%s\"\n", name);
    fail();
  }
  if (f->len != len) {
    print_error("file \"%s\": %lu bytes, want %lu\n", name, (unsigned long)f->len, (unsigned long)len);
    fail();
  }
  if (len) assert_memory_equal(f->data, want, len);
}

static int write_text(isph_sink *s, const char *text) {
  return isph_port_sink_write(s, text, strlen(text));
}

/* ---- clock --------------------------------------------------------------- */

static void test_clock(void **state) {
  (void)state;
  assert_true(isph_port_clock() == 0.0);
  fake_port_set_clock(12.5);
  assert_true(isph_port_clock() == 12.5); /* exact: the value is stored, not measured */
  assert_true(isph_port_clock() == 12.5); /* and does not run on by itself */
  fake_port_set_clock(1e9 + 0.25);
  assert_true(isph_port_clock() == 1e9 + 0.25);
  fake_port_reset();
  assert_true(isph_port_clock() == 0.0);
}

/* ---- sinks --------------------------------------------------------------- */

static void test_sink_capture(void **state) {
  static const unsigned char binary[] = {0, 1, 0xff, 0, '\n', 0x80, 0};
  isph_sink s;
  const fake_file *f;
  (void)state;
  assert_null(fake_port_file("a.txt"));
  assert_int_equal(isph_port_sink_open(&s, "a.txt"), 0);
  assert_non_null(s.handle);
  assert_int_equal(s.failed, 0);
  f = fake_port_file("a.txt");
  assert_non_null(f);
  assert_int_equal(f->open, 1);
  assert_int_equal(write_text(&s, "hello "), 0);
  assert_int_equal(isph_port_sink_write(&s, "", 0), 0);
  assert_int_equal(write_text(&s, "world\n"), 0);
  assert_int_equal(isph_port_sink_write(&s, binary, sizeof binary), 0); /* NULs and high bytes too */
  assert_int_equal(isph_port_sink_close(&s), 0);
  assert_null(s.handle);
  f = fake_port_file("a.txt");
  assert_int_equal(f->open, 0);
  assert_int_equal(f->len, 12 + sizeof binary);
  assert_memory_equal(f->data, "hello world\n", 12);
  assert_memory_equal(f->data + 12, binary, sizeof binary);

  /* reopening truncates */
  assert_int_equal(isph_port_sink_open(&s, "a.txt"), 0);
  assert_int_equal(write_text(&s, "x"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  check_file("a.txt", "x", 1);

  /* an empty file exists, with no bytes */
  assert_int_equal(isph_port_sink_open(&s, "empty"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  check_file("empty", "", 0);

  /* a closed sink takes nothing */
  assert_int_equal(write_text(&s, "late"), -1);
  assert_int_equal(isph_port_sink_close(&s), -1);
  check_file("a.txt", "x", 1);
}

static void test_sink_large_and_interleaved(void **state) {
  enum { BIG = 300000 };
  unsigned char *want = malloc(BIG);
  isph_sink a, b;
  char dots[64];
  size_t off = 0, piece = 1, npieces = 0;
  int i;
  (void)state;
  assert_non_null(want);
  for (i = 0; i < BIG; i++) want[i] = next_byte();
  assert_int_equal(isph_port_sink_open(&a, "big.bin"), 0);
  assert_int_equal(isph_port_sink_open(&b, "small.txt"), 0);
  /* pieces of growing size, with the other sink written between them */
  while (off < BIG) {
    size_t n = piece < BIG - off ? piece : BIG - off;
    assert_int_equal(isph_port_sink_write(&a, want + off, n), 0);
    assert_int_equal(write_text(&b, "."), 0);
    off += n;
    piece = piece * 3 + 1;
    dots[npieces++] = '.';
    assert_true(npieces < sizeof dots);
  }
  assert_int_equal(isph_port_sink_close(&b), 0);
  assert_int_equal(isph_port_sink_close(&a), 0);
  check_file("big.bin", want, BIG);
  assert_true(npieces > 5);
  check_file("small.txt", dots, npieces); /* one '.' per piece of big.bin */
  free(want);
}

static void test_rename(void **state) {
  isph_sink s;
  (void)state;
  assert_int_equal(isph_port_sink_open(&s, "frames.pvd.tmp"), 0);
  assert_int_equal(write_text(&s, "version 1"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  assert_int_equal(isph_port_rename("frames.pvd.tmp", "frames.pvd"), 0);
  assert_null(fake_port_file("frames.pvd.tmp"));
  check_file("frames.pvd", "version 1", 9);

  /* rename replaces an existing file */
  assert_int_equal(isph_port_sink_open(&s, "frames.pvd.tmp"), 0);
  assert_int_equal(write_text(&s, "version 2, longer"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  assert_int_equal(isph_port_rename("frames.pvd.tmp", "frames.pvd"), 0);
  assert_null(fake_port_file("frames.pvd.tmp"));
  check_file("frames.pvd", "version 2, longer", 17);

  /* renaming what does not exist fails and changes nothing */
  assert_int_equal(isph_port_rename("missing", "frames.pvd"), -1);
  check_file("frames.pvd", "version 2, longer", 17);
}

/* Append continues a file (or makes one); create refuses a name that
 * exists (1) without touching it; sync is counted; remove forgets a file
 * and fails, with a reason, when there is none. */
static void test_append_create_sync_remove(void **state) {
  isph_sink s;
  (void)state;
  assert_int_equal(isph_port_sink_append(&s, "series.csv"), 0); /* missing: made */
  assert_int_equal(write_text(&s, "t,dt\n"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  assert_int_equal(isph_port_sink_append(&s, "series.csv"), 0);
  assert_int_equal(write_text(&s, "1,2\n"), 0);
  assert_int_equal(isph_port_sink_sync(&s), 0);
  assert_int_equal(isph_port_sink_sync(&s), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  check_file("series.csv", "t,dt\n1,2\n", 9);
  assert_int_equal(fake_port_syncs("series.csv"), 2);
  assert_int_equal(isph_port_sink_create(&s, "lock"), 0);
  assert_int_equal(write_text(&s, "pid 7"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  assert_int_equal(isph_port_sink_create(&s, "lock"), 1);
  assert_null(s.handle);
  check_file("lock", "pid 7", 5);
  assert_int_equal(isph_port_remove("lock"), 0);
  assert_null(fake_port_file("lock"));
  assert_int_equal(isph_port_remove("lock"), -1);
  assert_string_equal(isph_port_error_text(), "No such file or directory");
  assert_int_equal(isph_port_sink_create(&s, "lock"), 0); /* free again */
  assert_int_equal(isph_port_sink_close(&s), 0);
}

static void test_processes(void **state) {
  (void)state;
  assert_true(isph_port_process_id() > 0);
  assert_int_equal(isph_port_process_alive(isph_port_process_id()), 1);
  assert_int_equal(isph_port_process_alive(4242), 0);
  fake_port_set_alive(4242, 1);
  assert_int_equal(isph_port_process_alive(4242), 1);
  fake_port_set_alive(4242, 0);
  assert_int_equal(isph_port_process_alive(4242), 0);
  fake_port_set_pid(77);
  assert_int_equal(isph_port_process_id(), 77);
  assert_int_equal(isph_port_process_alive(77), 1);
}

/* The kill: the write that crosses the point keeps the bytes up to it; then
 * everything reports success and changes nothing; back to life after. */
static void test_crash_after(void **state) {
  isph_sink s;
  (void)state;
  assert_int_equal(isph_port_sink_open(&s, "a"), 0);
  assert_int_equal(write_text(&s, "0123"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  fake_port_crash_after(6);
  assert_int_equal(isph_port_sink_open(&s, "b"), 0);
  assert_int_equal(write_text(&s, "abcd"), 0);
  assert_int_equal(fake_port_killed(), 0);
  assert_int_equal(write_text(&s, "efgh"), 0); /* crosses byte 6: "ef" kept */
  assert_int_equal(fake_port_killed(), 1);
  assert_int_equal(write_text(&s, "ijkl"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  check_file("b", "abcdef", 6);
  assert_int_equal(isph_port_rename("b", "a"), 0);
  assert_int_equal(isph_port_remove("a"), 0);
  assert_int_equal(isph_port_sink_open(&s, "a"), 0);
  assert_int_equal(write_text(&s, "new"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  check_file("a", "0123", 4);
  check_file("b", "abcdef", 6);
  assert_int_equal(fake_port_bytes_written(), 10);
  fake_port_crash_after(-1);
  assert_int_equal(fake_port_killed(), 0);
  assert_int_equal(isph_port_remove("a"), 0);
  assert_null(fake_port_file("a"));
}

/* ---- failure injection --------------------------------------------------- */

static void test_fail_after(void **state) {
  isph_sink s;
  (void)state;
  fake_port_fail_after(10);
  assert_int_equal(isph_port_sink_open(&s, "full.csv"), 0);
  assert_int_equal(write_text(&s, "123456"), 0);
  assert_int_equal(write_text(&s, "7890"), 0); /* exactly 10: still accepted */
  assert_int_equal(s.failed, 0);
  assert_int_equal(write_text(&s, "X"), -1); /* the 11th byte is refused */
  assert_int_equal(s.failed, 1);
  /* the failure sticks, even for writes that would fit */
  assert_int_equal(isph_port_sink_write(&s, "", 0), -1);
  /* and close reports it */
  assert_int_equal(isph_port_sink_close(&s), -1);
  check_file("full.csv", "1234567890", 10);

  /* the budget counts every file: a second sink has nothing left */
  assert_int_equal(isph_port_sink_open(&s, "other.csv"), 0);
  assert_int_equal(write_text(&s, "a"), -1);
  assert_int_equal(isph_port_sink_close(&s), -1);
  check_file("other.csv", "", 0);

  /* -1: never fail again */
  fake_port_fail_after(-1);
  assert_int_equal(isph_port_sink_open(&s, "other.csv"), 0);
  assert_int_equal(write_text(&s, "abc"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  check_file("other.csv", "abc", 3);

  /* a write bigger than the whole budget is refused whole, not cut */
  fake_port_reset();
  fake_port_fail_after(4);
  assert_int_equal(isph_port_sink_open(&s, "cut"), 0);
  assert_int_equal(write_text(&s, "12345"), -1);
  assert_int_equal(isph_port_sink_close(&s), -1);
  check_file("cut", "", 0);
}

static void test_fail_open(void **state) {
  isph_sink s;
  (void)state;
  fake_port_fail_open(1);
  assert_int_equal(isph_port_sink_open(&s, "out/frame_000000.csv"), -1);
  assert_null(s.handle);
  assert_int_equal(write_text(&s, "data"), -1);
  assert_int_equal(isph_port_sink_close(&s), -1);
  assert_null(fake_port_file("out/frame_000000.csv"));
  /* opens keep failing until cleared */
  assert_int_equal(isph_port_sink_open(&s, "other"), -1);
  fake_port_fail_open(0);
  assert_int_equal(isph_port_sink_open(&s, "out/frame_000000.csv"), 0);
  assert_int_equal(write_text(&s, "data"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  check_file("out/frame_000000.csv", "data", 4);
}

/* More distinct files than the fake keeps: opening one more fails cleanly
 * (-1), it does not write past its table. */
static void test_file_table_full(void **state) {
  char name[32];
  isph_sink s;
  int i;
  (void)state;
  for (i = 0; i < FAKE_MAX_FILES; i++) {
    sprintf(name, "f%03d", i);
    assert_int_equal(isph_port_sink_open(&s, name), 0);
    assert_int_equal(write_text(&s, name), 0);
    assert_int_equal(isph_port_sink_close(&s), 0);
  }
  assert_int_equal(isph_port_sink_open(&s, "one too many"), -1);
  /* an existing name still opens */
  assert_int_equal(isph_port_sink_open(&s, "f000"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  check_file("f063", "f063", 4);
}

/* ---- sources ------------------------------------------------------------- */

/* Read a whole source in pieces of `piece` bytes; returns the bytes read. */
static size_t read_all(const char *name, unsigned char *out, size_t cap, size_t piece) {
  isph_source src;
  size_t got = 0;
  long n;
  assert_int_equal(isph_port_source_open(&src, name), 0);
  assert_non_null(src.handle);
  for (;;) {
    size_t ask = piece < cap - got ? piece : cap - got;
    n = isph_port_source_read(&src, out + got, ask);
    assert_true(n >= 0 && (size_t)n <= ask);
    if (n == 0) break;
    got += (size_t)n;
  }
  /* at the end, reads keep returning 0 */
  assert_int_equal(isph_port_source_read(&src, out, 1), 0);
  isph_port_source_close(&src);
  assert_null(src.handle);
  return got;
}

static void test_sources(void **state) {
  enum { LEN = 1000 };
  static const size_t pieces[] = {1, 7, 64, 999, 1000, 4096};
  unsigned char data[LEN], back[LEN + 16];
  size_t i;
  isph_source a, b;
  unsigned char c;
  (void)state;
  for (i = 0; i < LEN; i++) data[i] = next_byte();
  fake_port_put_file("cases/x.case", data, LEN);
  for (i = 0; i < sizeof pieces / sizeof pieces[0]; i++) {
    memset(back, 0, sizeof back);
    assert_int_equal(read_all("cases/x.case", back, sizeof back, pieces[i]), LEN);
    assert_memory_equal(back, data, LEN);
  }

  /* the content was copied: changing the caller's bytes changes nothing */
  data[0] ^= 0xff;
  assert_int_equal(read_all("cases/x.case", back, sizeof back, 10), LEN);
  assert_true(back[0] == (unsigned char)(data[0] ^ 0xff));

  /* two sources on one file read independently */
  assert_int_equal(isph_port_source_open(&a, "cases/x.case"), 0);
  assert_int_equal(isph_port_source_open(&b, "cases/x.case"), 0);
  assert_int_equal(isph_port_source_read(&a, back, 10), 10);
  assert_int_equal(isph_port_source_read(&b, &c, 1), 1);
  assert_true(c == back[0]);
  isph_port_source_close(&a);
  isph_port_source_close(&b);

  /* put again: the new content replaces the old */
  fake_port_put_file("cases/x.case", "short", 5);
  assert_int_equal(read_all("cases/x.case", back, sizeof back, 3), 5);
  assert_memory_equal(back, "short", 5);

  /* an empty file reads 0 at once */
  fake_port_put_file("empty.case", "", 0);
  assert_int_equal(read_all("empty.case", back, sizeof back, 8), 0);

  /* a missing file does not open; a closed source reads -1 */
  assert_int_equal(isph_port_source_open(&a, "missing.case"), -1);
  assert_null(a.handle);
  assert_int_equal(isph_port_source_read(&a, back, 4), -1);
  isph_port_source_close(&a); /* closing twice is harmless */
}

/* What a sink wrote, a source reads back (restart frames go this way). */
static void test_sink_then_source(void **state) {
  unsigned char back[64];
  isph_sink s;
  (void)state;
  assert_int_equal(isph_port_sink_open(&s, "frame.bin"), 0);
  assert_int_equal(write_text(&s, "ISPH frame"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  assert_int_equal(read_all("frame.bin", back, sizeof back, 4), 10);
  assert_memory_equal(back, "ISPH frame", 10);
}

/* ---- log and formatting -------------------------------------------------- */

static void test_log(void **state) {
  (void)state;
  assert_string_equal(fake_port_log_text(), "");
  isph_port_log(ISPH_LOG_INFO, "case dam_break: 4000 particles");
  isph_port_log(ISPH_LOG_ERROR, "isph:cases/x.case:3: unknown key 'x'");
  isph_port_log(ISPH_LOG_PROGRESS, "step 10");
  assert_string_equal(fake_port_log_text(),
                      "case dam_break: 4000 particles\nisph:cases/x.case:3: unknown key 'x'\nstep 10\n");
  assert_int_equal(isph_port_log_is_terminal(), 0); /* so no \r progress in tests */
  fake_port_reset();
  assert_string_equal(fake_port_log_text(), "");
}

/* A log far beyond its buffer keeps what fit, whole lines only. */
static void test_log_overflow(void **state) {
  char line[101];
  const char *text;
  size_t len;
  int i;
  (void)state;
  memset(line, 'L', 100);
  line[100] = '\0';
  for (i = 0; i < 2000; i++) isph_port_log(ISPH_LOG_INFO, line); /* 202 kB against a smaller buffer */
  text = fake_port_log_text();
  len = strlen(text);
  assert_true(len > 0);
  assert_int_equal(len % 101, 0);
  assert_true(text[len - 1] == '\n');
}

static int format(char *buf, size_t n, const char *fmt, ...) {
  va_list ap;
  int r;
  va_start(ap, fmt);
  r = isph_port_vformat(buf, n, fmt, ap);
  va_end(ap);
  return r;
}

static void test_vformat(void **state) {
  char buf[16];
  (void)state;
  assert_int_equal(format(buf, sizeof buf, "%d %s %.3f", 42, "ok", 0.5), 11);
  assert_string_equal(buf, "42 ok 0.500");
  /* vsnprintf semantics: cut, terminated, returns the full length */
  assert_int_equal(format(buf, 8, "%s", "0123456789abcdef"), 16);
  assert_string_equal(buf, "0123456");
  assert_int_equal(format(buf, sizeof buf, "%g", 1e-5), 5);
  assert_string_equal(buf, "1e-05"); /* '.' and C formatting, whatever the locale */
  assert_int_equal(format(buf, sizeof buf, "%.1f", 2.5), 3);
  assert_string_equal(buf, "2.5");
}

static void test_reset(void **state) {
  isph_sink s;
  (void)state;
  assert_int_equal(isph_port_sink_open(&s, "keep"), 0);
  assert_int_equal(write_text(&s, "bytes"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  fake_port_put_file("src", "abc", 3);
  isph_port_log(ISPH_LOG_WARN, "w");
  fake_port_set_clock(3);
  fake_port_fail_after(0);
  fake_port_fail_open(1);
  fake_port_reset();
  assert_null(fake_port_file("keep"));
  assert_null(fake_port_file("src"));
  assert_string_equal(fake_port_log_text(), "");
  assert_true(isph_port_clock() == 0.0);
  /* no failures left over */
  assert_int_equal(isph_port_sink_open(&s, "new"), 0);
  assert_int_equal(write_text(&s, "fine"), 0);
  assert_int_equal(isph_port_sink_close(&s), 0);
  check_file("new", "fine", 4);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup(test_clock, setup),
      cmocka_unit_test_setup(test_sink_capture, setup),
      cmocka_unit_test_setup(test_sink_large_and_interleaved, setup),
      cmocka_unit_test_setup(test_rename, setup),
      cmocka_unit_test_setup(test_append_create_sync_remove, setup),
      cmocka_unit_test_setup(test_processes, setup),
      cmocka_unit_test_setup(test_crash_after, setup),
      cmocka_unit_test_setup(test_fail_after, setup),
      cmocka_unit_test_setup(test_fail_open, setup),
      cmocka_unit_test_setup(test_file_table_full, setup),
      cmocka_unit_test_setup(test_sources, setup),
      cmocka_unit_test_setup(test_sink_then_source, setup),
      cmocka_unit_test_setup(test_log, setup),
      cmocka_unit_test_setup(test_log_overflow, setup),
      cmocka_unit_test_setup(test_vformat, setup),
      cmocka_unit_test_setup(test_reset, setup),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
