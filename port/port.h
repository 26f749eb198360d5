/* The platform interface: the only door from the solver (src/) to the world.
 * One implementation per platform, chosen at link time (make PORT=posix|bare);
 * the tests link a fake port (tests/support/fake_port.c) that keeps bytes in memory
 * and has a settable clock. */
#ifndef ISPH_PORT_H
#define ISPH_PORT_H

#include <stdarg.h>
#include <stddef.h>

/* Seconds from an arbitrary origin, monotonic; only for progress and
 * benchmarks, never for anything that changes results. */
double isph_port_clock(void);

/* A named byte sink (a file on a host, a RAM buffer on a board). */
typedef struct isph_sink {
  void *handle; /* platform's own, NULL when closed */
  int failed;   /* set after the first failed write: later writes do nothing */
} isph_sink;

/* Open `name` for writing, truncating it. Returns 0 or -1. */
int isph_port_sink_open(isph_sink *s, const char *name);
/* Open `name` for writing at its end, creating it when missing (a series
 * that a restart continues). Returns 0 or -1. */
int isph_port_sink_append(isph_sink *s, const char *name);
/* Create `name` for writing only if no file of that name exists, in one
 * step that no other process can split (O_CREAT | O_EXCL: the output
 * folder's lock). Returns 0, 1 when the name exists already, or -1. */
int isph_port_sink_create(isph_sink *s, const char *name);
/* Push the bytes written so far out of the process and onto the medium
 * (fflush + fsync): after it they survive the process being killed and,
 * where the platform can promise it, a power cut. Returns 0 or -1. */
int isph_port_sink_sync(isph_sink *s);
/* Write n bytes. Returns 0, or -1 if not all bytes were accepted. */
int isph_port_sink_write(isph_sink *s, const void *bytes, size_t n);
/* Flush and close. Returns 0, or -1 if any write or the close failed. */
int isph_port_sink_close(isph_sink *s);
/* Replace `to` by `from` atomically where the platform can (rename(2)).
 * Returns 0 or -1. */
int isph_port_rename(const char *from, const char *to);
/* Remove the file `name`. Returns 0, or -1 (also when there is none). */
int isph_port_remove(const char *name);

/* A named byte source (case files, restart frames). */
typedef struct isph_source {
  void *handle;
} isph_source;
int isph_port_source_open(isph_source *s, const char *name);
/* Read up to n bytes; returns the count read (0 at the end) or -1. */
long isph_port_source_read(isph_source *s, void *bytes, size_t n);
void isph_port_source_close(isph_source *s);

/* The reason the last failed open, create, rename or remove of this port
 * gave ("No such file or directory", strerror on a host), or "" when the
 * platform has none. Valid until the next port call. */
const char *isph_port_error_text(void);

/* ---- processes (the output folder's lock) -------------------------------------- */

/* This program's process id (> 0; 1 where there are no processes). */
long isph_port_process_id(void);
/* 1 when a process with this id is running (it may belong to another
 * user), 0 when none is; a platform with one program only says 0. */
int isph_port_process_alive(long pid);

/* Log levels. */
#define ISPH_LOG_ERROR 0
#define ISPH_LOG_WARN 1
#define ISPH_LOG_INFO 2
#define ISPH_LOG_PROGRESS 3 /* one progress line; a terminal port rewrites it with \r */

/* Write one message (no trailing newline needed) to the log (stderr). */
void isph_port_log(int level, const char *message);

/* 1 when the log goes to an interactive terminal. */
int isph_port_log_is_terminal(void);

/* printf-style formatting into buf (vsnprintf semantics: always terminated,
 * returns the length the full text would have). Text formatting is the C
 * library's job, so it comes through the port and src/ includes no stdio. */
int isph_port_vformat(char *buf, size_t n, const char *fmt, va_list ap);

#endif
