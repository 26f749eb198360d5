/* Pictures of a run's output folder, for the command line and for programs
 * (isph animate DIR): the animation of its PNG frames. Files are read and
 * written through the port's sources and sinks. (The frames themselves come
 * from isph_run, sized by isph_run_image_bytes.) */
#ifndef ISPH_PICTURES_H
#define ISPH_PICTURES_H

#include <stddef.h>

#include "isph/status.h"

/* dir/name (NULL: animation.png): the PNG frames dir/frames.csv lists as one
 * animated PNG, delay seconds a frame (src/apng.h). ISPH_E_INPUT when the
 * index is missing or lists no frame, or a frame is missing, damaged or of
 * another size; ISPH_E_IO when the file cannot be written. */
isph_status isph_animation_write(const char *dir, const char *name, double delay, int *nframes, isph_error *err);

#endif
