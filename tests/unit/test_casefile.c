/* Tests of the case-file reader (src/casefile.c) on a small key table of its
 * own that has every key type, sections, a numbered REALS key at the top
 * level and one inside a section.
 *
 * Numbers are compared exactly (tolerance 0): strtod and the compiler both
 * round a decimal literal correctly to the nearest double, and the parser
 * then converts to isph_real exactly as the (isph_real) cast below does, so
 * the bits must agree in the double and the float build alike. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "casefile.h"
#include "fake_port.h"
#include "isph/real.h"
#include "testutil.h"
#include "writer.h"

typedef struct tparams {
  isph_real dx;
  isph_real tolerance;
  int steps;
  isph_real dt;
  int max_iter;
  int kernel;
  int verbose;
  isph_real gravity[2];
  isph_real fluid[8][4];
  int nfluid;
  isph_real point[3][2];
  int npoint;
} tparams;

#define OFF(f) offsetof(tparams, f)

/* Sections interleaved on purpose: the defaults writer must group them and
 * put "steps" (no dot) above the first section. */
static const isph_key keys[] = {
    {.name = "dx", .type = ISPH_KEY_REAL, .offset = OFF(dx), .ncomp = 1, .def = {0.01}, .min = 1e-6,
     .max = 10, .unit = "m", .help = "particle spacing"},
    {.name = "solver.tolerance", .type = ISPH_KEY_REAL, .offset = OFF(tolerance), .ncomp = 1,
     .def = {1e-8}, .min = 1e-12, .max = 0.1, .unit = "-", .help = "CG relative residual"},
    {.name = "steps", .type = ISPH_KEY_INT, .offset = OFF(steps), .ncomp = 1, .def = {100},
     .min = 1, .max = 1000000, .unit = "-", .help = "time steps"},
    {.name = "time.dt", .type = ISPH_KEY_REAL, .offset = OFF(dt), .ncomp = 1, .def = {1e-4},
     .min = 1e-9, .max = 1, .unit = "s", .help = "time step"},
    {.name = "solver.max_iter", .type = ISPH_KEY_INT, .offset = OFF(max_iter), .ncomp = 1,
     .def = {500}, .min = 1, .max = 100000, .unit = "-", .help = "CG iteration cap"},
    {.name = "kernel", .type = ISPH_KEY_ENUM, .offset = OFF(kernel), .ncomp = 1, .def = {1},
     .choices = "wendland|cubic|quintic", .unit = "-", .help = "smoothing kernel"},
    {.name = "output.verbose", .type = ISPH_KEY_BOOL, .offset = OFF(verbose), .ncomp = 1,
     .def = {1}, .min = 0, .max = 1, .unit = "-", .help = "talk a lot"},
    {.name = "gravity", .type = ISPH_KEY_REALS, .offset = OFF(gravity), .ncomp = 2,
     .def = {0, -9.81}, .min = -100, .max = 100, .choices = "gx|gy", .unit = "m/s^2",
     .help = "gravity"},
    {.name = "fluid", .type = ISPH_KEY_REALS, .offset = OFF(fluid), .ncomp = 4, .count = 8,
     .stride = sizeof(isph_real[4]), .count_offset = OFF(nfluid), .min = -10, .max = 10,
     .choices = "x0|y0|x1|y1;ISPH_MAX_RECTS", .unit = "m", .help = "fluid rectangle"},
    {.name = "probe.point", .type = ISPH_KEY_REALS, .offset = OFF(point), .ncomp = 2, .count = 3,
     .stride = sizeof(isph_real[2]), .count_offset = OFF(npoint), .min = -10, .max = 10,
     .unit = "m", .help = "pressure probe x y"},
};
#define NKEYS ((int)(sizeof keys / sizeof keys[0]))
#define SEEN_MAX 64

static void defaults(tparams *p) {
  memset(p, 0xA5, sizeof *p); /* garbage first: defaults must write every single key */
  isph_case_defaults(keys, NKEYS, p);
}

static isph_status parse_n(const char *text, size_t len, tparams *p, isph_error *e) {
  int seen[SEEN_MAX];
  assert_true(isph_case_seen_size(keys, NKEYS) <= SEEN_MAX);
  defaults(p);
  isph_error_clear(e);
  return isph_case_parse(keys, NKEYS, p, seen, text, len, "t.case", e);
}

static isph_status parse(const char *text, tparams *p, isph_error *e) {
  return parse_n(text, strlen(text), p, e);
}

/* Parsing must fail with ISPH_E_INPUT at `line` of t.case, with `needle` in the message. */
static void expect_error_n(const char *text, size_t len, int line, const char *needle) {
  tparams p;
  isph_error e;
  isph_status st = parse_n(text, len, &p, &e);
  if (st != ISPH_E_INPUT || e.line != line || strcmp(e.file, "t.case") != 0 ||
      !strstr(e.message, needle))
    fail_msg("text \"%s\": got status %d at %s:%d \"%s\"; expected line %d and \"%s\"", text, st,
             e.file, e.line, e.message, line, needle);
}

static void expect_error(const char *text, int line, const char *needle) {
  expect_error_n(text, strlen(text), line, needle);
}

static void expect_ok(const char *text, tparams *p) {
  isph_error e;
  isph_status st = parse(text, p, &e);
  if (st != ISPH_OK) fail_msg("text \"%s\": %s:%d: %s", text, e.file, e.line, e.message);
}

/* Every field, bit for bit (see the file comment for why exact). */
static void assert_same(const tparams *a, const tparams *b) {
  int i, j;
  assert_true(a->dx == b->dx);
  assert_true(a->tolerance == b->tolerance);
  assert_true(a->dt == b->dt);
  assert_int_equal(a->steps, b->steps);
  assert_int_equal(a->max_iter, b->max_iter);
  assert_int_equal(a->kernel, b->kernel);
  assert_int_equal(a->verbose, b->verbose);
  assert_true(a->gravity[0] == b->gravity[0] && a->gravity[1] == b->gravity[1]);
  assert_int_equal(a->nfluid, b->nfluid);
  assert_int_equal(a->npoint, b->npoint);
  for (i = 0; i < a->nfluid; i++)
    for (j = 0; j < 4; j++) assert_true(a->fluid[i][j] == b->fluid[i][j]);
  for (i = 0; i < a->npoint; i++)
    for (j = 0; j < 2; j++) assert_true(a->point[i][j] == b->point[i][j]);
}

/* ---- defaults, lookup ----------------------------------------------------- */

static void test_defaults(void **state) {
  tparams p;
  (void)state;
  defaults(&p);
  assert_true(p.dx == (isph_real)0.01);
  assert_true(p.tolerance == (isph_real)1e-8);
  assert_true(p.dt == (isph_real)1e-4);
  assert_int_equal(p.steps, 100);
  assert_int_equal(p.max_iter, 500);
  assert_int_equal(p.kernel, 1);
  assert_int_equal(p.verbose, 1);
  assert_true(p.gravity[0] == 0 && p.gravity[1] == (isph_real)-9.81);
  assert_int_equal(p.nfluid, 0); /* numbered keys: count cleared */
  assert_int_equal(p.npoint, 0);
}

static void test_find_and_seen_size(void **state) {
  int index = -1;
  (void)state;
  /* one int per single key (8) plus count per numbered key (8 + 3) */
  assert_int_equal(isph_case_seen_size(keys, NKEYS), 8 + 8 + 3);
  assert_ptr_equal(isph_case_find(keys, NKEYS, "fluid.3", &index), &keys[8]);
  assert_int_equal(index, 2);
  assert_ptr_equal(isph_case_find(keys, NKEYS, "probe.point.1", &index), &keys[9]);
  assert_int_equal(index, 0);
  assert_ptr_equal(isph_case_find(keys, NKEYS, "solver.tolerance", &index), &keys[1]);
  assert_int_equal(index, 0);
  assert_null(isph_case_find(keys, NKEYS, "fluid.9", &index));
  assert_null(isph_case_find(keys, NKEYS, "fluid.0", &index));
  assert_null(isph_case_find(keys, NKEYS, "fluid", &index));
  assert_null(isph_case_find(keys, NKEYS, "dx.1", &index));
  assert_null(isph_case_find(keys, NKEYS, "tolerance", NULL));
}

/* ---- happy paths ----------------------------------------------------------- */

static const char *const full_lf =
    "# a comment\n"
    "; another comment\n"
    "\n"
    "dx = 0.02   # trailing comment\n"
    "\tsteps\t=\t250\t\n"
    "kernel=quintic\n"
    "gravity = 0.5 -9.8\n"
    "fluid.1 = 0 0 0.5 1\n"
    "fluid.2 = 1 0 2 0.25 # second\n"
    "  [solver]  # the pressure solver\n"
    "tolerance = 1e-10\n"
    "max_iter = 42\n"
    "[output]\n"
    "verbose = off\n"
    "[time]\n"
    "dt = 2.5e-5\n"
    "[probe]\n"
    "point.1 = 0.25 0.75\n";

static void check_full(const tparams *p) {
  assert_true(p->dx == (isph_real)0.02);
  assert_int_equal(p->steps, 250);
  assert_int_equal(p->kernel, 2);
  assert_true(p->gravity[0] == (isph_real)0.5 && p->gravity[1] == (isph_real)-9.8);
  assert_int_equal(p->nfluid, 2);
  assert_true(p->fluid[0][0] == 0 && p->fluid[0][2] == (isph_real)0.5 && p->fluid[0][3] == 1);
  assert_true(p->fluid[1][0] == 1 && p->fluid[1][2] == 2 && p->fluid[1][3] == (isph_real)0.25);
  assert_true(p->tolerance == (isph_real)1e-10);
  assert_int_equal(p->max_iter, 42);
  assert_int_equal(p->verbose, 0);
  assert_true(p->dt == (isph_real)2.5e-5);
  assert_int_equal(p->npoint, 1);
  assert_true(p->point[0][0] == (isph_real)0.25 && p->point[0][1] == (isph_real)0.75);
}

static void test_full_file(void **state) {
  tparams p;
  (void)state;
  expect_ok(full_lf, &p);
  check_full(&p);
}

/* The same file with CRLF line endings and no final newline reads the same. */
static void test_crlf_no_final_newline(void **state) {
  char crlf[2048];
  size_t i, n = 0, len = strlen(full_lf);
  tparams lf, p;
  (void)state;
  for (i = 0; i < len; i++) {
    if (full_lf[i] == '\n') crlf[n++] = '\r';
    crlf[n++] = full_lf[i];
  }
  crlf[n - 2] = '\0'; /* drop the final "\r\n" */
  expect_ok(full_lf, &lf);
  expect_ok(crlf, &p);
  check_full(&p);
  assert_same(&p, &lf);
  expect_ok("dx = 0.5", &p); /* one line, no newline at all */
  assert_true(p.dx == (isph_real)0.5);
  expect_ok("steps = 7\r", &p); /* a lone CR at the very end */
  assert_int_equal(p.steps, 7);
}

static void test_empty_file_gives_defaults(void **state) {
  tparams p, d;
  isph_error e;
  int seen[SEEN_MAX];
  (void)state;
  defaults(&d);
  expect_ok("", &p);
  assert_same(&p, &d);
  expect_ok("\n\n  \t\n# only comments\n; here\n", &p);
  assert_same(&p, &d);
  defaults(&p);
  assert_int_equal(isph_case_parse(keys, NKEYS, &p, seen, NULL, 0, "t.case", &e), ISPH_OK);
  assert_same(&p, &d);
}

static void test_values(void **state) {
  tparams p;
  (void)state;
  expect_ok("output.verbose = yes\n", &p);
  assert_int_equal(p.verbose, 1);
  expect_ok("output.verbose = 0\n", &p);
  assert_int_equal(p.verbose, 0);
  expect_ok("output.verbose = true\n", &p);
  assert_int_equal(p.verbose, 1);
  expect_ok("output.verbose = false\n", &p);
  assert_int_equal(p.verbose, 0);
  expect_ok("kernel = wendland\n", &p);
  assert_int_equal(p.kernel, 0);
  expect_ok("dx = +.5\nsteps = +12\n", &p);
  assert_true(p.dx == (isph_real)0.5);
  assert_int_equal(p.steps, 12);
  expect_ok("dx = 10\ntime.dt = 1E-9\n", &p); /* both ends of a range are allowed */
  assert_true(p.dx == 10 && p.dt == (isph_real)1e-9);
  expect_ok("\xEF\xBB\xBF" "dx = 0.25\n", &p); /* UTF-8 byte order mark */
  assert_true(p.dx == (isph_real)0.25);
}

/* A section may be opened again; a dotted key works under a section. */
static void test_sections(void **state) {
  tparams p;
  (void)state;
  expect_ok("solver.max_iter = 9\n[solver]\ntolerance = 1e-9\n[output]\nverbose = no\n"
            "[solver]\n[probe]\npoint.1 = 1 2\npoint.2 = 3 4\n",
            &p);
  assert_int_equal(p.max_iter, 9);
  assert_true(p.tolerance == (isph_real)1e-9);
  assert_int_equal(p.verbose, 0);
  assert_int_equal(p.npoint, 2);
  assert_true(p.point[1][0] == 3 && p.point[1][1] == 4);
}

static void test_longest_line(void **state) {
  char text[2 * ISPH_CASE_MAX_LINE + 16];
  tparams p;
  (void)state;
  /* ISPH_CASE_MAX_LINE - 1 bytes of comment, then CRLF: allowed */
  memset(text, 'x', sizeof text);
  text[0] = '#';
  memcpy(text + ISPH_CASE_MAX_LINE - 1, "\r\ndx = 3\n", 10);
  expect_ok(text, &p);
  assert_true(p.dx == 3);
  /* one byte more, on line 2: refused, naming the macro */
  memset(text, 'x', sizeof text);
  memcpy(text, "dx = 1\n#", 8);
  memcpy(text + 7 + ISPH_CASE_MAX_LINE, "\ndx = 3\n", 9);
  expect_error(text, 2, "longer than ISPH_CASE_MAX_LINE");
}

/* ---- errors: each with its line and what was expected --------------------- */

static void test_unknown_keys(void **state) {
  (void)state;
  expect_error("dx = 1\nsolver.tolerence = 1e-9\n", 2,
               "unknown key 'solver.tolerence' (did you mean 'solver.tolerance'?)");
  expect_error("\n[solver]\ntolerence = 1e-9\n", 3,
               "unknown key 'solver.tolerence' (did you mean 'solver.tolerance'?)");
  expect_error("tolerance = 1e-9\n", 1, "(did you mean 'solver.tolerance'?)"); /* no section */
  expect_error("fluids.2 = 0 0 1 1\n", 1, "(did you mean 'fluid.2'?)");
  expect_error("dt = 1e-3\n", 1, "(did you mean 'time.dt'?)"); /* not 'dx': see distance() */
  expect_error("dz = 1\n", 1, "(did you mean 'dx'?)");
  expect_error("dx = 1\n\nzzzzzzzz = 1\n", 3, "unknown key 'zzzzzzzz'");
  expect_error("fluid = 0 0 1 1\n", 1, "'fluid' is a numbered key: write fluid.1");
  expect_error("fluid.0 = 0 0 1 1\n", 1, "numbered fluid.1 .. fluid.8");
  expect_error("fluid.01 = 0 0 1 1\n", 1, "without leading zeros");
  expect_error("#\nfluid.9 = 0 0 1 1\n", 2,
               "'fluid.9': at most 8 numbered entries (raise ISPH_MAX_RECTS)");
  expect_error("probe.point.4 = 0 0\n", 1,
               "at most 3 numbered entries (probe.point.1 .. probe.point.3)");
  expect_error("fluid.99999999999999 = 0 0 1 1\n", 1, "at most 8 numbered entries");
}

static void test_duplicates(void **state) {
  (void)state;
  expect_error("dx = 1\nsteps = 2\n\ndx = 2\n", 4, "duplicate key 'dx' (first set on line 1)");
  expect_error("solver.tolerance = 2e-9\n\n[solver]\ntolerance = 1e-9\n", 4,
               "duplicate key 'solver.tolerance' (first set on line 1)");
  expect_error("[solver]\ntolerance=1e-9\n[output]\nverbose=1\n[solver]\ntolerance=2e-9\n", 6,
               "duplicate key 'solver.tolerance' (first set on line 2)");
  expect_error("fluid.1 = 0 0 1 1\nfluid.2 = 0 0 1 1\nfluid.1 = 0 0 1 1\n", 3,
               "duplicate key 'fluid.1' (first set on line 1)");
}

static void test_bad_numbers(void **state) {
  (void)state;
  expect_error("\ndx = abc\n", 2, "'dx' needs one number in m, got 'abc'");
  expect_error("dx = 1.5x\n", 1, "got '1.5x'");
  expect_error("dx = 1e\n", 1, "got '1e'");
  expect_error("dx = 1..5\n", 1, "got '1..5'");
  expect_error("dx = nan\n", 1, "got 'nan'");
  expect_error("dx = inf\n", 1, "got 'inf'");
  expect_error("dx = -infinity\n", 1, "got '-infinity'");
  expect_error("dx = 0x1p-3\n", 1, "got '0x1p-3'");
  expect_error("dx = 1,5\n", 1, "got '1,5'");
  expect_error("dx = 1 2\n", 1, "'dx' needs one number in m, got '1 2'");
  expect_error("dx =\n", 1, "'dx' needs one number in m, got nothing");
  expect_error("dx = # nothing\n", 1, "got nothing");
  expect_error("dx = 1e999\n", 1, "'dx' = 1e999 cannot be held by a " ISPH_REAL_NAME);
  expect_error("dx = 1e-999\n", 1, "cannot be held");
  expect_error("solver.tolerance = abc\n", 1, "'solver.tolerance' needs one number, got 'abc'");
  expect_error("steps = 1.5\n", 1, "'steps' needs one integer, got '1.5'");
  expect_error("steps = 1e3\n", 1, "'steps' needs one integer, got '1e3'");
  expect_error("steps = 99999999999999999999\n", 1, "cannot be held by an int");
}

static void test_ranges(void **state) {
  (void)state;
  expect_error("dx = -1\n", 1, "'dx' = -1 is out of range [1e-06, 10] m");
  expect_error("dx = 10.000001\n", 1, "out of range");
  expect_error("steps = 0\n", 1, "'steps' = 0 is out of range [1, 1e+06]");
  expect_error("gravity = 0 -200\n", 1, "'gravity' gy = -200 is out of range [-100, 100] m/s^2");
  expect_error("fluid.1 = 0 0 20 1\n", 1, "'fluid.1' x1 = 20 is out of range");
  expect_error("probe.point.1 = 0 11\n", 1, "'probe.point.1' component 2 = 11 is out of range");
}

static void test_components_and_words(void **state) {
  (void)state;
  expect_error("fluid.1 = 0 0 1 1\nfluid.2 = 0 0 1 1\nfluid.3 = 0 0 1\n", 3,
               "'fluid.3' needs 4 numbers (x0 y0 x1 y1) in m, got 3");
  expect_error("gravity = 1\n", 1, "'gravity' needs 2 numbers (gx gy) in m/s^2, got 1");
  expect_error("gravity = 1 abc\n", 1, "got 'abc' for gy");
  expect_error("probe.point.1 = 1 2 3\n", 1, "'probe.point.1' needs 2 numbers in m, got 3");
  expect_error("kernel = gauss\n", 1,
               "'kernel' must be one of wendland|cubic|quintic, got 'gauss'");
  expect_error("kernel = cubic quintic\n", 1, "got 'cubic quintic'");
  expect_error("kernel = Cubic\n", 1, "got 'Cubic'");
  expect_error("output.verbose = maybe\n", 1,
               "'output.verbose' must be yes|no|true|false|on|off|1|0, got 'maybe'");
}

static void test_gaps(void **state) {
  (void)state;
  expect_error("fluid.1 = 0 0 1 1\n\nfluid.3 = 0 0 1 1\nfluid.4 = 0 0 1 1\n", 3,
               "'fluid.2' is missing");
  expect_error("dx = 1\nfluid.2 = 0 0 1 1\n", 2, "'fluid.1' is missing");
  expect_error("[probe]\npoint.3 = 0 0\npoint.1 = 0 0\n", 2, "'probe.point.2' is missing");
}

static void test_syntax(void **state) {
  static const char nul[] = "dx = 1\nsteps = 2\0\n";
  (void)state;
  expect_error("dx = 1\n[solver\n", 2, "section header without ']'");
  expect_error("[solver] tolerance = 1\n", 1, "text after ']' in section header");
  expect_error("[ ]\n", 1, "empty section name");
  expect_error("\n\n[solvr]\n", 3, "unknown section '[solvr]' (did you mean '[solver]'?)");
  expect_error("[nothing_like_it]\n", 1, "no key starts with 'nothing_like_it.'");
  expect_error("dx 1\n", 1, "expected 'key = value', '[section]' or a comment, got 'dx 1'");
  expect_error(" = 1\n", 1, "missing key name before '='");
  expect_error_n(nul, sizeof nul - 1, 2, "NUL byte");
}

static void test_error_stops_at_first(void **state) {
  tparams p;
  isph_error e;
  (void)state;
  assert_int_equal(parse("dx = 2\ngravity = 1 abc\ndx = x\n", &p, &e), ISPH_E_INPUT);
  assert_int_equal(e.line, 2);
  assert_true(p.dx == 2);                          /* lines before the error were applied */
  assert_true(p.gravity[0] == 0);                  /* the bad line wrote nothing */
  assert_int_equal(e.code, ISPH_E_INPUT);
  assert_int_equal(isph_case_parse(keys, NKEYS, &p, NULL, "", 0, "t.case", &e), ISPH_E_ARG);
}

/* Random texts from pieces of case files (tu_rng, fixed seed): the parser
 * must never crash, and must answer OK or ISPH_E_INPUT at a line that exists
 * with a message. Run under -fsanitize=address,undefined it also checks that
 * nothing is read or written out of bounds. */
static uint32_t draw(uint64_t *s) { return (uint32_t)(tu_rng(s) >> 32); }

static void test_random_text(void **state) {
  static const char *const pieces[] = {
      "dx", "steps", "kernel", "gravity", "fluid.", "probe.point.", "solver.", "tolerance",
      "[solver]", "[probe]", "[", "]", "=", " = ", " ", "\t", "\n", "\r\n", "\r", "#", ";",
      "1", "0", "-", "+", ".", "e", "9", "1e-3", "0.5", "cubic", "yes", "nan", "0x1", "\0", "x"};
  char text[512];
  uint64_t seed = 12345u;
  int trial, lines, i;
  (void)state;
  for (trial = 0; trial < 20000; trial++) {
    size_t len = 0, n;
    tparams p;
    isph_error e;
    isph_status st;
    int pieces_n = (int)(draw(&seed) % 40);
    for (i = 0; i < pieces_n; i++) {
      const char *pc = pieces[draw(&seed) % (sizeof pieces / sizeof pieces[0])];
      n = pc[0] ? strlen(pc) : 1; /* "\0" is one NUL byte */
      assert_true(len + n <= sizeof text); /* 40 pieces of at most 12 bytes */
      memcpy(text + len, pc, n);
      len += n;
    }
    for (i = 0, lines = 0; i < (int)len; i++) lines += text[i] == '\n';
    if (len > 0 && text[len - 1] != '\n') lines++;
    st = parse_n(text, len, &p, &e);
    if (st == ISPH_OK) continue;
    if (st != ISPH_E_INPUT || e.line < 1 || e.line > lines || !e.message[0])
      fail_msg("trial %d: status %d line %d of %d: \"%s\"", trial, st, e.line, lines, e.message);
  }
}

/* ---- --set ---------------------------------------------------------------------- */

static isph_status set(tparams *p, const char *a, isph_error *e) {
  isph_error_clear(e);
  return isph_case_set(keys, NKEYS, p, a, e);
}

static void expect_set_error(tparams *p, const char *a, const char *needle) {
  isph_error e;
  isph_status st = set(p, a, &e);
  if (st != ISPH_E_INPUT || e.line != 0 || strcmp(e.file, "--set") != 0 ||
      !strstr(e.message, needle))
    fail_msg("--set \"%s\": got status %d at %s:%d \"%s\"; expected \"%s\"", a, st, e.file, e.line,
             e.message, needle);
}

static void test_set(void **state) {
  tparams p;
  isph_error e;
  (void)state;
  expect_ok("solver.tolerance = 1e-9\nfluid.1 = 0 0 1 1\n", &p);
  assert_int_equal(set(&p, "solver.tolerance=1e-3", &e), ISPH_OK); /* repeats a file key */
  assert_true(p.tolerance == (isph_real)1e-3);
  assert_int_equal(set(&p, "  dx =  0.125 ", &e), ISPH_OK);
  assert_true(p.dx == (isph_real)0.125);
  assert_int_equal(set(&p, "kernel=wendland", &e), ISPH_OK);
  assert_int_equal(p.kernel, 0);
  assert_int_equal(set(&p, "fluid.2 = 1 1 2 2", &e), ISPH_OK); /* the next entry */
  assert_int_equal(p.nfluid, 2);
  assert_int_equal(set(&p, "fluid.1 = -1 -1 0 0", &e), ISPH_OK); /* replaces one */
  assert_int_equal(p.nfluid, 2);
  assert_true(p.fluid[0][0] == -1 && p.fluid[1][3] == 2);
  expect_set_error(&p, "solver.tolerance=abc",
                   "--set solver.tolerance=abc: 'solver.tolerance' needs one number");
  assert_true(p.tolerance == (isph_real)1e-3); /* unchanged */
  expect_set_error(&p, "solver.tolerence=1", "(did you mean 'solver.tolerance'?)");
  expect_set_error(&p, "fluid.4=0 0 1 1", "'fluid.4' would leave a gap: 2 entries of 'fluid' set");
  expect_set_error(&p, "dx", "--set dx: expected KEY=VALUE");
  expect_set_error(&p, "", "expected KEY=VALUE");
  expect_set_error(&p, "dx=-1", "'dx' = -1 is out of range");
}

/* A --set longer than a case line: refused whole, its text shown cut short
 * with "...", the message ending in whole words; escape codes of a garbage
 * file or option are shown as \xNN, never passed to the terminal. */
static void test_long_and_garbage_text(void **state) {
  char big[400];
  tparams p;
  isph_error e;
  size_t n;
  (void)state;
  memset(big, '1', sizeof big - 1);
  big[sizeof big - 1] = '\0';
  memcpy(big, "dx=", 3);
  expect_ok("dx = 0.1\n", &p);
  expect_set_error(&p, big, "...: 399 bytes, longer than a case line may be (255 bytes");
  assert_int_equal(set(&p, big, &e), ISPH_E_INPUT);
  n = strlen(e.message);
  printf("  %s\n", e.message);
  assert_true(n < sizeof e.message - 1);
  assert_true(e.message[n - 1] == ')'); /* whole, not cut mid-word */
  expect_error("dx = 0.1\n\033[31mred = 3\n", 2, "unknown key '\\x1b[31mred'");
  expect_error("fluid.1 = 0 0 \033]0;title\007 1\n", 1, "got '\\x1b]0;title\\x07'");
  assert_int_equal(set(&p, "dx=\033[2J", &e), ISPH_E_INPUT);
  printf("  %s\n", e.message);
  assert_null(strchr(e.message, '\033'));
}

/* ---- defaults file ------------------------------------------------------------- */

static char *defaults_text(size_t *len) {
  isph_writer w;
  isph_error e;
  const fake_file *f;
  char *text;
  fake_port_reset();
  assert_int_equal(isph_writer_open(&w, "defaults.case", &e), ISPH_OK);
  isph_case_write_defaults(keys, NKEYS, &w);
  assert_int_equal(isph_writer_close(&w, &e), ISPH_OK);
  f = fake_port_file("defaults.case");
  assert_non_null(f);
  text = malloc(f->len + 1);
  assert_non_null(text);
  memcpy(text, f->data, f->len);
  text[f->len] = '\0';
  *len = f->len;
  return text;
}

static int occurrences(const char *text, const char *s) {
  int n = 0;
  for (; (text = strstr(text, s)) != NULL; text++) n++;
  return n;
}

static void test_write_defaults(void **state) {
  size_t len;
  char *text = defaults_text(&len);
  (void)state;
  /* reals in the fewest digits that read back to the same isph_real */
  assert_non_null(strstr(text, "# particle spacing [m] range [1e-06, 10]\ndx = 0.01\n"));
  assert_non_null(strstr(text, "\ngravity = 0 -9.81\n"));
  assert_non_null(strstr(text, "\ntolerance = 1e-08\n"));
  assert_non_null(
      strstr(text, "# smoothing kernel [-] one of wendland|cubic|quintic\nkernel = cubic\n"));
  assert_non_null(strstr(text, "# fluid rectangle [m] range [-10, 10]; up to 8 (ISPH_MAX_RECTS)"));
  assert_non_null(strstr(text, "\n# fluid.1 = x0 y0 x1 y1\n"));
  assert_non_null(strstr(text, "\n# point.1 = <2 numbers in m>\n"));
  assert_non_null(strstr(text, "\nverbose = yes\n"));
  assert_non_null(strstr(text, "\nsteps = 100\n"));
  assert_int_equal(occurrences(text, "[solver]\n"), 1); /* its two keys under one header */
  assert_int_equal(occurrences(text, "[time]\n"), 1);
  assert_int_equal(occurrences(text, "[probe]\n"), 1);
  assert_true(strstr(text, "\nsteps = ") < strstr(text, "[solver]")); /* no dot: first */
  assert_true(strstr(text, "\ngravity = ") < strstr(text, "[solver]"));
  assert_true(strstr(text, "tolerance = ") < strstr(text, "max_iter = "));
  assert_true(strstr(text, "max_iter = ") < strstr(text, "[time]"));
  free(text);
}

/* Parse the written defaults over a struct where every key holds another
 * value: the result must be the defaults, bit for bit. */
static void test_defaults_round_trip(void **state) {
  size_t len;
  char *text = defaults_text(&len);
  tparams p, d;
  isph_error e;
  int seen[SEEN_MAX];
  (void)state;
  defaults(&d);
  expect_ok("dx = 0.3\nsteps = 3\nkernel = quintic\ngravity = 1 2\n[solver]\ntolerance = 1e-3\n"
            "max_iter = 3\n[output]\nverbose = no\n[time]\ndt = 0.5\n",
            &p);
  assert_false(p.dx == d.dx || p.steps == d.steps || p.kernel == d.kernel || p.dt == d.dt);
  if (isph_case_parse(keys, NKEYS, &p, seen, text, len, "defaults.case", &e) != ISPH_OK)
    fail_msg("%s:%d: %s\n%s", e.file, e.line, e.message, text);
  assert_same(&p, &d);
  free(text);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_defaults),
      cmocka_unit_test(test_long_and_garbage_text),
      cmocka_unit_test(test_find_and_seen_size),
      cmocka_unit_test(test_full_file),
      cmocka_unit_test(test_crlf_no_final_newline),
      cmocka_unit_test(test_empty_file_gives_defaults),
      cmocka_unit_test(test_values),
      cmocka_unit_test(test_sections),
      cmocka_unit_test(test_longest_line),
      cmocka_unit_test(test_unknown_keys),
      cmocka_unit_test(test_duplicates),
      cmocka_unit_test(test_bad_numbers),
      cmocka_unit_test(test_ranges),
      cmocka_unit_test(test_components_and_words),
      cmocka_unit_test(test_gaps),
      cmocka_unit_test(test_syntax),
      cmocka_unit_test(test_error_stops_at_first),
      cmocka_unit_test(test_random_text),
      cmocka_unit_test(test_set),
      cmocka_unit_test(test_write_defaults),
      cmocka_unit_test(test_defaults_round_trip),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
