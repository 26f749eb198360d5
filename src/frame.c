/* Labelled PNG frames (src/frame.h): the particles painted in the layout
 * of src/framelayout.c with the colours of src/framecolours.c, the labels
 * over them (src/framelabels.c), the PNG written. */
#include "frame.h"

#include "canvas.h"
#include "framelabels.h"
#include "out_png.h"
#include "pngz.h"

#define FLUID_RADIUS 0.7 /* disc radius of a fluid particle, in spacings (0.5 leaves white between them) */

static int is_finite(double v) { return v == v && v - v == 0; }

/* ---- particles -------------------------------------------------------------- */

/* A pixel coordinate to fixed point, rounded half away from zero, clamped
 * far outside any picture. */
static long fixed(double px) {
  double u = px * ISPH_CANVAS_ONE;
  if (!(u > -1e7)) return -10000000L;
  if (u > 1e7) return 10000000L;
  return u >= 0 ? (long)(u + 0.5) : -(long)(-u + 0.5);
}

static void particles(const isph_canvas *cv, const isph_frame_layout *l, const isph_frame_view *v,
                      const isph_frame_colours *c) {
  double sx = (double)l->w / (l->box[2] - l->box[0]), sy = (double)l->h / (l->box[3] - l->box[1]);
  double dx = (double)v->p->dx;
  long half = fixed(dx / 2 * sx) + 1, rf = fixed(FLUID_RADIUS * dx * sx);
  int pass, i;
  for (pass = 0; pass < 2; pass++) /* walls, then the fluid over them */
    for (i = 0; i < v->n; i++) {
      int wall = v->kind && v->kind[i];
      long cx, cy;
      if (wall != (pass == 0)) continue;
      cx = fixed(l->x0 + ((double)v->x[i] - l->box[0]) * sx);
      cy = fixed(l->y0 + (l->box[3] - (double)v->y[i]) * sy);
      if (wall) {
        isph_canvas_square(cv, cx, cy, half, ISPH_FRAME_WALL);
      } else {
        double val = v->value ? (double)v->value[i] : 0.5 * (c->lo + c->hi);
        isph_canvas_disc(cv, cx, cy, rf, is_finite(val) ? isph_frame_map((val - c->lo) / (c->hi - c->lo), c->diverging)
                                                     : ISPH_FRAME_NAN);
      }
    }
}

/* ---- the frame ---------------------------------------------------------------- */

static isph_status check(const isph_frame_view *v, const void *buf, size_t bytes, const isph_frame_layout *l,
                         isph_error *err) {
  if (!v || !v->p || v->n < 0 || (v->n > 0 && (!v->x || !v->y)))
    return isph_error_set(err, ISPH_E_ARG, "frame: no case, or particles without positions");
  if (!buf || bytes < isph_frame_pixel_bytes(l))
    return isph_error_set(err, ISPH_E_CAPACITY,
                          "frame: the %d x %d picture needs %lu bytes of pixels, the buffer holds %lu (size it with "
                          "isph_frame_bytes)",
                          l->width, l->height, (unsigned long)isph_frame_pixel_bytes(l),
                          buf ? (unsigned long)bytes : 0UL);
  return ISPH_OK;
}

isph_status isph_frame_render(unsigned char *rgb, size_t bytes, const isph_frame_view *v, isph_error *err) {
  isph_frame_layout l;
  isph_frame_colours c;
  isph_canvas cv;
  isph_status st;
  if (!v || !v->p) return check(v, rgb, bytes, NULL, err);
  isph_frame_layout_of(v->p, &l);
  st = check(v, rgb, bytes, &l, err);
  if (st) return st;
  cv.rgb = rgb;
  cv.width = l.width;
  cv.height = l.height;
  isph_frame_colours_of(v, &c);
  isph_canvas_fill(&cv, ISPH_FRAME_PAPER);
  particles(&cv, &l, v, &c);
  if (l.scale > 0) isph_frame_labels(&cv, &l, v, &c);
  return ISPH_OK;
}

isph_status isph_frame_png(isph_writer *w, const isph_frame_view *v, void *buf, size_t bytes, isph_error *err) {
  isph_frame_layout l;
  unsigned char *rgb = (unsigned char *)buf;
  isph_status st = isph_frame_render(rgb, bytes, v, err);
  if (st) return st;
  isph_frame_layout_of(v->p, &l);
  if (bytes - isph_frame_pixel_bytes(&l) >= isph_pngz_work_bytes(l.width))
    return isph_pngz_write(w, rgb, l.width, l.height, rgb + isph_frame_pixel_bytes(&l),
                           bytes - isph_frame_pixel_bytes(&l), err);
  return isph_png_write(w, rgb, l.width, l.height, err);
}


