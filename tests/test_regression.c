/* Golden fingerprints: the binary state of each case after a fixed number of
 * steps (tests/regress.c). A change that moves any bit of any state changes
 * them; the same values must come out of every compiler, optimisation level
 * and architecture (.ci/run compares the builds through tests/fingerprint). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>

#include "isph/real.h"
#include "regress.h"

/* Measured with gcc 12 -O2 on x86-64; equal with -O0, clang 14 (both precisions). */
#if ISPH_REAL_FLOAT
static const uint64_t golden[REGRESS_NCASES] = {UINT64_C(0xcad7e32ebb250088), UINT64_C(0x878b23d0c8062e96),
                                                UINT64_C(0xd0eef08e9b84f55a)};
#else
static const uint64_t golden[REGRESS_NCASES] = {UINT64_C(0xb9c9f9e23b1dd42b), UINT64_C(0x8e45a84b596de6af),
                                                UINT64_C(0x754aa91531eaf50d)};
#endif

static void test_golden(void **state) {
  int k, bad = 0;
  (void)state;
  for (k = 0; k < REGRESS_NCASES; k++) {
    uint64_t h = regress_fingerprint(&regress_cases[k]);
    printf("  %-22s %016llx (golden %016llx)\n", regress_cases[k].name, (unsigned long long)h,
           (unsigned long long)golden[k]);
    if (h != golden[k]) bad++;
  }
  assert_int_equal(bad, 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_golden)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
