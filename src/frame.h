/* Labelled PNG frames: the particles of one state coloured by a field, in
 * a picture a person can read without other tools: axes with ticks in
 * metres, the time and the step, a colour bar with the field's name, unit
 * and numbers (the ends of its range, round ticks between; the fluid's
 * minimum and maximum over the plot),
 * walls drawn as solid grey blocks, and the picture cropped to the walls'
 * and the fluid's extent (output.png_extent = domain keeps the domain).
 *
 * Every pixel is decided in integer or double arithmetic of the inputs, and
 * the numbers are printed digit by digit (src/ticks.h): the same state gives
 * the same file on every platform. The size of the picture depends on the
 * case only (isph_frame_size), so the caller sizes the buffer before a run;
 * with isph_frame_bytes of it the PNG is compressed (src/pngz.h), with only
 * the pixels (width x height x 3) it is written with stored blocks
 * (isph/out_png.h). Nothing here allocates. */
#ifndef ISPH_FRAME_H
#define ISPH_FRAME_H

#include <stddef.h>

#include "isph/params.h"
#include "writer.h"

/* One state as the frame sees it. */
typedef struct isph_frame_view {
  const isph_params *p;      /* domain, dx, walls and fluid (the crop), output.png_* */
  int n;                     /* particles */
  const isph_real *x, *y;    /* positions [m] */
  const isph_real *value;    /* the field output.png_field names, per particle (walls' ignored), or NULL */
  const unsigned char *kind; /* 0 fluid, else wall */
  double t;                  /* time [s] */
  long step;
} isph_frame_view;

/* Where things go: the picture, the plot inside it and the world box. */
typedef struct isph_frame_layout {
  int width, height; /* the picture [pixels] */
  int x0, y0, w, h;  /* the plot: top-left pixel and size */
  double box[4];     /* the world box the plot shows: x0 y0 x1 y1 [m] */
  int scale;         /* font scale, 0 for a bare picture (output.png_labels = no, or too narrow) */
} isph_frame_layout;

/* The colours of a frame: the range and the map. */
typedef struct isph_frame_colours {
  double lo, hi;   /* the field's values at the ends of the map */
  int diverging;   /* 1: cool-warm, symmetric about 0; 0: viridis */
  double min, max; /* the fluid's extremes (printed over the plot) */
  long count;      /* fluid particles with a finite value */
} isph_frame_colours;

void isph_frame_layout_of(const isph_params *p, isph_frame_layout *l);
/* Width (output.png_width) and height of the frames of the case. */
void isph_frame_size(const isph_params *p, int *width, int *height);
/* Bytes of a buffer that gives compressed frames: the pixels and the
 * compressor's work memory. */
size_t isph_frame_bytes(const isph_params *p);
/* src/framecolours.c: the colours the frame of v uses: output.png_range if set, else the range
 * of the fluid's values without the 0.5 % at each end (all of them below 200
 * particles; speed from 0, concentration 0..1); the map from
 * output.png_map (auto: cool-warm for the velocity components and the
 * pressure of a closed box, symmetric about 0; viridis otherwise). */
void isph_frame_colours_of(const isph_frame_view *v, isph_frame_colours *c);
/* src/framecolours.c: "pressure p [Pa]", ... for output.png_field. */
const char *isph_frame_field_label(int field);
/* Paint the frame of v into rgb (bytes >= width x height x 3). */
isph_status isph_frame_render(unsigned char *rgb, size_t bytes, const isph_frame_view *v, isph_error *err);
/* Paint and write it as a PNG; buf holds the pixels, then the compressor's
 * work memory when bytes allow (isph_frame_bytes). */
isph_status isph_frame_png(isph_writer *w, const isph_frame_view *v, void *buf, size_t bytes, isph_error *err);

/* src/framecolours.c: the colour of t in [0, 1] (clamped) on the map: 257 steps interpolated
 * in integers between 9 control points (every 32nd step one of them); viridis (van der Walt & Smith,
 * matplotlib 2015) or cool-warm (Moreland 2009, "Diverging color maps for
 * scientific visualization"). */
unsigned long isph_frame_map(double t, int diverging);

#define ISPH_FRAME_WALL 0x6E6E6EUL  /* walls */
#define ISPH_FRAME_NAN 0xFF00FFUL   /* a value that is not finite */
#define ISPH_FRAME_INK 0x000000UL   /* axes, text */
#define ISPH_FRAME_PAPER 0xFFFFFFUL /* the background, the margins */

#endif
