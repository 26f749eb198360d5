/* Continuing a run: the index and series.csv read back, what an earlier run
 * wrote after the state taken away (restart.h). */
#include "restart.h"

#include <stdlib.h>
#include <string.h>

#include "frames.h"
#include "outfile.h"
#include "port.h"
#include "simdata.h"

/* Relative tolerance of a time read back from frames.csv: a FLOAT=1 build
 * prints times with 9 significant digits (isph_writer_real), within 5e-9. */
#define TIME_TOL 1e-8

/* Lines of a source, each up to cap - 1 bytes (CR LF or LF ends a line). */
typedef struct lines {
  isph_source src;
  unsigned char buf[512];
  long len, pos;
  int line;     /* 1-based number of the last line returned */
  int complete; /* it ended with a newline (the last line of a crashed writer may not) */
} lines;

/* 1: a line in out; 0: end of the source; -1: a line longer than cap - 1. */
static int next_line(lines *l, char *out, size_t cap) {
  size_t n = 0;
  int any = 0;
  l->complete = 0;
  for (;;) {
    unsigned char c;
    if (l->pos == l->len) {
      l->len = isph_port_source_read(&l->src, l->buf, sizeof l->buf);
      l->pos = 0;
      if (l->len <= 0) {
        l->len = 0;
        break;
      }
    }
    c = l->buf[l->pos++];
    any = 1;
    if (c == '\n') {
      l->complete = 1;
      break;
    }
    if (n + 1 >= cap) return -1;
    out[n++] = (char)c;
  }
  if (n > 0 && out[n - 1] == '\r') n--;
  out[n] = '\0';
  if (any) l->line++;
  return any;
}

/* One "frame,t,file" row; 0 if it is not one. */
static int index_row(char *text, double *t, char **file) {
  char *end, *comma;
  strtol(text, &end, 10);
  if (end == text || *end != ',') return 0;
  text = end + 1;
  *t = strtod(text, &end);
  if (end == text || *end != ',') return 0;
  *file = end + 1;
  comma = strchr(*file, ',');
  return comma == NULL && (*file)[0] != '\0';
}

static void drop(isph_run_state *rs, long number) {
  if (number >= 0 && rs->ndropped < ISPH_MAX_FRAMES) rs->dropped[rs->ndropped++] = (int)number;
}

/* A row of the old index: kept (up to the state, restart) or dropped. */
static isph_status take_row(const isph_sim *s, isph_run_state *rs, double t, const char *file, long *top,
                            isph_error *err) {
  long number = isph_frames_number(file);
  isph_status st;
  if (!s || t > s->t + TIME_TOL * (s->t > 0 ? s->t : -s->t)) { /* a new run, or after the state */
    drop(rs, number);
    return ISPH_OK;
  }
  st = isph_frames_list(rs, t, file, err);
  if (st) return st;
  if (number > *top) {
    *top = number;
    isph_outfile_format(rs->last_frame, ISPH_RUN_NAME_MAX, "frame_%06ld", number);
    rs->last_t = t;
  }
  return ISPH_OK;
}

/* dir/frames.csv read back: s is the restart's state (rows up to it kept,
 * errors reported), or NULL for a new run (every row dropped, rows that do
 * not read passed over). */
static isph_status read_index(const isph_sim *s, const isph_run_options *o, isph_run_state *rs, isph_error *err) {
  char name[ISPH_RUN_PATH_MAX], text[128];
  lines l;
  long top = -1;
  int got;
  isph_status st = ISPH_OK;
  isph_outfile_path(name, o, "frames.csv");
  memset(&l, 0, sizeof l);
  if (isph_port_source_open(&l.src, name) != 0) return ISPH_OK; /* nothing to continue: a new index */
  while (!st && (got = next_line(&l, text, sizeof text)) != 0) {
    double t;
    char *file;
    if (got < 0 && !s) break;
    if (got < 0) {
      st = isph_error_at(err, ISPH_E_INPUT, name, l.line + 1, "line longer than %d bytes (a damaged index?)",
                         (int)sizeof text - 1);
    } else if (l.line == 1) {
      continue; /* header */
    } else if (!index_row(text, &t, &file) || strlen(file) >= ISPH_RUN_NAME_MAX) {
      if (s)
        st = isph_error_at(err, ISPH_E_INPUT, name, l.line,
                           "not a 'frame,t,file' row of at most %d-byte names (a damaged index?)",
                           ISPH_RUN_NAME_MAX - 1);
    } else {
      st = take_row(s, rs, t, file, &top, err);
    }
  }
  isph_port_source_close(&l.src);
  if (!st && top >= 0) rs->next_frame = (int)top + 1;
  return st;
}

isph_status isph_restart_index(const isph_sim *s, const isph_run_options *o, isph_run_state *rs,
                               isph_error *err) {
  return read_index(s, o, rs, err);
}

void isph_restart_old_frames(const isph_run_options *o, isph_run_state *rs) { read_index(NULL, o, rs, NULL); }

/* Frame `number` is in the index kept (a restart keeps its files). */
static int kept(const isph_run_state *rs, long number) {
  int k;
  for (k = 0; k < rs->nframes; k++)
    if (isph_frames_number(rs->frame_file[k]) == number) return 1;
  return 0;
}

void isph_restart_remove_dropped(const isph_run_options *o, const isph_run_state *rs) {
  static const char *const ext[] = {"bin", "csv", "png", "vtp"};
  char file[ISPH_RUN_NAME_MAX + 8], name[ISPH_RUN_PATH_MAX];
  int k, e, removed = 0, lo = 0, hi = 0;
  for (k = 0; k < rs->ndropped; k++) {
    int any = 0;
    if (kept(rs, rs->dropped[k])) continue;
    for (e = 0; e < 4; e++) {
      isph_outfile_format(file, sizeof file, "frame_%06d.%s", rs->dropped[k], ext[e]);
      isph_outfile_path(name, o, file);
      if (isph_port_remove(name) == 0) any = 1;
    }
    if (!any) continue;
    if (!removed || rs->dropped[k] < lo) lo = rs->dropped[k];
    if (!removed || rs->dropped[k] > hi) hi = rs->dropped[k];
    removed++;
  }
  if (removed == 1)
    isph_outfile_log(ISPH_LOG_WARN,
                     "isph: removed the files of frame_%06d, which an earlier run wrote in %s: this run's index "
                     "does not list it",
                     lo, o->dir && o->dir[0] ? o->dir : ".");
  else if (removed)
    isph_outfile_log(ISPH_LOG_WARN,
                     "isph: removed the files of %d frames an earlier run wrote in %s (frame_%06d .. frame_%06d): "
                     "this run's index does not list them",
                     removed, o->dir && o->dir[0] ? o->dir : ".", lo, hi);
}

int isph_restart_has_start(const isph_sim *s, const isph_run_state *rs) {
  return rs->nframes > 0 && rs->frame_t[rs->nframes - 1] >= s->t - TIME_TOL * s->t;
}

/* ---- series.csv cut back ---------------------------------------------------------- */

/* The third field (step) of a series row, or -1. */
static double row_step(const char *text) {
  char *end;
  int k;
  for (k = 0; k < 2; k++) {
    strtod(text, &end);
    if (end == text || *end != ',') return -1;
    text = end + 1;
  }
  {
    double step = strtod(text, &end);
    return end != text && (*end == ',' || *end == '\0') ? step : -1;
  }
}

/* What the cut did, for the notice. */
typedef struct cut {
  long kept, cut;           /* complete rows kept, cut */
  double last_kept;         /* step of the last row kept (0: none) */
  double first_cut, last_cut; /* steps of the rows cut */
  int partial;              /* a last line without its newline (a killed writer's) */
  int prev_open;            /* name.prev.tmp is open */
} cut;

/* Write text + "\n" to w. */
static void put_row(isph_writer *w, const char *text) {
  isph_writer_bytes(w, text, strlen(text));
  isph_writer_bytes(w, "\n", 1);
}

/* One line of the old series: to the kept file, to the cut file, or left out. */
static isph_status sort_row(const isph_sim *s, const char *text, int complete, isph_writer *keep, isph_writer *prev,
                            const char *prev_tmp, isph_restart_header header, cut *c, isph_error *err) {
  double step = row_step(text);
  isph_status st;
  if (!complete) {
    c->partial = text[0] != '\0';
    return ISPH_OK;
  }
  if (step < 1) return ISPH_OK; /* not a row */
  if (step <= (double)s->step) {
    put_row(keep, text);
    c->kept++;
    c->last_kept = step;
    return ISPH_OK;
  }
  if (!c->prev_open) {
    st = isph_writer_open(prev, prev_tmp, err);
    if (!st) st = header(prev, s, err);
    if (st) return st;
    c->prev_open = 1;
    c->first_cut = step;
  }
  put_row(prev, text);
  c->cut++;
  c->last_cut = step;
  return ISPH_OK;
}

/* Sync, close and rename a finished temporary file into place. */
static isph_status settle(isph_writer *w, const char *tmp, const char *final, isph_status st, isph_error *err) {
  if (!st) st = isph_writer_sync(w, err);
  if (isph_writer_close(w, st ? NULL : err) != ISPH_OK && !st) st = ISPH_E_IO;
  if (!st && isph_port_rename(tmp, final) != 0)
    st = isph_error_set(err, ISPH_E_IO, "cannot rename %s to %s: %s", tmp, final, isph_port_error_text());
  if (st) isph_port_remove(tmp);
  return st;
}

static void cut_notice(const isph_sim *s, const char *name, const char *prev, const cut *c) {
  char part[96] = "";
  if (c->partial) isph_outfile_format(part, sizeof part, "; a partial last row (a killed run's) left out");
  if (c->cut > 0)
    isph_outfile_log(ISPH_LOG_WARN,
                     "isph: %s cut back to the restart's step %ld: %ld row(s) kept, the %ld later row(s) (steps "
                     "%.0f .. %.0f) moved to %s%s",
                     name, s->step, c->kept, c->cut, c->first_cut, c->last_cut, prev, part);
  else if (c->partial)
    isph_outfile_log(ISPH_LOG_WARN, "isph: %s continued from step %ld%s", name, s->step, part);
  if (c->last_kept < (double)s->step)
    isph_outfile_log(ISPH_LOG_WARN, "isph: %s has rows up to step %.0f only: steps %.0f .. %ld are missing from it",
                     name, c->last_kept, c->last_kept + 1, s->step);
}

isph_status isph_restart_cut_series(const isph_sim *s, const char *name, isph_restart_header header, int *found,
                                    isph_error *err) {
  char text[ISPH_RUN_LINE_MAX], tmp[ISPH_RUN_PATH_MAX + 8], prev[ISPH_RUN_PATH_MAX + 8], prev_tmp[ISPH_RUN_PATH_MAX + 16];
  isph_writer keep, cutw;
  lines l;
  cut c;
  int got = 0;
  isph_status st;
  *found = 0;
  memset(&l, 0, sizeof l);
  memset(&c, 0, sizeof c);
  if (isph_port_source_open(&l.src, name) != 0) return ISPH_OK;
  *found = 1;
  isph_outfile_format(tmp, sizeof tmp, "%s.tmp", name);
  isph_outfile_format(prev, sizeof prev, "%s.prev", name);
  isph_outfile_format(prev_tmp, sizeof prev_tmp, "%s.prev.tmp", name);
  st = isph_writer_open(&keep, tmp, err);
  if (st) {
    isph_port_source_close(&l.src);
    return st;
  }
  st = header(&keep, s, err);
  while (!st && (got = next_line(&l, text, sizeof text)) > 0)
    if (l.line > 1) st = sort_row(s, text, l.complete, &keep, &cutw, prev_tmp, header, &c, err);
  isph_port_source_close(&l.src);
  if (!st && got < 0)
    st = isph_error_at(err, ISPH_E_INPUT, name, l.line + 1, "line longer than ISPH_RUN_LINE_MAX=%d bytes",
                       ISPH_RUN_LINE_MAX);
  /* the cut rows reach name.prev before name loses them */
  if (c.prev_open) st = settle(&cutw, prev_tmp, prev, st, err);
  st = settle(&keep, tmp, name, st, err);
  if (!st) cut_notice(s, name, prev, &c);
  return st;
}
