/* The strict case-file reader (src/casefile.h): a table of keys, one
 * fixed line buffer, every value checked, the line of the first error
 * reported (the inih pattern: INI_MAX_LINE, INI_USE_STACK). */
#include "casefile.h"

#include <errno.h>
#include <float.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "casekeys.h"
#include "isph/real.h"
#include "port.h"

#if ISPH_REAL_FLOAT
#define REAL_MAX FLT_MAX
#else
#define REAL_MAX DBL_MAX
#endif

#define FULL_MAX (2 * ISPH_CASE_MAX_LINE) /* section '.' key NUL: both shorter than a line */

/* Where a value comes from, for the messages. */
typedef struct ctx {
  const isph_key *keys;
  int nkeys;
  unsigned char *params;
  int *seen;       /* line each key was first set on; NULL for --set */
  const char *file;
  int line;
  const char *set; /* the --set text, NULL when reading a file */
  isph_error *err;
} ctx;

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

static isph_status fail(const ctx *c, const char *fmt, ...) {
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

static char *trim(char *s) {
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

static isph_status unknown_key(const ctx *c, const char *name) {
  const isph_key *k = isph_case_suggest(c->keys, c->nkeys, name);
  size_t baselen = 0;
  const char *num = isph_case_suffix(name, &baselen) >= 0 ? name + baselen : ".1";
  if (!k) return fail(c, "unknown key '%s'", name);
  return fail(c, "unknown key '%s' (did you mean '%s%s'?)", name, k->name, k->count > 0 ? num : "");
}

static isph_status bad_number(const ctx *c, const isph_key *k, const char *name) {
  const char *macro = isph_case_limit_macro(k);
  if (macro) return fail(c, "'%s': at most %d numbered entries (raise %s)", name, k->count, macro);
  return fail(c, "'%s': at most %d numbered entries (%s.1 .. %s.%d)", name, k->count, k->name,
              k->name, k->count);
}

/* The key and element index of a full name, or an error saying why not. */
static isph_status lookup(const ctx *c, const char *name, const isph_key **out, int *index) {
  size_t baselen = 0;
  long n = isph_case_suffix(name, &baselen);
  int i;
  *out = isph_case_find(c->keys, c->nkeys, name, index);
  if (*out) return ISPH_OK;
  for (i = 0; i < c->nkeys; i++) {
    const isph_key *k = &c->keys[i];
    if (n == 0 && isph_case_is_base(k, name, baselen))
      return fail(c, "'%s': entries are numbered %s.1 .. %s.%d, without leading zeros", name,
                  k->name, k->name, k->count);
    if (n > k->count && isph_case_is_base(k, name, baselen)) return bad_number(c, k, name);
    if (k->count > 0 && strcmp(k->name, name) == 0)
      return fail(c, "'%s' is a numbered key: write %s.1, %s.2, ... (at most %d)", name, name,
                  name, k->count);
  }
  return unknown_key(c, name);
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

static isph_status bad_value(const ctx *c, const isph_key *k, const char *name, const char *tok,
                             int i, int why) {
  char shp[ISPH_CASE_TEXT_MAX], lab[ISPH_CASE_TEXT_MAX];
  isph_case_label(k, i, lab, sizeof lab);
  if (why == NUM_UNREP)
    return fail(c, "'%s'%s = %s cannot be held by %s (too large or too small)", name, lab, tok,
                k->type == ISPH_KEY_INT ? "an int" : "a " ISPH_REAL_NAME);
  isph_case_shape(k, shp, sizeof shp);
  return fail(c, "'%s' needs %s, got '%s'%s%s", name, shp, tok, lab[0] ? " for" : "", lab);
}

static isph_status check_range(const ctx *c, const isph_key *k, const char *name, const char *tok,
                               int i, double v) {
  char lab[ISPH_CASE_TEXT_MAX];
  if (v >= k->min && v <= k->max) return ISPH_OK;
  isph_case_label(k, i, lab, sizeof lab);
  return fail(c, "'%s'%s = %s is out of range [%g, %g]%s%s", name, lab, tok, k->min, k->max,
              isph_case_sp_unit(k), isph_case_unit(k));
}

/* n numbers into dst[0..n), each checked; dst is written only if all are good. */
static isph_status read_reals(const ctx *c, const isph_key *k, const char *name, char *val, int n,
                              isph_real *dst) {
  double v[ISPH_CASE_MAX_LINE / 2 + 1];
  char shp[ISPH_CASE_TEXT_MAX];
  int got = count_tokens(val), i, why;
  isph_status st;
  if (got != n) {
    isph_case_shape(k, shp, sizeof shp);
    if (n == 1) return fail(c, "'%s' needs %s, got '%s'", name, shp, val);
    return fail(c, "'%s' needs %s, got %d", name, shp, got);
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

static isph_status read_int(const ctx *c, const isph_key *k, const char *name, char *val,
                            int *dst) {
  int v = 0, why = count_tokens(val) == 1 ? to_int(val, &v) : NUM_BAD;
  isph_status st;
  if (why != NUM_OK) return bad_value(c, k, name, val, 0, why);
  st = check_range(c, k, name, val, 0, (double)v);
  if (st) return st;
  *dst = v;
  return ISPH_OK;
}

static isph_status read_bool(const ctx *c, const char *name, const char *val, int *dst) {
  int i;
  for (i = 0; i < 4; i++) {
    if (strcmp(val, yes_words[i]) == 0 || strcmp(val, no_words[i]) == 0) {
      *dst = strcmp(val, yes_words[i]) == 0;
      return ISPH_OK;
    }
  }
  return fail(c, "'%s' must be " ISPH_CASE_BOOL_WORDS ", got '%s'", name, val);
}

static isph_status read_enum(const ctx *c, const isph_key *k, const char *name, const char *val,
                             int *dst) {
  size_t len, n = strlen(val);
  const char *s;
  int i;
  for (i = 0; (s = isph_case_segment(k->choices, i, &len)) != NULL; i++)
    if (len == n && memcmp(s, val, n) == 0) {
      *dst = i;
      return ISPH_OK;
    }
  return fail(c, "'%s' must be one of %s, got '%s'", name, k->choices ? k->choices : "", val);
}

static isph_status store(const ctx *c, const isph_key *k, const char *name, char *val, void *dst) {
  char shp[ISPH_CASE_TEXT_MAX];
  if (!*val) {
    isph_case_shape(k, shp, sizeof shp);
    return fail(c, "'%s' needs %s, got nothing", name, shp);
  }
  switch (k->type) {
  case ISPH_KEY_REAL: return read_reals(c, k, name, val, 1, (isph_real *)dst);
  case ISPH_KEY_REALS: return read_reals(c, k, name, val, k->ncomp, (isph_real *)dst);
  case ISPH_KEY_INT: return read_int(c, k, name, val, (int *)dst);
  case ISPH_KEY_BOOL: return read_bool(c, name, val, (int *)dst);
  case ISPH_KEY_ENUM: return read_enum(c, k, name, val, (int *)dst);
  }
  return fail(c, "'%s' has type %d in the key table, which the parser does not know", name,
              (int)k->type);
}

/* ---- lines ---------------------------------------------------------------- */

static void start(ctx *c, const isph_key *keys, int nkeys, void *params, const char *file,
                  isph_error *err) {
  c->keys = keys;
  c->nkeys = nkeys;
  c->params = (unsigned char *)params;
  c->seen = NULL;
  c->file = file;
  c->line = 0;
  c->set = NULL;
  c->err = err;
}

static int *count_of(const ctx *c, const isph_key *k) {
  return (int *)(c->params + k->count_offset);
}

/* Before a --set of a numbered key: it replaces an entry or adds the next one. */
static isph_status no_gap(const ctx *c, const isph_key *k, const char *name, int index) {
  int have = *count_of(c, k);
  if (index <= have) return ISPH_OK;
  return fail(c, "'%s' would leave a gap: %d entr%s of '%s' set, so the next one is %s.%d", name,
              have, have == 1 ? "y" : "ies", k->name, k->name, have + 1);
}

/* `key = value` under section sec ("" for none). */
static isph_status assign(ctx *c, const char *sec, char *s) {
  char full[FULL_MAX], *eq = strchr(s, '='), *key, *val;
  const isph_key *k;
  int index = 0, *first = NULL, *count;
  isph_status st;
  if (!eq && c->set) return fail(c, "expected KEY=VALUE");
  if (!eq) return fail(c, "expected 'key = value', '[section]' or a comment, got '%.80s'", s);
  *eq = '\0';
  key = trim(s);
  val = trim(eq + 1);
  if (!*key) return fail(c, "missing key name before '=' (got '= %s')", val);
  isph_case_format(full, sizeof full, "%s%s%s", sec, sec[0] ? "." : "", key);
  st = lookup(c, full, &k, &index);
  if (!st && c->seen) {
    first = &c->seen[isph_case_slot(c->keys, k, index)];
    if (*first) return fail(c, "duplicate key '%s' (first set on line %d)", full, *first);
  }
  if (!st && !c->seen && k->count > 0) st = no_gap(c, k, full, index);
  if (!st) st = store(c, k, full, val, c->params + k->offset + (size_t)index * k->stride);
  if (st) return st;
  if (first) *first = c->line;
  count = k->count > 0 ? count_of(c, k) : NULL;
  if (count && *count < index + 1) *count = index + 1;
  return ISPH_OK;
}

/* Some key starts with "name.". */
static int known_section(const ctx *c, const char *name) {
  size_t n = strlen(name);
  int i;
  for (i = 0; i < c->nkeys; i++)
    if (strncmp(c->keys[i].name, name, n) == 0 && c->keys[i].name[n] == '.') return 1;
  return 0;
}

static isph_status unknown_section(const ctx *c, const char *name) {
  size_t len = strlen(name), best_d = (size_t)-1, best_n = 0, n, d;
  const char *best = NULL;
  int i;
  for (i = 0; i < c->nkeys; i++) {
    const char *dot = strrchr(c->keys[i].name, '.');
    if (!dot) continue;
    n = (size_t)(dot - c->keys[i].name);
    d = isph_case_edit_distance(name, len, c->keys[i].name, n);
    if (d < best_d) {
      best_d = d;
      best = c->keys[i].name;
      best_n = n;
    }
  }
  if (best && best_d * 3 <= (len > 3 ? len : 3))
    return fail(c, "unknown section '[%s]' (did you mean '[%.*s]'?)", name, (int)best_n, best);
  return fail(c, "unknown section '[%s]': no key starts with '%s.'", name, name);
}

/* `[name]` (s trimmed, comment cut); the name goes to sec. */
static isph_status section(ctx *c, char *s, char *sec) {
  char *close = strchr(s, ']'), *name;
  if (!close) return fail(c, "section header without ']' (expected '[name]', got '%s')", s);
  if (*trim(close + 1)) return fail(c, "text after ']' in section header: '%s'", trim(close + 1));
  *close = '\0';
  name = trim(s + 1);
  if (!*name) return fail(c, "empty section name '[]'");
  if (!known_section(c, name)) return unknown_section(c, name);
  memcpy(sec, name, strlen(name) + 1); /* shorter than the line buffer it came from */
  return ISPH_OK;
}

static isph_status do_line(ctx *c, char *s, char *sec) {
  char *hash;
  s = trim(s);
  if (*s == ';' || *s == '#') return ISPH_OK;
  hash = strchr(s, '#');
  if (hash) *hash = '\0';
  s = trim(s);
  if (!*s) return ISPH_OK;
  if (*s == '[') return section(c, s, sec);
  return assign(c, sec, s);
}

/* The next line of text (from *pos) into buf, without its LF or CRLF. */
static isph_status read_line(ctx *c, const char *text, size_t len, size_t *pos, char *buf) {
  const char *p = text + *pos;
  const char *nl = (const char *)memchr(p, '\n', len - *pos);
  size_t n = nl ? (size_t)(nl - p) : len - *pos;
  *pos += n + (nl != NULL);
  if (n > 0 && p[n - 1] == '\r') n--;
  if (n >= ISPH_CASE_MAX_LINE)
    return fail(c, "line of %lu bytes is longer than ISPH_CASE_MAX_LINE=%d allows (%d bytes; "
                   "shorten it or rebuild with -DISPH_CASE_MAX_LINE=...)",
                (unsigned long)n, ISPH_CASE_MAX_LINE, ISPH_CASE_MAX_LINE - 1);
  if (memchr(p, '\0', n)) return fail(c, "NUL byte in the line (is this a text file?)");
  memcpy(buf, p, n);
  buf[n] = '\0';
  return ISPH_OK;
}

/* Numbered keys must run 1..N: the first missing number, at the line of the next one set. */
static isph_status check_gaps(ctx *c) {
  const isph_key *k;
  const int *lines;
  int j, missing;
  for (k = c->keys; k < c->keys + c->nkeys; k++) {
    lines = c->seen + isph_case_slot(c->keys, k, 0);
    for (j = 0, missing = 0; j < k->count; j++) {
      if (!lines[j] && !missing) missing = j + 1;
      if (lines[j] && missing) {
        c->line = lines[j];
        return fail(c, "'%s.%d' is missing: numbered entries run %s.1, %s.2, ... without gaps, "
                       "and %s.%d is set here",
                    k->name, missing, k->name, k->name, k->name, j + 1);
      }
    }
  }
  return ISPH_OK;
}

isph_status isph_case_parse(const isph_key *keys, int nkeys, void *params, int *seen,
                            const char *text, size_t len, const char *file, isph_error *err) {
  char buf[ISPH_CASE_MAX_LINE], sec[ISPH_CASE_MAX_LINE];
  ctx c;
  size_t pos = 0;
  isph_status st;
  if (!seen || (!text && len > 0))
    return isph_error_set(err, ISPH_E_ARG, "isph_case_parse: seen and text must not be NULL");
  memset(seen, 0, isph_case_seen_size(keys, nkeys) * sizeof *seen);
  start(&c, keys, nkeys, params, file, err);
  c.seen = seen;
  sec[0] = '\0';
  if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) pos = 3; /* UTF-8 byte order mark */
  while (pos < len) {
    c.line++;
    st = read_line(&c, text, len, &pos, buf);
    if (!st) st = do_line(&c, buf, sec);
    if (st) return st;
  }
  return check_gaps(&c);
}

isph_status isph_case_set(const isph_key *keys, int nkeys, void *params, const char *assignment,
                          isph_error *err) {
  char buf[ISPH_CASE_MAX_LINE], *s;
  size_t n;
  ctx c;
  if (!assignment) return isph_error_set(err, ISPH_E_ARG, "isph_case_set: assignment is NULL");
  start(&c, keys, nkeys, params, "--set", err);
  c.set = assignment;
  n = strlen(assignment);
  if (n >= ISPH_CASE_MAX_LINE)
    return fail(&c, "%lu bytes, longer than a case line may be (%d bytes: ISPH_CASE_MAX_LINE=%d; rebuild with "
                    "-DISPH_CASE_MAX_LINE=... for longer ones)",
                (unsigned long)n, ISPH_CASE_MAX_LINE - 1, ISPH_CASE_MAX_LINE);
  memcpy(buf, assignment, n + 1);
  s = trim(buf);
  if (!*s) return fail(&c, "expected KEY=VALUE");
  return assign(&c, "", s);
}

