/* isph compile-time configuration: every capacity and switch in one place.
 *
 * Each macro may be overridden with -DNAME=VALUE or from a user header named by
 * -DISPH_USER_CONFIG='"myconfig.h"', which is included first (the lwIP opt.h /
 * Lua luaconf.h pattern). Impossible combinations stop the build with #error. */
#ifndef ISPH_CONFIG_H
#define ISPH_CONFIG_H

#ifdef ISPH_USER_CONFIG
#include ISPH_USER_CONFIG
#endif

/* ---- precision -------------------------------------------------------- */
/* 1: isph_real is float (single precision build); 0: double. */
#ifndef ISPH_REAL_FLOAT
#define ISPH_REAL_FLOAT 0
#endif

/* ---- capacities --------------------------------------------------------- */
/* Largest particle count any scene may ask for (particles, all kinds). */
#ifndef ISPH_MAX_PARTICLES
#define ISPH_MAX_PARTICLES 4000000
#endif
/* Default neighbour-pool size per fluid particle (mean entries of a fluid
 * row, self included); a case may change it with the key
 * capacity.neighbours. 0: from the kernel, the mean particle count within
 * the search radius R, pi (R/dx)^2 (22.9 at the default h/dx = 1.3), plus
 * ISPH_NEIGHBOURS_HEADROOM percent (src/sim.c). */
#ifndef ISPH_NEIGHBOURS_PER_PARTICLE
#define ISPH_NEIGHBOURS_PER_PARTICLE 0
#endif
/* Default neighbour-pool size per wall particle (mean entries of a wall row;
 * the case key capacity.wall_neighbours). A wall row holds the fluid
 * neighbours only (the compact projection: the walls' Shepard sums), or
 * every neighbour of a wall with a fluid one (the exact projection: the
 * walls' pressures are unknowns). 0: a third (compact) or two thirds
 * (exact) of the fluid particles' capacity (src/sim.c). */
#ifndef ISPH_WALL_NEIGHBOURS_PER_PARTICLE
#define ISPH_WALL_NEIGHBOURS_PER_PARTICLE 0
#endif
/* Headroom of the automatic neighbour capacity over pi (R/dx)^2, in percent
 * (tests/measured/memory.md: the fluid rows' mean reached 1.055 times it in
 * the strained drop of cases/elliptic_drop.case, 0.98 in the dam break). */
#ifndef ISPH_NEIGHBOURS_HEADROOM
#define ISPH_NEIGHBOURS_HEADROOM 20
#endif
/* Largest number of cells of the cell-linked list (cells per axis multiplied). */
#ifndef ISPH_MAX_CELLS
#define ISPH_MAX_CELLS 8000000
#endif
/* Rectangles per case file (fluid, wall, porous zones together). */
#ifndef ISPH_MAX_RECTS
#define ISPH_MAX_RECTS 32
#endif
/* Probes (pressure points and water-level gauges) per case file. */
#ifndef ISPH_MAX_PROBES
#define ISPH_MAX_PROBES 16
#endif
/* Longest line of a case file, in bytes, terminating NUL included. */
#ifndef ISPH_CASE_MAX_LINE
#define ISPH_CASE_MAX_LINE 256
#endif
/* Longest error message, in bytes, terminating NUL included. */
#ifndef ISPH_MSG_MAX
#define ISPH_MSG_MAX 512
#endif
/* Longest file name kept in an error record, in bytes. */
#ifndef ISPH_PATH_MAX
#define ISPH_PATH_MAX 160
#endif
/* Frames listed in one run's index (frames.csv, frames.pvd). */
#ifndef ISPH_MAX_FRAMES
#define ISPH_MAX_FRAMES 4096
#endif
/* Bytes of an output path (folder, '/', file name, NUL); the folder may use
 * all but 32 of them. */
#ifndef ISPH_RUN_PATH_MAX
#define ISPH_RUN_PATH_MAX 512
#endif
/* Bytes of a file name in the frame index, NUL included. */
#ifndef ISPH_RUN_NAME_MAX
#define ISPH_RUN_NAME_MAX 24
#endif
/* Longest line of a series.csv that a restart continues, in bytes. */
#ifndef ISPH_RUN_LINE_MAX
#define ISPH_RUN_LINE_MAX 2048
#endif
/* Particles in frame_failed_particles.vtp (the culprit and its neighbours), at most. */
#ifndef ISPH_RUN_REPORTED
#define ISPH_RUN_REPORTED 64
#endif
/* Largest width or height of a PNG snapshot, in pixels (keeps every PNG
 * chunk length below 2^31). */
#ifndef ISPH_PNG_MAX_SIDE
#define ISPH_PNG_MAX_SIDE 16384
#endif
/* Bytes an output writer collects before they go to the sink; also the
 * longest text one formatted write may produce. */
#ifndef ISPH_WRITER_BUF
#define ISPH_WRITER_BUF 1024
#endif
/* Bytes of one line of the step trace (isph_state_trace), NUL included. */
#ifndef ISPH_TRACE_MAX
#define ISPH_TRACE_MAX 512
#endif
/* Arrays of the memory plan (isph_sim_plan, isph info): every array the
 * arena holds: a scene's 53 at most, and the AMG hierarchy's three per level
 * (but the finest's matrix and the coarsest's prolongation) and three more,
 * 31 at ISPH_AMG_MAX_LEVELS = 10. */
#ifndef ISPH_PLAN_MAX
#define ISPH_PLAN_MAX 96
#endif
/* Levels of the AMG preconditioner (solver.preconditioner = amg, src/amg.h)
 * at most, the finest included. */
#ifndef ISPH_AMG_MAX_LEVELS
#define ISPH_AMG_MAX_LEVELS 10
#endif
/* Rows up to which an AMG level is the coarsest, solved by its dense
 * Cholesky factor (n (n + 1) / 2 reals carved for this many rows). */
#ifndef ISPH_AMG_COARSEST
#define ISPH_AMG_COARSEST 64
#endif
/* The AMG carving's coarsening per level: each coarse level is carved for
 * 1 / ISPH_AMG_PLAN_RATIO of the rows above (half below 8 ISPH_AMG_COARSEST
 * rows); a set-up that coarsens less stops its hierarchy there. */
#ifndef ISPH_AMG_PLAN_RATIO
#define ISPH_AMG_PLAN_RATIO 5
#endif
/* --set options (and --until, --every, --steps) one isph command line takes. */
#ifndef ISPH_CLI_MAX_SETS
#define ISPH_CLI_MAX_SETS 64
#endif
/* Alignment of every array carved from the arena, in bytes (power of two).
 * The caller's buffer must be aligned to it; 8 suits malloc and static double
 * arrays on every supported target. */
#ifndef ISPH_ALIGN
#define ISPH_ALIGN 8
#endif

/* ---- threads (make THREADS=1 builds with OpenMP; src/par.h) ------------- */
/* Rows per chunk of a sum over particles or matrix rows: each chunk is
 * summed from 0 in index order and the chunks' sums are then added in chunk
 * order, in the serial build as on any number of threads, so every thread
 * count gives the serial build's bits. Changing it changes the bits of those
 * sums (CG's dot products) and with them the golden fingerprints. */
#ifndef ISPH_SUM_CHUNK
#define ISPH_SUM_CHUNK 512
#endif
/* Chunks one parallel region of a threaded build sums at a time (a stack
 * array of this many partial sums; no bits depend on it). */
#ifndef ISPH_SUM_ROUND
#define ISPH_SUM_ROUND 64
#endif
/* Fewest rows a loop needs to run on the threads (shorter loops run on one:
 * starting the threads costs microseconds; no bits depend on it). */
#ifndef ISPH_THREAD_MIN_ROWS
#define ISPH_THREAD_MIN_ROWS 2048
#endif

/* ---- models compiled in (a scene pays at run time only for what it uses;
 *      these switches remove the code as well, for the smallest targets) ---- */
#ifndef ISPH_WITH_MULTIFLUID
#define ISPH_WITH_MULTIFLUID 1 /* concentration transport, density from C */
#endif
#ifndef ISPH_WITH_POROUS
#define ISPH_WITH_POROUS 1 /* porosity field, Darcy-Forchheimer drag */
#endif
#ifndef ISPH_WITH_SPS
#define ISPH_WITH_SPS 1 /* Smagorinsky sub-particle-scale turbulence */
#endif

/* ---- sanity checks (lwip_sanity_check style, at compile time) ------------ */
/* A check of C99 constant expressions at file scope: a negative array size
 * stops the build (tables held to the size of their enumeration, say). */
#define ISPH_STATIC_ASSERT(cond, name) typedef char isph_static_assert_##name[(cond) ? 1 : -1]

#if ISPH_REAL_FLOAT != 0 && ISPH_REAL_FLOAT != 1
#error "ISPH_REAL_FLOAT must be 0 (double) or 1 (float)"
#endif
#if ISPH_MAX_PARTICLES < 1 || ISPH_MAX_PARTICLES > 100000000
#error "ISPH_MAX_PARTICLES must be in [1, 1e8] (indices are int)"
#endif
#if ISPH_NEIGHBOURS_PER_PARTICLE < 0 || ISPH_WALL_NEIGHBOURS_PER_PARTICLE < 0 || ISPH_NEIGHBOURS_HEADROOM < 0
#error "ISPH_NEIGHBOURS_PER_PARTICLE and ISPH_WALL_NEIGHBOURS_PER_PARTICLE must be >= 0 (0: automatic), ISPH_NEIGHBOURS_HEADROOM >= 0"
#endif
#if ISPH_MAX_CELLS < 9
#error "ISPH_MAX_CELLS must be at least 9 (a 3 x 3 cell block)"
#endif
#if (ISPH_ALIGN & (ISPH_ALIGN - 1)) != 0 || ISPH_ALIGN < 4
#error "ISPH_ALIGN must be a power of two, at least 4"
#endif
#if ISPH_CASE_MAX_LINE < 32 || ISPH_MSG_MAX < 64 || ISPH_PATH_MAX < 16
#error "ISPH_CASE_MAX_LINE >= 32, ISPH_MSG_MAX >= 64 and ISPH_PATH_MAX >= 16 are required"
#endif
#if ISPH_MAX_RECTS < 1 || ISPH_MAX_PROBES < 0
#error "ISPH_MAX_RECTS >= 1 and ISPH_MAX_PROBES >= 0 are required"
#endif
#if ISPH_MAX_FRAMES < 1 || ISPH_RUN_REPORTED < 1 || ISPH_CLI_MAX_SETS < 3
#error "ISPH_MAX_FRAMES >= 1, ISPH_RUN_REPORTED >= 1 and ISPH_CLI_MAX_SETS >= 3 are required"
#endif
#if ISPH_RUN_PATH_MAX < 64 || ISPH_RUN_NAME_MAX < 24 || ISPH_RUN_LINE_MAX < 256
#error "ISPH_RUN_PATH_MAX >= 64, ISPH_RUN_NAME_MAX >= 24 (frame_NNNNNNNN.vtp) and ISPH_RUN_LINE_MAX >= 256 are required"
#endif
#if ISPH_AMG_MAX_LEVELS < 1 || ISPH_AMG_MAX_LEVELS > 10 || ISPH_AMG_COARSEST < 1 || ISPH_AMG_PLAN_RATIO < 2
#error "ISPH_AMG_MAX_LEVELS in [1, 10] (src/amg_carve.c names ten levels), ISPH_AMG_COARSEST >= 1 and ISPH_AMG_PLAN_RATIO >= 2 are required"
#endif
#if ISPH_SUM_CHUNK < 1 || ISPH_SUM_ROUND < 1 || ISPH_SUM_CHUNK * ISPH_SUM_ROUND > 1000000000 || ISPH_THREAD_MIN_ROWS < 0
#error "ISPH_SUM_CHUNK >= 1, ISPH_SUM_ROUND >= 1 (their product at most 1e9, an int) and ISPH_THREAD_MIN_ROWS >= 0 are required"
#endif
#if ISPH_PNG_MAX_SIDE < 16 || ISPH_PNG_MAX_SIDE > 16384 || ISPH_WRITER_BUF < 256
#error "ISPH_PNG_MAX_SIDE in [16, 16384] and ISPH_WRITER_BUF >= 256 are required"
#endif

#endif
