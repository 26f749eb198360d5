/* The files of a run: names, atomic replacement, the log (outfile.h). */
#include "outfile.h"

#include "port.h"

void isph_outfile_format(char *buf, size_t n, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  isph_port_vformat(buf, n, fmt, ap);
  va_end(ap);
}

void isph_outfile_path(char *buf, const isph_run_options *o, const char *name) {
  if (!o->dir || !o->dir[0]) isph_outfile_format(buf, ISPH_RUN_PATH_MAX, "%s", name);
  else isph_outfile_format(buf, ISPH_RUN_PATH_MAX, "%s/%s", o->dir, name);
}

void isph_outfile_log(int level, const char *fmt, ...) {
  char msg[ISPH_MSG_MAX + ISPH_RUN_PATH_MAX];
  va_list ap;
  va_start(ap, fmt);
  isph_port_vformat(msg, sizeof msg, fmt, ap);
  va_end(ap);
  isph_port_log(level, msg);
}

isph_status isph_outfile_atomic(const char *final, isph_outfile_body body, isph_sim *s, const void *ctx,
                                isph_error *err) {
  char tmp[ISPH_RUN_PATH_MAX + 8];
  isph_writer w;
  isph_status st, st2;
  isph_outfile_format(tmp, sizeof tmp, "%s.tmp", final);
  st = isph_writer_open(&w, tmp, err);
  if (st) return st;
  st = body(&w, s, ctx, err);
  if (!st) st = isph_writer_sync(&w, err); /* on the medium before it takes the final name */
  st2 = isph_writer_close(&w, st ? NULL : err);
  if (!st && st2) st = st2;
  if (!st && isph_port_rename(tmp, final) != 0)
    st = isph_error_set(err, ISPH_E_IO, "cannot rename %s to %s: %s", tmp, final, isph_port_error_text());
  if (st) isph_port_remove(tmp); /* a full disk leaves no NAME.tmp behind */
  return st;
}
