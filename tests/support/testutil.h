/* Helpers shared by the tests and benchmarks (tests may allocate and use stdio). */
#ifndef ISPH_TESTUTIL_H
#define ISPH_TESTUTIL_H

#include <stddef.h>
#include <stdint.h>

/* A heap buffer aligned for the arena, of `bytes` bytes (abort on failure). */
void *tu_alloc(size_t bytes);
void tu_free(void *p);

/* Read a CSV reference file; skips '#' comment lines and the header row.
 * Returns rows read; values[r*ncol + c] for numeric columns (non-numeric cells
 * read as NaN; the first column may be text: then its text goes to labels[r]
 * if labels is non-NULL, up to 31 chars), from cases/ref/. Returns -1 if the
 * file is not found. */
int tu_read_csv(const char *name, int ncol, double *values, char (*labels)[32], int max_rows);

/* ---- whole cases ---------------------------------------------------------- */
#include "isph/params.h"
#include "simdata.h"

/* Read cases/<name> into p (defaults first), then apply the "KEY=VALUE"
 * overrides; prints the error and returns non-zero on failure. */
int tu_load_case(const char *path, const char *const *sets, int nsets, isph_params *p);
/* The case text (the case-file syntax, named "scene" in messages) into p;
 * prints the error and returns non-zero on failure. */
int tu_parse_case(const char *text, isph_params *p);
/* A simulation of p on a heap arena of the exact size (NULL on failure,
 * error printed). Free with tu_sim_free. */
isph_sim *tu_sim_new(const isph_params *p);
void tu_sim_free(isph_sim *s);
/* cases/dam_break.case at a/across in the bench's geometry (tank 4a, walls
 * 0.40 m, three layers), with solver.projection = projection and
 * solver.preconditioner = pc; NULL on failure, error printed. */
isph_sim *tu_dambreak(int across, const char *projection, const char *pc);
/* A simulation of the case text (tu_parse_case), or NULL. */
isph_sim *tu_scene(const char *text);
/* Run until time t (or a failure: returns its status, error printed). */
int tu_run_until(isph_sim *s, double t);

/* ---- small shared pieces of the tests --------------------------------------- */

/* The tests' one random generator: xorshift64 (Marsaglia 2003, shifts 13,
 * 7, 17), the same numbers on every host (no rand()); *state must not start
 * at 0. The next 64 bits (take the top ones for fewer: >> 32, >> 56), ... */
uint64_t tu_rng(uint64_t *state);
/* ... a draw in [0, 1) from the top 53 bits, ... */
double tu_rng_unit(uint64_t *state);
/* ... or one in [-1/2, 1/2). */
double tu_uniform(uint64_t *state);
/* Bed pressure of a tank at rest: the mean pressure of the fluid particles
 * within dx/4 of the lowest one, continued hydrostatically (rho g y) to y = 0. */
double tu_bed_pressure(const isph_sim *s, double rho, double g);
/* main's exit for a test program whose model the build compiled out
 * (include/isph/config.h ISPH_WITH_*): prints why and passes. */
int tu_skip_program(const char *why);
/* Run the CMocka group when the model is built, else skip the program. */
#define TU_RUN_GROUP_IF(built, why, tests) ((built) ? cmocka_run_group_tests(tests, NULL, NULL) : tu_skip_program(why))
/* Total fluid mass, summed in index order in double. */
double tu_fluid_mass(const isph_sim *s);
/* A checked bound: prints the value beside its limit, fails the CMocka test
 * (fail_msg) when value > limit or is NaN. */
#define TU_CHECK_LE(value, limit, what)                                                  \
  do {                                                                                  \
    double v_ = (value), l_ = (limit);                                                  \
    printf("  %-52s %12.5g (limit %.5g)\n", what, v_, l_);                              \
    if (!(v_ <= l_)) fail_msg("%s = %g exceeds %g", what, v_, l_);                      \
  } while (0)

#endif
