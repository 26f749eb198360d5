/* The state image's decoder (imagedec.h) and the check of a state file on
 * its own, without its case (isph_state_verify: isph check FRAME.bin). */
#include "imagedec.h"

#include <string.h>

#include "hash.h"
#include "isph/state.h"
#include "simdata.h"

void isph_dec_take(isph_dec *d, unsigned char *b, size_t n) {
  size_t got = 0;
  while (got < n && !d->short_read) {
    long r = isph_port_source_read(&d->src, b + got, n - got);
    if (r <= 0) d->short_read = 1;
    else got += (size_t)r;
  }
  if (d->short_read) memset(b + got, 0, n - got);
}

static uint32_t le32(const unsigned char *b) {
  return (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
}

static uint64_t le64(const unsigned char *b) { return le32(b) | (uint64_t)le32(b + 4) << 32; }

uint32_t isph_dec_get_u32(isph_dec *d) {
  unsigned char b[4];
  isph_dec_take(d, b, 4);
  return le32(b);
}

uint64_t isph_dec_get_u64(isph_dec *d) {
  uint64_t lo = isph_dec_get_u32(d);
  return lo | (uint64_t)isph_dec_get_u32(d) << 32;
}

double isph_dec_get_f64(isph_dec *d) {
  uint64_t bits = isph_dec_get_u64(d);
  double v;
  memcpy(&v, &bits, 8);
  return v;
}

float isph_dec_get_f32(isph_dec *d) {
  uint32_t bits = isph_dec_get_u32(d);
  float v;
  memcpy(&v, &bits, 4);
  return v;
}

isph_real isph_dec_get_real(isph_dec *d) {
#if ISPH_REAL_FLOAT
  return isph_dec_get_f32(d);
#else
  return isph_dec_get_f64(d);
#endif
}

void isph_dec_get_reals(isph_dec *d, isph_real *v, int n) {
  int i;
  for (i = 0; i < n; i++) v[i] = isph_dec_get_real(d);
}

static isph_status open_state(isph_dec *d, const char *name, isph_error *err) {
  const char *why;
  d->name = name;
  d->short_read = 0;
  if (isph_port_source_open(&d->src, name) == 0) return ISPH_OK;
  why = isph_port_error_text();
  return isph_error_at(err, ISPH_E_INPUT, name, 0, "cannot open the state file%s%s", why[0] ? ": " : "", why);
}

/* The header's fields; the magic and the version checked (nothing else can
 * be read without them). */
static isph_status read_head(isph_dec *d, isph_head *h, isph_error *err) {
  unsigned char magic[8];
  isph_dec_take(d, magic, 8);
  if (d->short_read || memcmp(magic, "ISPHSTAT", 8) != 0)
    return isph_error_at(err, ISPH_E_INPUT, d->name, 0, "not an isph state file (no ISPHSTAT header)");
  h->version = isph_dec_get_u32(d);
  h->rb = isph_dec_get_u32(d);
  h->n = isph_dec_get_u32(d);
  h->nf = isph_dec_get_u32(d);
  h->mask = isph_dec_get_u32(d);
  if (h->version != ISPH_STATE_VERSION)
    return isph_error_at(err, ISPH_E_INPUT, d->name, 0, "state version %lu, this isph reads %lu",
                         (unsigned long)h->version, (unsigned long)ISPH_STATE_VERSION);
  if (d->short_read) return isph_error_at(err, ISPH_E_INPUT, d->name, 0, "the state file is truncated");
  if ((h->rb != 4 && h->rb != 8) || h->nf > h->n || h->n > ISPH_MAX_PARTICLES || h->mask > 3)
    return isph_error_at(err, ISPH_E_INPUT, d->name, 0,
                         "header out of range: %lu-byte reals, %lu particles (%lu fluid), models %lu (a damaged "
                         "state file?)",
                         (unsigned long)h->rb, (unsigned long)h->n, (unsigned long)h->nf, (unsigned long)h->mask);
  return ISPH_OK;
}

/* Bytes of the file the header describes (the layout of state.h). */
uint64_t isph_dec_file_bytes(const isph_head *h) {
  uint64_t n = h->n, nf = h->nf, rb = h->rb, reals = 7 * n + 4 * nf;
  if (h->mask & ISPH_STATE_SCALAR) reals += n;
  if (h->mask & ISPH_STATE_SPS) reals += 4 * nf;
  return ISPH_IMAGE_HEAD_BYTES + 8 + 8 + rb + 8 + 3 * 8 + reals * rb + 2 * n + 8;
}

/* The checksum: every byte but the last 8 hashed, against those 8; and the
 * length against the header's. The header was read from d already. */
static isph_status check_sum(isph_dec *d, const isph_head *h, isph_error *err) {
  unsigned char buf[8 + 1024], head_bytes[ISPH_IMAGE_HEAD_BYTES];
  uint64_t hash, total = ISPH_IMAGE_HEAD_BYTES, want = isph_dec_file_bytes(h);
  size_t keep = 0; /* bytes at the front of buf not hashed yet (the last 8 seen) */
  long r;
  memcpy(head_bytes, "ISPHSTAT", 8);
  {
    const uint32_t f[5] = {h->version, h->rb, h->n, h->nf, h->mask};
    int k, b;
    for (k = 0; k < 5; k++)
      for (b = 0; b < 4; b++) head_bytes[8 + 4 * k + b] = (unsigned char)(f[k] >> (8 * b));
  }
  hash = isph_hash_bytes(ISPH_HASH_INIT, head_bytes, ISPH_IMAGE_HEAD_BYTES);
  while ((r = isph_port_source_read(&d->src, buf + keep, sizeof buf - keep)) > 0) {
    size_t have = keep + (size_t)r;
    total += (uint64_t)r;
    if (have > 8) {
      hash = isph_hash_bytes(hash, buf, have - 8);
      memmove(buf, buf + have - 8, 8);
      keep = 8;
    } else {
      keep = have;
    }
  }
  if (r < 0) return isph_error_at(err, ISPH_E_INPUT, d->name, 0, "the state file cannot be read: %s",
                                  isph_port_error_text());
  if (total < want)
    return isph_error_at(err, ISPH_E_INPUT, d->name, 0,
                         "the state file is truncated: %llu bytes of the %llu its header describes",
                         (unsigned long long)total, (unsigned long long)want);
  if (total > want)
    return isph_error_at(err, ISPH_E_INPUT, d->name, 0,
                         "the state file is longer than the %llu bytes its header describes (%llu)",
                         (unsigned long long)want, (unsigned long long)total);
  if (le64(buf) != hash)
    return isph_error_at(err, ISPH_E_INPUT, d->name, 0,
                         "checksum mismatch: the file's bytes hash to %016llx, its trailer says %016llx: the file "
                         "is damaged (restart from another frame)",
                         (unsigned long long)hash, (unsigned long long)le64(buf));
  return ISPH_OK;
}

/* Open, read the header, check the length and the checksum, and reopen
 * positioned after the header: the file is whole and as written. */
isph_status isph_dec_open_checked(isph_dec *d, const char *name, isph_head *h, isph_error *err) {
  isph_status st = open_state(d, name, err);
  if (st) return st;
  st = read_head(d, h, err);
  if (!st) st = check_sum(d, h, err);
  isph_port_source_close(&d->src);
  if (st) return st;
  st = open_state(d, name, err);
  if (!st) st = read_head(d, h, err);
  if (st && d->src.handle) isph_port_source_close(&d->src);
  return st;
}

/* ---- a state file on its own (isph check FRAME.bin) ------------------------------ */

/* The next real of the file's precision, as a double. */
static double get_any(isph_dec *d, uint32_t rb) {
  return rb == 4 ? (double)isph_dec_get_f32(d) : isph_dec_get_f64(d);
}

/* n reals of the array `what`, each finite (and > 0 with positive). */
static isph_status verify_reals(isph_dec *d, const isph_head *h, uint32_t n, const char *what, int positive,
                                isph_error *err) {
  uint32_t i;
  for (i = 0; i < n; i++) {
    double v = get_any(d, h->rb);
    if (!(v - v == 0) || (positive && !(v > 0)))
      return isph_error_at(err, ISPH_E_INPUT, d->name, 0, "particle %lu: %s %g is %s: the state is damaged",
                           (unsigned long)i, what, v, v - v == 0 ? "not positive" : "not finite");
  }
  return ISPH_OK;
}

/* Kinds: fluid first, walls after; surface flags 0/1. */
static isph_status verify_bytes(isph_dec *d, const isph_head *h, isph_error *err) {
  uint32_t i;
  for (i = 0; i < h->n; i++) {
    unsigned char k;
    isph_dec_take(d, &k, 1);
    if ((i < h->nf) != (k == ISPH_KIND_FLUID) || k > ISPH_KIND_DUMMY)
      return isph_error_at(err, ISPH_E_INPUT, d->name, 0,
                           "particle %lu is of kind %u, but the first %lu particles are fluid (0) and the others "
                           "walls (1, 2): the state is damaged",
                           (unsigned long)i, (unsigned)k, (unsigned long)h->nf);
  }
  for (i = 0; i < h->n; i++) {
    unsigned char f;
    isph_dec_take(d, &f, 1);
    if (f > 1)
      return isph_error_at(err, ISPH_E_INPUT, d->name, 0, "surface flag of particle %lu is %u (0 or 1 expected)",
                           (unsigned long)i, (unsigned)f);
  }
  return ISPH_OK;
}

static isph_status verify_body(isph_dec *d, const isph_head *h, isph_state_info *info, isph_error *err) {
  static const char *const per_particle[] = {"x", "y", "u", "v", "pressure", "density", "mass"};
  static const char *const per_fluid[] = {"acceleration x", "acceleration y", "pressure gradient x",
                                          "pressure gradient y"};
  isph_status st = ISPH_OK;
  int k;
  info->step = (long)isph_dec_get_u64(d);
  info->t = isph_dec_get_f64(d);
  info->dt = get_any(d, h->rb);
  info->cg_iterations = (long)isph_dec_get_u64(d);
  info->n_out = (long)isph_dec_get_u64(d);
  info->mass_out = isph_dec_get_f64(d);
  info->energy_out = isph_dec_get_f64(d);
  if (!(info->t >= 0) || !(info->t - info->t == 0) || !(info->dt >= 0) || !(info->dt - info->dt == 0))
    return isph_error_at(err, ISPH_E_INPUT, d->name, 0, "time %g s or time step %g s is negative or not finite",
                         info->t, info->dt);
  if (info->n_out < 0 || !(info->mass_out >= 0) || !(info->mass_out - info->mass_out == 0) ||
      !(info->energy_out - info->energy_out == 0))
    return isph_error_at(err, ISPH_E_INPUT, d->name, 0,
                         "%ld particles taken out, of mass %g kg/m and energy %g J/m: negative or not finite",
                         info->n_out, info->mass_out, info->energy_out);
  for (k = 0; !st && k < 7; k++) st = verify_reals(d, h, h->n, per_particle[k], k >= 5, err);
  if (!st) st = verify_bytes(d, h, err);
  for (k = 0; !st && k < 4; k++) st = verify_reals(d, h, h->nf, per_fluid[k], 0, err);
  if (!st && (h->mask & ISPH_STATE_SCALAR)) st = verify_reals(d, h, h->n, "concentration", 0, err);
  if (!st && (h->mask & ISPH_STATE_SPS)) st = verify_reals(d, h, h->nf, "SPS eddy viscosity", 0, err);
  if (!st && (h->mask & ISPH_STATE_SPS)) st = verify_reals(d, h, 3 * h->nf, "SPS stress", 0, err);
  if (!st) info->checksum = isph_dec_get_u64(d);
  return st;
}

isph_status isph_state_verify(const char *name, isph_state_info *info, isph_error *err) {
  isph_dec d;
  isph_head h;
  isph_status st;
  if (!name || !info) return isph_error_set(err, ISPH_E_ARG, "isph_state_verify: NULL name or info");
  memset(info, 0, sizeof *info);
  st = isph_dec_open_checked(&d, name, &h, err);
  if (st) return st;
  info->version = h.version;
  info->real_bytes = h.rb;
  info->n = (int)h.n;
  info->n_fluid = (int)h.nf;
  info->models = h.mask;
  info->bytes = isph_dec_file_bytes(&h);
  st = verify_body(&d, &h, info, err);
  isph_port_source_close(&d.src);
  return st;
}
