/* The labels of a frame (src/framelabels.h): axes with ticks in metres,
 * the colour bar with its numbers and the field's name, the time and step,
 * the fluid's extremes; in the bitmap font (src/font.h), the numbers
 * printed digit by digit (src/ticks.h). */
#include "framelabels.h"

#include "font.h"
#include "ticks.h"

#define TICK 4     /* tick length at scale 1 */
#define BAR_GAP 12 /* plot to colour bar */
#define BAR_W 12   /* colour bar width */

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

/* The n parts one after the other into line, at most cap bytes (no NUL);
 * returns the bytes written. */
static int join(char *line, int cap, const char *const *parts, int n) {
  int at = 0, k;
  for (k = 0; k < n; k++) {
    const char *q = parts[k];
    while (*q && at < cap) line[at++] = *q++;
  }
  return at;
}

/* "t = 0.250 s   step 504": milliseconds, or finer when the frames are;
 * returns the pixel column after it. */
static int title(const isph_canvas *cv, const isph_frame_layout *l, const isph_frame_view *v) {
  char line[96], num[ISPH_NUMBER_MAX];
  int decimals = 3, at;
  double every = (double)v->p->output_every, t = v->t;
  long long N;
  const char *parts[3];
  while (decimals < 6 && every > 0 && every < isph_pow10i(-decimals)) decimals++;
  N = (long long)(t * isph_pow10i(decimals) + 0.5);
  if (!(t >= 0) || t > 1e12) N = 0;
  isph_number_scaled(N, -decimals, decimals, 0, num);
  parts[0] = "t = ";
  parts[1] = num;
  parts[2] = " s      step ";
  at = join(line, (int)sizeof line - 24, parts, 3); /* room left for the step's digits */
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
  const char *parts[4];
  if (c->count == 0) return;
  isph_number_format(c->min, 3, a);
  isph_number_format(c->max, 3, b);
  parts[0] = "min ";
  parts[1] = a;
  parts[2] = ", max ";
  parts[3] = b;
  line[join(line, (int)sizeof line - 1, parts, 4)] = '\0';
  if (l->x0 + l->w - isph_font_width(line, l->scale) < after + 12 * l->scale) return; /* no room beside the time */
  text(cv, l->x0 + l->w, 5 * l->scale, line, l->scale, 2);
}

void isph_frame_labels(const isph_canvas *cv, const isph_frame_layout *l, const isph_frame_view *v,
                       const isph_frame_colours *c) {
  /* the margins cleared of particle discs that reached over the plot's edge */
  isph_canvas_rect(cv, 0, 0, l->width, l->y0, ISPH_FRAME_PAPER);
  isph_canvas_rect(cv, 0, l->y0 + l->h, l->width, l->height, ISPH_FRAME_PAPER);
  isph_canvas_rect(cv, 0, 0, l->x0, l->height, ISPH_FRAME_PAPER);
  isph_canvas_rect(cv, l->x0 + l->w, 0, l->width, l->height, ISPH_FRAME_PAPER);
  axes(cv, l);
  colour_bar(cv, l, c, v->p->png_field);
  extremes_line(cv, l, c, title(cv, l, v));
}
