/* The arena and the error record: carving is aligned, zero-filled and stays
 * inside the buffer; the counting arena (NULL buffer) gives exactly the bytes
 * the real carving then uses; every overflow is a status with a message that
 * names the pool, the need, what is left, the capacity and the key. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "arena.h"
#include "isph/status.h"
#include "testutil.h"

#define FILL 0xA5   /* what a buffer holds before carving (so zero-fill shows) */
#define CANARY 0x5A /* what lies after the end of a buffer */
#define CANARY_BYTES 64

/* A heap block with an ISPH_ALIGN-aligned start (malloc's own alignment may
 * be smaller when ISPH_ALIGN is raised), `bytes` long, then CANARY_BYTES of
 * canary. */
typedef struct block {
  unsigned char *raw, *buf;
  size_t bytes;
} block;

static block block_new(size_t bytes) {
  block b;
  uintptr_t p;
  b.raw = malloc(bytes + CANARY_BYTES + ISPH_ALIGN);
  assert_non_null(b.raw);
  p = ((uintptr_t)b.raw + (uintptr_t)(ISPH_ALIGN - 1)) & ~(uintptr_t)(ISPH_ALIGN - 1);
  b.buf = (unsigned char *)p;
  b.bytes = bytes;
  memset(b.buf, FILL, bytes);
  memset(b.buf + bytes, CANARY, CANARY_BYTES);
  return b;
}

static void check_canary(const block *b) {
  size_t i;
  for (i = 0; i < CANARY_BYTES; i++)
    if (b->buf[b->bytes + i] != CANARY) {
      print_error("byte %lu past the end of a %lu-byte buffer was written (0x%02x)\n", (unsigned long)i,
                  (unsigned long)b->bytes, b->buf[b->bytes + i]);
      fail();
    }
}

/* 1 when the decimal number v appears in s as a whole number (not as part of
 * a longer digit run). */
static int has_number(const char *s, unsigned long v) {
  while (*s) {
    if (*s >= '0' && *s <= '9') {
      char *end;
      unsigned long x = strtoul(s, &end, 10);
      if (x == v) return 1;
      s = end;
    } else {
      s++;
    }
  }
  return 0;
}

static void check_has(const char *message, const char *text) {
  if (!strstr(message, text)) {
    print_error("message \"%s\" lacks \"%s\"\n", message, text);
    fail();
  }
}

static void check_has_number(const char *message, unsigned long v, const char *what) {
  if (!has_number(message, v)) {
    print_error("message \"%s\" lacks the %s %lu\n", message, what, v);
    fail();
  }
}

static int aligned(const void *p) {
  return ((uintptr_t)p & (uintptr_t)(ISPH_ALIGN - 1)) == 0;
}

/* A fixed, platform-independent take sequence: the top 32 bits of each draw. */
static uint64_t rng_state = 2463534242u;
static uint32_t next_u32(void) { return (uint32_t)(tu_rng(&rng_state) >> 32); }

/* A mixed sequence of takes: element sizes of every kind the solver carves
 * plus odd ones, counts from 0 up, so pieces need rounding. The last take is
 * never empty, so a buffer one byte short fails exactly there. */
#define NTAKES 200
typedef struct take {
  size_t count, size;
} take;
static take takes[NTAKES];

static void make_takes(void) {
  static const size_t sizes[] = {1, 2, 3, 4, 8, 12, sizeof(int), sizeof(long), sizeof(double),
                                 sizeof(float), sizeof(void *)};
  int i;
  rng_state = 2463534242u;
  for (i = 0; i < NTAKES; i++) {
    takes[i].size = sizes[next_u32() % (sizeof sizes / sizeof sizes[0])];
    takes[i].count = next_u32() % 700;
  }
  takes[NTAKES - 1].count = 5;
  takes[NTAKES - 1].size = 3;
}

/* ---- round and init ------------------------------------------------------ */

static void test_round(void **state) {
  (void)state;
  assert_true(ISPH_ALIGN >= 1 && (ISPH_ALIGN & (ISPH_ALIGN - 1)) == 0);
  assert_int_equal(isph_arena_round(0), 0);
  assert_int_equal(isph_arena_round(1), ISPH_ALIGN);
  assert_int_equal(isph_arena_round(ISPH_ALIGN), ISPH_ALIGN);
  assert_int_equal(isph_arena_round(ISPH_ALIGN + 1), 2 * ISPH_ALIGN);
  assert_int_equal(isph_arena_round(7 * ISPH_ALIGN - 1), 7 * ISPH_ALIGN);
}

static void test_misaligned_buffer(void **state) {
#if ISPH_ALIGN > 1
  block b = block_new(4 * ISPH_ALIGN);
  isph_arena a;
  isph_error err;
  (void)state;
  isph_error_clear(&err);
  assert_int_equal(isph_arena_init(&a, b.buf + 1, 3 * ISPH_ALIGN, &err), ISPH_E_ARG);
  assert_int_equal(err.code, ISPH_E_ARG);
  check_has(err.message, "ISPH_ALIGN");
  check_has_number(err.message, ISPH_ALIGN, "alignment");
  /* a NULL error record is tolerated */
  assert_int_equal(isph_arena_init(&a, b.buf + ISPH_ALIGN / 2, ISPH_ALIGN, NULL), ISPH_E_ARG);
  /* the aligned start of the same block is fine */
  assert_int_equal(isph_arena_init(&a, b.buf, 4 * ISPH_ALIGN, &err), ISPH_OK);
  free(b.raw);
#else
  (void)state;
  skip(); /* every address is aligned to 1 byte */
#endif
}

/* ---- carving ------------------------------------------------------------- */

static void test_aligned_zeroed_in_order(void **state) {
  static const size_t counts[] = {1, 3, 0, 17, 5, 1, 64, 9};
  static const size_t sizes[] = {1, 1, 8, 8, 3, 2, 4, 7};
  enum { N = sizeof counts / sizeof counts[0] };
  size_t total = 0, off = 0, i, k;
  block b;
  isph_arena a;
  isph_error err;
  void *p[N];
  (void)state;
  for (i = 0; i < N; i++) total += isph_arena_round(counts[i] * sizes[i]);
  b = block_new(total);
  assert_int_equal(isph_arena_init(&a, b.buf, total, &err), ISPH_OK);
  for (i = 0; i < N; i++) {
    const unsigned char *q;
    assert_int_equal(isph_arena_take(&a, &p[i], counts[i], sizes[i], "piece", "KEY", &err), ISPH_OK);
    assert_true(aligned(p[i]));
    /* pieces follow each other, each rounded up to ISPH_ALIGN */
    assert_ptr_equal(p[i], b.buf + off);
    off += isph_arena_round(counts[i] * sizes[i]);
    assert_int_equal(a.used, off);
    /* zero-filled: the piece and its rounding padding */
    q = (const unsigned char *)p[i];
    for (k = 0; k < isph_arena_round(counts[i] * sizes[i]); k++)
      if (q[k] != 0) {
        print_error("piece %lu byte %lu is 0x%02x, want 0\n", (unsigned long)i, (unsigned long)k, q[k]);
        fail();
      }
  }
  assert_int_equal(a.used, total);
  check_canary(&b);
  free(b.raw);
}


/* Run the take sequence on arena a; returns the index of the first failing
 * take (NTAKES when all succeed) and leaves its status in *st. */
static int run_takes(isph_arena *a, void **ptrs, isph_status *st, isph_error *err) {
  int i;
  char what[32];
  for (i = 0; i < NTAKES; i++) {
    sprintf(what, "pool %d", i);
    *st = isph_arena_take(a, &ptrs[i], takes[i].count, takes[i].size, what, "ISPH_TEST_KEY", err);
    if (*st != ISPH_OK) return i;
  }
  return NTAKES;
}

static void test_count_is_exact(void **state) {
  isph_arena a;
  isph_error err;
  isph_status st;
  void *ptrs[NTAKES];
  static isph_arena_record records[NTAKES];
  size_t need = 0, expect = 0, recorded = 0;
  int i;
  block b;
  (void)state;
  make_takes();
  for (i = 0; i < NTAKES; i++) expect += isph_arena_round(takes[i].count * takes[i].size);

  /* counting arena: no memory, pointers NULL, used grows by the rounded pieces */
  assert_int_equal(isph_arena_init(&a, NULL, 12345, &err), ISPH_OK);
  assert_null(a.base);
  a.records = records;
  a.max_records = NTAKES;
  a.group = 7;
  assert_int_equal(run_takes(&a, ptrs, &st, &err), NTAKES);
  for (i = 0; i < NTAKES; i++) assert_null(ptrs[i]);
  need = a.used;
  assert_int_equal(need, expect);
  /* the ledger recorded every piece with its rounded size and the group */
  assert_int_equal(a.nrecords, NTAKES);
  for (i = 0; i < NTAKES; i++) {
    assert_int_equal(records[i].bytes, isph_arena_round(takes[i].count * takes[i].size));
    assert_int_equal(records[i].group, 7);
    recorded += records[i].bytes;
  }
  assert_int_equal(recorded, need);
  /* a full ledger is a capacity error, not a piece left out */
  assert_int_equal(isph_arena_take(&a, &ptrs[0], 1, 8, "one more", "KEY", &err), ISPH_E_CAPACITY);
  assert_non_null(strstr(err.message, "ISPH_PLAN_MAX"));

  /* a real arena of exactly that size: every take fits, nothing is left */
  b = block_new(need);
  assert_int_equal(isph_arena_init(&a, b.buf, need, &err), ISPH_OK);
  assert_int_equal(run_takes(&a, ptrs, &st, &err), NTAKES);
  assert_int_equal(a.used, need);
  for (i = 0; i < NTAKES; i++) {
    assert_non_null(ptrs[i]);
    assert_true(aligned(ptrs[i]));
    assert_true((unsigned char *)ptrs[i] + takes[i].count * takes[i].size <= b.buf + need);
  }
  check_canary(&b);
  free(b.raw);

  /* one byte short: only the last take fails, and writes nothing */
  b = block_new(need - 1);
  assert_int_equal(isph_arena_init(&a, b.buf, need - 1, &err), ISPH_OK);
  isph_error_clear(&err);
  assert_int_equal(run_takes(&a, ptrs, &st, &err), NTAKES - 1);
  assert_int_equal(st, ISPH_E_CAPACITY);
  assert_int_equal(err.code, ISPH_E_CAPACITY);
  assert_null(ptrs[NTAKES - 1]);
  assert_int_equal(a.used, need - isph_arena_round(takes[NTAKES - 1].count * takes[NTAKES - 1].size));
  check_has(err.message, "pool 199");
  check_has(err.message, "ISPH_TEST_KEY");
  check_canary(&b);
  free(b.raw);
}

/* The overflow message names the pool, the need, what is left, the capacity
 * and the key; sizes are multiples of ISPH_ALIGN so no rounding hides them. */
static void test_overflow_message(void **state) {
  const size_t cap = 32 * ISPH_ALIGN, first = 8 * ISPH_ALIGN, need = 40 * ISPH_ALIGN;
  block b = block_new(cap);
  isph_arena a;
  isph_error err;
  void *p, *q = &p;
  (void)state;
  assert_int_equal(isph_arena_init(&a, b.buf, cap, &err), ISPH_OK);
  assert_int_equal(isph_arena_take(&a, &p, first, 1, "warm-up", "K0", &err), ISPH_OK);
  isph_error_clear(&err);
  assert_int_equal(isph_arena_take(&a, &q, need / 8, 8, "neighbour pool", "capacity.neighbours", &err),
                   ISPH_E_CAPACITY);
  assert_null(q);
  assert_int_equal(err.code, ISPH_E_CAPACITY);
  check_has(err.message, "neighbour pool");
  check_has(err.message, "capacity.neighbours");
  check_has_number(err.message, (unsigned long)need, "need");
  check_has_number(err.message, (unsigned long)(cap - first), "bytes left");
  check_has_number(err.message, (unsigned long)cap, "capacity");
  /* a failed take leaves the arena as it was: what still fits still fits */
  assert_int_equal(a.used, first);
  assert_int_equal(isph_arena_take(&a, &p, cap - first, 1, "rest", "K1", &err), ISPH_OK);
  assert_ptr_equal(p, b.buf + first);
  assert_int_equal(a.used, cap);
  /* full: even one byte fails; with a NULL error record, only the status */
  assert_int_equal(isph_arena_take(&a, &p, 1, 1, "one more", "K2", NULL), ISPH_E_CAPACITY);
  assert_null(p);
  /* an empty piece still fits in a full arena */
  assert_int_equal(isph_arena_take(&a, &p, 0, 8, "empty", "K3", &err), ISPH_OK);
  assert_int_equal(a.used, cap);
  check_canary(&b);
  free(b.raw);
}

/* count * size past SIZE_MAX is caught before any multiplication wraps, in a
 * counting arena as well as a real one. */
static void test_product_overflow(void **state) {
  const size_t max = (size_t)-1;
  block b = block_new(4 * ISPH_ALIGN);
  isph_arena a, c;
  isph_error err;
  void *p = &p;
  (void)state;
  assert_int_equal(isph_arena_init(&a, b.buf, 4 * ISPH_ALIGN, &err), ISPH_OK);
  assert_int_equal(isph_arena_init(&c, NULL, 0, &err), ISPH_OK);

  isph_error_clear(&err);
  assert_int_equal(isph_arena_take(&a, &p, max / 2 + 1, 2, "matrix values", "ISPH_MAX_PARTICLES", &err),
                   ISPH_E_CAPACITY);
  assert_null(p);
  assert_int_equal(err.code, ISPH_E_CAPACITY);
  check_has(err.message, "matrix values");
  check_has(err.message, "ISPH_MAX_PARTICLES");
  assert_int_equal(a.used, 0);

  isph_error_clear(&err);
  assert_int_equal(isph_arena_take(&c, &p, max / 8 + 1, 8, "cell starts", "domain", &err),
                   ISPH_E_CAPACITY);
  check_has(err.message, "cell starts");
  check_has(err.message, "domain");
  assert_int_equal(c.used, 0);

  /* a product that fits size_t but not once rounded up to ISPH_ALIGN */
  assert_int_equal(isph_arena_take(&c, &p, max, 1, "bytes", "K", NULL), ISPH_E_CAPACITY);
  assert_int_equal(c.used, 0);
  assert_int_equal(isph_arena_take(&c, &p, 3, max / 2, "halves", "K", &err), ISPH_E_CAPACITY);
  assert_int_equal(c.used, 0);
  check_canary(&b);
  free(b.raw);
}

/* The counting arena's total must not wrap around either: a size query of a
 * scene bigger than size_t (4 GiB on 32-bit targets, e.g. armhf) must fail
 * rather than report a small, wrong number. */
static void test_count_total_overflow(void **state) {
  const size_t half = ((size_t)-1 / 2) & ~(size_t)(ISPH_ALIGN - 1);
  isph_arena c;
  isph_error err;
  isph_status st;
  void *p;
  (void)state;
  assert_int_equal(isph_arena_init(&c, NULL, 0, &err), ISPH_OK);
  assert_int_equal(isph_arena_take(&c, &p, half, 1, "first half", "K", &err), ISPH_OK);
  assert_int_equal(isph_arena_take(&c, &p, half, 1, "second half", "K", &err), ISPH_OK);
  assert_int_equal(c.used, 2 * half);
  isph_error_clear(&err);
  st = isph_arena_take(&c, &p, 4, ISPH_ALIGN, "the straw", "capacity.neighbours", &err);
  if (st != ISPH_E_CAPACITY) {
    print_error("counting arena total wrapped: status %d, used %lu after %lu + %lu + %lu bytes\n", st,
                (unsigned long)c.used, (unsigned long)half, (unsigned long)half,
                (unsigned long)(4 * ISPH_ALIGN));
    fail();
  }
  check_has(err.message, "the straw");
  check_has(err.message, "capacity.neighbours");
  assert_int_equal(c.used, 2 * half);
}

/* ---- the error record ---------------------------------------------------- */

static void test_error_set(void **state) {
  isph_error err;
  (void)state;
  memset(&err, 0x7f, sizeof err);
  isph_error_clear(&err);
  assert_int_equal(err.code, ISPH_OK);
  assert_string_equal(err.message, "");
  assert_string_equal(err.file, "");
  assert_int_equal(err.line, 0);

  assert_int_equal(isph_error_set(&err, ISPH_E_CAPACITY, "particle pool full: need %d > capacity %d (raise %s)",
                                  12001, 12000, "ISPH_MAX_PARTICLES"),
                   ISPH_E_CAPACITY);
  assert_int_equal(err.code, ISPH_E_CAPACITY);
  assert_string_equal(err.message, "particle pool full: need 12001 > capacity 12000 (raise ISPH_MAX_PARTICLES)");
  assert_string_equal(err.file, "");
  assert_int_equal(err.line, 0);

  /* set after at: file and line go back to "none" */
  isph_error_at(&err, ISPH_E_INPUT, "cases/a.case", 7, "x");
  isph_error_set(&err, ISPH_E_SOLVER, "CG: no convergence after %d iterations", 500);
  assert_int_equal(err.code, ISPH_E_SOLVER);
  assert_string_equal(err.message, "CG: no convergence after 500 iterations");
  assert_string_equal(err.file, "");
  assert_int_equal(err.line, 0);
}

static void test_error_at(void **state) {
  char longname[3 * ISPH_PATH_MAX];
  size_t n, keep = ISPH_PATH_MAX - 1;
  isph_error err;
  (void)state;
  isph_error_clear(&err);
  assert_int_equal(isph_error_at(&err, ISPH_E_INPUT, "cases/dam_break.case", 42, "unknown key '%s'", "time.bogus"),
                   ISPH_E_INPUT);
  assert_int_equal(err.code, ISPH_E_INPUT);
  assert_string_equal(err.message, "unknown key 'time.bogus'");
  assert_string_equal(err.file, "cases/dam_break.case");
  assert_int_equal(err.line, 42);

  /* a name that just fits is kept whole */
  memset(longname, 'd', keep);
  longname[keep] = '\0';
  isph_error_at(&err, ISPH_E_INPUT, longname, 1, "m");
  assert_string_equal(err.file, longname);

  /* a longer one keeps its tail (the file's own name), terminated */
  memset(longname, 'd', sizeof longname);
  strcpy(longname + sizeof longname - 20, "/deep/my_case.case");
  n = strlen(longname);
  assert_true(n > keep);
  isph_error_at(&err, ISPH_E_INPUT, longname, 3, "m");
  assert_int_equal(strlen(err.file), keep);
  assert_string_equal(err.file, longname + n - keep);
  assert_int_equal(err.line, 3);

  /* NULL file: no file */
  isph_error_at(&err, ISPH_E_IO, NULL, 0, "disk full");
  assert_string_equal(err.file, "");
  assert_string_equal(err.message, "disk full");
}

static void test_error_long_message(void **state) {
  char big[2 * ISPH_MSG_MAX];
  isph_error err;
  (void)state;
  memset(big, 'm', sizeof big - 1);
  big[sizeof big - 1] = '\0';
  isph_error_set(&err, ISPH_E_CAPACITY, "%s", big);
  /* cut to fit, always terminated, "..." saying so (no space: cut at the end) */
  assert_int_equal(strlen(err.message), ISPH_MSG_MAX - 1);
  assert_memory_equal(err.message, big, ISPH_MSG_MAX - 4);
  assert_string_equal(err.message + ISPH_MSG_MAX - 4, "...");
  /* words: the cut comes after the last whole one */
  memset(big, 'w', sizeof big - 1);
  big[ISPH_MSG_MAX - 20] = ' ';
  isph_error_set(&err, ISPH_E_CAPACITY, "%s", big);
  assert_int_equal(strlen(err.message), ISPH_MSG_MAX - 20 + 3);
  assert_string_equal(err.message + ISPH_MSG_MAX - 20, "...");
}

static void test_error_null_record(void **state) {
  (void)state;
  isph_error_clear(NULL);
  assert_int_equal(isph_error_set(NULL, ISPH_E_NUMERIC, "NaN in %s", "p"), ISPH_E_NUMERIC);
  assert_int_equal(isph_error_at(NULL, ISPH_E_INPUT, "f.case", 3, "bad"), ISPH_E_INPUT);
  assert_int_equal(isph_error_set(NULL, ISPH_OK, "fine"), ISPH_OK);
}

static void test_status_names(void **state) {
  static const isph_status codes[] = {ISPH_OK,     ISPH_E_CAPACITY, ISPH_E_INPUT, ISPH_E_NUMERIC,
                                      ISPH_E_SOLVER, ISPH_E_DOMAIN, ISPH_E_DT,    ISPH_E_IO,
                                      ISPH_E_ARG,  ISPH_E_LOCKED};
  enum { N = sizeof codes / sizeof codes[0] };
  const char *unknown = isph_status_name(-1000);
  int i, j;
  (void)state;
  assert_non_null(unknown);
  assert_string_equal(isph_status_name(1), unknown);
  assert_string_equal(isph_status_name(ISPH_E_LOCKED - 1), unknown);
  assert_string_equal(isph_status_name(ISPH_E_CAPACITY), "capacity"); /* as status.h documents */
  for (i = 0; i < N; i++) {
    const char *name = isph_status_name(codes[i]);
    assert_non_null(name);
    assert_true(name[0] != '\0');
    if (strcmp(name, unknown) == 0) {
      print_error("code %d has the fallback name \"%s\"\n", codes[i], name);
      fail();
    }
    for (j = 0; j < i; j++)
      if (strcmp(name, isph_status_name(codes[j])) == 0) {
        print_error("codes %d and %d share the name \"%s\"\n", codes[i], codes[j], name);
        fail();
      }
  }
  /* codes are 0 and distinct negatives */
  assert_int_equal(codes[0], 0);
  for (i = 1; i < N; i++) assert_true(codes[i] < 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_round),
      cmocka_unit_test(test_misaligned_buffer),
      cmocka_unit_test(test_aligned_zeroed_in_order),
      cmocka_unit_test(test_count_is_exact),
      cmocka_unit_test(test_overflow_message),
      cmocka_unit_test(test_product_overflow),
      cmocka_unit_test(test_count_total_overflow),
      cmocka_unit_test(test_error_set),
      cmocka_unit_test(test_error_at),
      cmocka_unit_test(test_error_long_message),
      cmocka_unit_test(test_error_null_record),
      cmocka_unit_test(test_status_names),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
