/* Labelled PNG frames (src/frame.h): the layout of a frame, the particles
 * painted, the labels over them (src/framelabels.c), the PNG written; the
 * colours in src/framecolours.c. */
#include "frame.h"

#include "canvas.h"
#include "framelabels.h"
#include "out_png.h"
#include "pngz.h"

/* Margins around the plot at font scale 1 [pixels]: the y tick labels and
 * axis label on the left, the colour bar with its numbers and label on the
 * right, the time on top, the x ticks and label below. */
#define M_LEFT 62
#define M_RIGHT 96
#define M_TOP 20
#define M_BOTTOM 36
#define MIN_PLOT 64   /* narrowest plot that gets labels */
#define PAD_DX 2      /* the scene's extent is padded by this many spacings */
#define FLUID_RADIUS 0.7 /* disc radius of a fluid particle, in spacings (0.5 leaves white between them) */

static int is_finite(double v) { return v == v && v - v == 0; }

/* ---- the world box and the layout ----------------------------------------- */

static void grow(double b[4], double x0, double y0, double x1, double y1, int *any) {
  if (!*any || x0 < b[0]) b[0] = x0;
  if (!*any || y0 < b[1]) b[1] = y0;
  if (!*any || x1 > b[2]) b[2] = x1;
  if (!*any || y1 > b[3]) b[3] = y1;
  *any = 1;
}

/* The walls' and the fluid's extent padded by PAD_DX spacings, inside the
 * domain; the domain on a periodic axis, and in a scene without walls (a
 * free drop can go anywhere in it). */
static void world_box(const isph_params *p, double b[4]) {
  int k, any = 0, a;
  for (k = 0; k < 4; k++) b[k] = (double)p->domain[k];
  if (p->png_extent == ISPH_PNG_EXTENT_DOMAIN || p->n_wall == 0) return;
  for (k = 0; k < p->n_wall; k++)
    grow(b, (double)p->wall[k][0], (double)p->wall[k][1], (double)p->wall[k][2], (double)p->wall[k][3], &any);
  for (k = 0; k < p->n_fluid; k++)
    grow(b, (double)p->fluid[k][0], (double)p->fluid[k][1], (double)p->fluid[k][2], (double)p->fluid[k][3], &any);
  for (k = 0; k < p->n_disc; k++) {
    double xc = (double)p->disc[k][0], yc = (double)p->disc[k][1], r = (double)p->disc[k][2];
    grow(b, xc - r, yc - r, xc + r, yc + r, &any);
  }
  for (a = 0; a < 2; a++) {
    double pad = PAD_DX * (double)p->dx;
    b[a] -= pad;
    b[a + 2] += pad;
    if (b[a] < (double)p->domain[a] || p->periodic[a]) b[a] = (double)p->domain[a];
    if (b[a + 2] > (double)p->domain[a + 2] || p->periodic[a]) b[a + 2] = (double)p->domain[a + 2];
    if (!(b[a + 2] > b[a])) { /* degenerate: the domain */
      b[a] = (double)p->domain[a];
      b[a + 2] = (double)p->domain[a + 2];
    }
  }
}

/* round(total * num / den) clamped to [lo, hi] before the conversion (a
 * slender domain gives ratios no int holds). */
static int scaled(int total, double num, double den, int lo, int hi) {
  double v = (double)total * num / den + 0.5;
  if (!(v >= lo)) return lo;
  if (v > hi) return hi;
  return (int)v;
}

void isph_frame_layout_of(const isph_params *p, isph_frame_layout *l) {
  int s = 1 + p->png_width / 1200, W = p->png_width;
  double ex, ey;
  world_box(p, l->box);
  ex = l->box[2] - l->box[0];
  ey = l->box[3] - l->box[1];
  l->width = W;
  if (p->png_labels && W - (M_LEFT + M_RIGHT) * s >= MIN_PLOT * s) {
    l->scale = s;
    l->x0 = M_LEFT * s;
    l->y0 = M_TOP * s;
    l->w = W - (M_LEFT + M_RIGHT) * s;
    l->h = scaled(l->w, ey, ex, 8, ISPH_PNG_MAX_SIDE - (M_TOP + M_BOTTOM) * s);
    l->height = l->h + (M_TOP + M_BOTTOM) * s;
  } else {
    l->scale = 0;
    l->x0 = l->y0 = 0;
    l->w = W;
    l->h = scaled(W, ey, ex, 16, ISPH_PNG_MAX_SIDE);
    l->height = l->h;
  }
}

void isph_frame_size(const isph_params *p, int *width, int *height) {
  isph_frame_layout l;
  isph_frame_layout_of(p, &l);
  *width = l.width;
  *height = l.height;
}

static size_t pixels(const isph_frame_layout *l) { return (size_t)l->width * (size_t)l->height * 3u; }

size_t isph_frame_bytes(const isph_params *p) {
  isph_frame_layout l;
  isph_frame_layout_of(p, &l);
  return pixels(&l) + isph_pngz_work_bytes(l.width);
}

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
  if (!buf || bytes < pixels(l))
    return isph_error_set(err, ISPH_E_CAPACITY,
                          "frame: the %d x %d picture needs %lu bytes of pixels, the buffer holds %lu (size it with "
                          "isph_frame_bytes)",
                          l->width, l->height, (unsigned long)pixels(l), buf ? (unsigned long)bytes : 0UL);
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
  if (bytes - pixels(&l) >= isph_pngz_work_bytes(l.width))
    return isph_pngz_write(w, rgb, l.width, l.height, rgb + pixels(&l), bytes - pixels(&l), err);
  return isph_png_write(w, rgb, l.width, l.height, err);
}

