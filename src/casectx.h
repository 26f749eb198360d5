/* The context of a case-file read, private to the reader (src/casefile.c
 * reads the lines, sections and keys; src/casevalue.c the values): where a
 * value comes from, so that every message names the file and line, or the
 * --set text. */
#ifndef ISPH_CASECTX_H
#define ISPH_CASECTX_H

#include "casekeys.h"
#include "isph/status.h"

/* Where a value comes from, for the messages. */
typedef struct isph_case_ctx {
  const isph_key *keys;
  int nkeys;
  unsigned char *params;
  int *seen;       /* line each key was first set on; NULL for --set */
  const char *file;
  int line;
  const char *set; /* the --set text, NULL when reading a file */
  isph_error *err;
} isph_case_ctx;

/* ISPH_E_INPUT with the printf-style message at c's file and line (or
 * "--set TEXT: message"), control characters shown as \xNN. */
isph_status isph_case_fail(const isph_case_ctx *c, const char *fmt, ...);
/* s without leading and trailing blanks (cut in place). */
char *isph_case_trim(char *s);
/* The value text val of key k (full name `name`, for the messages) into
 * dst, checked against the key's type, components and range; dst is
 * written only when all of it is good. */
isph_status isph_case_store(const isph_case_ctx *c, const isph_key *k, const char *name, char *val, void *dst);

#endif
