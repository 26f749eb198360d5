/* The binary state: a canonical, versioned little-endian image of everything
 * a run needs to continue bit for bit (particles, time-step controller, CG
 * warm start), closed by its checksum. Equal states give equal bytes on every
 * host: no wall-clock time, host name or padding inside. The FNV-1a hash of
 * its bytes before the checksum is the fingerprint that regression tests and
 * cross-architecture checks compare, and the checksum itself.
 *
 * Layout (all integers unsigned little-endian, reals IEEE bits LSB first):
 *   "ISPHSTAT" | u32 version | u32 bytes per real | u32 n | u32 n_fluid |
 *   u32 models (bit mask of the arrays at the end, 0 for one fluid) |
 *   u64 step | f64 t | real dt | u64 CG iterations so far |
 *   u64 particles taken out | f64 their mass | f64 their energy (spray.c) |
 *   x y u v p rho m [n reals each] | kind surface [n bytes each] |
 *   ax ay gpx gpy [n_fluid reals each] |
 *   models & 1 (ISPH_STATE_SCALAR): c [n reals] |
 *   models & 2 (ISPH_STATE_SPS): nut [n_fluid reals], tau [3 n_fluid reals] |
 *   u64 checksum: FNV-1a 64 of every byte before it (version 3; version 2
 *   had the particles taken out but no checksum, version 1 neither)
 * That is every array a step reads before writing it (step.c and the
 * physics files; the CG warm start is p, the time-step controller needs
 * ax, ay and the step count, the wall ghosts gpx, gpy, the shifting the
 * previous surface flags). Wall depths are laid out again from the case. */
#ifndef ISPH_STATE_H
#define ISPH_STATE_H

#include <stdint.h>
#include "isph/sim.h"

#define ISPH_STATE_VERSION 3u
#define ISPH_STATE_SCALAR 1u /* models bit: concentration c */
#define ISPH_STATE_SPS 2u    /* models bit: SPS eddy viscosity nut and stress tau */

/* Bytes of the state image of s, its checksum included. */
uint64_t isph_state_bytes(const isph_sim *s);
/* FNV-1a 64 of the state image before its checksum (the checksum
 * isph_state_write would write). */
uint64_t isph_state_fingerprint(const isph_sim *s);
/* The fingerprint of an image held in memory (n bytes, as isph_state_write
 * wrote them, checksum included): equal to isph_state_fingerprint of the
 * state that wrote it. */
uint64_t isph_state_image_hash(const void *image, size_t n);
/* The image through put(ctx, bytes, n), in order, piece by piece: the bytes
 * isph_state_write writes, to a sink of the caller's (a file, a serial line,
 * a checksum). */
typedef void (*isph_state_put)(void *ctx, const void *bytes, size_t n);
void isph_state_encode(const isph_sim *s, isph_state_put put, void *ctx);
/* Write the image to the named sink. ISPH_E_IO on failure. */
isph_status isph_state_write(const isph_sim *s, const char *name, isph_error *err);
/* Read an image into s, which was set up from the same case: same precision,
 * particle counts and particle kinds, else ISPH_E_INPUT saying what differs.
 * Also ISPH_E_INPUT naming the file (err->file) on another version, a length
 * other than the header describes (truncated, trailing bytes), a checksum
 * that does not match the bytes (all checked before anything is stored),
 * and on values no run can continue from: a time or step that is negative or
 * not finite, a non-finite value in any array, a mass or density that is
 * not positive, a surface flag other than 0/1, a particle outside the
 * domain. A failure after the checks of the whole file leaves s holding part
 * or all of it: set it up again (isph_sim_init) before using it. */
isph_status isph_state_read(isph_sim *s, const char *name, isph_error *err);

/* What a state file holds (isph_state_verify). */
typedef struct isph_state_info {
  unsigned long version, real_bytes, models; /* the header's */
  int n, n_fluid;
  long step, cg_iterations;
  double t, dt;
  long n_out;                  /* particles taken out so far (spray.c) */
  double mass_out, energy_out; /* their mass [kg/m] and KE + PE when taken out [J/m] */
  uint64_t bytes;    /* the file's length */
  uint64_t checksum; /* = the fingerprint of the state */
} isph_state_info;

/* Check a state file on its own, without its case (isph check FRAME.bin):
 * the version, the length the header describes, the checksum, every value
 * finite, masses and densities positive, kinds (fluid first, then walls) and
 * surface flags valid; reals of either precision. ISPH_E_INPUT naming the
 * file and what is wrong; info is filled as far as the file was read.
 * Positions against the domain need the case: isph_state_read does that. */
isph_status isph_state_verify(const char *name, isph_state_info *info, isph_error *err);

/* ---- the step trace (src/trace.c) ----------------------------------------------
 * One line of per-array hashes of the state, so that two builds whose
 * fingerprints differ can be diffed to the first step and array where their
 * bits part: "trace STEP t H dt H x H y H u H v H p H rho H ax H ay H gpx H
 * gpy H surface H" into line[0..n) (ISPH_TRACE_MAX bytes are enough), no
 * newline; H is 16 hex digits, the FNV-1a 64 of the array's IEEE bits (t as
 * its double bits). The per-particle arrays cover all particles, ax ay gpx
 * gpy the fluid ones. */
void isph_state_trace(const isph_sim *s, char *line, size_t n);

/* ---- in-memory snapshot (the run's "last good state", run.h) ----------------
 * The same content as the image (time, step, dt, statistics, every particle
 * array of the image) copied raw into a caller-owned buffer, and back: no
 * encoding, no hash, so it costs one memcpy of the state per step. A snapshot
 * is only for the sim it was taken from (same build, same n). */

/* Bytes of a snapshot of s: sizeof(double) + sizeof(long) + sizeof(isph_real)
 * + sizeof(isph_stats) + (7 n + 4 n_fluid) reals + 2 n bytes, plus the
 * model arrays the image carries. */
size_t isph_state_snapshot_bytes(const isph_sim *s);
/* Copy the state of s into buf (isph_state_snapshot_bytes(s) bytes, any
 * alignment). */
void isph_state_snapshot(const isph_sim *s, void *buf);
/* Put a snapshot taken from s back into s. */
void isph_state_restore(isph_sim *s, const void *buf);

#endif
