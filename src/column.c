/* The rules of a column's name and data (src/column.h), checked once for
 * every writer that takes columns. */
#include "column.h"

#include <stddef.h>

int isph_column_name_ok(const char *s) {
  if (!s || !*s) return 0;
  for (; *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c < 0x20 || c == 0x7f || c == ',' || c == '"' || c == '<' || c == '>' || c == '&') return 0;
  }
  return 1;
}

isph_status isph_column_name_check(const char *who, const char *name, int c, isph_error *err) {
  if (isph_column_name_ok(name)) return ISPH_OK;
  return isph_error_set(err, ISPH_E_ARG,
                        "%s: column %d has name '%s': a name must be non-empty, without ',' '\"' "
                        "'<' '>' '&' or control characters",
                        who, c, name ? name : "(null)");
}

isph_status isph_columns_check(const char *who, const isph_column *cols, int ncols, isph_error *err) {
  int c;
  for (c = 0; c < ncols; c++) {
    int set = (cols[c].real != NULL) + (cols[c].integer != NULL) + (cols[c].byte != NULL);
    isph_status s = isph_column_name_check(who, cols[c].name, c, err);
    if (s != ISPH_OK) return s;
    if (set != 1)
      return isph_error_set(err, ISPH_E_ARG,
                            "%s: column '%s' has %d data pointers; exactly one of real, integer, "
                            "byte must be set",
                            who, cols[c].name, set);
  }
  return ISPH_OK;
}
