/* The run loop, isph_run (isph/run.h): steps from the current state to time.end, each
 * followed by the domain check, its series row and, when one is due, a
 * frame; progress on the log; at the end the animation of the PNG frames.
 * The files are frames.c's, series.c's and apng.c's, a continued run's
 * reading back restart.c's, and what happens on a failure failure.c's. */
#include "isph/run.h"

#include <string.h>

#include "apng.h"
#include "failure.h"
#include "frames.h"
#include "isph/state.h"
#include "lock.h"
#include "outfile.h"
#include "physics.h"
#include "port.h"
#include "restart.h"
#include "series.h"

/* ---- the frame schedule -------------------------------------------------------- */

static int default_next_frame(const isph_sim *s) {
  double k = s->prm.output_every > 0 ? s->t / (double)s->prm.output_every + 0.5 : 0;
  return k >= 0 && k < 1e7 ? (int)k : 0;
}

/* A frame is due after a step that reached the output time next_out (the
 * steps land on it: dtctl.c); next_out moves on to the next one. */
static int frame_due(const isph_sim *s, double *next_out) {
  if (*next_out < 0 || !isph_sim_output_reached(s, *next_out)) return 0;
  *next_out = isph_sim_next_output(s);
  return 1;
}

/* ---- before the first step -------------------------------------------------------- */

/* The output folder's name fits the file names built on it. */
static isph_status check_dir(const isph_run_options *o, isph_error *err) {
  size_t dir = o->dir ? strlen(o->dir) : 0;
  if (dir > ISPH_RUN_DIR_MAX)
    return isph_error_set(err, ISPH_E_CAPACITY,
                          "output folder name of %lu bytes is longer than the %d bytes allowed "
                          "(ISPH_RUN_DIR_MAX: ISPH_RUN_PATH_MAX=%d less 32 for the file names): use a shorter path",
                          (unsigned long)dir, ISPH_RUN_DIR_MAX, ISPH_RUN_PATH_MAX);
  return ISPH_OK;
}

/* A restart from a state the run has passed already is a mistake, not a
 * run of no steps. */
static isph_status check_restart(const isph_sim *s, const isph_run_options *o, isph_error *err) {
  const isph_params *p = &s->prm;
  if (!o->restart) return ISPH_OK;
  if (p->max_steps > 0 && s->step > p->max_steps)
    return isph_error_set(err, ISPH_E_INPUT,
                          "the state read back is at step %ld, past time.max_steps = %ld (--steps): nothing to run "
                          "(raise --steps)",
                          s->step, (long)p->max_steps);
  if (s->t - (double)p->t_end > ISPH_TIME_TOL * (double)p->t_end)
    return isph_error_set(err, ISPH_E_INPUT,
                          "the state read back is at t = %.9g s (step %ld), past time.end = %.9g s (--until): "
                          "nothing to run (raise --until)",
                          s->t, s->step, (double)p->t_end);
  if (isph_sim_finished(s))
    isph_outfile_log(ISPH_LOG_WARN, "isph: the state read back (step %ld, t = %.9g s) is at the run's end already: "
                                    "nothing to run",
                     s->step, s->t);
  return ISPH_OK;
}

static isph_status check_options(const isph_sim *s, const isph_run_options *o, const isph_run_state *rs,
                                 isph_error *err) {
  int w, h;
  isph_run_image_size(&s->prm, &w, &h);
  if ((o->formats & ISPH_OUT_PNG) && (!o->image || o->image_bytes < (unsigned long)w * (unsigned long)h * 3))
    return isph_error_set(err, ISPH_E_CAPACITY,
                          "PNG image buffer: the %d x %d snapshot needs %lu bytes, the buffer holds %lu (size it "
                          "with isph_run_image_size; output.png_width sets the width)",
                          w, h, (unsigned long)w * (unsigned long)h * 3, o->image ? o->image_bytes : 0UL);
  if (o->backup && o->backup_bytes < isph_state_snapshot_bytes(s))
    return isph_error_set(err, ISPH_E_CAPACITY,
                          "last-good-state buffer: need %lu bytes, it holds %lu (size it with "
                          "isph_state_snapshot_bytes)",
                          (unsigned long)isph_state_snapshot_bytes(s), (unsigned long)o->backup_bytes);
  if (s->prm.output_every > 0 && s->prm.max_steps == 0 &&
      rs->nframes + (s->prm.t_end - s->t) / s->prm.output_every > ISPH_MAX_FRAMES)
    return isph_error_set(err, ISPH_E_CAPACITY,
                          "frame index full: the run writes %.0f frames or more > ISPH_MAX_FRAMES=%d (raise "
                          "time.output_every, or rebuild with -DISPH_MAX_FRAMES=...)",
                          rs->nframes + (s->prm.t_end - s->t) / s->prm.output_every, ISPH_MAX_FRAMES);
  return ISPH_OK;
}

static void reset_state(isph_run_state *rs, const isph_sim *s) {
  rs->nframes = 0;
  rs->ndropped = 0;
  rs->next_frame = default_next_frame(s);
  rs->last_frame[0] = '\0';
  rs->last_t = 0;
  rs->fail_step = 0;
  rs->fail_t = 0;
  rs->bad_particle = -1;
  rs->failed_written = 0;
  rs->restored = 0;
}

/* Before the first step: the index read back (continued on a restart; a new
 * run notes the frames an earlier run listed), the options, the frames of
 * the earlier run the index no longer keeps taken away (once the index on
 * disk has stopped listing them), the series, and the frame of the start
 * unless the index has it already. */
static isph_status begin(isph_sim *s, const isph_run_options *o, isph_run_state *rs, isph_writer *series,
                         char *series_name, isph_error *err) {
  isph_status st = ISPH_OK;
  reset_state(rs, s);
  if (o->restart) st = isph_restart_index(s, o, rs, err);
  else if (o->formats) isph_restart_old_frames(o, rs);
  if (!st) st = check_options(s, o, rs, err);
  if (!st && o->formats && rs->ndropped > 0) {
    st = isph_frames_write_index(s, o, rs, 0, err);
    if (!st) isph_restart_remove_dropped(o, rs);
  }
  if (!st && o->series) st = isph_series_open(s, o, series, series_name, err);
  if (!st && o->series) st = isph_writer_sync(series, err); /* the header, or the rows up to the state */
  if (!st && isph_restart_has_start(s, rs))
    st = isph_frames_write_index(s, o, rs, 0, err); /* the start is on disk */
  else if (!st)
    st = isph_frames_next(s, o, rs, err);
  if (st && o->series && series->sink.handle) isph_writer_close(series, NULL);
  return st;
}

/* ---- the steps ------------------------------------------------------------------- */

/* The domain check after a step (grid.c would only see it at the next one). */
static isph_status check_domain(isph_sim *s, isph_error *err) {
  const isph_grid *g = &s->grid;
  char limit[ISPH_MSG_MAX];
  int i = isph_grid_first_outside(g, s->n, s->x, s->y);
  if (i < 0) return ISPH_OK;
  isph_dt_limit_text(s, 1, limit, sizeof limit); /* the advice for the limit that bound the step */
  return isph_error_set(err, ISPH_E_DOMAIN,
                        "particle %d (%s) left the domain: it is at (%g, %g) m, outside [%g, %g] x [%g, %g] m "
                        "(widen the domain if the flow goes there); %s",
                        i, isph_kind_name(s->kind[i]), (double)s->x[i], (double)s->y[i], (double)g->lo[0],
                        (double)g->hi[0], (double)g->lo[1], (double)g->hi[1], limit);
}

static void progress(const isph_sim *s, double t0, double wall0, double now) {
  double done = s->t - t0, left = s->prm.t_end - s->t, eta = done > 0 ? (now - wall0) * left / done : 0;
  isph_outfile_log(ISPH_LOG_PROGRESS,
                   "step %ld  t %.5g/%.5g s  dt %.3g s  cg %d it (res %.1e)  max|u| %.3g m/s  left %.0f s", s->step,
                   s->t, (double)s->prm.t_end, (double)s->dt, s->stats.cg_iterations, (double)s->stats.cg_residual,
                   (double)s->stats.max_speed, eta);
}

/* One step, the domain check, its series row and its frame. */
static isph_status advance(isph_sim *s, const isph_run_options *o, isph_run_state *rs, isph_writer *series,
                           double *next_out, isph_error *err) {
  long step0 = s->step;
  double t0 = s->t;
  isph_status st;
  if (o->backup) isph_state_snapshot(s, o->backup);
  st = isph_step(s, err);
  if (!st) st = check_domain(s, err);
  if (st) return isph_failure_step(s, o, rs, st, step0, t0, err);
  if (o->series) {
    st = isph_series_row(series, s, err);
    if (st) return isph_failure_output(s, o, rs, st);
    if (series->failed) { /* a full disk stops the run now, not at the end */
      st = isph_writer_close(series, err);
      series->sink.handle = NULL;
      return isph_failure_output(s, o, rs, st ? st : ISPH_E_IO);
    }
  }
  if (frame_due(s, next_out) || isph_sim_finished(s)) {
    /* series.csv on the medium up to this step before the index lists the frame */
    if (o->series) st = isph_writer_sync(series, err);
    if (!st) st = isph_frames_next(s, o, rs, err);
    if (st) return isph_failure_output(s, o, rs, st);
  }
  return ISPH_OK;
}

/* The run, once the folder is locked. */
static isph_status run_locked(isph_sim *s, const isph_run_options *o, isph_run_state *rs, isph_error *err) {
  char series_name[ISPH_RUN_PATH_MAX]; /* the writer keeps a pointer to it */
  isph_writer series;
  isph_status st;
  double t0 = s->t, wall0 = isph_port_clock(), last_log = wall0, next_out = isph_sim_next_output(s);
  memset(&series, 0, sizeof series);
  st = begin(s, o, rs, &series, series_name, err);
  if (st == ISPH_E_IO) return isph_failure_output(s, o, rs, st);
  while (!st && !isph_sim_finished(s)) {
    double now;
    st = advance(s, o, rs, &series, &next_out, err);
    now = isph_port_clock();
    if (!st && !o->quiet && (now - last_log > 1.0 || isph_sim_finished(s))) {
      progress(s, t0, wall0, now);
      last_log = now;
    }
  }
  if (o->series && series.sink.handle) {
    isph_status sc = isph_writer_close(&series, st ? NULL : err);
    if (!st && sc) st = isph_failure_output(s, o, rs, sc);
  }
  if (!st) st = isph_apng_after_run(o->dir, &s->prm, o->formats, err); /* the frames as one animated PNG */
  return st;
}

isph_status isph_run(isph_sim *s, const isph_run_options *o, isph_run_state *rs, isph_error *err) {
  char lock[ISPH_RUN_PATH_MAX];
  isph_status st;
  if (!s || !o || !rs) return isph_error_set(err, ISPH_E_ARG, "isph_run: NULL simulation, options or run state");
  st = check_dir(o, err);
  if (!st) st = check_restart(s, o, err);
  if (!st) st = isph_lock_take(o, lock, err);
  if (st) return st;
  st = run_locked(s, o, rs, err);
  isph_lock_release(lock);
  return st;
}
