/* The canonical binary state image (isph/state.h): one encoder feeds a
 * sink, the byte count or the fingerprint hash, so the fingerprint is the
 * hash of the file; and the reader, which checks the image against the
 * case before it stores anything (its decoder: imagedec.c). */
#include "isph/state.h"

#include <string.h>

#include "hash.h"
#include "imagedec.h"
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

static isph_status check_head(const isph_dec *d, const isph_head *h, const isph_sim *s, isph_error *err) {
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
static isph_status check_kinds(isph_dec *d, const isph_sim *s, isph_error *err) {
  int i;
  for (i = 0; i < s->n; i++) {
    unsigned char k;
    isph_dec_take(d, &k, 1);
    if (k != s->kind[i])
      return isph_error_at(err, ISPH_E_INPUT, d->name, 0,
                           "particle %d is of kind %u in the state but %u in the case: restart with the "
                           "case that wrote it",
                           i, (unsigned)k, (unsigned)s->kind[i]);
  }
  return ISPH_OK;
}

/* Step, time, dt and CG count: checked before anything is stored. */
static isph_status read_scalars(isph_dec *d, isph_sim *s, isph_error *err) {
  uint64_t step = isph_dec_get_u64(d), cg_total;
  double t = isph_dec_get_f64(d);
  isph_real dt = isph_dec_get_real(d);
  cg_total = isph_dec_get_u64(d);
  s->stats.n_out = (long)isph_dec_get_u64(d);
  s->stats.mass_out = isph_dec_get_f64(d);
  s->stats.energy_out = isph_dec_get_f64(d);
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

static isph_status read_body(isph_dec *d, isph_sim *s, isph_error *err) {
  isph_status st = read_scalars(d, s, err);
  if (st) return st;
  isph_dec_get_reals(d, s->x, s->n);
  isph_dec_get_reals(d, s->y, s->n);
  isph_dec_get_reals(d, s->u, s->n);
  isph_dec_get_reals(d, s->v, s->n);
  isph_dec_get_reals(d, s->p, s->n);
  isph_dec_get_reals(d, s->rho, s->n);
  isph_dec_get_reals(d, s->m, s->n);
  st = check_kinds(d, s, err);
  if (st) return st;
  isph_dec_take(d, s->surface, (size_t)s->n);
  isph_dec_get_reals(d, s->ax, s->n_fluid);
  isph_dec_get_reals(d, s->ay, s->n_fluid);
  isph_dec_get_reals(d, s->gpx, s->n_fluid);
  isph_dec_get_reals(d, s->gpy, s->n_fluid);
  if (carried(s) & ISPH_STATE_SCALAR) isph_dec_get_reals(d, s->c, s->n);
  if (carried(s) & ISPH_STATE_SPS) {
    isph_dec_get_reals(d, s->nut, s->n_fluid);
    isph_dec_get_reals(d, s->tau, 3 * s->n_fluid);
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
  isph_dec d;
  isph_head h;
  isph_status st = isph_dec_open_checked(&d, name, &h, err);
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
