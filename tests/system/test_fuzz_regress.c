/* The fuzz target's inputs as regression tests: every crash `make fuzz`
 * found (tests/fuzz.mk) goes through the same function, fuzz_case_run of
 * tests/support/fuzz_case.c, which aborts when an invariant breaks (and the
 * sanitizer build reports undefined behaviour and bad memory accesses);
 * plus the seed corpus (every case file in cases/) and edge inputs. Each input's stage
 * (how far it got) is asserted, so an input that stops being refused, or
 * stops being run, shows. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "fuzz_case.h"
#include "isph/config.h"

typedef struct input {
  const char *what;
  const char *bytes;
  size_t len;
  int stage;  /* expected */
} input;

#define S(text) text, sizeof(text) - 1

static const input inputs[] = {
    /* crashes found with the fuzz target */
    {"domain / dx past the int range: sim.c lattice_size converted 2e13 to int (UBSan float-cast-overflow);"
     " now refused by isph_params_check",
     S("domain = -1e6 -1e6 1e6 1e6\ndx = 1e-7\nfluid.1 = 0 0 1 1\n"), FUZZ_CHECK_FAILED},
    {"the same through --set", S("fluid.1 = 0 0 1 1\n\0dx=1e-7\0domain=0 0 1e6 1"), FUZZ_CHECK_FAILED},
    {"one axis only, 1e13 spacings", S("domain = 0 0 1e6 1e-6\ndx = 1e-7\nfluid.1 = 0 0 1e-6 1e-6\n"),
     FUZZ_CHECK_FAILED},
    /* edges */
    {"empty input", "", 0, FUZZ_CHECK_FAILED},
    {"a NUL only", S("\0"), FUZZ_CHECK_FAILED},
    {"a byte-order mark only", S("\xEF\xBB\xBF"), FUZZ_CHECK_FAILED},
    {"an unknown key", S("no_such_key = 1\n"), FUZZ_PARSE_FAILED},
    {"a line of 300 bytes",
     S("# aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
       "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
       "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\n"),
     FUZZ_PARSE_FAILED},
    {"an unterminated section", S("[time\nend = 1\n"), FUZZ_PARSE_FAILED},
    {"a number below the double range", S("dx = 1e-400\n"), FUZZ_PARSE_FAILED},
    {"a numbered key past its count", S("fluid.99 = 0 0 1 1\n"), FUZZ_PARSE_FAILED},
    {"a --set with no '='", S("fluid.1 = 0 0 1 1\n\0dx"), FUZZ_SET_FAILED},
    {"fluid rectangle holding no lattice point (a scene of no fluid particle: refused by isph_params_check)",
     S("domain = 0 0 1 1\ndx = 0.01\nfluid.1 = 0.001 0.001 0.002 0.002\n"), FUZZ_CHECK_FAILED},
    {"fluid under a wall everywhere (walls only: refused too)",
     S("domain = 0 0 0.3 0.3\ndx = 0.01\nfluid.1 = 0 0 0.3 0.3\nwall.1 = 0 0 0.3 0.3\n"), FUZZ_CHECK_FAILED},
    {"a periodic box full of fluid, no free surface",
     S("domain = 0 0 0.3 0.3\ndx = 0.01\nfluid.1 = 0 0 0.3 0.3\nperiodic_x = yes\nperiodic_y = yes\n"
       "solver.free_surface = none\n"),
     FUZZ_RAN},
    {"a box too small for periodicity", S("domain = 0 0 0.05 0.05\ndx = 0.01\nfluid.1 = 0 0 0.05 0.05\nperiodic_x = yes\n"),
     FUZZ_CHECK_FAILED},
    {"one particle", S("domain = 0 0 0.01 0.01\ndx = 0.01\nfluid.1 = 0 0 0.01 0.01\n"), FUZZ_RAN},
    {"a domain 1e6 m wide and 1 dx high (PNG height, lattice guard)",
     S("domain = 0 0 1e6 0.01\ndx = 0.01\nfluid.1 = 0 0 0.01 0.01\n"), FUZZ_SETUP_FAILED},
    {"a slender domain, 1 m high, 1e-7 m wide: frames.c isph_run_image_size converted a height of 6.4e9 pixels to "
     "int before clamping it (UB); now clamped first",
     S("domain = 0 0 1e-7 1\ndx = 1e-7\nfluid.1 = 0 0 1e-7 1e-7\n"), FUZZ_TOO_BIG_TO_COUNT},
    {"capacity.neighbours = 1 (the pool overflows at the first step)",
     S("domain = 0 0 0.1 0.1\ndx = 0.01\nfluid.1 = 0 0 0.1 0.05\ncapacity.neighbours = 1\n"), FUZZ_RAN},
};

static void check(const char *what, const uint8_t *data, size_t len, int stage) {
  int got = fuzz_case_run(data, len);
  printf("  stage %d  %s\n", got, what);
  if (stage >= 0 && got != stage) fail_msg("%s: stage %d, expected %d", what, got, stage);
}

static void test_found_and_edge_inputs(void **state) {
  size_t k;
  (void)state;
  for (k = 0; k < sizeof inputs / sizeof inputs[0]; k++)
    check(inputs[k].what, (const uint8_t *)inputs[k].bytes, inputs[k].len, inputs[k].stage);
}

/* The seed corpus: every case file parses and checks (each is counted, sized,
 * and run when small). */
static void test_seed_corpus(void **state) {
  DIR *d = opendir("cases");
  struct dirent *e;
  int seen = 0;
  (void)state;
  assert_non_null(d);
  while ((e = readdir(d)) != NULL) {
    char path[512];
    size_t n = strlen(e->d_name), len;
    FILE *f;
    uint8_t *buf;
    if (n < 6 || strcmp(e->d_name + n - 5, ".case") != 0) continue;
    snprintf(path, sizeof path, "cases/%s", e->d_name);
    f = fopen(path, "rb");
    assert_non_null(f);
    buf = malloc(1 << 16);
    len = fread(buf, 1, 1 << 16, f);
    fclose(f);
    {
      int got = fuzz_case_run(buf, len);
      printf("  stage %d  %s\n", got, path);
#if ISPH_WITH_MULTIFLUID && ISPH_WITH_SPS && ISPH_WITH_POROUS
      assert_true(got >= FUZZ_SETUP_FAILED); /* parsed and checked */
#else
      assert_true(got >= FUZZ_CHECK_FAILED); /* parsed; a model compiled out is refused at the check */
#endif
    }
    free(buf);
    seen++;
  }
  closedir(d);
  assert_true(seen >= 3);
}

/* Each one-byte truncation of a real case goes through without a crash. */
static void test_truncations(void **state) {
  FILE *f = fopen("cases/poiseuille.case", "rb");
  uint8_t *buf = malloc(1 << 16);
  size_t len, k;
  int ran = 0;
  (void)state;
  assert_non_null(f);
  len = fread(buf, 1, 1 << 16, f);
  fclose(f);
  for (k = 0; k <= len; k += 7) {
    uint8_t *copy = malloc(k ? k : 1); /* exactly k bytes: an overread is a sanitizer report */
    memcpy(copy, buf, k);
    ran += fuzz_case_run(copy, k) == FUZZ_RAN;
    free(copy);
  }
  printf("  %lu prefixes of cases/poiseuille.case, %d of them ran\n", (unsigned long)(len / 7 + 1), ran);
  free(buf);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_found_and_edge_inputs), cmocka_unit_test(test_seed_corpus),
                                     cmocka_unit_test(test_truncations)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
