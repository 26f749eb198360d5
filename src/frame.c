/* Labelled PNG frames (src/frame.h). */
#include "frame.h"

#include "canvas.h"
#include "font.h"
#include "out_png.h"
#include "pngz.h"
#include "ticks.h"

/* Margins around the plot at font scale 1 [pixels]: the y tick labels and
 * axis label on the left, the colour bar with its numbers and label on the
 * right, the time on top, the x ticks and label below. */
#define M_LEFT 62
#define M_RIGHT 96
#define M_TOP 20
#define M_BOTTOM 36
#define MIN_PLOT 64   /* narrowest plot that gets labels */
#define PAD_DX 2      /* the scene's extent is padded by this many spacings */
#define TICK 4        /* tick length at scale 1 */
#define BAR_GAP 12    /* plot to colour bar */
#define BAR_W 12      /* colour bar width */
#define HIST_BINS 1024 /* bins of the histogram that finds the colour range */
#define TAIL 0.005     /* fraction of the fluid's values left out at each end of the colour range */
#define MIN_ROBUST 200 /* fewer values than this: the range is their minimum and maximum */
#define FLUID_RADIUS 0.7 /* disc radius of a fluid particle, in spacings (0.5 leaves white between them) */

#define WHITE 0xFFFFFFUL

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

/* ---- colours -------------------------------------------------------------- */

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

/* ---- labels ------------------------------------------------------------------ */

static void text(const isph_canvas *cv, int x, int y, const char *s, int scale, int align) {
  int w = isph_font_width(s, scale);
  isph_font_draw(cv, align == 0 ? x : align == 1 ? x - w / 2 : x - w, y, s, scale, 0, ISPH_FRAME_INK);
}

static void text_up(const isph_canvas *cv, int x, int ymid, const char *s, int scale) {
  isph_font_draw(cv, x, ymid - isph_font_width(s, scale) / 2, s, scale, 1, ISPH_FRAME_INK);
}

/* Pixel offset of world value v along an axis of n pixels spanning [a, b]. */
static int along(double v, double a, double b, int n) {
  double u = (v - a) / (b - a) * n;
  int k = u >= 0 ? (int)u : -1;
  return k < 0 ? 0 : k > n - 1 ? n - 1 : k;
}

static void axes(const isph_canvas *cv, const isph_frame_layout *l) {
  int s = l->scale, k, t = TICK * s, half = ISPH_FONT_ASCENT * s / 2, widest = 0, left;
  isph_ticks tx, ty;
  char b[ISPH_NUMBER_MAX];
  isph_canvas_frame(cv, l->x0 - 1, l->y0 - 1, l->x0 + l->w, l->y0 + l->h, ISPH_FRAME_INK);
  isph_ticks_linear(l->box[0], l->box[2], 4, &tx);
  for (k = 0; k < tx.n; k++) {
    int X = l->x0 + along(isph_ticks_value(&tx, k), l->box[0], l->box[2], l->w);
    isph_canvas_rect(cv, X, l->y0 + l->h + 1, X + s, l->y0 + l->h + 1 + t, ISPH_FRAME_INK);
    isph_ticks_label(&tx, k, b);
    text(cv, X, l->y0 + l->h + 1 + t + 2 * s, b, s, 1);
  }
  text(cv, l->x0 + l->w / 2, l->y0 + l->h + 1 + t + 2 * s + isph_font_height(s) + 3 * s, "x [m]", s, 1);
  isph_ticks_linear(l->box[1], l->box[3], 4, &ty);
  for (k = 0; k < ty.n; k++) {
    int Y = l->y0 + l->h - 1 - along(isph_ticks_value(&ty, k), l->box[1], l->box[3], l->h);
    isph_canvas_rect(cv, l->x0 - 1 - t, Y, l->x0 - 1, Y + s, ISPH_FRAME_INK);
    isph_ticks_label(&ty, k, b);
    text(cv, l->x0 - 1 - t - 2 * s, Y - half, b, s, 2);
    if (isph_font_width(b, s) > widest) widest = isph_font_width(b, s);
  }
  /* the axis label beside the widest number, inside the margin */
  left = l->x0 - 1 - t - 2 * s - widest - 6 * s - isph_font_height(s);
  text_up(cv, left > 4 * s ? left : 4 * s, l->y0 + l->h / 2, "y [m]", s);
}

/* The bar's pixel row (0 at its top, n - 1 at its bottom) of value v. */
static int bar_row(double v, const isph_frame_colours *c, int n) {
  return n - 1 - along(v, c->lo, c->hi + (c->hi - c->lo) / (n > 1 ? n - 1 : 1), n);
}

static void colour_bar(const isph_canvas *cv, const isph_frame_layout *l, const isph_frame_colours *c, int field) {
  int s = l->scale, bx = l->x0 + l->w + BAR_GAP * s, bw = BAR_W * s, n = l->h, j, k;
  int lx = bx + bw + 3 * s + 2 * s, half = ISPH_FONT_ASCENT * s / 2, gap = 2 * isph_font_height(s), widest = 0, last = -1;
  isph_ticks tk;
  char b[ISPH_NUMBER_MAX];
  for (j = 0; j < n; j++) { /* row j shows the value at its fraction (n - 1 - j) / (n - 1) of the range */
    double t = n > 1 ? (double)(n - 1 - j) / (double)(n - 1) : 0.5;
    isph_canvas_rect(cv, bx, l->y0 + j, bx + bw, l->y0 + j + 1, isph_frame_map(t, c->diverging));
  }
  isph_canvas_frame(cv, bx - 1, l->y0 - 1, bx + bw, l->y0 + n, ISPH_FRAME_INK);
  /* the ends: the range itself */
  isph_number_format(c->hi, 3, b);
  isph_canvas_rect(cv, bx + bw, l->y0, bx + bw + 3 * s, l->y0 + s, ISPH_FRAME_INK);
  text(cv, lx, l->y0 - half, b, s, 0);
  widest = isph_font_width(b, s);
  isph_number_format(c->lo, 3, b);
  isph_canvas_rect(cv, bx + bw, l->y0 + n - s, bx + bw + 3 * s, l->y0 + n, ISPH_FRAME_INK);
  text(cv, lx, l->y0 + n - s - half, b, s, 0);
  if (isph_font_width(b, s) > widest) widest = isph_font_width(b, s);
  /* round ticks between, where their labels clear the ends' */
  isph_ticks_linear(c->lo, c->hi, 4, &tk);
  for (k = 0; k < tk.n; k++) {
    int row = bar_row(isph_ticks_value(&tk, k), c, n);
    isph_canvas_rect(cv, bx + bw, l->y0 + row, bx + bw + 3 * s, l->y0 + row + s, ISPH_FRAME_INK);
    if (row < gap || row > n - 1 - gap || (last >= 0 && last - row < gap / 2 + s)) continue;
    last = row;
    isph_ticks_label(&tk, k, b);
    text(cv, lx, l->y0 + row - half, b, s, 0);
    if (isph_font_width(b, s) > widest) widest = isph_font_width(b, s);
  }
  /* the field's name and unit beside the widest number, inside the margin */
  lx += widest + 6 * s;
  if (lx > l->width - 4 * s - isph_font_height(s)) lx = l->width - 4 * s - isph_font_height(s);
  text_up(cv, lx, l->y0 + n / 2, isph_frame_field_label(field), s);
}

/* "t = 0.250 s   step 504": milliseconds, or finer when the frames are;
 * returns the pixel column after it. */
static int title(const isph_canvas *cv, const isph_frame_layout *l, const isph_frame_view *v) {
  char line[96], num[ISPH_NUMBER_MAX];
  int decimals = 3, at = 0, k;
  double every = (double)v->p->output_every, t = v->t;
  long long N;
  const char *parts[4];
  while (decimals < 6 && every > 0 && every < isph_pow10i(-decimals)) decimals++;
  N = (long long)(t * isph_pow10i(decimals) + 0.5);
  if (!(t >= 0) || t > 1e12) N = 0;
  isph_number_scaled(N, -decimals, decimals, 0, num);
  parts[0] = "t = ";
  parts[1] = num;
  parts[2] = " s      step ";
  parts[3] = NULL;
  for (k = 0; k < 3; k++) {
    const char *q = parts[k];
    while (*q && at < (int)sizeof line - 24) line[at++] = *q++;
  }
  {
    char d[24];
    long st = v->step < 0 ? 0 : v->step;
    int n = 0, i;
    do {
      d[n++] = (char)('0' + (int)(st % 10));
      st /= 10;
    } while (st > 0 && n < 20);
    for (i = n - 1; i >= 0; i--) line[at++] = d[i];
  }
  line[at] = '\0';
  text(cv, l->x0 - 1, 5 * l->scale, line, l->scale, 0);
  return l->x0 - 1 + isph_font_width(line, l->scale);
}

/* "min -1510, max 1730" over the plot's right end: the fluid's extremes,
 * which the colour range may leave out. */
static void extremes_line(const isph_canvas *cv, const isph_frame_layout *l, const isph_frame_colours *c, int after) {
  char line[64], a[ISPH_NUMBER_MAX], b[ISPH_NUMBER_MAX];
  int at = 0, k;
  const char *parts[4];
  if (c->count == 0) return;
  isph_number_format(c->min, 3, a);
  isph_number_format(c->max, 3, b);
  parts[0] = "min ";
  parts[1] = a;
  parts[2] = ", max ";
  parts[3] = b;
  for (k = 0; k < 4; k++) {
    const char *q = parts[k];
    while (*q && at < (int)sizeof line - 1) line[at++] = *q++;
  }
  line[at] = '\0';
  if (l->x0 + l->w - isph_font_width(line, l->scale) < after + 12 * l->scale) return; /* no room beside the time */
  text(cv, l->x0 + l->w, 5 * l->scale, line, l->scale, 2);
}

static void labels(const isph_canvas *cv, const isph_frame_layout *l, const isph_frame_view *v,
                   const isph_frame_colours *c) {
  /* the margins cleared of particle discs that reached over the plot's edge */
  isph_canvas_rect(cv, 0, 0, l->width, l->y0, WHITE);
  isph_canvas_rect(cv, 0, l->y0 + l->h, l->width, l->height, WHITE);
  isph_canvas_rect(cv, 0, 0, l->x0, l->height, WHITE);
  isph_canvas_rect(cv, l->x0 + l->w, 0, l->width, l->height, WHITE);
  axes(cv, l);
  colour_bar(cv, l, c, v->p->png_field);
  extremes_line(cv, l, c, title(cv, l, v));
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
  isph_canvas_fill(&cv, WHITE);
  particles(&cv, &l, v, &c);
  if (l.scale > 0) labels(&cv, &l, v, &c);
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
