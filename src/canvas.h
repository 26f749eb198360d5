/* An RGB raster the caller owns (width*height*3 bytes, row 0 at the top,
 * R G B per pixel) and the few shapes pictures are drawn with: rectangles,
 * lines, discs and squares. Positions of shapes that come from real numbers
 * are fixed-point integers (ISPH_CANVAS_ONE units per pixel), so that a
 * picture has the same bits on every platform; everything is clipped to the
 * raster. Nothing here allocates. */
#ifndef ISPH_CANVAS_H
#define ISPH_CANVAS_H

#include <stddef.h>

#define ISPH_CANVAS_ONE 64L /* fixed-point units per pixel */

typedef struct isph_canvas {
  unsigned char *rgb;
  int width, height;
} isph_canvas;

/* A colour as 0xRRGGBB. */
typedef unsigned long isph_colour;

void isph_canvas_fill(const isph_canvas *cv, isph_colour c);
void isph_canvas_pixel(const isph_canvas *cv, int x, int y, isph_colour c);
/* The pixels x0 <= x < x1, y0 <= y < y1. */
void isph_canvas_rect(const isph_canvas *cv, int x0, int y0, int x1, int y1, isph_colour c);
/* The one-pixel outline of the rectangle with corners (x0, y0) and (x1, y1), both drawn. */
void isph_canvas_frame(const isph_canvas *cv, int x0, int y0, int x1, int y1, isph_colour c);
/* A line from pixel (x0, y0) to (x1, y1), both drawn (Bresenham 1965), of
 * `width` pixels (a width x width square at every step); dash > 0 draws
 * dash pixels on, dash off, *phase (if not NULL) counting the steps so that
 * a dashed polyline keeps its pattern from one segment to the next. */
void isph_canvas_line(const isph_canvas *cv, int x0, int y0, int x1, int y1, int width, int dash, int *phase,
                      isph_colour c);
/* The pixels whose centres lie within r of (cx, cy) (fixed point), and
 * always the pixel under the centre, so a small disc never vanishes. */
void isph_canvas_disc(const isph_canvas *cv, long cx, long cy, long r, isph_colour c);
/* The pixels whose centres lie in [cx - r, cx + r) on both axes (fixed
 * point): squares of side 2r centred on a lattice tile without gaps. */
void isph_canvas_square(const isph_canvas *cv, long cx, long cy, long r, isph_colour c);

#endif
