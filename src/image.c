/* The canonical binary state image (isph/state.h): one encoder feeds a
 * sink, the byte count or the fingerprint hash, so the fingerprint is the
 * hash of the file; and the reader, which checks the image against the
 * case before it stores anything. */
#include "isph/state.h"

#include <string.h>

#include "hash.h"
#include "simdata.h"
#include "writer.h"

typedef struct enc {
  isph_state_put put; /* or NULL: count and hash only */
  void *ctx;
  uint64_t hash;
  uint64_t count;
} enc;

static void emit(enc *e, const unsigned char *b, size_t n) {
  if (e->put) e->put(e->ctx, b, n);
  e->hash = isph_hash_bytes(e->hash, b, n);
  e->count += n;
}

static void put_u32(enc *e, uint32_t v) {
  unsigned char b[4];
  int k;
  for (k = 0; k < 4; k++) b[k] = (unsigned char)(v >> (8 * k));
  emit(e, b, 4);
}

static void put_u64(enc *e, uint64_t v) {
  unsigned char b[8];
  int k;
  for (k = 0; k < 8; k++) b[k] = (unsigned char)(v >> (8 * k));
  emit(e, b, 8);
}

static void put_f64(enc *e, double v) {
  uint64_t bits;
  memcpy(&bits, &v, 8);
  put_u64(e, bits);
}

static void put_real(enc *e, isph_real v) {
#if ISPH_REAL_FLOAT
  uint32_t bits;
  memcpy(&bits, &v, 4);
  put_u32(e, bits);
#else
  put_f64(e, v);
#endif
}

static void put_reals(enc *e, const isph_real *v, int n) {
  int i;
  for (i = 0; i < n; i++) put_real(e, v[i]);
}

/* The models whose arrays the state carries (state.h). */
static uint32_t carried(const isph_sim *s) {
  return (s->with_c ? ISPH_STATE_SCALAR : 0u) | (s->with_sps ? ISPH_STATE_SPS : 0u);
}

static void encode(enc *e, const isph_sim *s) {
  emit(e, (const unsigned char *)"ISPHSTAT", 8);
  put_u32(e, ISPH_STATE_VERSION);
  put_u32(e, (uint32_t)sizeof(isph_real));
  put_u32(e, (uint32_t)s->n);
  put_u32(e, (uint32_t)s->n_fluid);
  put_u32(e, carried(s));
  put_u64(e, (uint64_t)s->step);
  put_f64(e, s->t);
  put_real(e, s->dt);
  put_u64(e, (uint64_t)s->stats.cg_iterations_total);
  put_u64(e, (uint64_t)s->stats.n_out);
  put_f64(e, s->stats.mass_out);
  put_f64(e, s->stats.energy_out);
  put_reals(e, s->x, s->n);
  put_reals(e, s->y, s->n);
  put_reals(e, s->u, s->n);
  put_reals(e, s->v, s->n);
  put_reals(e, s->p, s->n);
  put_reals(e, s->rho, s->n);
  put_reals(e, s->m, s->n);
  emit(e, s->kind, (size_t)s->n);
  emit(e, s->surface, (size_t)s->n);
  put_reals(e, s->ax, s->n_fluid);
  put_reals(e, s->ay, s->n_fluid);
  put_reals(e, s->gpx, s->n_fluid);
  put_reals(e, s->gpy, s->n_fluid);
  if (carried(s) & ISPH_STATE_SCALAR) put_reals(e, s->c, s->n);
  if (carried(s) & ISPH_STATE_SPS) {
    put_reals(e, s->nut, s->n_fluid);
    put_reals(e, s->tau, 3 * s->n_fluid);
  }
}

/* The checksum: the hash of every byte before it, i.e. the fingerprint. */
static void put_trailer(enc *e) {
  unsigned char b[8];
  int k;
  for (k = 0; k < 8; k++) b[k] = (unsigned char)(e->hash >> (8 * k));
  if (e->put) e->put(e->ctx, b, 8);
  e->count += 8;
}

uint64_t isph_state_bytes(const isph_sim *s) {
  enc e = {NULL, NULL, ISPH_HASH_INIT, 0};
  encode(&e, s);
  put_trailer(&e);
  return e.count;
}

uint64_t isph_state_fingerprint(const isph_sim *s) {
  enc e = {NULL, NULL, ISPH_HASH_INIT, 0};
  encode(&e, s);
  return e.hash;
}

void isph_state_encode(const isph_sim *s, isph_state_put put, void *ctx) {
  enc e;
  e.put = put;
  e.ctx = ctx;
  e.hash = ISPH_HASH_INIT;
  e.count = 0;
  encode(&e, s);
  put_trailer(&e);
}

static void to_writer(void *w, const void *bytes, size_t n) { isph_writer_bytes((isph_writer *)w, bytes, n); }

isph_status isph_state_write(const isph_sim *s, const char *name, isph_error *err) {
  isph_writer w;
  isph_status st = isph_writer_open(&w, name, err);
  if (st) return st;
  isph_state_encode(s, to_writer, &w);
  return isph_writer_close(&w, err);
}

/* ---- reading ------------------------------------------------------------ */

#define HEAD_BYTES 28 /* magic, version, real bytes, n, n_fluid, models */

typedef struct dec {
  isph_source src;
  const char *name;
  int short_read;
} dec;

/* What the header says. */
typedef struct head {
  uint32_t version, rb, n, nf, mask;
} head;

static void take(dec *d, unsigned char *b, size_t n) {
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

static uint32_t get_u32(dec *d) {
  unsigned char b[4];
  take(d, b, 4);
  return le32(b);
}

static uint64_t get_u64(dec *d) {
  uint64_t lo = get_u32(d);
  return lo | (uint64_t)get_u32(d) << 32;
}

static double get_f64(dec *d) {
  uint64_t bits = get_u64(d);
  double v;
  memcpy(&v, &bits, 8);
  return v;
}

static float get_f32(dec *d) {
  uint32_t bits = get_u32(d);
  float v;
  memcpy(&v, &bits, 4);
  return v;
}

static isph_real get_real(dec *d) {
#if ISPH_REAL_FLOAT
  return get_f32(d);
#else
  return get_f64(d);
#endif
}

static void get_reals(dec *d, isph_real *v, int n) {
  int i;
  for (i = 0; i < n; i++) v[i] = get_real(d);
}

static isph_status open_state(dec *d, const char *name, isph_error *err) {
  const char *why;
  d->name = name;
  d->short_read = 0;
  if (isph_port_source_open(&d->src, name) == 0) return ISPH_OK;
  why = isph_port_error_text();
  return isph_error_at(err, ISPH_E_INPUT, name, 0, "cannot open the state file%s%s", why[0] ? ": " : "", why);
}

/* The header's fields; the magic and the version checked (nothing else can
 * be read without them). */
static isph_status read_head(dec *d, head *h, isph_error *err) {
  unsigned char magic[8];
  take(d, magic, 8);
  if (d->short_read || memcmp(magic, "ISPHSTAT", 8) != 0)
    return isph_error_at(err, ISPH_E_INPUT, d->name, 0, "not an isph state file (no ISPHSTAT header)");
  h->version = get_u32(d);
  h->rb = get_u32(d);
  h->n = get_u32(d);
  h->nf = get_u32(d);
  h->mask = get_u32(d);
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
static uint64_t file_bytes(const head *h) {
  uint64_t n = h->n, nf = h->nf, rb = h->rb, reals = 7 * n + 4 * nf;
  if (h->mask & ISPH_STATE_SCALAR) reals += n;
  if (h->mask & ISPH_STATE_SPS) reals += 4 * nf;
  return HEAD_BYTES + 8 + 8 + rb + 8 + 3 * 8 + reals * rb + 2 * n + 8;
}

/* The checksum: every byte but the last 8 hashed, against those 8; and the
 * length against the header's. The header was read from d already. */
static isph_status check_sum(dec *d, const head *h, isph_error *err) {
  unsigned char buf[8 + 1024], head_bytes[HEAD_BYTES];
  uint64_t hash, total = HEAD_BYTES, want = file_bytes(h);
  size_t keep = 0; /* bytes at the front of buf not hashed yet (the last 8 seen) */
  long r;
  memcpy(head_bytes, "ISPHSTAT", 8);
  {
    const uint32_t f[5] = {h->version, h->rb, h->n, h->nf, h->mask};
    int k, b;
    for (k = 0; k < 5; k++)
      for (b = 0; b < 4; b++) head_bytes[8 + 4 * k + b] = (unsigned char)(f[k] >> (8 * b));
  }
  hash = isph_hash_bytes(ISPH_HASH_INIT, head_bytes, HEAD_BYTES);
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
static isph_status open_checked(dec *d, const char *name, head *h, isph_error *err) {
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

static isph_status check_head(const dec *d, const head *h, const isph_sim *s, isph_error *err) {
  if (h->rb != sizeof(isph_real))
    return isph_error_at(err, ISPH_E_INPUT, d->name, 0,
                         "state written with %lu-byte reals, this build uses %s (rebuild with FLOAT=%d)",
                         (unsigned long)h->rb, ISPH_REAL_NAME, h->rb == 4 ? 1 : 0);
  /* particles taken out (spray.c) leave fewer fluid particles than the case lays out, never other walls */
  if (h->nf > h->n || h->n - h->nf != (uint32_t)(s->n - s->n_fluid) || h->nf > (uint32_t)s->n_fluid)
    return isph_error_at(err, ISPH_E_INPUT, d->name, 0,
                         "state holds %lu particles (%lu fluid), the case lays out %d (%d fluid): "
                         "restart with the case that wrote it",
                         (unsigned long)h->n, (unsigned long)h->nf, s->n, s->n_fluid);
  if (h->mask != carried(s))
    return isph_error_at(err, ISPH_E_INPUT, d->name, 0,
                         "state carries the model arrays %lu (1 concentration, 2 SPS), the case uses %lu: "
                         "restart with the case that wrote it",
                         (unsigned long)h->mask, (unsigned long)carried(s));
  return ISPH_OK;
}

/* The kinds are the case's layout (isph_sim_init put them in s): a state
 * with other kinds comes from another case with the same counts. */
static isph_status check_kinds(dec *d, const isph_sim *s, isph_error *err) {
  int i;
  for (i = 0; i < s->n; i++) {
    unsigned char k;
    take(d, &k, 1);
    if (k != s->kind[i])
      return isph_error_at(err, ISPH_E_INPUT, d->name, 0,
                           "particle %d is of kind %u in the state but %u in the case: restart with the "
                           "case that wrote it",
                           i, (unsigned)k, (unsigned)s->kind[i]);
  }
  return ISPH_OK;
}

/* Step, time, dt and CG count: checked before anything is stored. */
static isph_status read_scalars(dec *d, isph_sim *s, isph_error *err) {
  uint64_t step = get_u64(d), cg_total;
  double t = get_f64(d);
  isph_real dt = get_real(d);
  cg_total = get_u64(d);
  s->stats.n_out = (long)get_u64(d);
  s->stats.mass_out = get_f64(d);
  s->stats.energy_out = get_f64(d);
  if (step > (uint64_t)2000000000 || cg_total > (uint64_t)0x7fffffff || s->stats.n_out < 0 ||
      !(s->stats.mass_out >= 0) || !isph_finite(s->stats.mass_out) || !isph_finite(s->stats.energy_out))
    return isph_error_at(err, ISPH_E_INPUT, d->name, 0,
                         "step %llu or CG iteration count %llu out of range (a damaged state file?)",
                         (unsigned long long)step, (unsigned long long)cg_total);
  if (!(t >= 0) || !isph_finite(t) || !(dt >= 0) || !isph_finite(dt))
    return isph_error_at(err, ISPH_E_INPUT, d->name, 0,
                         "time %g s or time step %g s is negative or not finite (a damaged state file?)", t,
                         (double)dt);
  s->step = (long)step;
  s->t = t;
  s->dt = dt;
  s->stats.cg_iterations_total = (long)cg_total;
  return ISPH_OK;
}

static isph_status read_body(dec *d, isph_sim *s, isph_error *err) {
  isph_status st = read_scalars(d, s, err);
  if (st) return st;
  get_reals(d, s->x, s->n);
  get_reals(d, s->y, s->n);
  get_reals(d, s->u, s->n);
  get_reals(d, s->v, s->n);
  get_reals(d, s->p, s->n);
  get_reals(d, s->rho, s->n);
  get_reals(d, s->m, s->n);
  st = check_kinds(d, s, err);
  if (st) return st;
  take(d, s->surface, (size_t)s->n);
  get_reals(d, s->ax, s->n_fluid);
  get_reals(d, s->ay, s->n_fluid);
  get_reals(d, s->gpx, s->n_fluid);
  get_reals(d, s->gpy, s->n_fluid);
  if (carried(s) & ISPH_STATE_SCALAR) get_reals(d, s->c, s->n);
  if (carried(s) & ISPH_STATE_SPS) {
    get_reals(d, s->nut, s->n_fluid);
    get_reals(d, s->tau, 3 * s->n_fluid);
  }
  if (d->short_read) return isph_error_at(err, ISPH_E_INPUT, d->name, 0, "the state file is truncated");
  return ISPH_OK;
}

/* ---- the values of a state: what a run can continue from ------------------------ */

/* The first of n values that is not finite (or, with positive, not > 0), or -1. */
static int first_bad(const isph_real *v, int n, int positive) {
  int i;
  for (i = 0; i < n; i++)
    if (!isph_finite(v[i]) || (positive && !(v[i] > 0))) return i;
  return -1;
}

/* Every value finite, masses and densities positive, surface flags 0/1,
 * every particle inside the domain: a damaged or hand-edited state that
 * passed the checksum (or frame_failed.bin of a run without a copy of the
 * last good state, which holds the failing step's values) is refused before
 * a step starts from it. */
static isph_status validate(const char *name, const isph_sim *s, isph_error *err) {
  static const char *const what[] = {"x", "y", "u", "v", "pressure", "density", "mass", "acceleration x",
                                     "acceleration y", "pressure gradient x", "pressure gradient y",
                                     "concentration", "SPS eddy viscosity"};
  const isph_real *arrays[13] = {s->x,  s->y,  s->u,   s->v,   s->p,   s->rho, s->m,
                                 s->ax, s->ay, s->gpx, s->gpy, s->c,   s->nut};
  int counts[13], k, i;
  for (k = 0; k < 13; k++) counts[k] = k < 7 || k == 11 ? s->n : s->n_fluid;
  for (k = 0; k < 13; k++) {
    if (!arrays[k]) continue;
    i = first_bad(arrays[k], counts[k], k == 5 || k == 6);
    if (i >= 0)
      return isph_error_at(err, ISPH_E_INPUT, name, 0,
                           "particle %d (%s): %s %g is %s: the state is damaged (restart from another frame)", i,
                           isph_kind_name(s->kind[i]), what[k], (double)arrays[k][i],
                           isph_finite(arrays[k][i]) ? "not positive" : "not finite");
  }
  if (s->tau && (i = first_bad(s->tau, 3 * s->n_fluid, 0)) >= 0)
    return isph_error_at(err, ISPH_E_INPUT, name, 0, "particle %d: an SPS stress is not finite: the state is damaged",
                         i / 3);
  for (i = 0; i < s->n; i++)
    if (s->surface[i] > 1)
      return isph_error_at(err, ISPH_E_INPUT, name, 0, "surface flag of particle %d is %u (0 or 1 expected)", i,
                           (unsigned)s->surface[i]);
  i = isph_grid_first_outside(&s->grid, s->n, s->x, s->y);
  if (i >= 0)
    return isph_error_at(err, ISPH_E_INPUT, name, 0,
                         "particle %d (%s) is at (%g, %g) m, outside the domain [%g, %g] x [%g, %g] m: the state "
                         "is damaged or of another case",
                         i, isph_kind_name(s->kind[i]), (double)s->x[i], (double)s->y[i], (double)s->grid.lo[0],
                         (double)s->grid.hi[0], (double)s->grid.lo[1], (double)s->grid.hi[1]);
  return ISPH_OK;
}

/* A state with nf < s->n_fluid fluid particles (some were taken out): the
 * case's walls move down to follow its fluid block, as spray.c moves them. */
static void fit_fluid_block(isph_sim *s, int nf) {
  int nw = s->n - s->n_fluid;
  memmove(s->kind + nf, s->kind + s->n_fluid, (size_t)nw);
  s->n_fluid = nf;
  s->n = nf + nw;
}

isph_status isph_state_read(isph_sim *s, const char *name, isph_error *err) {
  dec d;
  head h;
  isph_status st = open_checked(&d, name, &h, err);
  if (st) return st;
  st = check_head(&d, &h, s, err);
  if (!st) {
    fit_fluid_block(s, (int)h.nf);
    st = read_body(&d, s, err);
  }
  isph_port_source_close(&d.src);
  if (!st) st = validate(name, s, err);
  return st;
}

/* ---- a state file on its own (isph check FRAME.bin) ------------------------------ */

/* The next real of the file's precision, as a double. */
static double get_any(dec *d, uint32_t rb) { return rb == 4 ? (double)get_f32(d) : get_f64(d); }

/* n reals of the array `what`, each finite (and > 0 with positive). */
static isph_status verify_reals(dec *d, const head *h, uint32_t n, const char *what, int positive,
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
static isph_status verify_bytes(dec *d, const head *h, isph_error *err) {
  uint32_t i;
  for (i = 0; i < h->n; i++) {
    unsigned char k;
    take(d, &k, 1);
    if ((i < h->nf) != (k == ISPH_KIND_FLUID) || k > ISPH_KIND_DUMMY)
      return isph_error_at(err, ISPH_E_INPUT, d->name, 0,
                           "particle %lu is of kind %u, but the first %lu particles are fluid (0) and the others "
                           "walls (1, 2): the state is damaged",
                           (unsigned long)i, (unsigned)k, (unsigned long)h->nf);
  }
  for (i = 0; i < h->n; i++) {
    unsigned char f;
    take(d, &f, 1);
    if (f > 1)
      return isph_error_at(err, ISPH_E_INPUT, d->name, 0, "surface flag of particle %lu is %u (0 or 1 expected)",
                           (unsigned long)i, (unsigned)f);
  }
  return ISPH_OK;
}

static isph_status verify_body(dec *d, const head *h, isph_state_info *info, isph_error *err) {
  static const char *const per_particle[] = {"x", "y", "u", "v", "pressure", "density", "mass"};
  static const char *const per_fluid[] = {"acceleration x", "acceleration y", "pressure gradient x",
                                          "pressure gradient y"};
  isph_status st = ISPH_OK;
  int k;
  info->step = (long)get_u64(d);
  info->t = get_f64(d);
  info->dt = get_any(d, h->rb);
  info->cg_iterations = (long)get_u64(d);
  info->n_out = (long)get_u64(d);
  info->mass_out = get_f64(d);
  info->energy_out = get_f64(d);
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
  if (!st) info->checksum = get_u64(d);
  return st;
}

isph_status isph_state_verify(const char *name, isph_state_info *info, isph_error *err) {
  dec d;
  head h;
  isph_status st;
  if (!name || !info) return isph_error_set(err, ISPH_E_ARG, "isph_state_verify: NULL name or info");
  memset(info, 0, sizeof *info);
  st = open_checked(&d, name, &h, err);
  if (st) return st;
  info->version = h.version;
  info->real_bytes = h.rb;
  info->n = (int)h.n;
  info->n_fluid = (int)h.nf;
  info->models = h.mask;
  info->bytes = file_bytes(&h);
  st = verify_body(&d, &h, info, err);
  isph_port_source_close(&d.src);
  return st;
}
