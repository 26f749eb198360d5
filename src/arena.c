/* The arena: one caller-supplied buffer carved into aligned, zeroed arrays. */
#include "arena.h"

#include <stdint.h>
#include <string.h>

size_t isph_arena_round(size_t bytes) {
  return (bytes + (size_t)(ISPH_ALIGN - 1)) & ~(size_t)(ISPH_ALIGN - 1);
}

isph_status isph_arena_init(isph_arena *a, void *buf, size_t bytes, isph_error *err) {
  a->base = (unsigned char *)buf;
  a->capacity = buf ? bytes : 0;
  a->used = 0;
  a->group = 0;
  a->sized = ISPH_SIZED_FIXED;
  a->records = NULL;
  a->max_records = a->nrecords = 0;
  if (buf && ((uintptr_t)buf & (uintptr_t)(ISPH_ALIGN - 1)) != 0)
    return isph_error_set(err, ISPH_E_ARG, "arena buffer is not aligned to ISPH_ALIGN=%d bytes",
                          ISPH_ALIGN);
  return ISPH_OK;
}

isph_status isph_arena_take(isph_arena *a, void **out, size_t count, size_t size, const char *what,
                            const char *key, isph_error *err) {
  size_t bytes, rounded;
  *out = NULL;
  if (size != 0 && count > ((size_t)-1 - ISPH_ALIGN) / size)
    return isph_error_set(err, ISPH_E_CAPACITY, "arena: %s of %lu x %lu bytes overflows size_t (%s)",
                          what, (unsigned long)count, (unsigned long)size, key);
  bytes = count * size;
  rounded = isph_arena_round(bytes);
  if (rounded > (size_t)-1 - a->used)
    return isph_error_set(err, ISPH_E_CAPACITY, "arena: %s takes the total past the size_t range (%s)", what,
                          key);
  if (a->records && a->nrecords == a->max_records)
    return isph_error_set(err, ISPH_E_CAPACITY, "arena ledger full at %s: %d pieces recorded (ISPH_PLAN_MAX)",
                          what, a->nrecords);
  if (a->base) {
    if (rounded > a->capacity - a->used)
      return isph_error_set(err, ISPH_E_CAPACITY,
                            "arena full carving %s: need %lu more bytes, %lu of %lu left (%s; size the "
                            "buffer with isph_sim_bytes)",
                            what, (unsigned long)rounded, (unsigned long)(a->capacity - a->used),
                            (unsigned long)a->capacity, key);
    *out = a->base + a->used;
    memset(*out, 0, rounded);
  }
  a->used += rounded;
  if (a->records) {
    isph_arena_record *r = &a->records[a->nrecords++];
    r->what = what;
    r->bytes = rounded;
    r->group = a->group;
    r->sized = a->sized;
  }
  return ISPH_OK;
}
