/* The animation of a run: its PNG frames as one animated PNG (APNG,
 * Mozilla's extension of PNG: acTL, fcTL and fdAT chunks; a viewer without
 * APNG shows the first frame). The frames are not decoded: each frame's
 * compressed image data (its IDAT chunks) is copied into the animation as it
 * is, the first frame's as IDAT, the others' as fdAT, each chunk's CRC-32
 * checked on the way in. So the animation costs the frames' sizes, and any
 * folder of frames written by isph (or by any PNG writer of 8-bit RGB
 * frames of one size) can be animated again without the case or the state.
 * Files are read through the port's sources and written through a writer;
 * nothing here allocates. */
#ifndef ISPH_APNG_H
#define ISPH_APNG_H

#include "isph/status.h"
#include "writer.h"

#define ISPH_APNG_NAME "animation.png" /* the animation's file in the output folder */
#define ISPH_APNG_HOLD 1.0             /* seconds the last frame is held beyond the delay */

/* The frames listed in dir/frames.csv (each row's file with its extension
 * replaced by .png), in the index's order, shown `delay` seconds each and
 * looping, written to dir/out_name (through out_name.tmp and a rename).
 * *nframes (if not NULL) receives the frame count. ISPH_E_INPUT when the
 * index lists no frame, a frame is missing, damaged (a CRC that does not
 * match) or of another size than the first; ISPH_E_IO when the animation
 * cannot be written. */
isph_status isph_apng_from_index(const char *dir, const char *out_name, double delay, int *nframes, isph_error *err);

/* The end of a run (isph_run): with PNG frames (ISPH_OUT_PNG in formats)
 * and output.animation, the animation of dir's index as ISPH_APNG_NAME,
 * each frame shown output.animation_delay; a failure is an output failure
 * (ISPH_E_IO, the message naming the file). */
struct isph_params;
isph_status isph_apng_after_run(const char *dir, const struct isph_params *p, int formats, isph_error *err);

#endif
