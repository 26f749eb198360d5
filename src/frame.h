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
 * (isph/out_png.h). Nothing here allocates. src/framelayout.c lays the
 * frame out, src/framecolours.c colours it, src/frame.c paints the
 * particles and src/framelabels.c the labels. */
#ifndef ISPH_FRAME_H
#define ISPH_FRAME_H

#include <stddef.h>

#include "framecolours.h" /* the view of a state, its colours */
#include "framelayout.h"  /* the layout, the picture's size */
#include "writer.h"

/* Paint the frame of v into rgb (bytes >= width x height x 3). */
isph_status isph_frame_render(unsigned char *rgb, size_t bytes, const isph_frame_view *v, isph_error *err);
/* Paint and write it as a PNG; buf holds the pixels, then the compressor's
 * work memory when bytes allow (isph_frame_bytes). */
isph_status isph_frame_png(isph_writer *w, const isph_frame_view *v, void *buf, size_t bytes, isph_error *err);

#endif
