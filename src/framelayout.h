/* The layout of a labelled frame (src/frame.h): where the plot goes in the
 * picture and which world box it shows. It depends on the case only, so the
 * caller sizes the frame buffer before a run. */
#ifndef ISPH_FRAMELAYOUT_H
#define ISPH_FRAMELAYOUT_H

#include <stddef.h>

#include "isph/params.h"

/* Where things go: the picture, the plot inside it and the world box. */
typedef struct isph_frame_layout {
  int width, height; /* the picture [pixels] */
  int x0, y0, w, h;  /* the plot: top-left pixel and size */
  double box[4];     /* the world box the plot shows: x0 y0 x1 y1 [m] */
  int scale;         /* font scale, 0 for a bare picture (output.png_labels = no, or too narrow) */
} isph_frame_layout;

void isph_frame_layout_of(const isph_params *p, isph_frame_layout *l);
/* Width (output.png_width) and height of the frames of the case. */
void isph_frame_size(const isph_params *p, int *width, int *height);
/* Bytes of the picture's pixels, width x height x 3. */
size_t isph_frame_pixel_bytes(const isph_frame_layout *l);
/* Bytes of a buffer that gives compressed frames: the pixels and the
 * compressor's work memory. */
size_t isph_frame_bytes(const isph_params *p);

#endif
