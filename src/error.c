/* Status codes and the caller-owned error record (isph/status.h). */
#include "isph/status.h"

#include <string.h>

#include "port.h"

void isph_error_clear(isph_error *err) {
  if (!err) return;
  err->code = ISPH_OK;
  err->message[0] = '\0';
  err->file[0] = '\0';
  err->line = 0;
}

static void fill(isph_error *err, isph_status code, const char *file, int line, const char *fmt,
                 va_list ap) {
  size_t n;
  int len;
  err->code = code;
  len = isph_port_vformat(err->message, sizeof err->message, fmt, ap);
  if (len >= (int)sizeof err->message) { /* too long: end after the last whole word, with "..." */
    size_t cut = sizeof err->message - 4;
    while (cut > sizeof err->message / 2 && err->message[cut] != ' ') cut--;
    if (err->message[cut] != ' ') cut = sizeof err->message - 4; /* one long word: cut it */
    memcpy(err->message + cut, "...", 4);
  }
  err->line = line;
  err->file[0] = '\0';
  if (file) {
    n = strlen(file);
    if (n >= sizeof err->file) { /* keep the tail: it names the file */
      file += n - (sizeof err->file - 1);
    }
    memcpy(err->file, file, strlen(file) + 1);
  }
}

isph_status isph_error_set(isph_error *err, isph_status code, const char *fmt, ...) {
  va_list ap;
  if (!err) return code;
  va_start(ap, fmt);
  fill(err, code, NULL, 0, fmt, ap);
  va_end(ap);
  return code;
}

isph_status isph_error_at(isph_error *err, isph_status code, const char *file, int line,
                          const char *fmt, ...) {
  va_list ap;
  if (!err) return code;
  va_start(ap, fmt);
  fill(err, code, file, line, fmt, ap);
  va_end(ap);
  return code;
}

const char *isph_status_name(isph_status code) {
  switch (code) {
  case ISPH_OK: return "ok";
  case ISPH_E_CAPACITY: return "capacity";
  case ISPH_E_INPUT: return "input";
  case ISPH_E_NUMERIC: return "numeric";
  case ISPH_E_SOLVER: return "solver";
  case ISPH_E_DOMAIN: return "domain";
  case ISPH_E_DT: return "time step";
  case ISPH_E_IO: return "output";
  case ISPH_E_ARG: return "argument";
  case ISPH_E_LOCKED: return "locked";
  default: return "unknown";
  }
}
