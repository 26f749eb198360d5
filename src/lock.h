/* The output folder's lock (isph/run.h): DIR/isph.lock, created in one step
 * that no other run can split (isph_port_sink_create), holding the owner's
 * process id; removed when the run ends. A lock whose process is no longer
 * running (a run killed with kill -9, a power cut) is taken over with a
 * notice on the log. */
#ifndef ISPH_LOCK_H
#define ISPH_LOCK_H

#include "isph/output.h"

#define ISPH_LOCK_FILE "isph.lock"

/* Take the lock of o->dir; name (ISPH_RUN_PATH_MAX bytes) receives its file
 * name, "" when the run writes no file (no format, no series: nothing to
 * lock). ISPH_E_LOCKED naming the owner when a running process holds it,
 * ISPH_E_IO when it cannot be made (no folder, not writable). */
isph_status isph_lock_take(const isph_run_options *o, char *name, isph_error *err);

/* Remove the lock taken (nothing when name is ""). */
void isph_lock_release(const char *name);

#endif
