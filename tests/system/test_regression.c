/* Golden fingerprints: the binary state of each case after a fixed number of
 * steps (tests/support/regress.c). A change that moves any bit of any state changes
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

/* Measured with gcc 12 -O2 on x86-64; equal with -O0, clang 14 (both precisions).
 * Changed on purpose with the viscous term's lattice normalisation (sim.c
 * visc_scale, predict.c): every case has viscosity; the Poiseuille channel's
 * also with the pinned pressure of closed boxes (ppe.c); the still tank's and
 * the dam break's with the implicit free surface, their cases' setting now, and
 * again with its surface normal fitted to the surface line (pairs.c), and
 * once more with that normal turned continuously from the deficit direction;
 * every case with the SSOR preconditioner, the default of solver.preconditioner
 * (the PPE solved to the same tolerance in fewer iterations, other bits);
 * every case with the state image's version 2 (the particles taken out,
 * src/spray.c: three more header fields) and wall pressures from the step's
 * own solve (walls.c); the still tank and the dam break with the energy-bounded,
 * centre-keeping shifts (shift.c); the dam break with the exact projection,
 * its case's setting now (projection.c); the Poiseuille channel with the
 * volume source's time scale dt_flow (its step is bound by the viscosity);
 * every case with the state image's version 3 (its checksum trailer is not
 * part of the fingerprint, the version in the header is); every case again
 * with the steps landing on every output time (dtctl.c: each interval to the
 * next output time crossed in equal steps, a little shorter than the limit,
 * from the first step on);
 * the still tank and the Poiseuille channel with the AMG preconditioner
 * (src/amg.h), the default of solver.preconditioner since: the compact PPE
 * solved to the same tolerance in fewer iterations (over these 20 steps 6.6 /
 * 8.1 CG iterations per step against SSOR's 32.4 / 22.4; float 3.0 / 5.5
 * against 14.7 / 17.4), other bits. The dam break's exact projection had its
 * own Jacobi CG then (projection.c): the same bits; it changed with that CG
 * preconditioned by AMG on the compact surrogate (projection_pc.c, the
 * default solver.preconditioner = amg applying to it since): the same
 * system solved to the same tolerance in fewer iterations (over these 20
 * steps 38.2 CG iterations per step against Jacobi's 78.9; float 22.5
 * against 55.3), other bits; and again with its case's time-step factors
 * (cases/dam_break.case: time.cfl 0.4, time.pressure_factor 0.5, from the
 * exact projection's measured stability bound, tests/measured/speed.md):
 * longer steps; the still tank with CG's dot products summed in chunks of
 * ISPH_SUM_CHUNK = 512 rows (src/par.h: the same bits on any number of
 * threads): its 3200 rows are 7 chunks (double: 6.6 iterations per step as
 * before; float 3.05 against 3.0), the Poiseuille channel's 200 one, so its
 * bits stay, as do the dam break's (the exact projection's CG sums in
 * projection.c). */
#if ISPH_REAL_FLOAT
static const uint64_t golden[REGRESS_NCASES] = {UINT64_C(0x0a47ef70e12a4d81), UINT64_C(0x658b22c280a9c531),
                                                UINT64_C(0xc285467e46e5e1d6)};
#else
static const uint64_t golden[REGRESS_NCASES] = {UINT64_C(0xffb22d4f16d72deb), UINT64_C(0xfde4dd814c7533a4),
                                                UINT64_C(0x46a9a93e69b44f10)};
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
