/* series.csv: one row per step (time, time step, solver and energy figures,
 * the dense front, the pressure probes and the water-level gauges). */
#ifndef ISPH_SERIES_H
#define ISPH_SERIES_H

#include "isph/output.h"
#include "writer.h"

/* Open series.csv in the output folder and write its header; on a restart
 * (o->restart) the file there is cut back to the state's step instead (the
 * rows after it go to series.csv.prev: isph_restart_cut_series) and opened
 * at its end. name (ISPH_RUN_PATH_MAX bytes) receives the file name and must
 * live as long as w. The run syncs it (isph_writer_sync) before every frame
 * it lists, so series.csv always reaches the last frame of the index. */
isph_status isph_series_open(const isph_sim *s, const isph_run_options *o, isph_writer *w, char *name,
                             isph_error *err);

/* The row of the step s has just made. */
isph_status isph_series_row(isph_writer *w, const isph_sim *s, isph_error *err);

/* The fluid pressure at (px, py), Shepard-interpolated over the kernel support
 * (the p_probeN columns); 0 where no particle is in reach. */
double isph_series_probe_pressure(const isph_sim *s, isph_real px, isph_real py);

#endif
