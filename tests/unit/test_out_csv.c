/* CSV output: a table and a series parse back exactly; bad arguments write
 * nothing. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fake_port.h"
#include "out_csv.h"
#include "testutil.h"

static int setup(void **state) {
  (void)state;
  fake_port_reset();
  return 0;
}

static uint64_t rng = 0x9E3779B97F4A7C15ull;
static uint64_t next_u64(void) { return tu_rng(&rng); }

/* Values of every magnitude and sign, from random bits (finite only). */
static isph_real random_real(void) {
  for (;;) {
    uint64_t b = next_u64();
#if ISPH_REAL_FLOAT
    uint32_t bits = (uint32_t)b;
    float v;
    memcpy(&v, &bits, 4);
#else
    double v;
    memcpy(&v, &b, 8);
#endif
    if (isph_finite(v)) return v;
  }
}

static int same_bits(isph_real a, isph_real b) { return memcmp(&a, &b, sizeof a) == 0; }

static char *file_text(const char *name) {
  const fake_file *f = fake_port_file(name);
  char *s;
  assert_non_null(f);
  s = malloc(f->len + 1);
  assert_non_null(s);
  memcpy(s, f->data, f->len);
  s[f->len] = '\0';
  return s;
}

/* Split s in place at sep; returns the number of fields, at most max. */
static int split(char *s, char sep, char **fields, int max) {
  int n = 0;
  for (;;) {
    char *e = strchr(s, sep);
    if (n == max) return max + 1;
    fields[n++] = s;
    if (!e) return n;
    *e = '\0';
    s = e + 1;
  }
}

#define NROWS 200

static void test_table_round_trip(void **state) {
  static isph_real x[NROWS], p[NROWS];
  static int id[NROWS];
  static unsigned char kind[NROWS];
  static char *lines[NROWS + 3];
  isph_column cols[4];
  isph_writer w;
  isph_error err;
  char *text, *cell[8];
  int i, nlines;
  (void)state;
  for (i = 0; i < NROWS; i++) {
    x[i] = (isph_real)i * ISPH_R(0.001); /* ordinary positions */
    p[i] = random_real();                /* every exponent */
    id[i] = (int)(next_u64() >> 33) - (1 << 30);
    kind[i] = (unsigned char)(next_u64() >> 56);
  }
  id[0] = -2147483647 - 1;
  id[1] = 2147483647;
  memset(cols, 0, sizeof cols);
  cols[0].name = "x";
  cols[0].real = x;
  cols[1].name = "p";
  cols[1].real = p;
  cols[2].name = "id";
  cols[2].integer = id;
  cols[3].name = "kind";
  cols[3].byte = kind;
  assert_int_equal(isph_writer_open(&w, "table.csv", &err), ISPH_OK);
  assert_int_equal(isph_csv_write_table(&w, NROWS, cols, 4, &err), ISPH_OK);
  assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);

  text = file_text("table.csv");
  nlines = split(text, '\n', lines, NROWS + 2);
  assert_int_equal(nlines, NROWS + 2); /* header, rows, and "" after the last '\n' */
  assert_string_equal(lines[NROWS + 1], "");
  assert_int_equal(split(lines[0], ',', cell, 8), 4);
  assert_string_equal(cell[0], "x");
  assert_string_equal(cell[1], "p");
  assert_string_equal(cell[2], "id");
  assert_string_equal(cell[3], "kind");
  for (i = 0; i < NROWS; i++) {
    char *end;
    assert_int_equal(split(lines[i + 1], ',', cell, 8), 4);
    /* reals: tolerance none, %.17g / %.9g round-trip (IEEE 754-2008 5.12.2) */
    assert_true(same_bits((isph_real)strtod(cell[0], &end), x[i]) && *end == '\0');
    if (!same_bits((isph_real)strtod(cell[1], &end), p[i]) || *end != '\0') {
      print_error("row %d: p %.17g written as '%s'\n", i, (double)p[i], cell[1]);
      fail();
    }
    /* integers print as integers: digits and an optional sign only */
    assert_int_equal(strspn(cell[2], "-0123456789"), strlen(cell[2]));
    assert_int_equal(strtol(cell[2], &end, 10), id[i]);
    assert_int_equal(strspn(cell[3], "0123456789"), strlen(cell[3]));
    assert_int_equal(strtol(cell[3], &end, 10), kind[i]);
  }
  free(text);
}

static void test_empty_table_is_header(void **state) {
  static const isph_real none[1] = {0};
  isph_column col;
  isph_writer w;
  isph_error err;
  char *text;
  (void)state;
  memset(&col, 0, sizeof col);
  col.name = "t";
  col.real = none;
  assert_int_equal(isph_writer_open(&w, "e.csv", &err), ISPH_OK);
  assert_int_equal(isph_csv_write_table(&w, 0, &col, 1, &err), ISPH_OK);
  assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
  text = file_text("e.csv");
  assert_string_equal(text, "t\n");
  free(text);
}

static void test_bad_columns_write_nothing(void **state) {
  static const isph_real r[2] = {1, 2};
  static const int k[2] = {3, 4};
  isph_column cols[2];
  isph_writer w;
  isph_error err;
  (void)state;
  memset(cols, 0, sizeof cols);
  cols[0].name = "a";
  cols[0].real = r;
  cols[1].name = "b";
  cols[1].real = r;
  cols[1].integer = k; /* two data pointers */
  assert_int_equal(isph_writer_open(&w, "bad.csv", &err), ISPH_OK);
  assert_int_equal(isph_csv_write_table(&w, 2, cols, 2, &err), ISPH_E_ARG);
  assert_string_equal(err.message, "csv: column 'b' has 2 data pointers; exactly one of real, integer, byte must be set");
  cols[1].real = NULL;
  cols[1].integer = NULL; /* no data pointer */
  assert_int_equal(isph_csv_write_table(&w, 2, cols, 2, &err), ISPH_E_ARG);
  cols[1].integer = k;
  cols[1].name = "b,c"; /* would split the header */
  assert_int_equal(isph_csv_write_table(&w, 2, cols, 2, &err), ISPH_E_ARG);
  assert_string_equal(err.message, "csv: column 1 has name 'b,c': a name must be non-empty, without ',' '\"' '<' '>' "
                                   "'&' or control characters");
  cols[1].name = "";
  assert_int_equal(isph_csv_write_table(&w, 2, cols, 2, &err), ISPH_E_ARG);
  assert_int_equal(isph_csv_write_table(&w, -1, cols, 1, &err), ISPH_E_ARG);
  assert_int_equal(isph_csv_write_table(&w, 2, cols, 0, &err), ISPH_E_ARG);
  assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
  assert_int_equal(fake_port_file("bad.csv")->len, 0);
}

/* A series: header once, then rows appended; counters print as integers and
 * every value parses back exactly. */
static void test_series(void **state) {
  static const char *const names[4] = {"step", "t", "dt", "residual"};
  double rows[3][4];
  static char *lines[8];
  isph_writer w;
  isph_error err;
  char *text, *cell[8], *end;
  int r, c;
  (void)state;
  for (r = 0; r < 3; r++) {
    rows[r][0] = 1000.0 * r + 1;
    rows[r][1] = 0.1 * (r + 1);
    rows[r][2] = (double)random_real();
    rows[r][3] = 1e-9 / (r + 3);
    /* the values a solver hands over are isph_real: round them so (a float
     * build's 9 digits are exact only for floats) */
    for (c = 0; c < 4; c++) rows[r][c] = (double)(isph_real)rows[r][c];
  }
  assert_int_equal(isph_writer_open(&w, "series.csv", &err), ISPH_OK);
  assert_int_equal(isph_csv_write_header(&w, names, 4, &err), ISPH_OK);
  for (r = 0; r < 3; r++) assert_int_equal(isph_csv_write_row(&w, rows[r], 4, &err), ISPH_OK);
  assert_int_equal(isph_csv_write_row(&w, rows[0], 0, &err), ISPH_E_ARG);
  assert_int_equal(isph_csv_write_header(&w, names, 0, &err), ISPH_E_ARG);
  assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
  text = file_text("series.csv");
  assert_int_equal(split(text, '\n', lines, 6), 5);
  assert_string_equal(lines[0], "step,t,dt,residual");
  for (r = 0; r < 3; r++) {
    assert_int_equal(split(lines[r + 1], ',', cell, 8), 4);
    assert_int_equal(strspn(cell[0], "0123456789"), strlen(cell[0])); /* "1001", not "1001.0" */
    for (c = 0; c < 4; c++) {
      /* tolerance none: isph_writer_real round-trips every isph_real */
      double back = strtod(cell[c], &end);
      assert_int_equal(*end, '\0');
      assert_true(same_bits((isph_real)back, (isph_real)rows[r][c]));
    }
  }
  free(text);
}

/* A series row with a word in it (series.csv's dt_limit): the word where it
 * was asked for, first, between values or last; a word that is not a plain
 * name is refused and writes nothing. */
static void test_series_word(void **state) {
  static const double v[2] = {1, 0.5};
  isph_writer w;
  isph_error err;
  char *text;
  (void)state;
  assert_int_equal(isph_writer_open(&w, "words.csv", &err), ISPH_OK);
  assert_int_equal(isph_csv_write_row_word(&w, v, 2, 0, "courant", &err), ISPH_OK);
  assert_int_equal(isph_csv_write_row_word(&w, v, 2, 1, "viscous+landing", &err), ISPH_OK);
  assert_int_equal(isph_csv_write_row_word(&w, v, 2, 2, "dt_max", &err), ISPH_OK);
  assert_int_equal(isph_csv_write_row_word(&w, v, 0, 0, "force", &err), ISPH_OK);
  assert_int_equal(isph_csv_write_row_word(&w, v, 2, 1, "a,b", &err), ISPH_E_ARG);
  assert_int_equal(isph_csv_write_row_word(&w, v, 2, 1, "", &err), ISPH_E_ARG);
  assert_int_equal(isph_csv_write_row_word(&w, v, 2, 3, "x", &err), ISPH_E_ARG);
  assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
  text = file_text("words.csv");
  assert_string_equal(text, "courant,1,0.5\n1,viscous+landing,0.5\n1,0.5,dt_max\nforce\n");
  free(text);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup(test_table_round_trip, setup),
      cmocka_unit_test_setup(test_empty_table_is_header, setup),
      cmocka_unit_test_setup(test_bad_columns_write_nothing, setup),
      cmocka_unit_test_setup(test_series, setup),
      cmocka_unit_test_setup(test_series_word, setup),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
