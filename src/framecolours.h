/* The colours of a labelled frame (src/frame.h): the state as the frame
 * sees it, the range and map of its field, the colour of a value. */
#ifndef ISPH_FRAMECOLOURS_H
#define ISPH_FRAMECOLOURS_H

#include "isph/params.h"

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

/* The colours of a frame: the range and the map. */
typedef struct isph_frame_colours {
  double lo, hi;   /* the field's values at the ends of the map */
  int diverging;   /* 1: cool-warm, symmetric about 0; 0: viridis */
  double min, max; /* the fluid's extremes (printed over the plot) */
  long count;      /* fluid particles with a finite value */
} isph_frame_colours;

/* The colours the frame of v uses: output.png_range if set, else the range
 * of the fluid's values without the 0.5 % at each end (all of them below 200
 * particles; speed from 0, concentration 0..1); the map from
 * output.png_map (auto: cool-warm for the velocity components and the
 * pressure of a closed box, symmetric about 0; viridis otherwise). */
void isph_frame_colours_of(const isph_frame_view *v, isph_frame_colours *c);
/* "pressure p [Pa]", ... for output.png_field. */
const char *isph_frame_field_label(int field);
/* The colour of t in [0, 1] (clamped) on the map: 257 steps interpolated
 * in integers between 9 control points (every 32nd step one of them); viridis (van der Walt & Smith,
 * matplotlib 2015) or cool-warm (Moreland 2009, "Diverging color maps for
 * scientific visualization"). */
unsigned long isph_frame_map(double t, int diverging);

#define ISPH_FRAME_WALL 0x6E6E6EUL  /* walls */
#define ISPH_FRAME_NAN 0xFF00FFUL   /* a value that is not finite */
#define ISPH_FRAME_INK 0x000000UL   /* axes, text */
#define ISPH_FRAME_PAPER 0xFFFFFFUL /* the background, the margins */

#endif
