/* VTK output: the .vtp holds the expected arrays, whose base64 payloads
 * decode (with an independent decoder) to a UInt64 byte count and the exact
 * values; the .pvd lists the frames and times. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fake_port.h"
#include "out_vtk.h"
#include "testutil.h"

#if ISPH_REAL_FLOAT
#define REAL_TYPE "Float32"
#else
#define REAL_TYPE "Float64"
#endif

static int setup(void **state) {
  (void)state;
  fake_port_reset();
  return 0;
}

static uint64_t rng = 0x2545F4914F6CDD1Dull;
static uint64_t next_u64(void) { return tu_rng(&rng); }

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

/* RFC 4648 base64, decoded with a search in the alphabet (independent of the
 * writer's table-driven encoder). Whitespace is skipped; returns the byte
 * count, or -1 on a character outside the alphabet, misplaced padding or a
 * length that is not whole 4-character quanta. */
static long b64_decode(const char *s, const char *end, unsigned char *out) {
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  unsigned long acc = 0;
  int nbits = 0, pad = 0;
  long n = 0, nchars = 0;
  for (; s < end; s++) {
    const char *d;
    if (*s == ' ' || *s == '\n' || *s == '\r' || *s == '\t') continue;
    nchars++;
    if (*s == '=') {
      pad++;
      continue;
    }
    if (pad) return -1; /* data after padding */
    d = strchr(digits, *s);
    if (!d || !*s) return -1;
    acc = (acc << 6) | (unsigned long)(d - digits);
    nbits += 6;
    if (nbits >= 8) {
      nbits -= 8;
      out[n++] = (unsigned char)((acc >> nbits) & 0xFFu);
    }
  }
  if (nchars % 4 != 0 || pad > 2) return -1; /* RFC 4648 section 4: whole quanta */
  return n;
}

static uint64_t get_le(const unsigned char *p, int nbytes) {
  uint64_t v = 0;
  int k;
  for (k = nbytes - 1; k >= 0; k--) v = (v << 8) | p[k];
  return v;
}

/* The DataArray whose Name is `name`: its opening tag (copied into tag) and
 * its payload decoded into out; returns the decoded byte count. */
static long array_payload(const char *xml, const char *name, char *tag, size_t tagmax,
                          unsigned char *out) {
  char key[96];
  const char *at, *open, *gt, *close;
  snprintf(key, sizeof key, "Name=\"%s\"", name);
  at = strstr(xml, key);
  if (!at) {
    print_error("no DataArray named %s\n", name);
    return -2;
  }
  open = at;
  while (open > xml && strncmp(open, "<DataArray", 10) != 0) open--;
  gt = strchr(at, '>');
  close = strstr(gt, "</DataArray>");
  if (!gt || !close || (size_t)(gt - open + 1) >= tagmax) return -2;
  memcpy(tag, open, (size_t)(gt - open + 1));
  tag[gt - open + 1] = '\0';
  return b64_decode(gt + 1, close, out);
}

/* Check the UInt64 little-endian byte count that leads every payload. */
static void expect_count(long got, const unsigned char *payload, uint64_t nbytes) {
  assert_true(got >= 8);
  assert_true(get_le(payload, 8) == nbytes);
  assert_int_equal(got, (long)(8 + nbytes));
}

static isph_real real_at(const unsigned char *p) {
  isph_real v;
#if ISPH_REAL_FLOAT
  uint32_t b = (uint32_t)get_le(p, 4);
#else
  uint64_t b = get_le(p, 8);
#endif
  memcpy(&v, &b, sizeof v);
  return v;
}

static int same_bits(isph_real a, isph_real b) { return memcmp(&a, &b, sizeof a) == 0; }

#define N 13

static void test_polydata_arrays(void **state) {
  static isph_real x[N], y[N], p[N];
  static int id[N];
  static unsigned char kind[N];
  static unsigned char out[4096];
  const size_t rb = sizeof(isph_real);
  isph_column cols[3];
  isph_writer w;
  isph_error err;
  char tag[256], *xml;
  long got;
  int i;
  (void)state;
  for (i = 0; i < N; i++) {
    x[i] = (isph_real)i * ISPH_R(0.25);
    y[i] = ISPH_R(1.0) / (isph_real)(i + 3);
    p[i] = (isph_real)((double)(int64_t)next_u64() * 1e-12);
    id[i] = (int)(next_u64() >> 33) - (1 << 30);
    kind[i] = (unsigned char)(next_u64() >> 56);
  }
  id[0] = -1; /* two's complement bytes ff ff ff ff */
  memset(cols, 0, sizeof cols);
  cols[0].name = "p";
  cols[0].real = p;
  cols[1].name = "id";
  cols[1].integer = id;
  cols[2].name = "kind";
  cols[2].byte = kind;
  assert_int_equal(isph_writer_open(&w, "f.vtp", &err), ISPH_OK);
  assert_int_equal(isph_vtk_write_polydata(&w, N, x, y, cols, 3, &err), ISPH_OK);
  assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
  xml = file_text("f.vtp");

  assert_non_null(strstr(xml, "<VTKFile type=\"PolyData\""));
  assert_non_null(strstr(xml, "header_type=\"UInt64\""));
  assert_non_null(strstr(xml, "byte_order=\"LittleEndian\""));
  assert_non_null(strstr(xml, "NumberOfPoints=\"13\" NumberOfVerts=\"13\""));
  assert_non_null(strstr(xml, "</VTKFile>"));
  assert_true(strstr(xml, "<PointData>") < strstr(xml, "Name=\"p\""));
  assert_true(strstr(xml, "Name=\"kind\"") < strstr(xml, "</PointData>"));

  got = array_payload(xml, "p", tag, sizeof tag, out);
  assert_non_null(strstr(tag, "type=\"" REAL_TYPE "\""));
  assert_non_null(strstr(tag, "format=\"binary\""));
  expect_count(got, out, N * rb);
  for (i = 0; i < N; i++) assert_true(same_bits(real_at(out + 8 + i * rb), p[i])); /* exact */

  got = array_payload(xml, "id", tag, sizeof tag, out);
  assert_non_null(strstr(tag, "type=\"Int32\""));
  expect_count(got, out, N * 4);
  for (i = 0; i < N; i++) assert_int_equal((int32_t)(uint32_t)get_le(out + 8 + 4 * i, 4), id[i]);

  got = array_payload(xml, "kind", tag, sizeof tag, out);
  assert_non_null(strstr(tag, "type=\"UInt8\""));
  expect_count(got, out, N);
  assert_memory_equal(out + 8, kind, N);

  got = array_payload(xml, "Points", tag, sizeof tag, out);
  assert_non_null(strstr(tag, "NumberOfComponents=\"3\""));
  assert_non_null(strstr(tag, "type=\"" REAL_TYPE "\""));
  assert_true(strstr(xml, "<Points>") < strstr(xml, "Name=\"Points\""));
  expect_count(got, out, 3 * N * rb);
  for (i = 0; i < N; i++) {
    assert_true(same_bits(real_at(out + 8 + (3 * i) * rb), x[i]));
    assert_true(same_bits(real_at(out + 8 + (3 * i + 1) * rb), y[i]));
    assert_true(same_bits(real_at(out + 8 + (3 * i + 2) * rb), 0));
  }

  got = array_payload(xml, "connectivity", tag, sizeof tag, out);
  assert_true(strstr(xml, "<Verts>") < strstr(xml, "Name=\"connectivity\""));
  expect_count(got, out, N * 4);
  for (i = 0; i < N; i++) assert_int_equal(get_le(out + 8 + 4 * i, 4), i);
  got = array_payload(xml, "offsets", tag, sizeof tag, out);
  expect_count(got, out, N * 4);
  for (i = 0; i < N; i++) assert_int_equal(get_le(out + 8 + 4 * i, 4), i + 1);
  free(xml);
}

/* Payload lengths of every residue mod 3 (base64 padding "", "==", "="), and
 * n = 0 (a bare byte count). */
static void test_base64_padding(void **state) {
  static unsigned char kind[8], out[64];
  static const isph_real xy[8] = {0};
  isph_column col;
  char tag[256], *xml;
  int n;
  (void)state;
  for (n = 0; n < 8; n++) kind[n] = (unsigned char)(200 + n);
  for (n = 0; n <= 4; n++) {
    isph_writer w;
    isph_error err;
    long got;
    memset(&col, 0, sizeof col);
    col.name = "kind";
    col.byte = kind;
    fake_port_reset();
    assert_int_equal(isph_writer_open(&w, "k.vtp", &err), ISPH_OK);
    assert_int_equal(isph_vtk_write_polydata(&w, n, xy, xy, &col, 1, &err), ISPH_OK);
    assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
    xml = file_text("k.vtp");
    got = array_payload(xml, "kind", tag, sizeof tag, out);
    expect_count(got, out, (uint64_t)n);
    assert_memory_equal(out + 8, kind, (size_t)n);
    free(xml);
  }
}

static void test_polydata_bad_arguments(void **state) {
  static const isph_real v[2] = {1, 2};
  static const int k[2] = {1, 2};
  isph_column col;
  isph_writer w;
  isph_error err;
  (void)state;
  memset(&col, 0, sizeof col);
  col.name = "a";
  assert_int_equal(isph_writer_open(&w, "bad.vtp", &err), ISPH_OK);
  assert_int_equal(isph_vtk_write_polydata(&w, 2, v, v, &col, 1, &err), ISPH_E_ARG); /* no data */
  assert_non_null(strstr(err.message, "'a'"));
  col.real = v;
  col.integer = k;
  assert_int_equal(isph_vtk_write_polydata(&w, 2, v, v, &col, 1, &err), ISPH_E_ARG); /* two */
  col.integer = NULL;
  col.name = "a<b";
  assert_int_equal(isph_vtk_write_polydata(&w, 2, v, v, &col, 1, &err), ISPH_E_ARG);
  assert_string_equal(err.message, "vtk: column 0 has name 'a<b': a name must be non-empty, without ',' '\"' '<' '>' "
                                   "'&' or control characters");
  col.name = "a";
  assert_int_equal(isph_vtk_write_polydata(&w, 2, NULL, v, &col, 1, &err), ISPH_E_ARG);
  assert_int_equal(isph_vtk_write_polydata(&w, -1, v, v, &col, 1, &err), ISPH_E_ARG);
  assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
  assert_int_equal(fake_port_file("bad.vtp")->len, 0);
}

static void test_pvd(void **state) {
  static const char *const files[3] = {"frames/f_0000.vtp", "frames/f_0001.vtp", "a&b\".vtp"};
  double times[3];
  isph_writer w;
  isph_error err;
  char *xml, *p, *end;
  int k;
  (void)state;
  times[0] = 0.0;
  times[1] = 0.1;
  times[2] = 1.0 / 3.0;
  assert_int_equal(isph_writer_open(&w, "run.pvd", &err), ISPH_OK);
  assert_int_equal(isph_pvd_write(&w, 3, times, files, &err), ISPH_OK);
  assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
  xml = file_text("run.pvd");
  assert_non_null(strstr(xml, "<VTKFile type=\"Collection\""));
  assert_non_null(strstr(xml, "</Collection>"));
  p = xml;
  for (k = 0; k < 3; k++) {
    char want[64];
    double t;
    p = strstr(p, "<DataSet timestep=\"");
    assert_non_null(p);
    p += strlen("<DataSet timestep=\"");
    t = strtod(p, &end);
    assert_int_equal(*end, '"');
    assert_true(memcmp(&t, &times[k], sizeof t) == 0); /* exact: printed with %.17g */
    snprintf(want, sizeof want, "file=\"%s\"", k < 2 ? files[k] : "a&amp;b&quot;.vtp");
    assert_non_null(strstr(end, want));
    if (k < 2) assert_true(strstr(end, want) < strstr(end + 1, "<DataSet"));
  }
  assert_null(strstr(p, "<DataSet"));
  free(xml);
}

static void test_pvd_bad_arguments(void **state) {
  static const char *const files[1] = {"f.vtp"};
  double t[1];
  isph_writer w;
  isph_error err;
  volatile double zero = 0.0;
  (void)state;
  t[0] = zero / zero;
  assert_int_equal(isph_writer_open(&w, "bad.pvd", &err), ISPH_OK);
  assert_int_equal(isph_pvd_write(&w, 1, t, files, &err), ISPH_E_ARG);
  assert_non_null(strstr(err.message, "f.vtp"));
  assert_int_equal(isph_pvd_write(&w, 1, NULL, files, &err), ISPH_E_ARG);
  assert_int_equal(isph_pvd_write(&w, -1, t, files, &err), ISPH_E_ARG);
  assert_int_equal(isph_writer_close(&w, &err), ISPH_OK);
  assert_int_equal(fake_port_file("bad.pvd")->len, 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup(test_polydata_arrays, setup),
      cmocka_unit_test_setup(test_base64_padding, setup),
      cmocka_unit_test_setup(test_polydata_bad_arguments, setup),
      cmocka_unit_test_setup(test_pvd, setup),
      cmocka_unit_test_setup(test_pvd_bad_arguments, setup),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
