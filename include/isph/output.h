/* What a run writes and keeps (isph/run.h): the frame formats, the options
 * of a run, and the run state (the frame index, and where a failure
 * happened). Types only, shared by the run loop and its writers. */
#ifndef ISPH_OUTPUT_H
#define ISPH_OUTPUT_H

#include <stddef.h>

#include "isph/sim.h"

#define ISPH_OUT_CSV 1
#define ISPH_OUT_BIN 2
#define ISPH_OUT_VTK 4
#define ISPH_OUT_PNG 8

/* The longest output folder name, in bytes: ISPH_RUN_PATH_MAX less room for
 * '/', the longest file name a run writes and the NUL. */
#define ISPH_RUN_DIR_MAX (ISPH_RUN_PATH_MAX - 32)

typedef struct isph_run_options {
  const char *dir;      /* output folder ("" or NULL for the current one); must exist */
  int formats;          /* ISPH_OUT_* bits */
  int quiet;            /* no progress lines */
  int series;           /* write series.csv (one row per step) */
  unsigned char *image; /* PNG buffer of image_bytes (caller-owned), or NULL; with ISPH_OUT_PNG it must hold
                         * width x height x 3 bytes (isph_run_image_size), else ISPH_E_CAPACITY, and with
                         * isph_run_image_bytes the frames are compressed */
  unsigned long image_bytes;
  /* s holds a state read from a frame (isph_state_read): continue what dir holds of the run that wrote
   * it: frames.csv / frames.pvd keep their rows up to the state's time (the files of the later frames
   * are removed) and the frame numbering goes on after them; series.csv is cut back to the state's
   * step, the rows cut going to series.csv.prev, with a notice on the log. With no index in dir the run
   * starts one. A state past time.end (or time.max_steps) is refused (ISPH_E_INPUT). */
  int restart;
  /* Snapshot buffer for the last good state (isph_state_snapshot_bytes(s) bytes, any alignment), or
   * NULL: see isph/run.h. Copied into at the start of every step (one memcpy). */
  void *backup;
  size_t backup_bytes;
} isph_run_options;

/* What the run keeps between frames and reports at the end (caller-owned:
 * it is large). isph_run fills it; nothing needs setting before. */
typedef struct isph_run_state {
  int nframes; /* frames in the index */
  double frame_t[ISPH_MAX_FRAMES];
  char frame_file[ISPH_MAX_FRAMES][ISPH_RUN_NAME_MAX]; /* frame_NNNNNN.vtp */
  int next_frame;                                      /* NNNNNN of the next frame */
  /* the last frame written by this run or listed by the index it continued ("" if none) */
  char last_frame[ISPH_RUN_NAME_MAX]; /* frame_NNNNNN (no extension) */
  double last_t;
  /* the failure, when isph_run returned one */
  long fail_step;     /* the step that failed (steps are counted from 1), or whose output failed */
  double fail_t;      /* the time at its start [s] */
  int bad_particle;   /* the particle named in the message, -1 when none is to blame */
  int failed_written; /* frame_failed.bin was written */
  int restored;       /* s was put back to the start of the failing step (o->backup) */
  /* frames an earlier run in the folder listed that this run's index does not keep (all of them for a
   * new run, those after the state for a restart): their numbers; the run removed their files */
  int ndropped;
  int dropped[ISPH_MAX_FRAMES];
} isph_run_state;

/* Image size of the PNG frames of the case: output.png_width wide, the
 * height from the extent shown (output.png_extent) and the labels' margins,
 * clamped to ISPH_PNG_MAX_SIDE (src/frame.h). */
void isph_run_image_size(const isph_params *p, int *width, int *height);
/* Bytes of a PNG buffer (isph_run_options.image) that gives compressed
 * frames: the pixels and the compressor's work memory; a buffer of only the
 * width x height x 3 pixels gives frames in stored blocks. */
size_t isph_run_image_bytes(const isph_params *p);

#endif
