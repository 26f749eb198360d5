/* The fake port (see fake_port.h). Tests may allocate; the solver may not. */
#include "fake_port.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "port.h"

#define FAKE_MAX_ALIVE 8

typedef struct fake_source {
  fake_file *f;
  size_t pos;
} fake_source;
static fake_source sources[8];
static fake_file files[FAKE_MAX_FILES];
static int nfiles;
static double clock_now;
static int fail_open;
static long fail_after = -1;
static char log_text[65536];
static size_t log_len;
static long crash_after = -1, crash_written, bytes_written;
static int killed;
static long own_pid = 1000, alive_pids[FAKE_MAX_ALIVE];
static int nalive;
static int syncs[FAKE_MAX_FILES];
static fake_file dead_file; /* what the sinks of a killed port write into: nothing is kept */

void fake_port_reset(void) {
  int i;
  for (i = 0; i < nfiles; i++) free(files[i].data);
  memset(files, 0, sizeof files);
  nfiles = 0;
  clock_now = 0;
  fail_open = 0;
  fail_after = -1;
  log_len = 0;
  log_text[0] = '\0';
  memset(sources, 0, sizeof sources);
  crash_after = -1;
  crash_written = 0;
  bytes_written = 0;
  killed = 0;
  own_pid = 1000;
  nalive = 0;
  memset(syncs, 0, sizeof syncs);
}

void fake_port_crash_after(long bytes) {
  crash_after = bytes;
  crash_written = 0;
  killed = 0;
}

int fake_port_killed(void) { return killed; }
void fake_port_set_pid(long pid) { own_pid = pid; }

void fake_port_set_alive(long pid, int alive) {
  int i;
  for (i = 0; i < nalive; i++)
    if (alive_pids[i] == pid) {
      if (!alive) alive_pids[i] = alive_pids[--nalive];
      return;
    }
  if (alive && nalive < FAKE_MAX_ALIVE) alive_pids[nalive++] = pid;
}

void fake_port_set_clock(double seconds) { clock_now = seconds; }
void fake_port_fail_open(int flag) { fail_open = flag; }
void fake_port_fail_after(long bytes) { fail_after = bytes; }
const char *fake_port_log_text(void) { return log_text; }

static fake_file *find(const char *name) {
  int i;
  for (i = nfiles - 1; i >= 0; i--)
    if (strcmp(files[i].name, name) == 0) return &files[i];
  return NULL;
}

const fake_file *fake_port_file(const char *name) { return find(name); }

const fake_file *fake_port_file_in(const char *dir, const char *name) {
  char full[FAKE_NAME_MAX];
  snprintf(full, sizeof full, "%s/%s", dir, name);
  return find(full);
}

int fake_file_same(const fake_file *a, const fake_file *b) {
  return a && b && a->len == b->len && memcmp(a->data, b->data, a->len) == 0;
}

long fake_port_bytes_written(void) { return bytes_written; }

int fake_port_files_ending(const char *suffix, const char **first) {
  size_t n = strlen(suffix);
  int i, count = 0;
  if (first) *first = NULL;
  for (i = 0; i < nfiles; i++) {
    size_t len = strlen(files[i].name);
    if (len >= n && strcmp(files[i].name + len - n, suffix) == 0) {
      if (first && !count) *first = files[i].name;
      count++;
    }
  }
  return count;
}

int fake_port_syncs(const char *name) {
  fake_file *f = find(name);
  return f ? syncs[f - files] : 0;
}

int fake_port_delete(const char *name) {
  fake_file *f = find(name);
  if (!f) return -1;
  free(f->data);
  memset(f, 0, sizeof *f); /* an empty name: find skips it, slot never reuses it */
  syncs[f - files] = 0;
  return 0;
}

int fake_port_file_has(const fake_file *f, const char *part) {
  size_t n = strlen(part), i;
  for (i = 0; f && i + n <= f->len; i++)
    if (memcmp(f->data + i, part, n) == 0) return 1;
  return 0;
}

static fake_file *slot(const char *name) {
  fake_file *f = find(name);
  if (f) {
    f->len = 0;
    return f;
  }
  for (f = files; f < files + nfiles; f++) /* a slot a rename or a delete emptied */
    if (!f->name[0] && !f->data) break;
  if (f == files + nfiles) {
    if (nfiles == FAKE_MAX_FILES) return NULL;
    nfiles++;
  }
  memset(f, 0, sizeof *f);
  syncs[f - files] = 0;
  strncpy(f->name, name, FAKE_NAME_MAX - 1);
  return f;
}

static void append(fake_file *f, const void *bytes, size_t n) {
  if (n == 0) return; /* f->data may still be NULL: no pointer arithmetic on it */
  if (f->len + n > f->cap) {
    f->cap = (f->len + n) * 2 + 64;
    f->data = realloc(f->data, f->cap);
    if (!f->data) abort();
  }
  memcpy(f->data + f->len, bytes, n);
  f->len += n;
}

void fake_port_put_file(const char *name, const void *data, size_t len) {
  fake_file *f = slot(name);
  if (f) append(f, data, len);
}

double isph_port_clock(void) { return clock_now; }

static const char *error_text = "";

static int failed(const char *why) {
  error_text = why;
  return -1;
}

const char *isph_port_error_text(void) { return error_text; }

int isph_port_sink_open(isph_sink *s, const char *name) {
  fake_file *f;
  s->handle = NULL;
  s->failed = 0;
  if (killed) return (s->handle = &dead_file), 0;
  if (fail_open) return failed("fake: opens fail");
  f = slot(name);
  if (!f) return failed("fake: file table full");
  f->open = 1;
  s->handle = f;
  return 0;
}

int isph_port_sink_append(isph_sink *s, const char *name) {
  fake_file *f;
  s->handle = NULL;
  s->failed = 0;
  if (killed) return (s->handle = &dead_file), 0;
  if (fail_open) return failed("fake: opens fail");
  f = find(name);
  if (!f) f = slot(name);
  if (!f) return failed("fake: file table full");
  f->open = 1;
  s->handle = f;
  return 0;
}

int isph_port_sink_create(isph_sink *s, const char *name) {
  s->handle = NULL;
  s->failed = 0;
  if (!killed && find(name)) return failed("File exists"), 1;
  return isph_port_sink_open(s, name);
}

int isph_port_sink_sync(isph_sink *s) {
  fake_file *f = (fake_file *)s->handle;
  if (!f || s->failed) return -1;
  if (f != &dead_file) syncs[f - files]++;
  return 0;
}

static long total_written(void) {
  long t = 0;
  int i;
  for (i = 0; i < nfiles; i++) t += (long)files[i].len;
  return t;
}

int isph_port_sink_write(isph_sink *s, const void *bytes, size_t n) {
  fake_file *f = (fake_file *)s->handle;
  if (!f || s->failed) return -1;
  if (killed || f == &dead_file) return 0;
  if (fail_after >= 0 && total_written() + (long)n > fail_after) {
    s->failed = 1;
    return -1;
  }
  if (crash_after >= 0 && crash_written + (long)n >= crash_after) { /* killed in this write */
    append(f, bytes, (size_t)(crash_after - crash_written));
    bytes_written += crash_after - crash_written;
    killed = 1;
    return 0;
  }
  crash_written += (long)n;
  bytes_written += (long)n;
  append(f, bytes, n);
  return 0;
}

int isph_port_sink_close(isph_sink *s) {
  fake_file *f = (fake_file *)s->handle;
  int bad = s->failed;
  if (!f) return -1;
  f->open = 0;
  s->handle = NULL;
  return bad ? -1 : 0;
}

int isph_port_remove(const char *name) {
  if (killed) return 0;
  return fake_port_delete(name) == 0 ? 0 : failed("No such file or directory");
}

int isph_port_rename(const char *from, const char *to) {
  fake_file *f = find(from), *g;
  if (killed) return 0;
  if (!f) return failed("No such file or directory");
  g = find(to);
  if (g && g != f) {
    free(g->data);
    memset(g, 0, sizeof *g);
    g->name[0] = '\0';
    syncs[g - files] = 0;
  }
  strncpy(f->name, to, FAKE_NAME_MAX - 1);
  return 0;
}


int isph_port_source_open(isph_source *s, const char *name) {
  int i;
  fake_file *f = find(name);
  s->handle = NULL;
  if (!f) return failed("No such file or directory");
  for (i = 0; i < 8; i++)
    if (!sources[i].f) {
      sources[i].f = f;
      sources[i].pos = 0;
      s->handle = &sources[i];
      return 0;
    }
  return -1;
}

long isph_port_source_read(isph_source *s, void *bytes, size_t n) {
  fake_source *src = (fake_source *)s->handle;
  size_t left;
  if (!src) return -1;
  left = src->f->len - src->pos;
  if (n > left) n = left;
  if (n == 0) return 0; /* at the end, or an empty file whose data is NULL */
  memcpy(bytes, src->f->data + src->pos, n);
  src->pos += n;
  return (long)n;
}

void isph_port_source_close(isph_source *s) {
  fake_source *src = (fake_source *)s->handle;
  if (src) src->f = NULL;
  s->handle = NULL;
}

void isph_port_log(int level, const char *message) {
  size_t n = strlen(message);
  (void)level;
  if (log_len + n + 2 >= sizeof log_text) return;
  memcpy(log_text + log_len, message, n);
  log_len += n;
  log_text[log_len++] = '\n';
  log_text[log_len] = '\0';
}

int isph_port_log_is_terminal(void) { return 0; }

long isph_port_process_id(void) { return own_pid; }

int isph_port_process_alive(long pid) {
  int i;
  if (pid == own_pid) return 1;
  for (i = 0; i < nalive; i++)
    if (alive_pids[i] == pid) return 1;
  return 0;
}

int isph_port_vformat(char *buf, size_t n, const char *fmt, va_list ap) {
  return vsnprintf(buf, n, fmt, ap);
}
