/* The strict case-file reader (src/casefile.h): a table of keys, one
 * fixed line buffer, every value checked (src/casevalue.c), the line of the
 * first error reported (the inih pattern: INI_MAX_LINE, INI_USE_STACK).
 * This file reads the lines, the sections and the keys. */
#include "casefile.h"

#include <string.h>

#include "casectx.h"
#include "casekeys.h"

#define FULL_MAX (2 * ISPH_CASE_MAX_LINE) /* section '.' key NUL: both shorter than a line */


static isph_status unknown_key(const isph_case_ctx *c, const char *name) {
  const isph_key *k = isph_case_suggest(c->keys, c->nkeys, name);
  size_t baselen = 0;
  const char *num = isph_case_suffix(name, &baselen) >= 0 ? name + baselen : ".1";
  if (!k) return isph_case_fail(c, "unknown key '%s'", name);
  return isph_case_fail(c, "unknown key '%s' (did you mean '%s%s'?)", name, k->name, k->count > 0 ? num : "");
}

static isph_status bad_number(const isph_case_ctx *c, const isph_key *k, const char *name) {
  const char *macro = isph_case_limit_macro(k);
  if (macro) return isph_case_fail(c, "'%s': at most %d numbered entries (raise %s)", name, k->count, macro);
  return isph_case_fail(c, "'%s': at most %d numbered entries (%s.1 .. %s.%d)", name, k->count, k->name,
              k->name, k->count);
}

/* The key and element index of a full name, or an error saying why not. */
static isph_status lookup(const isph_case_ctx *c, const char *name, const isph_key **out, int *index) {
  size_t baselen = 0;
  long n = isph_case_suffix(name, &baselen);
  int i;
  *out = isph_case_find(c->keys, c->nkeys, name, index);
  if (*out) return ISPH_OK;
  for (i = 0; i < c->nkeys; i++) {
    const isph_key *k = &c->keys[i];
    if (n == 0 && isph_case_is_base(k, name, baselen))
      return isph_case_fail(c, "'%s': entries are numbered %s.1 .. %s.%d, without leading zeros", name,
                  k->name, k->name, k->count);
    if (n > k->count && isph_case_is_base(k, name, baselen)) return bad_number(c, k, name);
    if (k->count > 0 && strcmp(k->name, name) == 0)
      return isph_case_fail(c, "'%s' is a numbered key: write %s.1, %s.2, ... (at most %d)", name, name,
                  name, k->count);
  }
  return unknown_key(c, name);
}

/* ---- lines ---------------------------------------------------------------- */

static void start(isph_case_ctx *c, const isph_key *keys, int nkeys, void *params, const char *file,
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

static int *count_of(const isph_case_ctx *c, const isph_key *k) {
  return (int *)(c->params + k->count_offset);
}

/* Before a --set of a numbered key: it replaces an entry or adds the next one. */
static isph_status no_gap(const isph_case_ctx *c, const isph_key *k, const char *name, int index) {
  int have = *count_of(c, k);
  if (index <= have) return ISPH_OK;
  return isph_case_fail(c, "'%s' would leave a gap: %d entr%s of '%s' set, so the next one is %s.%d", name,
              have, have == 1 ? "y" : "ies", k->name, k->name, have + 1);
}

/* `key = value` under section sec ("" for none). */
static isph_status assign(isph_case_ctx *c, const char *sec, char *s) {
  char full[FULL_MAX], *eq = strchr(s, '='), *key, *val;
  const isph_key *k;
  int index = 0, *first = NULL, *count;
  isph_status st;
  if (!eq && c->set) return isph_case_fail(c, "expected KEY=VALUE");
  if (!eq) return isph_case_fail(c, "expected 'key = value', '[section]' or a comment, got '%.80s'", s);
  *eq = '\0';
  key = isph_case_trim(s);
  val = isph_case_trim(eq + 1);
  if (!*key) return isph_case_fail(c, "missing key name before '=' (got '= %s')", val);
  isph_case_format(full, sizeof full, "%s%s%s", sec, sec[0] ? "." : "", key);
  st = lookup(c, full, &k, &index);
  if (!st && c->seen) {
    first = &c->seen[isph_case_slot(c->keys, k, index)];
    if (*first) return isph_case_fail(c, "duplicate key '%s' (first set on line %d)", full, *first);
  }
  if (!st && !c->seen && k->count > 0) st = no_gap(c, k, full, index);
  if (!st) st = isph_case_store(c, k, full, val, c->params + k->offset + (size_t)index * k->stride);
  if (st) return st;
  if (first) *first = c->line;
  count = k->count > 0 ? count_of(c, k) : NULL;
  if (count && *count < index + 1) *count = index + 1;
  return ISPH_OK;
}

/* Some key starts with "name.". */
static int known_section(const isph_case_ctx *c, const char *name) {
  size_t n = strlen(name);
  int i;
  for (i = 0; i < c->nkeys; i++)
    if (strncmp(c->keys[i].name, name, n) == 0 && c->keys[i].name[n] == '.') return 1;
  return 0;
}

static isph_status unknown_section(const isph_case_ctx *c, const char *name) {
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
    return isph_case_fail(c, "unknown section '[%s]' (did you mean '[%.*s]'?)", name, (int)best_n, best);
  return isph_case_fail(c, "unknown section '[%s]': no key starts with '%s.'", name, name);
}

/* `[name]` (s trimmed, comment cut); the name goes to sec. */
static isph_status section(isph_case_ctx *c, char *s, char *sec) {
  char *close = strchr(s, ']'), *name;
  if (!close) return isph_case_fail(c, "section header without ']' (expected '[name]', got '%s')", s);
  if (*isph_case_trim(close + 1))
    return isph_case_fail(c, "text after ']' in section header: '%s'", isph_case_trim(close + 1));
  *close = '\0';
  name = isph_case_trim(s + 1);
  if (!*name) return isph_case_fail(c, "empty section name '[]'");
  if (!known_section(c, name)) return unknown_section(c, name);
  memcpy(sec, name, strlen(name) + 1); /* shorter than the line buffer it came from */
  return ISPH_OK;
}

static isph_status do_line(isph_case_ctx *c, char *s, char *sec) {
  char *hash;
  s = isph_case_trim(s);
  if (*s == ';' || *s == '#') return ISPH_OK;
  hash = strchr(s, '#');
  if (hash) *hash = '\0';
  s = isph_case_trim(s);
  if (!*s) return ISPH_OK;
  if (*s == '[') return section(c, s, sec);
  return assign(c, sec, s);
}

/* The next line of text (from *pos) into buf, without its LF or CRLF. */
static isph_status read_line(isph_case_ctx *c, const char *text, size_t len, size_t *pos, char *buf) {
  const char *p = text + *pos;
  const char *nl = (const char *)memchr(p, '\n', len - *pos);
  size_t n = nl ? (size_t)(nl - p) : len - *pos;
  *pos += n + (nl != NULL);
  if (n > 0 && p[n - 1] == '\r') n--;
  if (n >= ISPH_CASE_MAX_LINE)
    return isph_case_fail(c, "line of %lu bytes is longer than ISPH_CASE_MAX_LINE=%d allows (%d bytes; "
                   "shorten it or rebuild with -DISPH_CASE_MAX_LINE=...)",
                (unsigned long)n, ISPH_CASE_MAX_LINE, ISPH_CASE_MAX_LINE - 1);
  if (memchr(p, '\0', n)) return isph_case_fail(c, "NUL byte in the line (is this a text file?)");
  memcpy(buf, p, n);
  buf[n] = '\0';
  return ISPH_OK;
}

/* Numbered keys must run 1..N: the first missing number, at the line of the next one set. */
static isph_status check_gaps(isph_case_ctx *c) {
  const isph_key *k;
  const int *lines;
  int j, missing;
  for (k = c->keys; k < c->keys + c->nkeys; k++) {
    lines = c->seen + isph_case_slot(c->keys, k, 0);
    for (j = 0, missing = 0; j < k->count; j++) {
      if (!lines[j] && !missing) missing = j + 1;
      if (lines[j] && missing) {
        c->line = lines[j];
        return isph_case_fail(c, "'%s.%d' is missing: numbered entries run %s.1, %s.2, ... without gaps, "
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
  isph_case_ctx c;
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
  isph_case_ctx c;
  if (!assignment) return isph_error_set(err, ISPH_E_ARG, "isph_case_set: assignment is NULL");
  start(&c, keys, nkeys, params, "--set", err);
  c.set = assignment;
  n = strlen(assignment);
  if (n >= ISPH_CASE_MAX_LINE)
    return isph_case_fail(&c,
                          "%lu bytes, longer than a case line may be (%d bytes: ISPH_CASE_MAX_LINE=%d; rebuild with "
                          "-DISPH_CASE_MAX_LINE=... for longer ones)",
                          (unsigned long)n, ISPH_CASE_MAX_LINE - 1, ISPH_CASE_MAX_LINE);
  memcpy(buf, assignment, n + 1);
  s = isph_case_trim(buf);
  if (!*s) return isph_case_fail(&c, "expected KEY=VALUE");
  return assign(&c, "", s);
}


