/* The bare-metal port (port.h) over the chip layer of bare.h: RAM files and
 * semihosting files as byte sinks and sources, the console as the log, the
 * chip's timer as the clock, the C library's vsnprintf (newlib) as the
 * formatter. Plain C99; nothing here knows the chip. */
#include <stdio.h>
#include <string.h>

#include "bare.h"
#include "port.h"

#define KIND_RAM 1
#define KIND_HOST 2
#define RAM_PREFIX "ram:"
#define RAM_PREFIX_LEN 4

/* Every handle points at one of these; `kind` comes first. */
typedef struct ram_file {
  int kind;
  int open;   /* 1 while a sink or source has it */
  size_t len; /* bytes held */
  size_t pos; /* read position of a source */
  char name[ISPH_BARE_NAME_MAX]; /* "" when the slot is free */
  unsigned char bytes[ISPH_BARE_RAM_FILE_BYTES];
} ram_file;

typedef struct host_file {
  int kind;
  int fd; /* -1 when the slot is free */
} host_file;

#if ISPH_BARE_RAM_FILES > 0
static ram_file ram[ISPH_BARE_RAM_FILES];
#endif
#if ISPH_BARE_HOST_FILES > 0
static host_file host[ISPH_BARE_HOST_FILES];
static int host_ready;
#endif

static void warn(const char *what, const char *name) {
  char msg[160];
  snprintf(msg, sizeof msg, "isph: %.80s '%.60s'", what, name); /* fits: no truncation */
  isph_port_log(ISPH_LOG_WARN, msg);
}

static int is_ram(const char *name) { return strncmp(name, RAM_PREFIX, RAM_PREFIX_LEN) == 0; }

static ram_file *ram_find(const char *name) {
#if ISPH_BARE_RAM_FILES > 0
  int k;
  for (k = 0; k < ISPH_BARE_RAM_FILES; k++)
    if (ram[k].name[0] && strcmp(ram[k].name, name) == 0) return &ram[k];
#else
  (void)name;
#endif
  return NULL;
}

/* The slot named `name` (truncated), or a free one; NULL when none is left. */
static ram_file *ram_create(const char *name) {
  ram_file *f = ram_find(name);
#if ISPH_BARE_RAM_FILES > 0
  int k;
  for (k = 0; !f && k < ISPH_BARE_RAM_FILES; k++)
    if (!ram[k].name[0]) f = &ram[k];
#endif
  if (strlen(name) >= ISPH_BARE_NAME_MAX) {
    warn("RAM file name too long (raise ISPH_BARE_NAME_MAX):", name);
    return NULL;
  }
  if (!f) {
    warn("no free RAM file (raise ISPH_BARE_RAM_FILES) for", name);
    return NULL;
  }
  if (f->open) {
    warn("RAM file already open:", name);
    return NULL;
  }
  f->kind = KIND_RAM;
  f->open = 1;
  f->len = 0;
  f->pos = 0;
  strcpy(f->name, name);
  return f;
}

const unsigned char *isph_bare_ram_file(const char *name, size_t *len) {
  const ram_file *f = ram_find(name);
  if (!f) return NULL;
  *len = f->len;
  return f->bytes;
}

static host_file *host_slot(int fd) {
#if ISPH_BARE_HOST_FILES > 0
  int k;
  if (!host_ready)
    for (k = 0; k < ISPH_BARE_HOST_FILES; k++) host[k].fd = -1;
  host_ready = 1;
  for (k = 0; k < ISPH_BARE_HOST_FILES; k++)
    if (host[k].fd < 0) {
      host[k].kind = KIND_HOST;
      host[k].fd = fd;
      return &host[k];
    }
#else
  (void)fd;
#endif
  return NULL;
}

static void *host_open(const char *name, int write) {
  host_file *f;
  int fd = isph_bare_host_open(name, write);
  if (fd < 0) return NULL;
  f = host_slot(fd);
  if (!f) {
    isph_bare_host_close(fd);
    warn("too many host files open (raise ISPH_BARE_HOST_FILES) for", name);
  }
  return f;
}

/* ---- clock ------------------------------------------------------------------ */

double isph_port_clock(void) { return isph_bare_clock_seconds(); }

/* ---- sinks ------------------------------------------------------------------ */

int isph_port_sink_open(isph_sink *s, const char *name) {
  s->failed = 0;
  s->handle = is_ram(name) ? (void *)ram_create(name) : host_open(name, 1);
  return s->handle ? 0 : -1;
}

/* A RAM file continues where it ends; semihosting has an append mode, but
 * the board never continues a file on the host: refused. */
int isph_port_sink_append(isph_sink *s, const char *name) {
  ram_file *f = is_ram(name) ? ram_find(name) : NULL;
  size_t len = f ? f->len : 0;
  s->failed = 0;
  s->handle = NULL;
  if (!is_ram(name)) return -1;
  f = ram_create(name);
  if (!f) return -1;
  f->len = len;
  s->handle = f;
  return 0;
}

/* One program and no other writer: "exclusive" is "not there yet" (a host
 * file is probed by opening it for reading). */
int isph_port_sink_create(isph_sink *s, const char *name) {
  s->failed = 0;
  s->handle = NULL;
  if (is_ram(name) ? ram_find(name) != NULL : 0) return 1;
  if (!is_ram(name)) {
    host_file *f = (host_file *)host_open(name, 0);
    if (f) {
      isph_bare_host_close(f->fd);
      f->fd = -1;
      return 1;
    }
  }
  return isph_port_sink_open(s, name);
}

/* Every write went straight to RAM or to the host: nothing is held back. */
int isph_port_sink_sync(isph_sink *s) { return s->handle && !s->failed ? 0 : -1; }

int isph_port_sink_write(isph_sink *s, const void *bytes, size_t n) {
  int kind;
  if (!s->handle || s->failed) return -1;
  kind = *(const int *)s->handle;
  if (kind == KIND_RAM) {
    ram_file *f = (ram_file *)s->handle;
    if (n > ISPH_BARE_RAM_FILE_BYTES - f->len) {
      s->failed = 1;
      warn("RAM file full (raise ISPH_BARE_RAM_FILE_BYTES):", f->name);
      return -1;
    }
    if (n) memcpy(f->bytes + f->len, bytes, n);
    f->len += n;
    return 0;
  }
  if (isph_bare_host_write(((host_file *)s->handle)->fd, bytes, n) != 0) {
    s->failed = 1;
    return -1;
  }
  return 0;
}

int isph_port_sink_close(isph_sink *s) {
  int bad, kind;
  if (!s->handle) return -1;
  bad = s->failed;
  kind = *(const int *)s->handle;
  if (kind == KIND_RAM) {
    ((ram_file *)s->handle)->open = 0;
  } else {
    host_file *f = (host_file *)s->handle;
    if (isph_bare_host_close(f->fd) != 0) bad = 1;
    f->fd = -1;
  }
  s->handle = NULL;
  return bad ? -1 : 0;
}

int isph_port_rename(const char *from, const char *to) {
  ram_file *f, *old;
  if (is_ram(from) != is_ram(to)) return -1;
  if (!is_ram(from)) return isph_bare_host_rename(from, to);
  f = ram_find(from);
  old = ram_find(to);
  if (!f || f->open || strlen(to) >= ISPH_BARE_NAME_MAX || (old && old->open)) return -1;
  if (old && old != f) old->name[0] = '\0';
  strcpy(f->name, to);
  return 0;
}

/* A RAM file is forgotten; the chip layer has no remove for host files. */
int isph_port_remove(const char *name) {
  ram_file *f = is_ram(name) ? ram_find(name) : NULL;
  if (!f || f->open) return -1;
  f->name[0] = '\0';
  f->len = 0;
  return 0;
}

const char *isph_port_error_text(void) { return ""; }

/* ---- processes: one program, no other ------------------------------------------ */

long isph_port_process_id(void) { return 1; }
int isph_port_process_alive(long pid) {
  (void)pid;
  return 0;
}

/* ---- sources ------------------------------------------------------------------ */

int isph_port_source_open(isph_source *s, const char *name) {
  if (is_ram(name)) {
    ram_file *f = ram_find(name);
    s->handle = NULL;
    if (!f || f->open) return -1;
    f->open = 1;
    f->pos = 0;
    s->handle = f;
  } else {
    s->handle = host_open(name, 0);
  }
  return s->handle ? 0 : -1;
}

long isph_port_source_read(isph_source *s, void *bytes, size_t n) {
  if (!s->handle) return -1;
  if (*(const int *)s->handle == KIND_RAM) {
    ram_file *f = (ram_file *)s->handle;
    size_t left = f->len - f->pos;
    if (n > left) n = left;
    if (n) memcpy(bytes, f->bytes + f->pos, n);
    f->pos += n;
    return (long)n;
  }
  return isph_bare_host_read(((host_file *)s->handle)->fd, bytes, n);
}

void isph_port_source_close(isph_source *s) {
  if (!s->handle) return;
  if (*(const int *)s->handle == KIND_RAM) {
    ((ram_file *)s->handle)->open = 0;
  } else {
    host_file *f = (host_file *)s->handle;
    isph_bare_host_close(f->fd);
    f->fd = -1;
  }
  s->handle = NULL;
}

/* ---- log and text --------------------------------------------------------------- */

/* No terminal: a progress line is a line like any other. */
void isph_port_log(int level, const char *message) {
  (void)level;
  isph_bare_console_write(2, message, strlen(message));
  isph_bare_console_write(2, "\n", 1);
}

int isph_port_log_is_terminal(void) { return 0; }

int isph_port_vformat(char *buf, size_t n, const char *fmt, va_list ap) { return vsnprintf(buf, n, fmt, ap); }
