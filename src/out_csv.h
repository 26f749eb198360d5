/* CSV output: one header row of column names, then one row per record;
 * values are round-trip exact (isph_writer_real), '.' decimals (the C locale:
 * the core never calls setlocale), integers as integers, '\n' line ends.
 * gnuplot reads it with `set datafile separator ','` and `columnheader`
 * (or `using "p":"x"`); spreadsheets open it as it is.
 *
 * Every function writes through an open isph_writer; write failures stick in
 * the writer and isph_writer_close reports them. The functions themselves fail
 * only on invalid arguments (ISPH_E_ARG), before writing anything. */
#ifndef ISPH_OUT_CSV_H
#define ISPH_OUT_CSV_H

#include "column.h"
#include "isph/status.h"
#include "writer.h"

/* A table: a header row with cols[c].name, then n rows, row i holding each
 * column's value i. n >= 0, ncols >= 1, every column valid (isph/column.h). */
isph_status isph_csv_write_table(isph_writer *w, int n, const isph_column *cols, int ncols,
                                 isph_error *err);

/* A series written row by row (one row per step, say): the header row with
 * the k names (same naming rules as a column name), ... */
isph_status isph_csv_write_header(isph_writer *w, const char *const *names, int k,
                                  isph_error *err);
/* ... then one row of k values per call (counters such as a step number print
 * as integers: "%g"-style formatting drops a zero fraction). */
isph_status isph_csv_write_row(isph_writer *w, const double *vals, int k, isph_error *err);
/* ... or a row of k values with one text cell (a word, by the naming rules
 * of a column name) before value `at` (0 <= at <= k). */
isph_status isph_csv_write_row_word(isph_writer *w, const double *vals, int k, int at, const char *word,
                                    isph_error *err);

#endif
