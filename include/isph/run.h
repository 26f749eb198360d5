/* A whole run: steps from the current state to time.end (or time.max_steps),
 * frames at every time.output_every (the steps land on each output time),
 * a series row per step, progress on the log, and what happens when
 * something goes wrong. The output folder is locked for the run
 * (DIR/isph.lock holding the process id: another run's is ISPH_E_LOCKED, a
 * dead process's is taken over). All files go through the port's byte
 * sinks, each written to NAME.tmp, synced and renamed into place, and
 * series.csv is synced before each frame enters the index, so whatever
 * stops the run (a crash, kill -9), the frames.csv / frames.pvd index only
 * ever lists complete frames and series.csv reaches the last of them.
 * A run with PNG frames ends by writing the frames its index lists as one
 * animated PNG, DIR/animation.png (output.animation, output.animation_delay;
 * isph/pictures.h makes it again).
 *
 * When a step fails (NaN or infinity, CG breakdown or no convergence, a
 * particle leaving the domain, the time step below time.dt_min, a pool
 * full), isph_run returns its status and:
 *  - err says what happened and where: the step, its start time and, when
 *    one particle is to blame, that particle (the stage that failed names
 *    it) and its position;
 *  - DIR/frame_failed_particles.vtp holds that particle and its neighbours as
 *    the failing step left them (columns u v p rho m kind surface, the
 *    particle index, offending = 1 for the culprit, c in two-fluid scenes);
 *  - DIR/frame_failed.bin (and .csv when csv is among the formats) holds the
 *    last good state: the state at the start of the failing step, when the
 *    caller gives a snapshot buffer (o->backup, isph_state_snapshot_bytes:
 *    about 5 % of the arena; the command line always does). The run restores
 *    that state into s before returning, so `isph run --restart
 *    frame_failed.bin` (or, in a program, another isph_run) continues from
 *    it, bit for bit as if nothing had failed. Without a buffer (small
 *    targets) frame_failed.bin holds the state reached instead, and the log
 *    names the last frame written (a good state on disk, rs->last_frame).
 * An output that cannot be written (no directory, full disk) stops the run
 * with ISPH_E_IO naming the file; the state then is a good one and is
 * written to frame_failed.bin when the sink still takes bytes.
 * Particles are checked against the domain after every step, so a particle
 * that leaves it fails the step that moved it (ISPH_E_DOMAIN). */
#ifndef ISPH_RUN_H
#define ISPH_RUN_H

#include "isph/output.h"
#include "isph/sim.h"

/* Run s to time.end (or time.max_steps); rs receives the index and, on
 * failure, where it happened. Returns the first failure (see above);
 * ISPH_E_ARG on NULL arguments, ISPH_E_CAPACITY before the first step when
 * the output folder name is longer than ISPH_RUN_DIR_MAX bytes, the PNG or
 * snapshot buffer is too small, or the run would list more than
 * ISPH_MAX_FRAMES frames (also during the run, when the index fills);
 * ISPH_E_LOCKED when another running process holds the folder; ISPH_E_INPUT
 * for a restart (o->restart) from a state past time.end or time.max_steps. */
isph_status isph_run(isph_sim *s, const isph_run_options *o, isph_run_state *rs, isph_error *err);

#endif
