/* The POSIX port: files through stdio (open(2) for the exclusive create,
 * fsync(2) for the sync), clock_gettime, kill(pid, 0) for a process check,
 * stderr log. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

#include "port.h"

static char error_text[128]; /* strerror of the last failed file call */

static int failed_call(void) {
  const char *why = strerror(errno);
  size_t n = strlen(why);
  if (n >= sizeof error_text) n = sizeof error_text - 1;
  memcpy(error_text, why, n);
  error_text[n] = '\0';
  return -1;
}

const char *isph_port_error_text(void) { return error_text; }

double isph_port_clock(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int isph_port_sink_open(isph_sink *s, const char *name) {
  s->failed = 0;
  s->handle = fopen(name, "wb");
  return s->handle ? 0 : failed_call();
}

int isph_port_sink_append(isph_sink *s, const char *name) {
  s->failed = 0;
  s->handle = fopen(name, "ab");
  return s->handle ? 0 : failed_call();
}

int isph_port_sink_create(isph_sink *s, const char *name) {
  int fd = open(name, O_WRONLY | O_CREAT | O_EXCL, 0666);
  s->failed = 0;
  s->handle = NULL;
  if (fd < 0) return errno == EEXIST ? (failed_call(), 1) : failed_call();
  s->handle = fdopen(fd, "wb");
  if (!s->handle) {
    failed_call();
    close(fd);
    remove(name);
    return -1;
  }
  return 0;
}

int isph_port_sink_sync(isph_sink *s) {
  FILE *f = (FILE *)s->handle;
  if (!f || s->failed) return -1;
  if (fflush(f) != 0) {
    s->failed = 1;
    return failed_call();
  }
  /* a pipe or terminal has no medium to reach: EINVAL, nothing lost */
  if (fsync(fileno(f)) != 0 && errno != EINVAL && errno != ENOTSUP) {
    s->failed = 1;
    return failed_call();
  }
  return 0;
}

int isph_port_sink_write(isph_sink *s, const void *bytes, size_t n) {
  if (!s->handle || s->failed) return -1;
  if (n && fwrite(bytes, 1, n, (FILE *)s->handle) != n) {
    s->failed = 1;
    return -1;
  }
  return 0;
}

int isph_port_sink_close(isph_sink *s) {
  int bad;
  if (!s->handle) return -1;
  bad = s->failed;
  if (fflush((FILE *)s->handle) != 0) bad = 1;
  if (ferror((FILE *)s->handle)) bad = 1;
  if (fclose((FILE *)s->handle) != 0) bad = 1;
  s->handle = NULL;
  return bad ? -1 : 0;
}

int isph_port_rename(const char *from, const char *to) { return rename(from, to) == 0 ? 0 : failed_call(); }

int isph_port_remove(const char *name) { return remove(name) == 0 ? 0 : failed_call(); }

int isph_port_source_open(isph_source *s, const char *name) {
  struct stat st;
  s->handle = fopen(name, "rb");
  if (!s->handle) return failed_call();
  if (fstat(fileno((FILE *)s->handle), &st) == 0 && S_ISDIR(st.st_mode)) { /* fopen takes a folder */
    fclose((FILE *)s->handle);
    s->handle = NULL;
    errno = EISDIR;
    return failed_call();
  }
  return 0;
}

long isph_port_source_read(isph_source *s, void *bytes, size_t n) {
  size_t got;
  if (!s->handle) return -1;
  got = fread(bytes, 1, n, (FILE *)s->handle);
  if (got < n && ferror((FILE *)s->handle)) return -1;
  return (long)got;
}

void isph_port_source_close(isph_source *s) {
  if (s->handle) fclose((FILE *)s->handle);
  s->handle = NULL;
}

long isph_port_process_id(void) { return (long)getpid(); }

/* kill with signal 0 only asks: EPERM means the process exists but is another user's. */
int isph_port_process_alive(long pid) {
  if (pid <= 0 || (long)(pid_t)pid != pid) return 0;
  return kill((pid_t)pid, 0) == 0 || errno == EPERM;
}

static int progress_open; /* a \r progress line is on the terminal */

void isph_port_log(int level, const char *message) {
  int tty = isph_port_log_is_terminal();
  if (level == ISPH_LOG_PROGRESS && tty) {
    fprintf(stderr, "\r%s\033[K", message);
    progress_open = 1;
  } else {
    if (progress_open) fputc('\n', stderr);
    progress_open = 0;
    fprintf(stderr, "%s\n", message);
  }
  fflush(stderr);
}

int isph_port_log_is_terminal(void) {
  static int cached = -1;
  if (cached < 0) cached = isatty(2) ? 1 : 0;
  return cached;
}

int isph_port_vformat(char *buf, size_t n, const char *fmt, va_list ap) {
  return vsnprintf(buf, n, fmt, ap);
}
