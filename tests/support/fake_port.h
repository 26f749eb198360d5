/* The fake port for tests: sinks kept in memory, a settable clock, a log
 * that is captured, failure injection (a sink that fails after N bytes, an
 * open that fails), a simulated kill (the files as a process killed after N
 * bytes leaves them), and settable process ids for the folder lock. */
#ifndef ISPH_FAKE_PORT_H
#define ISPH_FAKE_PORT_H

#include <stddef.h>

#define FAKE_MAX_FILES 64
#define FAKE_NAME_MAX 160

typedef struct fake_file {
  char name[FAKE_NAME_MAX];
  unsigned char *data; /* test-owned heap memory (tests may allocate) */
  size_t len, cap;
  int open;
} fake_file;

/* Forget every captured file and log line; clock back to 0; no failures. */
void fake_port_reset(void);
void fake_port_set_clock(double seconds);
/* The next opens fail (-1) when flag is 1. */
void fake_port_fail_open(int flag);
/* Writes fail once a sink has taken `bytes` bytes in all (-1: never). */
void fake_port_fail_after(long bytes);
/* The captured file of that name (latest), or NULL. */
const fake_file *fake_port_file(const char *name);
/* The file DIR/NAME, or NULL. */
const fake_file *fake_port_file_in(const char *dir, const char *name);
/* Both exist and hold the same bytes. */
int fake_file_same(const fake_file *a, const fake_file *b);
/* 1 when the text part occurs in the captured file f (NULL: 0); the file's
 * bytes are not NUL-terminated. */
int fake_port_file_has(const fake_file *f, const char *part);
/* A kill after `bytes` bytes in all (-1: never): the write that crosses it
 * keeps only the bytes up to it, and from then on every sink, rename, remove
 * and create reports success but changes nothing, so the files stay as a
 * process killed at that moment would leave them while the program runs on
 * blind. fake_port_killed says whether it happened; fake_port_crash_after(-1)
 * brings the port back to life with the files as they were. */
void fake_port_crash_after(long bytes);
int fake_port_killed(void);
/* The process id the port reports (default 1000), and whether a process id
 * counts as running (default: only the port's own). */
void fake_port_set_pid(long pid);
void fake_port_set_alive(long pid, int alive);
/* Bytes the sinks have taken since the reset (what a kill point counts). */
long fake_port_bytes_written(void);
/* Captured files whose names end with suffix (".tmp"), and the first of
 * them (NULL when none). */
int fake_port_files_ending(const char *suffix, const char **first);
/* isph_port_sink_sync calls on the sink of that name since the reset. */
int fake_port_syncs(const char *name);
/* Remove a captured file as if it was deleted (0, or -1 when there is none). */
int fake_port_delete(const char *name);
/* Provide the content a source of that name reads (copied). */
void fake_port_put_file(const char *name, const void *data, size_t len);
/* Everything logged since the last reset, lines joined by '\n'. */
const char *fake_port_log_text(void);

#endif
