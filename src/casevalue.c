/* The values of a case file (src/casectx.h): the tokens of a line, numbers
 * read strictly (decimal only, representable, in range), booleans and
 * enumeration names, each error worded with the key, what it needs and what
 * it got, at the file's line or the --set text. */
#include "casectx.h"

#include <errno.h>
#include <float.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "isph/real.h"
#include "port.h"

#if ISPH_REAL_FLOAT
#define REAL_MAX FLT_MAX
#else
#define REAL_MAX DBL_MAX
#endif

enum { NUM_OK, NUM_BAD, NUM_UNREP };

static const char *const yes_words[] = {"yes", "true", "on", "1"};
static const char *const no_words[] = {"no", "false", "off", "0"};

#define SET_SHOWN 48 /* bytes of a --set text a message quotes */

/* text into out[0..n) with control characters (a garbage file's escape
 * codes) written as \xNN, cut after max bytes of text with "...". */
static void shown(char *out, size_t n, const char *text, size_t max) {
  static const char hex[] = "0123456789abcdef";
  size_t o = 0, i;
  for (i = 0; text[i] && o + 8 < n; i++) {
    unsigned char ch = (unsigned char)text[i];
    if (i == max) {
      memcpy(out + o, "...", 3);
      o += 3;
      break;
    }
    if (ch < 0x20 || ch == 0x7f) {
      out[o++] = '\\';
      out[o++] = 'x';
      out[o++] = hex[ch >> 4];
      out[o++] = hex[ch & 15];
    } else {
      out[o++] = (char)ch;
    }
  }
  out[o] = '\0';
}

isph_status isph_case_fail(const isph_case_ctx *c, const char *fmt, ...) {
  char msg[ISPH_MSG_MAX], text[ISPH_MSG_MAX + 8], set[4 * SET_SHOWN];
  va_list ap;
  va_start(ap, fmt);
  isph_port_vformat(msg, sizeof msg, fmt, ap);
  va_end(ap);
  shown(text, sizeof text, msg, sizeof text);
  if (c->set) {
    shown(set, sizeof set, c->set, SET_SHOWN);
    return isph_error_at(c->err, ISPH_E_INPUT, "--set", 0, "--set %s: %s", set, text);
  }
  return isph_error_at(c->err, ISPH_E_INPUT, c->file, c->line, "%s", text);
}

static int is_space(char ch) {
  return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\v' || ch == '\f';
}

char *isph_case_trim(char *s) {
  size_t n;
  while (is_space(*s)) s++;
  n = strlen(s);
  while (n > 0 && is_space(s[n - 1])) s[--n] = '\0';
  return s;
}

static int count_tokens(const char *s) {
  int n = 0;
  while (*s) {
    while (is_space(*s)) s++;
    if (!*s) break;
    n++;
    while (*s && !is_space(*s)) s++;
  }
  return n;
}

/* The next space-separated token of *s, NUL-terminated in place. */
static char *next_token(char **s) {
  char *t;
  while (is_space(**s)) (*s)++;
  t = *s;
  while (**s && !is_space(**s)) (*s)++;
  if (**s) *(*s)++ = '\0';
  return t;
}

/* ---- values --------------------------------------------------------------- */

/* Decimal numbers only: this rejects nan, inf and hex floats before strtod sees them. */
static int decimal_chars(const char *t, int real) {
  if (!*t) return 0;
  return t[strspn(t, real ? "0123456789+-.eE" : "0123456789+-")] == '\0';
}

static int to_double(const char *t, double *v) {
  char *end;
  if (!decimal_chars(t, 1)) return NUM_BAD;
  errno = 0;
  *v = strtod(t, &end);
  if (end == t || *end) return NUM_BAD;
  if (errno == ERANGE || *v > REAL_MAX || *v < -REAL_MAX) return NUM_UNREP;
  if (*v != 0 && (isph_real)*v == 0) return NUM_UNREP; /* float build: underflows to 0 */
  return NUM_OK;
}

static int to_int(const char *t, int *v) {
  char *end;
  long l;
  if (!decimal_chars(t, 0)) return NUM_BAD;
  errno = 0;
  l = strtol(t, &end, 10);
  if (end == t || *end) return NUM_BAD;
  if (errno == ERANGE || l > INT_MAX || l < INT_MIN) return NUM_UNREP;
  *v = (int)l;
  return NUM_OK;
}

static isph_status bad_value(const isph_case_ctx *c, const isph_key *k, const char *name, const char *tok,
                             int i, int why) {
  char shp[ISPH_CASE_TEXT_MAX], lab[ISPH_CASE_TEXT_MAX];
  isph_case_label(k, i, lab, sizeof lab);
  if (why == NUM_UNREP)
    return isph_case_fail(c, "'%s'%s = %s cannot be held by %s (too large or too small)", name, lab, tok,
                k->type == ISPH_KEY_INT ? "an int" : "a " ISPH_REAL_NAME);
  isph_case_shape(k, shp, sizeof shp);
  return isph_case_fail(c, "'%s' needs %s, got '%s'%s%s", name, shp, tok, lab[0] ? " for" : "", lab);
}

static isph_status check_range(const isph_case_ctx *c, const isph_key *k, const char *name, const char *tok,
                               int i, double v) {
  char lab[ISPH_CASE_TEXT_MAX];
  if (v >= k->min && v <= k->max) return ISPH_OK;
  isph_case_label(k, i, lab, sizeof lab);
  return isph_case_fail(c, "'%s'%s = %s is out of range [%g, %g]%s%s", name, lab, tok, k->min, k->max,
              isph_case_sp_unit(k), isph_case_unit(k));
}

/* n numbers into dst[0..n), each checked; dst is written only if all are good. */
static isph_status read_reals(const isph_case_ctx *c, const isph_key *k, const char *name, char *val, int n,
                              isph_real *dst) {
  double v[ISPH_CASE_MAX_LINE / 2 + 1];
  char shp[ISPH_CASE_TEXT_MAX];
  int got = count_tokens(val), i, why;
  isph_status st;
  if (got != n) {
    isph_case_shape(k, shp, sizeof shp);
    if (n == 1) return isph_case_fail(c, "'%s' needs %s, got '%s'", name, shp, val);
    return isph_case_fail(c, "'%s' needs %s, got %d", name, shp, got);
  }
  for (i = 0; i < n; i++) {
    char *tok = next_token(&val);
    why = to_double(tok, &v[i]);
    if (why != NUM_OK) return bad_value(c, k, name, tok, i, why);
    st = check_range(c, k, name, tok, i, v[i]);
    if (st) return st;
  }
  for (i = 0; i < n; i++) dst[i] = (isph_real)v[i];
  return ISPH_OK;
}

static isph_status read_int(const isph_case_ctx *c, const isph_key *k, const char *name, char *val,
                            int *dst) {
  int v = 0, why = count_tokens(val) == 1 ? to_int(val, &v) : NUM_BAD;
  isph_status st;
  if (why != NUM_OK) return bad_value(c, k, name, val, 0, why);
  st = check_range(c, k, name, val, 0, (double)v);
  if (st) return st;
  *dst = v;
  return ISPH_OK;
}

static isph_status read_bool(const isph_case_ctx *c, const char *name, const char *val, int *dst) {
  int i;
  for (i = 0; i < 4; i++) {
    if (strcmp(val, yes_words[i]) == 0 || strcmp(val, no_words[i]) == 0) {
      *dst = strcmp(val, yes_words[i]) == 0;
      return ISPH_OK;
    }
  }
  return isph_case_fail(c, "'%s' must be " ISPH_CASE_BOOL_WORDS ", got '%s'", name, val);
}

static isph_status read_enum(const isph_case_ctx *c, const isph_key *k, const char *name, const char *val,
                             int *dst) {
  size_t len, n = strlen(val);
  const char *s;
  int i;
  for (i = 0; (s = isph_case_segment(k->choices, i, &len)) != NULL; i++)
    if (len == n && memcmp(s, val, n) == 0) {
      *dst = i;
      return ISPH_OK;
    }
  return isph_case_fail(c, "'%s' must be one of %s, got '%s'", name, k->choices ? k->choices : "", val);
}

isph_status isph_case_store(const isph_case_ctx *c, const isph_key *k, const char *name, char *val, void *dst) {
  char shp[ISPH_CASE_TEXT_MAX];
  if (!*val) {
    isph_case_shape(k, shp, sizeof shp);
    return isph_case_fail(c, "'%s' needs %s, got nothing", name, shp);
  }
  switch (k->type) {
  case ISPH_KEY_REAL: return read_reals(c, k, name, val, 1, (isph_real *)dst);
  case ISPH_KEY_REALS: return read_reals(c, k, name, val, k->ncomp, (isph_real *)dst);
  case ISPH_KEY_INT: return read_int(c, k, name, val, (int *)dst);
  case ISPH_KEY_BOOL: return read_bool(c, name, val, (int *)dst);
  case ISPH_KEY_ENUM: return read_enum(c, k, name, val, (int *)dst);
  }
  return isph_case_fail(c, "'%s' has type %d in the key table, which the parser does not know", name,
              (int)k->type);
}
