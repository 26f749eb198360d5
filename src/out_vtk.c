/* VTK XML PolyData and PVD output (src/out_vtk.h). */
#include "out_vtk.h"

#include <stdint.h>
#include <string.h>

/* The bit copies below need IEEE types of exactly these widths. */
typedef char vtk_double_is_8_bytes[sizeof(double) == 8 ? 1 : -1];
typedef char vtk_float_is_4_bytes[sizeof(float) == 4 ? 1 : -1];

#if ISPH_REAL_FLOAT
#define REAL_TYPE "Float32"
#define REAL_BYTES 4
#else
#define REAL_TYPE "Float64"
#define REAL_BYTES 8
#endif

/* ---- base64 (RFC 4648 section 4), streamed into the writer -------------- */

typedef struct b64 {
  isph_writer *w;
  unsigned char in[3];
  int nin;
  char out[192]; /* a multiple of 4 */
  int nout;
} b64;

static const char b64_digits[] =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

static void b64_quad(b64 *b, int valid) {
  unsigned long v = ((unsigned long)b->in[0] << 16) | ((unsigned long)b->in[1] << 8) | b->in[2];
  b->out[b->nout++] = b64_digits[(v >> 18) & 63];
  b->out[b->nout++] = b64_digits[(v >> 12) & 63];
  b->out[b->nout++] = valid > 1 ? b64_digits[(v >> 6) & 63] : '=';
  b->out[b->nout++] = valid > 2 ? b64_digits[v & 63] : '=';
  if (b->nout == (int)sizeof b->out) {
    isph_writer_bytes(b->w, b->out, (size_t)b->nout);
    b->nout = 0;
  }
}

static void b64_byte(b64 *b, unsigned c) {
  b->in[b->nin++] = (unsigned char)c;
  if (b->nin == 3) {
    b64_quad(b, 3);
    b->nin = 0;
  }
}

static void b64_end(b64 *b) {
  if (b->nin) {
    int valid = b->nin;
    while (b->nin < 3) b->in[b->nin++] = 0;
    b64_quad(b, valid);
    b->nin = 0;
  }
  isph_writer_bytes(b->w, b->out, (size_t)b->nout);
  b->nout = 0;
}

/* ---- little-endian values ----------------------------------------------- */

static void le(b64 *b, uint64_t v, int nbytes) {
  int k;
  for (k = 0; k < nbytes; k++) b64_byte(b, (unsigned)((v >> (8 * k)) & 0xffu));
}

/* The IEEE bit pattern of v (as isph_real), least significant byte first. */
static void le_real(b64 *b, isph_real v) {
#if ISPH_REAL_FLOAT
  uint32_t bits;
#else
  uint64_t bits;
#endif
  memcpy(&bits, &v, sizeof bits);
  le(b, (uint64_t)bits, REAL_BYTES);
}

/* Two's complement of v in 32 bits (conversion to unsigned is modulo 2^32). */
static void le_int(b64 *b, int v) { le(b, (uint64_t)(uint32_t)v, 4); }

/* ---- XML ---------------------------------------------------------------- */

/* Attribute text with the five XML metacharacters escaped (XML 1.0, 2.4). */
static void xml_text(isph_writer *w, const char *s) {
  for (; *s; s++) {
    switch (*s) {
    case '&': isph_writer_bytes(w, "&amp;", 5); break;
    case '<': isph_writer_bytes(w, "&lt;", 4); break;
    case '>': isph_writer_bytes(w, "&gt;", 4); break;
    case '"': isph_writer_bytes(w, "&quot;", 6); break;
    case '\'': isph_writer_bytes(w, "&apos;", 6); break;
    default: isph_writer_bytes(w, s, 1); break;
    }
  }
}

/* Opens a binary DataArray and its base64 stream with the UInt64 byte count. */
static void array_open(b64 *b, isph_writer *w, const char *type, const char *name, int ncomp,
                       uint64_t nbytes) {
  isph_writer_printf(w, "        <DataArray type=\"%s\"", type);
  if (name) {
    isph_writer_bytes(w, " Name=\"", 7);
    xml_text(w, name);
    isph_writer_bytes(w, "\"", 1);
  }
  if (ncomp > 1) isph_writer_printf(w, " NumberOfComponents=\"%d\"", ncomp);
  isph_writer_printf(w, " format=\"binary\">\n          ");
  b->w = w;
  b->nin = 0;
  b->nout = 0;
  le(b, nbytes, 8);
}

static void array_close(b64 *b, isph_writer *w) {
  b64_end(b);
  isph_writer_printf(w, "\n        </DataArray>\n");
}

static void column_array(isph_writer *w, int n, const isph_column *col) {
  b64 b;
  int i;
  if (col->real) {
    array_open(&b, w, REAL_TYPE, col->name, 1, (uint64_t)n * REAL_BYTES);
    for (i = 0; i < n; i++) le_real(&b, col->real[i]);
  } else if (col->integer) {
    array_open(&b, w, "Int32", col->name, 1, (uint64_t)n * 4);
    for (i = 0; i < n; i++) le_int(&b, col->integer[i]);
  } else {
    array_open(&b, w, "UInt8", col->name, 1, (uint64_t)n);
    for (i = 0; i < n; i++) b64_byte(&b, col->byte[i]);
  }
  array_close(&b, w);
}

static void points(isph_writer *w, int n, const isph_real *x, const isph_real *y) {
  b64 b;
  int i;
  array_open(&b, w, REAL_TYPE, "Points", 3, (uint64_t)n * 3 * REAL_BYTES);
  for (i = 0; i < n; i++) {
    le_real(&b, x[i]);
    le_real(&b, y[i]);
    le_real(&b, 0);
  }
  array_close(&b, w);
}

/* One VTK_VERTEX cell per point: connectivity i, end offset i + 1. */
static void verts(isph_writer *w, int n) {
  b64 b;
  int i;
  array_open(&b, w, "Int32", "connectivity", 1, (uint64_t)n * 4);
  for (i = 0; i < n; i++) le_int(&b, i);
  array_close(&b, w);
  array_open(&b, w, "Int32", "offsets", 1, (uint64_t)n * 4);
  for (i = 0; i < n; i++) le_int(&b, i + 1);
  array_close(&b, w);
}

/* ---- argument checks ------------------------------------------------------ */

static isph_status check(int n, const isph_real *x, const isph_real *y, const isph_column *cols,
                         int ncols, isph_error *err) {
  if (n < 0 || ncols < 0 || (n > 0 && (!x || !y)) || (ncols > 0 && !cols))
    return isph_error_set(err, ISPH_E_ARG,
                          "vtk: %d points, %d columns, x %s, y %s, columns %s (need n >= 0, "
                          "ncols >= 0 and the arrays they count)",
                          n, ncols, x ? "set" : "NULL", y ? "set" : "NULL", cols ? "set" : "NULL");
  return isph_columns_check("vtk", cols, ncols, err);
}

/* ---- public ----------------------------------------------------------------- */

isph_status isph_vtk_write_polydata(isph_writer *w, int n, const isph_real *x, const isph_real *y,
                                    const isph_column *cols, int ncols, isph_error *err) {
  int c;
  isph_status s = check(n, x, y, cols, ncols, err);
  if (s != ISPH_OK) return s;
  isph_writer_printf(w, "<?xml version=\"1.0\"?>\n"
                        "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
                        "header_type=\"UInt64\">\n"
                        "  <PolyData>\n");
  isph_writer_printf(w, "    <Piece NumberOfPoints=\"%d\" NumberOfVerts=\"%d\" NumberOfLines=\"0\" "
                        "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                     n, n);
  isph_writer_printf(w, "      <PointData>\n");
  for (c = 0; c < ncols; c++) column_array(w, n, &cols[c]);
  isph_writer_printf(w, "      </PointData>\n      <Points>\n");
  points(w, n, x, y);
  isph_writer_printf(w, "      </Points>\n      <Verts>\n");
  verts(w, n);
  isph_writer_printf(w, "      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n");
  return ISPH_OK;
}

isph_status isph_pvd_write(isph_writer *w, int nframes, const double *times,
                           const char *const *files, isph_error *err) {
  int k;
  if (nframes < 0 || (nframes > 0 && (!times || !files)))
    return isph_error_set(err, ISPH_E_ARG, "pvd: %d frames with times %s and files %s", nframes,
                          times ? "set" : "NULL", files ? "set" : "NULL");
  for (k = 0; k < nframes; k++) {
    if (!files[k] || !*files[k])
      return isph_error_set(err, ISPH_E_ARG, "pvd: frame %d has no file name", k);
    if (!isph_finite(times[k]))
      return isph_error_set(err, ISPH_E_ARG, "pvd: frame %d ('%s') has time %g; ParaView needs a "
                            "finite time", k, files[k], times[k]);
  }
  isph_writer_printf(w, "<?xml version=\"1.0\"?>\n"
                        "<VTKFile type=\"Collection\" version=\"0.1\" "
                        "byte_order=\"LittleEndian\">\n"
                        "  <Collection>\n");
  for (k = 0; k < nframes; k++) {
    /* %.17g: a double's time round-trips, whatever isph_real is. */
    isph_writer_printf(w, "    <DataSet timestep=\"%.17g\" group=\"\" part=\"0\" file=\"",
                       times[k]);
    xml_text(w, files[k]);
    isph_writer_printf(w, "\"/>\n");
  }
  isph_writer_printf(w, "  </Collection>\n</VTKFile>\n");
  return ISPH_OK;
}
