/* FNV-1a 64 fingerprints: published test vectors, canonical byte order of
 * reals and integers, and the regression hash of a CG solution. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "hash.h"
#include "problems.h"

static void check_hash(uint64_t got, uint64_t want, const char *what) {
  if (got != want) {
    print_error("%s: hash %016llx, want %016llx\n", what, (unsigned long long)got, (unsigned long long)want);
    fail();
  }
}

/* FNV-1a 64 vectors of the reference implementation's test suite (Landon
 * Curt Noll's fnv source, test_fnv.c, fnv1a_64_vector): "", "a", "foobar". */
static void test_known_vectors(void **state) {
  (void)state;
  check_hash(ISPH_HASH_INIT, UINT64_C(0xcbf29ce484222325), "offset basis");
  check_hash(isph_hash_bytes(ISPH_HASH_INIT, "", 0), UINT64_C(0xcbf29ce484222325), "\"\"");
  check_hash(isph_hash_bytes(ISPH_HASH_INIT, "a", 1), UINT64_C(0xaf63dc4c8601ec8c), "\"a\"");
  check_hash(isph_hash_bytes(ISPH_HASH_INIT, "foobar", 6), UINT64_C(0x85944171f73967e8), "\"foobar\"");
  /* chaining: hashing "foo" then "bar" is hashing "foobar" */
  check_hash(isph_hash_bytes(isph_hash_bytes(ISPH_HASH_INIT, "foo", 3), "bar", 3),
             UINT64_C(0x85944171f73967e8), "\"foo\" + \"bar\"");
}

/* Reals hash as their IEEE 754 patterns, least significant byte first, built
 * here by hand from the known encodings, so the result cannot depend on the
 * host's byte order. */
static void test_reals_little_endian(void **state) {
#if ISPH_REAL_FLOAT
  /* 1.0f = 0x3f800000, -0.1f = 0xbdcccccd */
  static const unsigned char one[4] = {0x00, 0x00, 0x80, 0x3f};
  static const unsigned char two[8] = {0x00, 0x00, 0x80, 0x3f, 0xcd, 0xcc, 0xcc, 0xbd};
#else
  /* 1.0 = 0x3ff0000000000000, -0.1 = 0xbfb999999999999a */
  static const unsigned char one[8] = {0, 0, 0, 0, 0, 0, 0xf0, 0x3f};
  static const unsigned char two[16] = {0, 0, 0, 0, 0, 0, 0xf0, 0x3f,
                                        0x9a, 0x99, 0x99, 0x99, 0x99, 0x99, 0xb9, 0xbf};
#endif
  const isph_real v[2] = {ISPH_R(1.0), ISPH_R(-0.1)};
  const isph_real zeros[2] = {ISPH_R(0.0), -ISPH_R(0.0)};
  (void)state;
  check_hash(isph_hash_reals(ISPH_HASH_INIT, v, 1), isph_hash_bytes(ISPH_HASH_INIT, one, sizeof one), "1.0");
  check_hash(isph_hash_reals(ISPH_HASH_INIT, v, 2), isph_hash_bytes(ISPH_HASH_INIT, two, sizeof two),
             "1.0, -0.1");
  /* the hash sees bits, not values: 0 and -0 differ */
  assert_true(isph_hash_reals(ISPH_HASH_INIT, zeros, 1) != isph_hash_reals(ISPH_HASH_INIT, zeros + 1, 1));
}

static void test_ints_and_u64_little_endian(void **state) {
  static const unsigned char ib[8] = {0x04, 0x03, 0x02, 0x01, 0xff, 0xff, 0xff, 0xff};
  static const unsigned char ub[8] = {0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01};
  const int iv[2] = {0x01020304, -1};
  (void)state;
  check_hash(isph_hash_ints(ISPH_HASH_INIT, iv, 2), isph_hash_bytes(ISPH_HASH_INIT, ib, sizeof ib),
             "ints 0x01020304, -1 as 32-bit LE");
  check_hash(isph_hash_u64(ISPH_HASH_INIT, UINT64_C(0x0102030405060708)),
             isph_hash_bytes(ISPH_HASH_INIT, ub, sizeof ub), "u64 as LE");
}

/* Golden fingerprint of the CG solution of the 64 x 64 Poisson problem
 * (pb_cg_poisson64: b = A u, x0 = 0, PB_REG_TOL), measured once on x86-64
 * with gcc 12 -O2 -ffp-contract=off; -O0, clang and aarch64 must give the
 * same bits. A change here means the solver's arithmetic changed: if that is
 * intended, record the new value and say why in the commit. Changed with the
 * dot products summed in chunks of ISPH_SUM_CHUNK rows (src/par.h): the same
 * iteration counts, other bits. */
#if ISPH_REAL_FLOAT
#define GOLDEN_CG_POISSON64 UINT64_C(0x4a5b92237eece379)
#define GOLDEN_ITERATIONS 83
#else
#define GOLDEN_CG_POISSON64 UINT64_C(0x7d1042292aec2024)
#define GOLDEN_ITERATIONS 121
#endif

static void test_regression_cg_poisson64(void **state) {
  isph_status st;
  isph_cg_result res;
  uint64_t h;
  (void)state;
  h = pb_cg_poisson64(&st, &res);
  print_message("cg_poisson64 %016llx (%d iterations, residual %.6g)\n", (unsigned long long)h,
                res.iterations, (double)res.residual);
  assert_int_equal(st, ISPH_OK);
  assert_int_equal(res.iterations, GOLDEN_ITERATIONS);
  check_hash(h, GOLDEN_CG_POISSON64, "cg_poisson64");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_known_vectors),
      cmocka_unit_test(test_reals_little_endian),
      cmocka_unit_test(test_ints_and_u64_little_endian),
      cmocka_unit_test(test_regression_cg_poisson64),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
