/* Continuing a run from a state read back from one of its frames
 * (isph_run_options.restart), and a new run in a folder an earlier run
 * used: the rows of the index (frames.csv) and of series.csv up to the
 * state go on, the frame numbering after them, and what the earlier run
 * wrote after the state is taken away, so that the folder only ever lists
 * complete frames and series.csv reaches at least the last of them. */
#ifndef ISPH_RESTART_H
#define ISPH_RESTART_H

#include "isph/output.h"
#include "writer.h"

/* The rows of dir/frames.csv up to the state's time go back into the index
 * in rs; the numbering goes on after the highest frame kept (rs->next_frame,
 * rs->last_frame); the frames after the state go to rs->dropped. No
 * frames.csv: nothing to continue, a new index. ISPH_E_INPUT naming the line
 * of a damaged index. */
isph_status isph_restart_index(const isph_sim *s, const isph_run_options *o, isph_run_state *rs,
                               isph_error *err);

/* A new run (no restart): every frame the folder's old frames.csv lists goes
 * to rs->dropped (rows that do not read as frames are passed over). */
void isph_restart_old_frames(const isph_run_options *o, isph_run_state *rs);

/* The files of the frames in rs->dropped (frame_NNNNNN.bin, .csv, .png,
 * .vtp) removed, with a notice on the log. Call it once the index on disk no
 * longer lists them. */
void isph_restart_remove_dropped(const isph_run_options *o, const isph_run_state *rs);

/* The index continued has the frame of the state's time already (the start
 * of the continued run is on disk). */
int isph_restart_has_start(const isph_sim *s, const isph_run_state *rs);

/* Writes the header of series.csv. */
typedef isph_status (*isph_restart_header)(isph_writer *w, const isph_sim *s, isph_error *err);

/* series.csv (`name`) cut back to the state's step for a restart, without
 * a moment at which a kill loses a row the file had up to that step: the
 * header and the complete rows of steps 1 .. s->step go to name.tmp, the
 * complete rows after them to name.prev (through name.prev.tmp), each synced
 * and renamed into place, name.prev first; a notice on the log says what was
 * kept and cut. *found is 0 when there is no series to continue (nothing
 * done). ISPH_E_IO naming a file that cannot be written or renamed,
 * ISPH_E_INPUT for a line longer than ISPH_RUN_LINE_MAX. */
isph_status isph_restart_cut_series(const isph_sim *s, const char *name, isph_restart_header header, int *found,
                                    isph_error *err);

#endif
