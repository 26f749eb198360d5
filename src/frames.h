/* The frames of a run: the state at an instant in the chosen formats
 * (frame_NNNNNN.bin, .csv, .png, .vtp), and the index that lists them
 * (frames.csv with any format, frames.pvd with the VTK one), rewritten after
 * every frame so that it only ever lists complete frames. */
#ifndef ISPH_FRAMES_H
#define ISPH_FRAMES_H

#include "isph/output.h"

/* "frame_NNNNNN.vtp" (or .csv, .png, .bin) -> NNNNNN, or -1 for any other name. */
long isph_frames_number(const char *file);

/* Add (t, file) to the index in rs; ISPH_E_CAPACITY when it holds
 * ISPH_MAX_FRAMES frames already. */
isph_status isph_frames_list(isph_run_state *rs, double t, const char *file, isph_error *err);

/* Rewrite frames.csv (any format) and frames.pvd (VTK) from the index in rs,
 * in the order that keeps every frame frames.csv lists in frames.pvd too:
 * frames.pvd first when the index has taken a frame (adding), last when it
 * has dropped some. No format (isph fingerprint): no files at all. */
isph_status isph_frames_write_index(isph_sim *s, const isph_run_options *o, const isph_run_state *rs, int adding,
                                    isph_error *err);

/* The files stem.bin, .csv, .png, .vtp of the formats o->formats holds; with
 * listed, the frame then goes into the index, which is rewritten, and
 * becomes rs->last_frame. */
isph_status isph_frames_write(isph_sim *s, const isph_run_options *o, isph_run_state *rs, const char *stem,
                              int listed, isph_error *err);

/* The next numbered frame, frame_NNNNNN with NNNNNN = rs->next_frame, listed. */
isph_status isph_frames_next(isph_sim *s, const isph_run_options *o, isph_run_state *rs, isph_error *err);

#endif
