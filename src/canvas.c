/* Raster shapes (src/canvas.h): integer arithmetic only. */
#include "canvas.h"

void isph_canvas_pixel(const isph_canvas *cv, int x, int y, isph_colour c) {
  unsigned char *p;
  if (x < 0 || y < 0 || x >= cv->width || y >= cv->height) return;
  p = cv->rgb + ((size_t)y * (size_t)cv->width + (size_t)x) * 3u;
  p[0] = (unsigned char)(c >> 16);
  p[1] = (unsigned char)(c >> 8);
  p[2] = (unsigned char)c;
}

void isph_canvas_rect(const isph_canvas *cv, int x0, int y0, int x1, int y1, isph_colour c) {
  int x, y;
  if (x0 < 0) x0 = 0;
  if (y0 < 0) y0 = 0;
  if (x1 > cv->width) x1 = cv->width;
  if (y1 > cv->height) y1 = cv->height;
  for (y = y0; y < y1; y++)
    for (x = x0; x < x1; x++) isph_canvas_pixel(cv, x, y, c);
}

void isph_canvas_fill(const isph_canvas *cv, isph_colour c) { isph_canvas_rect(cv, 0, 0, cv->width, cv->height, c); }

void isph_canvas_frame(const isph_canvas *cv, int x0, int y0, int x1, int y1, isph_colour c) {
  isph_canvas_rect(cv, x0, y0, x1 + 1, y0 + 1, c);
  isph_canvas_rect(cv, x0, y1, x1 + 1, y1 + 1, c);
  isph_canvas_rect(cv, x0, y0, x0 + 1, y1 + 1, c);
  isph_canvas_rect(cv, x1, y0, x1 + 1, y1 + 1, c);
}

static int iabs(int v) { return v < 0 ? -v : v; }

void isph_canvas_line(const isph_canvas *cv, int x0, int y0, int x1, int y1, int width, int dash, int *phase,
                      isph_colour c) {
  int dx = iabs(x1 - x0), dy = -iabs(y1 - y0), sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int e = dx + dy, e2, k = phase ? *phase : 0, lo = (width - 1) / 2;
  /* a line far outside the raster is not walked pixel by pixel */
  if ((x0 < -4096 && x1 < -4096) || (y0 < -4096 && y1 < -4096) || (x0 > cv->width + 4096 && x1 > cv->width + 4096) ||
      (y0 > cv->height + 4096 && y1 > cv->height + 4096))
    return;
  if (width < 1) width = 1;
  for (;;) {
    if (dash <= 0 || (k / dash) % 2 == 0) isph_canvas_rect(cv, x0 - lo, y0 - lo, x0 - lo + width, y0 - lo + width, c);
    if (x0 == x1 && y0 == y1) break;
    k++;
    e2 = 2 * e;
    if (e2 >= dy) {
      e += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      e += dx;
      y0 += sy;
    }
  }
  if (phase) *phase = k % (2 * (dash > 0 ? dash : 1));
}

/* The pixel range whose centres (i + 1/2 pixels) lie in [lo, hi) (fixed point). */
static void centres_in(long lo, long hi, int size, int *i0, int *i1) {
  long a = lo - ISPH_CANVAS_ONE / 2, b = hi - ISPH_CANVAS_ONE / 2; /* i ONE in [a, b) */
  long first = a >= 0 ? (a + ISPH_CANVAS_ONE - 1) / ISPH_CANVAS_ONE : -((-a) / ISPH_CANVAS_ONE);
  long last = b > 0 ? (b - 1) / ISPH_CANVAS_ONE : -((-b) / ISPH_CANVAS_ONE) - 1;
  if (first < 0) first = 0;
  if (last > size - 1) last = size - 1;
  *i0 = (int)first;
  *i1 = (int)last;
}

static int on_raster(const isph_canvas *cv, long cx, long cy, long r) {
  long big = 1L << 24; /* keeps every sum below in range of a 32-bit long */
  return cx + r >= 0 && cy + r >= 0 && cx - r <= (long)cv->width * ISPH_CANVAS_ONE &&
         cy - r <= (long)cv->height * ISPH_CANVAS_ONE && r < big && cx < big && cy < big;
}

void isph_canvas_disc(const isph_canvas *cv, long cx, long cy, long r, isph_colour c) {
  int i0, i1, j0, j1, i, j;
  if (r < 0 || !on_raster(cv, cx, cy, r)) return;
  centres_in(cx - r, cx + r + 1, cv->width, &i0, &i1);
  centres_in(cy - r, cy + r + 1, cv->height, &j0, &j1);
  for (j = j0; j <= j1; j++) {
    long long dy = (long long)j * ISPH_CANVAS_ONE + ISPH_CANVAS_ONE / 2 - cy;
    for (i = i0; i <= i1; i++) {
      long long dx = (long long)i * ISPH_CANVAS_ONE + ISPH_CANVAS_ONE / 2 - cx;
      if (dx * dx + dy * dy <= (long long)r * r) isph_canvas_pixel(cv, i, j, c);
    }
  }
  if (cx >= 0 && cy >= 0) isph_canvas_pixel(cv, (int)(cx / ISPH_CANVAS_ONE), (int)(cy / ISPH_CANVAS_ONE), c);
}

void isph_canvas_square(const isph_canvas *cv, long cx, long cy, long r, isph_colour c) {
  int i0, i1, j0, j1, i, j;
  if (r < 0 || !on_raster(cv, cx, cy, r)) return;
  centres_in(cx - r, cx + r, cv->width, &i0, &i1);
  centres_in(cy - r, cy + r, cv->height, &j0, &j1);
  for (j = j0; j <= j1; j++)
    for (i = i0; i <= i1; i++) isph_canvas_pixel(cv, i, j, c);
}
