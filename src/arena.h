/* The arena: one caller-supplied buffer, carved into aligned arrays once at
 * set-up. The solver never allocates otherwise. An arena made with a NULL
 * buffer only counts, so the size query and the real carving run the same
 * code and the query is exact (CMSIS-DSP "instance" style: the caller owns
 * the memory). */
#ifndef ISPH_ARENA_H
#define ISPH_ARENA_H

#include <stddef.h>
#include "isph/status.h"

/* What a piece's size is proportional to (the ledger's split, isph info). */
typedef enum isph_arena_sizing {
  ISPH_SIZED_FIXED = 0, /* nothing: records, fixed tables */
  ISPH_SIZED_PARTICLES, /* the particles, fluid and wall */
  ISPH_SIZED_FLUID,     /* the fluid particles */
  ISPH_SIZED_WALLS,     /* the wall particles */
  ISPH_SIZED_CELLS,     /* the cells of the grid */
  ISPH_SIZED_POOL,      /* the neighbour pool's entries */
  ISPH_SIZED_PAIRS,     /* the pair cache's entries */
  ISPH_SIZED_COUNT
} isph_arena_sizing;

/* One piece carved, as the arena's ledger records it. */
typedef struct isph_arena_record {
  const char *what; /* the name given to isph_arena_take (a string that outlives the ledger) */
  size_t bytes;     /* rounded to ISPH_ALIGN */
  int group;        /* the arena's group when it was carved (the caller's tag: sim.c's model) */
  int sized;        /* the arena's sizing when it was carved (isph_arena_sizing) */
} isph_arena_record;

typedef struct isph_arena {
  unsigned char *base; /* caller's buffer, NULL for a counting arena */
  size_t capacity;     /* bytes in the buffer */
  size_t used;         /* bytes carved so far (each piece rounded up to ISPH_ALIGN) */
  int group;           /* recorded with the pieces carved from now on (0 after init) */
  int sized;           /* likewise, isph_arena_sizing (ISPH_SIZED_FIXED after init) */
  /* optional ledger (the memory plan of isph info): every piece carved, in
   * order, into records[0 .. max_records); NULL for none */
  isph_arena_record *records;
  int max_records, nrecords;
} isph_arena;

/* Bytes one piece of `bytes` takes in the arena (rounded up to ISPH_ALIGN). */
size_t isph_arena_round(size_t bytes);

/* Start an arena on buf (aligned to ISPH_ALIGN) of `bytes` bytes. With buf
 * NULL the arena counts only. Fails with ISPH_E_ARG on a misaligned buffer. */
isph_status isph_arena_init(isph_arena *a, void *buf, size_t bytes, isph_error *err);

/* Carve count * size bytes, zero-filled. `what` names the pool and `key` the
 * macro or case key that sizes it, for the message when the buffer is too
 * small. In a counting arena *out is set to NULL and only `used` grows.
 * Overflow of count * size is caught, and a full ledger is ISPH_E_CAPACITY
 * (ISPH_PLAN_MAX). */
isph_status isph_arena_take(isph_arena *a, void **out, size_t count, size_t size, const char *what,
                            const char *key, isph_error *err);

#endif
