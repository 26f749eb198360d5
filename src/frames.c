/* The frames of a run and their index (frames.h). */
#include "frames.h"

#include <string.h>

#include "frame.h"
#include "isph/state.h"
#include "out_csv.h"
#include "out_vtk.h"
#include "outfile.h"
#include "simdata.h"

#define FRAME_COLUMNS 10

void isph_run_image_size(const isph_params *p, int *width, int *height) { isph_frame_size(p, width, height); }

size_t isph_run_image_bytes(const isph_params *p) { return isph_frame_bytes(p); }

long isph_frames_number(const char *file) {
  long k = 0;
  int d = 0;
  if (strncmp(file, "frame_", 6) != 0) return -1;
  for (file += 6; *file >= '0' && *file <= '9' && d < 9; file++, d++) k = 10 * k + (*file - '0');
  return d > 0 && *file == '.' ? k : -1;
}

isph_status isph_frames_list(isph_run_state *rs, double t, const char *file, isph_error *err) {
  if (rs->nframes >= ISPH_MAX_FRAMES)
    return isph_error_set(err, ISPH_E_CAPACITY,
                          "frame index full: %d frames listed = ISPH_MAX_FRAMES (raise time.output_every, or "
                          "rebuild with -DISPH_MAX_FRAMES=...)",
                          rs->nframes);
  rs->frame_t[rs->nframes] = t;
  isph_outfile_format(rs->frame_file[rs->nframes], ISPH_RUN_NAME_MAX, "%s", file);
  rs->nframes++;
  return ISPH_OK;
}

/* The per-particle columns of a frame; the concentration c only in
 * two-fluid scenes. */
static int columns(const isph_sim *s, isph_column *c) {
  static const char *names[] = {"x", "y", "u", "v", "p", "rho", "m", "kind", "surface", "c"};
  const isph_real *reals[] = {s->x, s->y, s->u, s->v, s->p, s->rho, s->m};
  int k;
  memset(c, 0, FRAME_COLUMNS * sizeof *c);
  for (k = 0; k < FRAME_COLUMNS; k++) c[k].name = names[k];
  for (k = 0; k < 7; k++) c[k].real = reals[k];
  c[7].byte = s->kind;
  c[8].byte = s->surface;
  if (!s->c) return 9;
  c[9].real = s->c;
  return 10;
}

static isph_status csv_body(isph_writer *w, isph_sim *s, const void *ctx, isph_error *err) {
  isph_column c[FRAME_COLUMNS];
  (void)ctx;
  return isph_csv_write_table(w, s->n, c, columns(s, c), err);
}

static isph_status vtk_body(isph_writer *w, isph_sim *s, const void *ctx, isph_error *err) {
  isph_column c[FRAME_COLUMNS];
  int nc = columns(s, c);
  (void)ctx;
  return isph_vtk_write_polydata(w, s->n, s->x, s->y, c + 2, nc - 2, err);
}

static isph_status pvd_body(isph_writer *w, isph_sim *s, const void *ctx, isph_error *err) {
  const isph_run_state *rs = (const isph_run_state *)ctx;
  const char *files[ISPH_MAX_FRAMES];
  int k;
  (void)s;
  for (k = 0; k < rs->nframes; k++) files[k] = rs->frame_file[k];
  return isph_pvd_write(w, rs->nframes, rs->frame_t, files, err);
}

static isph_status index_body(isph_writer *w, isph_sim *s, const void *ctx, isph_error *err) {
  const isph_run_state *rs = (const isph_run_state *)ctx;
  int k;
  (void)s;
  (void)err;
  isph_writer_printf(w, "frame,t,file\n");
  for (k = 0; k < rs->nframes; k++) { /* the frame column is the file's number: frame_NNNNNN */
    long number = isph_frames_number(rs->frame_file[k]);
    isph_writer_printf(w, "%ld,", number >= 0 ? number : (long)k);
    isph_writer_real(w, rs->frame_t[k]);
    isph_writer_printf(w, ",%s\n", rs->frame_file[k]);
  }
  return ISPH_OK;
}

static isph_status png_body(isph_writer *w, isph_sim *s, const void *ctx, isph_error *err) {
  const isph_run_options *o = (const isph_run_options *)ctx;
  isph_real *val = s->us; /* u* is free scratch between steps */
  isph_frame_view v;
  int i, f = s->prm.png_field;
  for (i = 0; i < s->n; i++) {
    val[i] = f == ISPH_PNG_SPEED        ? isph_sqrt(s->u[i] * s->u[i] + s->v[i] * s->v[i])
             : f == ISPH_PNG_VELOCITY_X ? s->u[i]
             : f == ISPH_PNG_VELOCITY_Y ? s->v[i]
                                        : s->p[i];
    if (f == ISPH_PNG_CONCENTRATION) val[i] = s->c && i < s->n_fluid ? s->c[i] : 0; /* C in [0, 1] */
  }
  v.p = &s->prm;
  v.n = s->n;
  v.x = s->x;
  v.y = s->y;
  v.value = val;
  v.kind = s->kind;
  v.t = s->t;
  v.step = s->step;
  return isph_frame_png(w, &v, o->image, o->image_bytes, err);
}

static void to_writer(void *w, const void *bytes, size_t n) { isph_writer_bytes((isph_writer *)w, bytes, n); }

static isph_status state_body(isph_writer *w, isph_sim *s, const void *ctx, isph_error *err) {
  (void)ctx;
  (void)err;
  isph_state_encode(s, to_writer, w);
  return ISPH_OK;
}

isph_status isph_frames_write_index(isph_sim *s, const isph_run_options *o, const isph_run_state *rs, int adding,
                                    isph_error *err) {
  char csv[ISPH_RUN_PATH_MAX], pvd[ISPH_RUN_PATH_MAX];
  int vtk = (o->formats & ISPH_OUT_VTK) != 0;
  isph_status st = ISPH_OK;
  if (!o->formats) return ISPH_OK;
  isph_outfile_path(csv, o, "frames.csv");
  isph_outfile_path(pvd, o, "frames.pvd");
  /* frames.pvd lists every frame frames.csv lists at every moment: it takes a
   * new frame first and lets a dropped one go last (frames.csv is what a
   * restart reads back) */
  if (vtk && adding) st = isph_outfile_atomic(pvd, pvd_body, s, rs, err);
  if (!st) st = isph_outfile_atomic(csv, index_body, s, rs, err);
  if (!st && vtk && !adding) st = isph_outfile_atomic(pvd, pvd_body, s, rs, err);
  return st;
}

static isph_status one_format(isph_sim *s, const isph_run_options *o, const char *stem, const char *ext,
                              isph_outfile_body body, isph_error *err) {
  char name[ISPH_RUN_PATH_MAX], file[64];
  isph_outfile_format(file, sizeof file, "%s.%s", stem, ext);
  isph_outfile_path(name, o, file);
  return isph_outfile_atomic(name, body, s, o, err);
}

isph_status isph_frames_write(isph_sim *s, const isph_run_options *o, isph_run_state *rs, const char *stem,
                              int listed, isph_error *err) {
  char file[ISPH_RUN_NAME_MAX];
  isph_status st = ISPH_OK;
  if (o->formats & ISPH_OUT_BIN) st = one_format(s, o, stem, "bin", state_body, err);
  if (!st && (o->formats & ISPH_OUT_CSV)) st = one_format(s, o, stem, "csv", csv_body, err);
  if (!st && (o->formats & ISPH_OUT_PNG)) st = one_format(s, o, stem, "png", png_body, err);
  if (!st && (o->formats & ISPH_OUT_VTK)) st = one_format(s, o, stem, "vtp", vtk_body, err);
  if (st || !listed) return st;
  /* the index names a file that exists: the ParaView one if written, else the first of csv, png, bin */
  isph_outfile_format(file, sizeof file, "%s.%s", stem,
                      o->formats & ISPH_OUT_VTK   ? "vtp"
                      : o->formats & ISPH_OUT_CSV ? "csv"
                      : o->formats & ISPH_OUT_PNG ? "png"
                                                  : "bin");
  st = isph_frames_list(rs, s->t, file, err);
  if (!st) st = isph_frames_write_index(s, o, rs, 1, err);
  if (!st) {
    isph_outfile_format(rs->last_frame, sizeof rs->last_frame, "%s", stem);
    rs->last_t = s->t;
  }
  return st;
}

isph_status isph_frames_next(isph_sim *s, const isph_run_options *o, isph_run_state *rs, isph_error *err) {
  char stem[ISPH_RUN_NAME_MAX];
  isph_outfile_format(stem, sizeof stem, "frame_%06d", rs->next_frame++);
  return isph_frames_write(s, o, rs, stem, 1, err);
}
