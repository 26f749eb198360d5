/* CSV tables through port sources (src/csvread.h). */
#include "csvread.h"

#include <stdlib.h>
#include <string.h>

isph_status isph_lines_open(isph_lines *r, const char *name, isph_error *err) {
  memset(r, 0, sizeof *r);
  if (!name || isph_port_source_open(&r->src, name) != 0)
    return isph_error_set(err, ISPH_E_IO, "cannot read '%s' (does it exist?)", name ? name : "(null)");
  r->open = 1;
  return ISPH_OK;
}

void isph_lines_close(isph_lines *r) {
  if (r->open) isph_port_source_close(&r->src);
  r->open = 0;
}

/* The next byte, or -1 at the end. */
static int next_byte(isph_lines *r) {
  if (r->at == r->len) {
    long got;
    if (r->eof || !r->open) return -1;
    got = isph_port_source_read(&r->src, r->buf, sizeof r->buf);
    if (got <= 0) {
      r->eof = 1;
      return -1;
    }
    r->len = (size_t)got;
    r->at = 0;
  }
  return (unsigned char)r->buf[r->at++];
}

long isph_lines_next(isph_lines *r, char *text, size_t n) {
  size_t k = 0;
  int c, any = 0, longer = 0;
  while ((c = next_byte(r)) >= 0) {
    any = 1;
    if (c == '\n') break;
    if (k + 1 < n) text[k++] = (char)c;
    else longer = 1;
  }
  if (!any) return -1;
  r->line++;
  if (k > 0 && text[k - 1] == '\r') k--;
  text[k] = '\0';
  return longer ? -2 : (long)k;
}

int isph_csv_split(char *text, char **fields, int max) {
  int n = 0;
  char *p = text;
  if (max < 1) return 0;
  fields[n++] = p;
  for (; *p; p++)
    if (*p == ',') {
      *p = '\0';
      if (n == max) break;
      fields[n++] = p + 1;
    }
  return n;
}

static double nan_value(void) { return strtod("nan", NULL); }

double isph_csv_number(const char *field) {
  char *end;
  double v;
  while (*field == ' ' || *field == '\t') field++;
  v = strtod(field, &end);
  if (end == field) return nan_value();
  while (*end == ' ' || *end == '\t') end++;
  return *end ? nan_value() : v;
}

/* The header line of an open table (comments and blank lines skipped). */
static isph_status header(isph_lines *r, const char *name, char *text, isph_csv_header *h, isph_error *err) {
  char *f[ISPH_CSV_MAX_COLS + 1];
  long got;
  int k;
  while ((got = isph_lines_next(r, text, ISPH_CSV_LINE_MAX)) != -1) {
    if (got == -2) return isph_error_at(err, ISPH_E_INPUT, name, (int)r->line, "line longer than ISPH_CSV_LINE_MAX=%d bytes", ISPH_CSV_LINE_MAX);
    if (got == 0 || text[0] == '#') continue;
    h->first_line = r->line;
    h->ncols = isph_csv_split(text, f, ISPH_CSV_MAX_COLS + 1);
    if (h->ncols > ISPH_CSV_MAX_COLS)
      return isph_error_at(err, ISPH_E_INPUT, name, (int)r->line, "more than ISPH_CSV_MAX_COLS=%d columns", ISPH_CSV_MAX_COLS);
    for (k = 0; k < h->ncols; k++) {
      const char *q = f[k];
      size_t n;
      while (*q == ' ') q++;
      n = strlen(q);
      while (n > 0 && q[n - 1] == ' ') n--;
      if (n >= ISPH_CSV_NAME_MAX)
        return isph_error_at(err, ISPH_E_INPUT, name, (int)r->line, "column name '%.20s...' longer than %d bytes", q,
                             ISPH_CSV_NAME_MAX - 1);
      memcpy(h->names[k], q, n);
      h->names[k][n] = '\0';
    }
    return ISPH_OK;
  }
  return isph_error_at(err, ISPH_E_INPUT, name, (int)r->line + 1, "no header line (column names) in the file");
}

isph_status isph_csv_scan(const char *name, isph_csv_header *h, isph_error *err) {
  char text[ISPH_CSV_LINE_MAX];
  isph_lines r;
  long got;
  isph_status st;
  memset(h, 0, sizeof *h);
  st = isph_lines_open(&r, name, err);
  if (st) return st;
  st = header(&r, name, text, h, err);
  while (!st && (got = isph_lines_next(&r, text, sizeof text)) != -1) {
    if (got == -2) st = isph_error_at(err, ISPH_E_INPUT, name, (int)r.line, "line longer than ISPH_CSV_LINE_MAX=%d bytes", ISPH_CSV_LINE_MAX);
    else if (got > 0 && text[0] != '#') h->rows++;
  }
  isph_lines_close(&r);
  return st;
}

int isph_csv_column(const isph_csv_header *h, const char *name) {
  int k;
  for (k = 0; k < h->ncols; k++)
    if (strcmp(h->names[k], name) == 0) return k;
  return -1;
}

/* The data rows of a table, one at a time, each split at its commas. */
typedef struct table_rows {
  isph_lines r;
  char text[ISPH_CSV_LINE_MAX];
  char *f[ISPH_CSV_MAX_COLS];
  int nf; /* fields of the row */
  isph_status st;
} table_rows;

/* Open the table and read past its header. */
static isph_status rows_open(table_rows *t, const char *name, isph_error *err) {
  isph_csv_header h;
  t->st = isph_lines_open(&t->r, name, err);
  if (!t->st) t->st = header(&t->r, name, t->text, &h, err);
  return t->st;
}

/* The next data row into t->f: 1, or 0 at the end or for a line too long
 * (t->st says which). */
static int rows_next(table_rows *t, const char *name, isph_error *err) {
  long n;
  while (!t->st && (n = isph_lines_next(&t->r, t->text, sizeof t->text)) != -1) {
    if (n == -2) {
      t->st = isph_error_at(err, ISPH_E_INPUT, name, (int)t->r.line, "line longer than ISPH_CSV_LINE_MAX=%d bytes",
                            ISPH_CSV_LINE_MAX);
      return 0;
    }
    if (n == 0 || t->text[0] == '#') continue;
    t->nf = isph_csv_split(t->text, t->f, ISPH_CSV_MAX_COLS);
    return 1;
  }
  return 0;
}

static isph_status rows_close(table_rows *t) {
  isph_lines_close(&t->r);
  return t->st;
}

isph_status isph_csv_read(const char *name, const int *cols, int ncols, double *out, long rows, long *got,
                          isph_error *err) {
  table_rows t;
  *got = 0;
  if (rows_open(&t, name, err)) return rows_close(&t);
  while (*got < rows && rows_next(&t, name, err)) {
    int c;
    for (c = 0; c < ncols; c++)
      out[(size_t)c * (size_t)rows + (size_t)*got] =
          cols[c] >= 0 && cols[c] < t.nf ? isph_csv_number(t.f[cols[c]]) : nan_value();
    (*got)++;
  }
  return rows_close(&t);
}

/* The index of the field's word (up to the first character of cut, spaces
 * trimmed) in w, added when new; -1 for an empty word or a full list. */
static int word_index(isph_csv_words *w, const char *field, const char *cut) {
  size_t n;
  int k;
  while (*field == ' ' || *field == '\t') field++;
  n = cut ? strcspn(field, cut) : strlen(field);
  while (n > 0 && (field[n - 1] == ' ' || field[n - 1] == '\t')) n--;
  if (n == 0) return -1;
  if (n >= ISPH_CSV_NAME_MAX) n = ISPH_CSV_NAME_MAX - 1;
  for (k = 0; k < w->n; k++)
    if (strncmp(w->word[k], field, n) == 0 && w->word[k][n] == '\0') return k;
  if (w->n == ISPH_CSV_MAX_WORDS) {
    w->more = 1;
    return -1;
  }
  memcpy(w->word[w->n], field, n);
  w->word[w->n][n] = '\0';
  return w->n++;
}

isph_status isph_csv_read_words(const char *name, int col, const char *cut, isph_csv_words *w, double *code,
                                long rows, long *got, isph_error *err) {
  table_rows t;
  *got = 0;
  memset(w, 0, sizeof *w);
  if (rows_open(&t, name, err)) return rows_close(&t);
  while (*got < rows && rows_next(&t, name, err)) {
    int k = col >= 0 && col < t.nf ? word_index(w, t.f[col], cut) : -1;
    code[*got] = k >= 0 ? (double)k : nan_value();
    (*got)++;
  }
  return rows_close(&t);
}
