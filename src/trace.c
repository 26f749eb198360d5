/* The step trace (isph/state.h): one line of per-array hashes of the state,
 * so that two builds whose fingerprints differ can be diffed to the first
 * step and array where their bits part (port/bare/tracediff.awk). The board
 * (src/cli/board/main.c) and the host (tests/tools/trace.c) print it. */
#include "isph/state.h"

#include <string.h>

#include "hash.h"
#include "port.h"
#include "simdata.h"

static size_t put(char *line, size_t n, size_t at, const char *fmt, ...) {
  va_list ap;
  int k;
  if (at >= n) return at;
  va_start(ap, fmt);
  k = isph_port_vformat(line + at, n - at, fmt, ap);
  va_end(ap);
  return k < 0 ? n : at + (size_t)k;
}

static size_t hash(char *line, size_t n, size_t at, const char *name, uint64_t h) {
  return put(line, n, at, " %s %08lx%08lx", name, (unsigned long)(h >> 32), (unsigned long)(h & 0xFFFFFFFFu));
}

void isph_state_trace(const isph_sim *s, char *line, size_t n) {
  const size_t np = (size_t)s->n, nf = (size_t)s->n_fluid;
  const uint64_t h0 = ISPH_HASH_INIT;
  uint64_t tbits;
  size_t at;
  if (n == 0) return;
  memcpy(&tbits, &s->t, sizeof tbits);
  at = put(line, n, 0, "trace %ld", s->step);
  at = hash(line, n, at, "t", isph_hash_u64(h0, tbits));
  at = hash(line, n, at, "dt", isph_hash_reals(h0, &s->dt, 1));
  at = hash(line, n, at, "x", isph_hash_reals(h0, s->x, np));
  at = hash(line, n, at, "y", isph_hash_reals(h0, s->y, np));
  at = hash(line, n, at, "u", isph_hash_reals(h0, s->u, np));
  at = hash(line, n, at, "v", isph_hash_reals(h0, s->v, np));
  at = hash(line, n, at, "p", isph_hash_reals(h0, s->p, np));
  at = hash(line, n, at, "rho", isph_hash_reals(h0, s->rho, np));
  at = hash(line, n, at, "ax", isph_hash_reals(h0, s->ax, nf));
  at = hash(line, n, at, "ay", isph_hash_reals(h0, s->ay, nf));
  at = hash(line, n, at, "gpx", isph_hash_reals(h0, s->gpx, nf));
  at = hash(line, n, at, "gpy", isph_hash_reals(h0, s->gpy, nf));
  hash(line, n, at, "surface", isph_hash_bytes(h0, s->surface, np));
}

/* The bytes before the checksum (the last 8). */
uint64_t isph_state_image_hash(const void *image, size_t n) {
  return isph_hash_bytes(ISPH_HASH_INIT, image, n >= 8 ? n - 8 : 0);
}
