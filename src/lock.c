/* The output folder's lock (lock.h). */
#include "lock.h"

#include <string.h>

#include "outfile.h"
#include "port.h"
#include "writer.h"

/* Attempts at creating the lock: the first, and one after a stale lock was
 * taken away (another run may take it in between: then that run owns it). */
#define LOCK_TRIES 2

/* The process id a lock file holds ("pid 12345"), 0 when it holds none (a
 * run killed between creating the file and writing it), -1 when it cannot be
 * read. */
static long owner(const char *name) {
  isph_source src;
  char text[64];
  long got, pid = 0;
  int k, digits = 0;
  if (isph_port_source_open(&src, name) != 0) return -1;
  got = isph_port_source_read(&src, text, sizeof text - 1);
  isph_port_source_close(&src);
  if (got < 0) return -1;
  text[got] = '\0';
  for (k = 0; text[k] && (text[k] < '0' || text[k] > '9'); k++) continue;
  for (; text[k] >= '0' && text[k] <= '9' && digits < 9; k++, digits++) pid = 10 * pid + (text[k] - '0');
  return pid;
}

/* Write our process id into the lock just created. */
static isph_status write_owner(isph_sink *sink, const char *name, isph_error *err) {
  char text[48];
  isph_outfile_format(text, sizeof text, "pid %ld\n", isph_port_process_id());
  if (isph_port_sink_write(sink, text, strlen(text)) != 0 || isph_port_sink_close(sink) != 0) {
    if (sink->handle) isph_port_sink_close(sink);
    isph_port_remove(name);
    return isph_error_set(err, ISPH_E_IO, "cannot write the output folder's lock '%s' (disk full?)", name);
  }
  return ISPH_OK;
}

/* The lock exists: refuse when its owner runs, else take it away. */
static isph_status stale(const char *name, isph_error *err) {
  long pid = owner(name);
  if (pid > 0 && pid != isph_port_process_id() && isph_port_process_alive(pid))
    return isph_error_set(err, ISPH_E_LOCKED,
                          "the output folder is in use by the run of process %ld (its lock is '%s'): wait for "
                          "it to end or write elsewhere (-o); if no such run is going on, remove the lock",
                          pid, name);
  if (pid > 0 && pid == isph_port_process_id())
    isph_outfile_log(ISPH_LOG_WARN,
                     "isph: '%s' holds this process's id %ld, left by an earlier run that did not end (killed?): "
                     "taken over",
                     name, pid);
  else if (pid > 0)
    isph_outfile_log(ISPH_LOG_WARN, "isph: '%s' was left by process %ld, which is not running (killed?): taken over",
                     name, pid);
  else
    isph_outfile_log(ISPH_LOG_WARN, "isph: '%s' holds no process id (a run killed as it started?): taken over",
                     name);
  if (isph_port_remove(name) != 0 && owner(name) >= 0)
    return isph_error_set(err, ISPH_E_IO, "cannot remove the stale lock '%s': %s", name, isph_port_error_text());
  return ISPH_OK;
}

isph_status isph_lock_take(const isph_run_options *o, char *name, isph_error *err) {
  int k;
  name[0] = '\0';
  if (!o->formats && !o->series) return ISPH_OK;
  isph_outfile_path(name, o, ISPH_LOCK_FILE);
  for (k = 0; k < LOCK_TRIES; k++) {
    isph_sink sink;
    isph_status st;
    int made = isph_port_sink_create(&sink, name);
    if (made == 0) {
      st = write_owner(&sink, name, err);
      if (st) name[0] = '\0';
      return st;
    }
    if (made < 0) {
      isph_error_set(err, ISPH_E_IO, "cannot create the output folder's lock '%s': %s (does the folder exist "
                                     "and is it writable?)",
                     name, isph_port_error_text());
      name[0] = '\0';
      return ISPH_E_IO;
    }
    st = stale(name, err);
    if (st) {
      name[0] = '\0';
      return st;
    }
  }
  isph_error_set(err, ISPH_E_LOCKED, "the output folder's lock '%s' was taken by another run as this one started",
                 name);
  name[0] = '\0';
  return ISPH_E_LOCKED;
}

void isph_lock_release(const char *name) {
  if (!name[0] || owner(name) != isph_port_process_id()) return; /* not ours (any more) */
  if (isph_port_remove(name) != 0)
    isph_outfile_log(ISPH_LOG_WARN, "isph: could not remove the output folder's lock '%s': %s", name,
                     isph_port_error_text());
}
