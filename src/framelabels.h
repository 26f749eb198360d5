/* The labels of a frame (src/frame.h): src/frame.c paints the particles,
 * src/framelabels.c the labels over them. */
#ifndef ISPH_FRAMELABELS_H
#define ISPH_FRAMELABELS_H

#include "canvas.h"
#include "framecolours.h"
#include "framelayout.h"

/* The margins of layout l cleared, then the axes, the colour bar of the
 * colours c, the time and step, and the fluid's extremes (l->scale > 0). */
void isph_frame_labels(const isph_canvas *cv, const isph_frame_layout *l, const isph_frame_view *v,
                       const isph_frame_colours *c);

#endif
