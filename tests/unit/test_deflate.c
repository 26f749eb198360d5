/* The zlib stream compressor (src/deflate.c) against zlib's own inflate
 * (Python's zlib, tests/support/pngdecode.py): inputs that exercise literals only,
 * the longest matches, the window's slide and matches across it, streams of
 * many blocks, and pieces of any size; the streams are the same bytes
 * however the input is cut, they compress what repeats, and a block takes
 * the codes of its own symbol counts where they pay (a skewed alphabet) and
 * the fixed ones where they do not (a few bytes). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "deflate.h"
#include "out_png.h"
#include "refdecode.h"

typedef struct sink {
  unsigned char *data;
  size_t len, cap;
} sink;

static void collect(void *ctx, const unsigned char *bytes, size_t n) {
  sink *s = (sink *)ctx;
  if (s->len + n > s->cap) {
    s->cap = 2 * (s->len + n) + 1024;
    s->data = realloc(s->data, s->cap);
    assert_non_null(s->data);
  }
  memcpy(s->data + s->len, bytes, n);
  s->len += n;
}

/* The stream of `in`, fed in pieces of `piece` bytes (0: at once). */
static sink compress(const unsigned char *in, size_t n, size_t piece) {
  sink s = {NULL, 0, 0};
  isph_deflate z;
  void *work = malloc(isph_deflate_work_bytes());
  size_t at = 0;
  assert_non_null(work);
  isph_deflate_begin(&z, work, collect, &s);
  while (at < n) {
    size_t k = piece && n - at > piece ? piece : n - at;
    isph_deflate_put(&z, in + at, k);
    at += k;
  }
  isph_deflate_end(&z);
  free(work);
  return s;
}

static uint64_t rng = 0x9E3779B97F4A7C15ull;
static uint32_t next(void) { /* xorshift64 (Marsaglia 2003) */
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return (uint32_t)(rng >> 32);
}

/* The type of the stream's first block (RFC 1951 section 3.2.3: BTYPE,
 * bits 1-2 of the byte after the zlib header): 1 fixed, 2 its own codes. */
static int first_block_type(const sink *s) { return (s->data[2] >> 1) & 3; }

static int last_type; /* the first block's type of the last round trip */

/* Compress, inflate with zlib, compare; the compressed size. */
static size_t round_trip(const char *what, const unsigned char *in, size_t n) {
  sink s = compress(in, n, 0);
  unsigned char *out;
  size_t len;
  char msg[256];
  int rc = ref_inflate(s.data, s.len, &out, &len, msg, sizeof msg);
  printf("  %-44s %8lu -> %7lu bytes%s%s\n", what, (unsigned long)n, (unsigned long)s.len, rc ? "  zlib: " : "",
         rc ? msg : "");
  assert_int_equal(rc, 0);
  assert_int_equal(len, n);
  assert_true(n == 0 || memcmp(out, in, n) == 0);
  /* the header: deflate, 32 KiB window, check bits (RFC 1950 section 2.2) */
  assert_int_equal(s.data[0], 0x78);
  assert_int_equal((s.data[0] * 256 + s.data[1]) % 31, 0);
  last_type = first_block_type(&s);
  free(out);
  free(s.data);
  return s.len;
}

static int have_python(void) {
  if (ref_have_python()) return 1;
  printf("  python3 with zlib is not installed: the reference decoder is missing (.ci/run installs it)\n");
  return 0;
}

static void test_small_inputs(void **state) {
  static const unsigned char abc[] = "abcabcabcabcabcabcabcabcabcabcabcabcabcabcabcabcabc";
  unsigned char all[256];
  int k;
  (void)state;
  if (!have_python()) skip();
  for (k = 0; k < 256; k++) all[k] = (unsigned char)k;
  round_trip("nothing", all, 0);
  round_trip("one byte", all + 7, 1);
  round_trip("two bytes", all + 200, 2);
  assert_int_equal(last_type, 1); /* the fixed codes: a code table would cost more than the symbols */
  round_trip("every byte value once (literals 0..255)", all, 256);
  round_trip("'abc' repeated (overlapping matches)", abc, sizeof abc - 1);
}

static void test_long_inputs(void **state) {
  size_t n = 300000, k, size;
  unsigned char *buf = malloc(n);
  (void)state;
  assert_non_null(buf);
  if (!have_python()) skip();
  for (k = 0; k < n; k++) buf[k] = (unsigned char)next();
  size = round_trip("random bytes (no matches, 19 blocks)", buf, n);
  assert_true(size < n + n / 100 + 64); /* a literal costs 8 bits with the block's own codes (8.4 fixed) */
  memset(buf, 255, n);
  size = round_trip("one byte value (258-byte matches)", buf, n);
  assert_true(size < n / 100); /* a 258-byte match costs about 2 bytes */
  for (k = 0; k < n; k++) /* a 40000-byte random block repeated: matches beyond the window are not allowed */
    buf[k] = k < 40000 ? (unsigned char)next() : buf[k - 40000];
  round_trip("40000 random bytes repeated", buf, n);
  for (k = 0; k < n; k++) /* a 30000-byte block repeated: matches 30000 back, across the slides */
    buf[k] = k < 30000 ? (unsigned char)next() : buf[k - 30000];
  size = round_trip("30000 random bytes repeated", buf, n);
  assert_true(size < 30000 + 30000 / 8 + 4000);
  for (k = 0; k < n; k++) /* text-like: a small alphabet with short repeats */
    buf[k] = (unsigned char)("  etaoinshrdlu\n"[next() % 15]);
  size = round_trip("15 letters at random", buf, n);
  assert_int_equal(last_type, 2);
  /* 3.77 bits of information a letter (14 letters, the space twice as likely): the fixed codes took
   * 225966 bytes (6.0 bits a letter), zlib -9 (Python's zlib.compress) takes 161570 (4.31) */
  assert_true(size < n * 9 / 16);
  free(buf);
}

/* The same input cut into pieces of any size gives the same bytes. */
static void test_pieces(void **state) {
  size_t n = 200000, k, p;
  static const size_t pieces[] = {1, 3, 257, 1000, 32768, 65536, 70001};
  unsigned char *buf = malloc(n);
  sink whole;
  (void)state;
  assert_non_null(buf);
  for (k = 0; k < n; k++) buf[k] = (unsigned char)(k % 1000 < 600 ? next() % 4 : k / 1000);
  whole = compress(buf, n, 0);
  for (p = 0; p < sizeof pieces / sizeof pieces[0]; p++) {
    sink s = compress(buf, n, pieces[p]);
    assert_int_equal(s.len, whole.len);
    assert_memory_equal(s.data, whole.data, whole.len);
    free(s.data);
  }
  printf("  200000 bytes in pieces of 1 ... 70001 bytes: the same %lu-byte stream\n", (unsigned long)whole.len);
  free(whole.data);
  free(buf);
}

/* The Adler-32 at the end is the input's (RFC 1950 section 8). */
static void test_trailer(void **state) {
  static const unsigned char text[] = "Wikipedia";
  sink s = compress(text, 9, 0);
  uint32_t a;
  (void)state;
  a = ((uint32_t)s.data[s.len - 4] << 24) | ((uint32_t)s.data[s.len - 3] << 16) | ((uint32_t)s.data[s.len - 2] << 8) |
      s.data[s.len - 1];
  assert_int_equal(a, 0x11E60398u);
  free(s.data);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_small_inputs), cmocka_unit_test(test_long_inputs),
                                     cmocka_unit_test(test_pieces), cmocka_unit_test(test_trailer)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
