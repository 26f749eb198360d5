/* A named column of per-particle data, as the generic writers (out_csv,
 * out_vtk) take it: they know nothing of the solver's particle struct, the
 * caller lists the arrays it wants written; src/column.c checks the rules
 * below for them. */
#ifndef ISPH_COLUMN_H
#define ISPH_COLUMN_H

#include "isph/real.h"
#include "isph/status.h"

/* Exactly one of real, integer, byte is non-NULL; it points at n values (n is
 * given to the writer). name is a non-empty text without ',', '"', '<', '>',
 * '&', or control characters (a CSV header cell and a VTK array name). */
typedef struct isph_column {
  const char *name;
  const isph_real *real;       /* isph_real values: CSV round-trip text, VTK Float64/Float32 */
  const int *integer;          /* int values: CSV integers, VTK Int32 */
  const unsigned char *byte;   /* 0..255 values (e.g. particle kind): CSV integers, VTK UInt8 */
} isph_column;

/* 1 when s is a name by the rule above (a header cell, an array name, the
 * word of a series row). */
int isph_column_name_ok(const char *s);
/* ISPH_E_ARG "WHO: column C has name '...': ..." unless name is one. */
isph_status isph_column_name_check(const char *who, const char *name, int c, isph_error *err);
/* Every column's name, and exactly one data pointer set; the error starts
 * with "WHO: ". */
isph_status isph_columns_check(const char *who, const isph_column *cols, int ncols, isph_error *err);

#endif
