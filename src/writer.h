/* A buffered writer on a byte sink: text (printf-style, through the port's
 * formatter) and raw bytes. The first failure sticks: later calls do nothing
 * and isph_writer_close reports it, so a full disk is never a silent
 * truncation. */
#ifndef ISPH_WRITER_H
#define ISPH_WRITER_H

#include <stddef.h>
#include "isph/status.h"
#include "port.h"

/* ISPH_WRITER_BUF (config.h): bytes collected before they go to the sink;
 * also the longest text one isph_writer_printf may format. */

typedef struct isph_writer {
  isph_sink sink;
  const char *name; /* for messages */
  size_t len;       /* bytes waiting in buf */
  int failed;       /* a write failed; nothing more is written */
  unsigned long long total; /* bytes accepted so far */
  unsigned char buf[ISPH_WRITER_BUF];
} isph_writer;

/* Open the named sink. ISPH_E_IO with the name (and the port's reason) on
 * failure. */
isph_status isph_writer_open(isph_writer *w, const char *name, isph_error *err);
/* Open the named sink at its end (created when missing). */
isph_status isph_writer_append(isph_writer *w, const char *name, isph_error *err);
void isph_writer_bytes(isph_writer *w, const void *bytes, size_t n);
void isph_writer_printf(isph_writer *w, const char *fmt, ...);
/* A real printed round-trip exact ("%.17g" for double, "%.9g" for float). */
void isph_writer_real(isph_writer *w, double v);
/* Hand the buffered bytes to the sink and have the port put them on the
 * medium (isph_port_sink_sync): what was written survives a kill from here
 * on. ISPH_E_IO naming the sink when that or an earlier write failed. */
isph_status isph_writer_sync(isph_writer *w, isph_error *err);
/* Flush and close; ISPH_E_IO naming the sink if any write or the close failed. */
isph_status isph_writer_close(isph_writer *w, isph_error *err);

#endif
