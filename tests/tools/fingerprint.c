/* fingerprint: print the regression fingerprints, one "name hash" line each,
 * for comparing builds (optimisation levels, compilers, architectures) with
 * the golden values in tests/test_hash.c. No CMocka, so a cross build runs
 * it under an emulator with nothing else installed.
 *
 *   build/tests/fingerprint   ->   cg_poisson64 7d1042292aec2024   (double build)
 *
 * Exit status 0, or 1 when a problem's solve failed (its line is still
 * printed, with the status). */
#include <stdio.h>

#include "problems.h"
#include "regress.h"

int main(void) {
  isph_status st;
  isph_cg_result res;
  const uint64_t h = pb_cg_poisson64(&st, &res);
  int k, bad = 0;
  printf("cg_poisson64 %016llx\n", (unsigned long long)h);
  for (k = 0; k < REGRESS_NCASES; k++) {
    uint64_t c = regress_fingerprint(&regress_cases[k]);
    printf("%s %016llx\n", regress_cases[k].name, (unsigned long long)c);
    if (c == 0) bad = 1;
  }
  if (st != ISPH_OK) {
    fprintf(stderr, "fingerprint: cg_poisson64: CG status %d (%s) after %d iterations\n", st,
            isph_status_name(st), res.iterations);
    return 1;
  }
  return bad;
}
