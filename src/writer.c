/* The buffered writer (src/writer.h): bytes collect in w->buf and go
 * to the port's sink when it fills; the first failure sticks. */
#include "writer.h"

#include <string.h>

#include "isph/real.h"

/* Why w->failed is set (0: not failed). */
#define WF_WRITE 1  /* the sink refused bytes (disk full, device gone) */
#define WF_LONG 2   /* one formatted text was longer than ISPH_WRITER_BUF */
#define WF_OPEN 3   /* the sink never opened */
#define WF_FORMAT 4 /* the port's formatter reported an encoding error */

static void flush(isph_writer *w) {
  if (w->failed || w->len == 0) return;
  if (isph_port_sink_write(&w->sink, w->buf, w->len) != 0) w->failed = WF_WRITE;
  w->len = 0;
}

static isph_status open_sink(isph_writer *w, const char *name, int append, isph_error *err) {
  w->name = name ? name : "(unnamed)";
  w->len = 0;
  w->failed = 0;
  w->total = 0;
  if (!name || (append ? isph_port_sink_append(&w->sink, name) : isph_port_sink_open(&w->sink, name)) != 0) {
    const char *why = name ? isph_port_error_text() : "";
    w->sink.handle = NULL;
    w->failed = WF_OPEN;
    return isph_error_set(err, ISPH_E_IO,
                          "cannot open output '%s' for writing%s%s (does its directory exist and is "
                          "it writable?)",
                          w->name, why[0] ? ": " : "", why);
  }
  return ISPH_OK;
}

isph_status isph_writer_open(isph_writer *w, const char *name, isph_error *err) {
  return open_sink(w, name, 0, err);
}

isph_status isph_writer_append(isph_writer *w, const char *name, isph_error *err) {
  return open_sink(w, name, 1, err);
}

void isph_writer_bytes(isph_writer *w, const void *bytes, size_t n) {
  const unsigned char *p = (const unsigned char *)bytes;
  if (w->failed || n == 0) return;
  if (n > ISPH_WRITER_BUF - w->len) {
    flush(w);
    if (w->failed) return;
    if (n >= ISPH_WRITER_BUF) { /* too big to buffer: straight through */
      if (isph_port_sink_write(&w->sink, p, n) != 0)
        w->failed = WF_WRITE;
      else
        w->total += n;
      return;
    }
  }
  memcpy(w->buf + w->len, p, n);
  w->len += n;
  w->total += n;
}

/* Format into the free tail of the buffer; if the text does not fit there,
 * flush and format again into the empty buffer (hence the va_copy). */
static void vprint(isph_writer *w, const char *fmt, va_list ap) {
  va_list again;
  size_t room = ISPH_WRITER_BUF - w->len;
  int n;
  if (w->failed) return;
  va_copy(again, ap);
  n = isph_port_vformat((char *)w->buf + w->len, room, fmt, ap);
  if (n >= 0 && (size_t)n >= room) {
    flush(w);
    room = ISPH_WRITER_BUF;
    if (!w->failed) n = isph_port_vformat((char *)w->buf, room, fmt, again);
  }
  va_end(again);
  if (w->failed) return;
  if (n < 0) {
    w->failed = WF_FORMAT;
  } else if ((size_t)n >= room) {
    w->failed = WF_LONG;
  } else {
    w->len += (size_t)n;
    w->total += (unsigned long long)n;
  }
}

void isph_writer_printf(isph_writer *w, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vprint(w, fmt, ap);
  va_end(ap);
}

/* Shortest digit counts that always round-trip (IEEE 754-2008 5.12.2):
 * 17 significant digits for binary64, 9 for binary32. */
void isph_writer_real(isph_writer *w, double v) {
#if ISPH_REAL_FLOAT
  isph_writer_printf(w, "%.9g", v);
#else
  isph_writer_printf(w, "%.17g", v);
#endif
}

static isph_status report(isph_writer *w, isph_error *err) {
  switch (w->failed) {
  case WF_OPEN:
    return isph_error_set(err, ISPH_E_IO, "output '%s' was never opened, nothing was written",
                          w->name);
  case WF_LONG:
    return isph_error_set(err, ISPH_E_IO,
                          "output '%s': one formatted text was longer than ISPH_WRITER_BUF=%d "
                          "bytes; the file is incomplete (split the isph_writer_printf call)",
                          w->name, ISPH_WRITER_BUF);
  case WF_FORMAT:
    return isph_error_set(err, ISPH_E_IO,
                          "output '%s': the formatter reported an encoding error; the file is "
                          "incomplete",
                          w->name);
  default:
    return isph_error_set(err, ISPH_E_IO,
                          "writing output '%s' failed; %llu bytes had been handed to it (disk "
                          "full, quota, or the device went away?)",
                          w->name, w->total);
  }
}

isph_status isph_writer_sync(isph_writer *w, isph_error *err) {
  flush(w);
  if (!w->failed && w->sink.handle && isph_port_sink_sync(&w->sink) != 0) w->failed = WF_WRITE;
  if (w->failed) return report(w, err);
  return ISPH_OK;
}

isph_status isph_writer_close(isph_writer *w, isph_error *err) {
  int closed = 0;
  flush(w);
  if (w->sink.handle) closed = isph_port_sink_close(&w->sink);
  if (closed != 0 && !w->failed) w->failed = WF_WRITE;
  if (w->failed) return report(w, err);
  return ISPH_OK;
}
