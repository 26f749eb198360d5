/* The layout of a labelled frame (src/framelayout.h): the world box the
 * plot shows (the walls' and the fluid's extent, or the domain), the
 * margins for the labels at the font scale of the picture's width, the
 * picture's size and the buffer it needs. */
#include "framelayout.h"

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

size_t isph_frame_pixel_bytes(const isph_frame_layout *l) { return (size_t)l->width * (size_t)l->height * 3u; }

size_t isph_frame_bytes(const isph_params *p) {
  isph_frame_layout l;
  isph_frame_layout_of(p, &l);
  return isph_frame_pixel_bytes(&l) + isph_pngz_work_bytes(l.width);
}
