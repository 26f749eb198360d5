/* Reading CSV tables through the port's byte sources: series.csv, frames.csv
 * and the reference data of cases/ref (lines starting with '#' are comments,
 * the first other line names the columns, then one row of numbers per line).
 * A scan counts the rows so the caller can size the arrays; a read fills
 * them. Fields that are empty or not numbers read as NaN; a column of
 * words (series.csv's dt_limit) reads as the index of each row's word in a
 * list of the words met. Nothing here allocates. */
#ifndef ISPH_CSVREAD_H
#define ISPH_CSVREAD_H

#include <stddef.h>

#include "isph/status.h"
#include "port.h"

#define ISPH_CSV_LINE_MAX 4096 /* bytes of a line, newline included */
#define ISPH_CSV_MAX_COLS 64   /* columns of a table */
#define ISPH_CSV_NAME_MAX 48   /* bytes of a column name or a word, NUL included */
#define ISPH_CSV_MAX_WORDS 16  /* distinct words of a column of words */

typedef struct isph_lines {
  isph_source src;
  int open, eof;
  long line; /* lines read so far */
  size_t len, at;
  char buf[1024];
} isph_lines;

/* Open a source for reading lines; ISPH_E_IO naming it when it cannot be. */
isph_status isph_lines_open(isph_lines *r, const char *name, isph_error *err);
/* The next line without its end ("\n" or "\r\n") into text (n bytes):
 * returns its length, -1 at the end of the source, -2 when it is longer than
 * n - 1 bytes (the rest of that line is skipped). */
long isph_lines_next(isph_lines *r, char *text, size_t n);
void isph_lines_close(isph_lines *r);

/* Split text at commas in place; at most max fields; returns their count. */
int isph_csv_split(char *text, char **fields, int max);
/* A field as a number (surrounding spaces allowed); NaN when it is not one. */
double isph_csv_number(const char *field);

typedef struct isph_csv_header {
  int ncols;
  char names[ISPH_CSV_MAX_COLS][ISPH_CSV_NAME_MAX];
  long rows;       /* data rows */
  long first_line; /* line number of the header */
} isph_csv_header;

/* The header and the number of rows of a table. ISPH_E_IO when the file
 * cannot be read, ISPH_E_INPUT (with the line) for a missing header, too
 * many columns, a name too long or a line too long. */
isph_status isph_csv_scan(const char *name, isph_csv_header *h, isph_error *err);
/* The index of the column named so, or -1. */
int isph_csv_column(const isph_csv_header *h, const char *name);
/* Columns cols[0..ncols-1] of the first `rows` rows into out (column c's
 * values at out + c * rows); *got receives the rows read. */
isph_status isph_csv_read(const char *name, const int *cols, int ncols, double *out, long rows, long *got,
                          isph_error *err);

/* The distinct words of a column, in the order they first appear. */
typedef struct isph_csv_words {
  int n;
  int more; /* 1: the column has more than ISPH_CSV_MAX_WORDS distinct words */
  char word[ISPH_CSV_MAX_WORDS][ISPH_CSV_NAME_MAX];
} isph_csv_words;

/* Column col of the first `rows` rows as words: each field up to the first
 * character of cut (NULL: the whole field; "+" makes "courant+landing" read
 * as "courant"), spaces trimmed, cut to ISPH_CSV_NAME_MAX - 1 bytes. Each
 * row's index in w into code[row] (NaN for an empty field, a missing one,
 * or a word beyond the first ISPH_CSV_MAX_WORDS); *got receives the rows
 * read. */
isph_status isph_csv_read_words(const char *name, int col, const char *cut, isph_csv_words *w, double *code,
                                long rows, long *got, isph_error *err);

#endif
