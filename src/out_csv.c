/* CSV output (src/out_csv.h). RFC 4180 shape without quoting: the
 * names are checked to need none. */
#include "out_csv.h"

#include <stddef.h>
#include <string.h>

static isph_status check_cols(int n, const isph_column *cols, int ncols, isph_error *err) {
  if (n < 0 || ncols < 1 || !cols)
    return isph_error_set(err, ISPH_E_ARG, "csv: table of %d rows and %d columns (need n >= 0, "
                          "at least one column)", n, ncols);
  return isph_columns_check("csv", cols, ncols, err);
}

/* Names go as raw bytes: no length limit from the writer's format buffer. */
static void name_cell(isph_writer *w, const char *name, int first) {
  if (!first) isph_writer_bytes(w, ",", 1);
  isph_writer_bytes(w, name, strlen(name));
}

static void cell(isph_writer *w, const isph_column *col, int i) {
  if (col->real)
    isph_writer_real(w, (double)col->real[i]);
  else if (col->integer)
    isph_writer_printf(w, "%d", col->integer[i]);
  else
    isph_writer_printf(w, "%u", (unsigned)col->byte[i]);
}

isph_status isph_csv_write_table(isph_writer *w, int n, const isph_column *cols, int ncols,
                                 isph_error *err) {
  int i, c;
  isph_status s = check_cols(n, cols, ncols, err);
  if (s != ISPH_OK) return s;
  for (c = 0; c < ncols; c++) name_cell(w, cols[c].name, c == 0);
  isph_writer_bytes(w, "\n", 1);
  for (i = 0; i < n; i++) {
    for (c = 0; c < ncols; c++) {
      if (c) isph_writer_bytes(w, ",", 1);
      cell(w, &cols[c], i);
    }
    isph_writer_bytes(w, "\n", 1);
  }
  return ISPH_OK;
}

isph_status isph_csv_write_header(isph_writer *w, const char *const *names, int k,
                                  isph_error *err) {
  int c;
  if (k < 1 || !names)
    return isph_error_set(err, ISPH_E_ARG, "csv: series header with %d names (need at least one)",
                          k);
  for (c = 0; c < k; c++) {
    isph_status s = isph_column_name_check("csv", names[c], c, err);
    if (s != ISPH_OK) return s;
  }
  for (c = 0; c < k; c++) name_cell(w, names[c], c == 0);
  isph_writer_bytes(w, "\n", 1);
  return ISPH_OK;
}

isph_status isph_csv_write_row(isph_writer *w, const double *vals, int k, isph_error *err) {
  int c;
  if (k < 1 || !vals)
    return isph_error_set(err, ISPH_E_ARG, "csv: series row with %d values (need at least one)",
                          k);
  for (c = 0; c < k; c++) {
    if (c) isph_writer_bytes(w, ",", 1);
    isph_writer_real(w, vals[c]);
  }
  isph_writer_bytes(w, "\n", 1);
  return ISPH_OK;
}

isph_status isph_csv_write_row_word(isph_writer *w, const double *vals, int k, int at, const char *word,
                                    isph_error *err) {
  int c, cells = 0;
  if (k < 0 || (k > 0 && !vals) || at < 0 || at > k)
    return isph_error_set(err, ISPH_E_ARG, "csv: series row with %d values and a word at %d", k, at);
  if (!isph_column_name_ok(word))
    return isph_error_set(err, ISPH_E_ARG, "csv: the word of a series row must be non-empty, without ',' '\"' "
                          "'<' '>' '&' or control characters");
  for (c = 0; c <= k; c++) {
    if (c == at) name_cell(w, word, cells++ == 0);
    if (c == k) break;
    if (cells++) isph_writer_bytes(w, ",", 1);
    isph_writer_real(w, vals[c]);
  }
  isph_writer_bytes(w, "\n", 1);
  return ISPH_OK;
}
