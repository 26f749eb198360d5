/* The files of a run (loop.c and its writers frames.c, series.c, restart.c,
 * failure.c): names inside the output folder, every file written under
 * NAME.tmp and renamed into place, and the log. */
#ifndef ISPH_OUTFILE_H
#define ISPH_OUTFILE_H

#include <stddef.h>

#include "isph/output.h"
#include "writer.h"

/* printf-style formatting into buf[0..n) through the port (always terminated). */
void isph_outfile_format(char *buf, size_t n, const char *fmt, ...);

/* buf (ISPH_RUN_PATH_MAX bytes) = o->dir/name, or name when o->dir is NULL or "". */
void isph_outfile_path(char *buf, const isph_run_options *o, const char *name);

/* One printf-style message to the port's log at level (ISPH_LOG_*). */
void isph_outfile_log(int level, const char *fmt, ...);

/* What goes into a file: written through w; write failures stick in w. */
typedef isph_status (*isph_outfile_body)(isph_writer *w, isph_sim *s, const void *ctx, isph_error *err);

/* The file `final`, written by body as final.tmp, synced to the medium, then
 * renamed into place: a crash mid-write never leaves a truncated file under
 * the final name. ISPH_E_IO naming the file when it cannot be written or
 * renamed; final.tmp is removed then. */
isph_status isph_outfile_atomic(const char *final, isph_outfile_body body, isph_sim *s, const void *ctx,
                                isph_error *err);

#endif
