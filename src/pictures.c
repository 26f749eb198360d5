/* The public entry to the pictures of an output folder (isph/pictures.h):
 * the animation assembled (src/apng.h). */
#include "isph/pictures.h"

#include "apng.h"

isph_status isph_animation_write(const char *dir, const char *name, double delay, int *nframes, isph_error *err) {
  return isph_apng_from_index(dir, name ? name : ISPH_APNG_NAME, delay, nframes, err);
}
