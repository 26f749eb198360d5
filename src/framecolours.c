/* The colours of a labelled frame (src/framecolours.h): the maps (viridis,
 * cool-warm) interpolated in integers, the range of the fluid's values
 * without its tails, and the field's label. */
#include "framecolours.h"

#define HIST_BINS 1024 /* bins of the histogram that finds the colour range */
#define TAIL 0.005     /* fraction of the fluid's values left out at each end of the colour range */
#define MIN_ROBUST 200 /* fewer values than this: the range is their minimum and maximum */

static const unsigned char viridis9[9][3] = { /* viridisLite::viridis(9) */
    {0x44, 0x01, 0x54}, {0x47, 0x2D, 0x7B}, {0x3B, 0x52, 0x8B}, {0x2C, 0x72, 0x8E}, {0x21, 0x90, 0x8C},
    {0x27, 0xAD, 0x81}, {0x5D, 0xC8, 0x63}, {0xAA, 0xDC, 0x32}, {0xFD, 0xE7, 0x25}};
static const unsigned char coolwarm9[9][3] = { /* Moreland (2009) cool-warm at 0, 1/8, ..., 1 */
    {59, 76, 192},   {98, 130, 234}, {141, 176, 254}, {184, 208, 249}, {221, 221, 221},
    {245, 196, 173}, {244, 154, 123}, {222, 96, 77},  {180, 4, 38}};

unsigned long isph_frame_map(double t, int diverging) {
  const unsigned char(*m)[3] = diverging ? coolwarm9 : viridis9;
  int k, seg, rem, ch;
  unsigned long c = 0;
  if (!(t == t)) return ISPH_FRAME_NAN;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  k = (int)(t * 256 + 0.5); /* the step 0..256: 32 to a segment, the control points exact (0 at 1/2) */
  seg = k / 32;
  rem = k % 32;
  if (seg > 7) {
    seg = 7;
    rem = 32;
  }
  for (ch = 0; ch < 3; ch++) {
    int a = m[seg][ch], b = m[seg + 1][ch];
    c = (c << 8) | (unsigned long)((a * (32 - rem) + b * rem + 16) / 32);
  }
  return c;
}

static int is_finite(double v) { return v == v && v - v == 0; }

/* Fields whose sign is physical: the velocity components, and the pressure
 * of a closed box, which is fixed by its zero mean (solver.free_surface =
 * none). Under a free surface the pressure is a gauge pressure, >= 0 up to
 * the solver's noise, so a sequential map shows more of it; and a map that
 * depends on the field, not on each frame's values, keeps the colours of an
 * animation from switching. */
static int signed_field(const isph_params *p) {
  return p->png_field == ISPH_PNG_VELOCITY_X || p->png_field == ISPH_PNG_VELOCITY_Y ||
         (p->png_field == ISPH_PNG_PRESSURE && p->free_surface == ISPH_FS_NONE);
}

/* The fluid's finite values: count, minimum and maximum. */
static long extremes(const isph_frame_view *v, double *lo, double *hi) {
  long n = 0;
  int i;
  *lo = *hi = 0;
  for (i = 0; v->value && i < v->n; i++) {
    double x = (double)v->value[i];
    if ((v->kind && v->kind[i]) || !is_finite(x)) continue;
    if (!n || x < *lo) *lo = x;
    if (!n || x > *hi) *hi = x;
    n++;
  }
  return n;
}

/* The range without its TAIL fraction of values at each end (a histogram of
 * HIST_BINS bins over [lo, hi]: a pass, no sort, no memory): a single
 * particle's spike does not wash out the colours of all the others. */
static void robust(const isph_frame_view *v, long n, double *lo, double *hi) {
  long hist[HIST_BINS], cut = (long)(TAIL * (double)n), run;
  double a = *lo, w = (*hi - *lo) / HIST_BINS;
  int i, b;
  if (n < MIN_ROBUST || !(w > 0)) return;
  for (b = 0; b < HIST_BINS; b++) hist[b] = 0;
  for (i = 0; i < v->n; i++) {
    double x = (double)v->value[i];
    if ((v->kind && v->kind[i]) || !is_finite(x)) continue;
    b = (int)((x - a) / w);
    hist[b < 0 ? 0 : b >= HIST_BINS ? HIST_BINS - 1 : b]++;
  }
  for (b = 0, run = 0; b < HIST_BINS - 1 && run + hist[b] <= cut; b++) run += hist[b];
  *lo = a + w * b;
  for (b = HIST_BINS - 1, run = 0; b > 0 && run + hist[b] <= cut; b--) run += hist[b];
  *hi = a + w * (b + 1);
}

void isph_frame_colours_of(const isph_frame_view *v, isph_frame_colours *c) {
  const isph_params *p = v->p;
  c->count = extremes(v, &c->min, &c->max);
  c->lo = c->min;
  c->hi = c->max;
  robust(v, c->count, &c->lo, &c->hi);
  if (p->png_field == ISPH_PNG_SPEED && c->lo > 0) c->lo = 0; /* speed from rest */
  if (p->png_field == ISPH_PNG_CONCENTRATION) {
    c->lo = 0;
    c->hi = 1;
  }
  if (p->png_range[0] < p->png_range[1]) {
    c->lo = (double)p->png_range[0];
    c->hi = (double)p->png_range[1];
  }
  c->diverging = p->png_map == ISPH_PNG_MAP_DIVERGING || (p->png_map == ISPH_PNG_MAP_AUTO && signed_field(p));
  if (c->diverging) {
    double m = -c->lo > c->hi ? -c->lo : c->hi;
    c->lo = -m;
    c->hi = m;
  }
  if (!(c->hi > c->lo)) { /* one value (a fluid at rest): a unit range above it */
    double a = c->lo < 0 ? -c->lo : c->lo;
    if (c->diverging) {
      c->lo = -1;
      c->hi = 1;
    } else {
      c->hi = c->lo + (a > 0 ? 0.1 * a : 1);
    }
  }
}

static const char *const field_labels[] = {"pressure p [Pa]", "speed |u| [m/s]", "concentration C [-]",
                                           "velocity u [m/s]", "velocity v [m/s]"}; /* isph_png_field's order */
ISPH_STATIC_ASSERT(sizeof field_labels / sizeof field_labels[0] == ISPH_PNG_FIELD_COUNT, field_labels_count);

const char *isph_frame_field_label(int field) {
  return field >= 0 && field < ISPH_PNG_FIELD_COUNT ? field_labels[field] : "value";
}
