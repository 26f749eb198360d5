/* The scene of a case laid out as particles (scene.h): the lattice of
 * spacing dx, the fluid and wall kinds, the wall depths, the masses, the
 * initial concentration and the initial velocity. */
#include "scene.h"

#include "porosity.h"

/* Lattice point (i, j) of the scene: cell centres of a grid of spacing dx
 * anchored at the domain's lower-left corner, so that rectangles whose edges
 * lie on multiples of dx fit without gaps or overlaps. */
static void lattice_point(const isph_params *p, int i, int j, isph_real *x, isph_real *y) {
  *x = p->domain[0] + ((isph_real)i + ISPH_R(0.5)) * p->dx;
  *y = p->domain[1] + ((isph_real)j + ISPH_R(0.5)) * p->dx;
}

static int in_rect(const isph_real r[4], isph_real x, isph_real y) {
  return x > r[0] && x < r[2] && y > r[1] && y < r[3];
}

static int in_any(const isph_real (*r)[4], int n, isph_real x, isph_real y) {
  int k;
  for (k = 0; k < n; k++)
    if (in_rect(r[k], x, y)) return 1;
  return 0;
}

static int in_any_disc(const isph_params *p, isph_real x, isph_real y) {
  int k;
  for (k = 0; k < p->n_disc; k++) {
    isph_real dx = x - p->disc[k][0], dy = y - p->disc[k][1];
    if (dx * dx + dy * dy < p->disc[k][2] * p->disc[k][2]) return 1;
  }
  return 0;
}

/* What a lattice point holds. */
typedef enum point { EMPTY, FLUID, WALL } point;

/* Walls win over fluid where rectangles overlap. */
static point classify(const isph_params *p, int i, int j) {
  isph_real x, y;
  if (i < 0 || j < 0) return EMPTY;
  lattice_point(p, i, j, &x, &y);
  if (x >= p->domain[2] || y >= p->domain[3]) return EMPTY;
  if (in_any((const isph_real(*)[4])p->wall, p->n_wall, x, y)) return WALL;
  if (in_any((const isph_real(*)[4])p->fluid, p->n_fluid, x, y) || in_any_disc(p, x, y)) return FLUID;
  return EMPTY;
}

/* Lattice points per axis, clamped before the conversion to int (a domain of
 * more than 1e9 spacings is refused by isph_params_check, and then by
 * isph_sim_count's particle bound). */
static int axis_points(isph_real length, isph_real dx) {
  double n = (double)(length / dx) + 0.5;
  return n > 1e9 ? 1000000000 : n < 0 ? 0 : (int)n;
}

static void lattice_size(const isph_params *p, int *nx, int *ny) {
  *nx = axis_points(p->domain[2] - p->domain[0], p->dx);
  *ny = axis_points(p->domain[3] - p->domain[1], p->dx);
}

isph_status isph_sim_count(const isph_params *prm, int *n_fluid, int *n_wall, isph_error *err) {
  int nx, ny, i, j;
  double total;
  lattice_size(prm, &nx, &ny);
  if ((double)nx * (double)ny > 4.0 * ISPH_MAX_PARTICLES + 1e6)
    return isph_error_set(err, ISPH_E_CAPACITY,
                          "particle pool full: the domain holds %.0f lattice points at dx = %g m "
                          "(ISPH_MAX_PARTICLES=%d; use a larger dx or a smaller domain)",
                          (double)nx * ny, (double)prm->dx, ISPH_MAX_PARTICLES);
  *n_fluid = *n_wall = 0;
  for (j = 0; j < ny; j++)
    for (i = 0; i < nx; i++) {
      point c = classify(prm, i, j);
      if (c == FLUID) ++*n_fluid;
      else if (c == WALL) ++*n_wall;
    }
  total = (double)*n_fluid + *n_wall;
  if (total > ISPH_MAX_PARTICLES)
    return isph_error_set(err, ISPH_E_CAPACITY,
                          "particle pool full: need %.0f > ISPH_MAX_PARTICLES=%d (rebuild with "
                          "-DISPH_MAX_PARTICLES=... or use a larger dx)",
                          total, ISPH_MAX_PARTICLES);
  return ISPH_OK;
}

/* The lattice indices whose points may lie in [lo, hi] on an axis from
 * origin o: a margin of one point each side (in_rect decides). */
static void index_range(isph_real o, isph_real lo, isph_real hi, isph_real dx, double *i0, double *i1) {
  *i0 = (double)((lo - o) / dx) - 1.5;
  *i1 = (double)((hi - o) / dx) + 0.5;
  if (*i0 < 0) *i0 = 0;
}

static int in_region(const isph_params *p, int k, isph_real x, isph_real y) {
  if (k < p->n_fluid) return in_rect(p->fluid[k], x, y);
  k -= p->n_fluid;
  return (x - p->disc[k][0]) * (x - p->disc[k][0]) + (y - p->disc[k][1]) * (y - p->disc[k][1]) <
         p->disc[k][2] * p->disc[k][2];
}

int isph_scene_region_empty(const isph_params *p, int k, isph_scene_empty *why) {
  isph_real box[4];
  double i0, i1, j0, j1;
  int nx, ny, i, j;
  if (k < p->n_fluid) {
    box[0] = p->fluid[k][0], box[1] = p->fluid[k][1], box[2] = p->fluid[k][2], box[3] = p->fluid[k][3];
  } else {
    const isph_real *d = p->disc[k - p->n_fluid];
    box[0] = d[0] - d[2], box[1] = d[1] - d[2], box[2] = d[0] + d[2], box[3] = d[1] + d[2];
  }
  why->points = why->walled = why->outside = 0;
  index_range(p->domain[0], box[0], box[2], p->dx, &i0, &i1);
  index_range(p->domain[1], box[1], box[3], p->dx, &j0, &j1);
  if (!((i1 - i0 + 1) * (j1 - j0 + 1) <= 4.0 * ISPH_MAX_PARTICLES + 1e6)) return 0; /* too large to count */
  lattice_size(p, &nx, &ny);
  for (j = (int)j0; j <= (int)j1; j++)
    for (i = (int)i0; i <= (int)i1; i++) {
      isph_real x, y;
      lattice_point(p, i, j, &x, &y);
      if (!in_region(p, k, x, y)) continue;
      why->points++;
      if (i >= nx || j >= ny || x >= p->domain[2] || y >= p->domain[3]) why->outside++;
      else if (in_any((const isph_real(*)[4])p->wall, p->n_wall, x, y)) why->walled++;
      else return 0; /* a fluid particle */
    }
  return 1;
}

/* cos(2 pi t) from + - * / only (no libm: same bits everywhere): reduce t to
 * [-1/2, 1/2], then to |2 pi t| <= pi/2 by symmetry, then a Taylor series to
 * degree 20 (error < 1e-17 on [0, pi/2]). Used for initial fields only. */
static double cos_2pi(double t) {
  double r, x2, term, sum, sign = 1;
  int k;
  t = t - (double)(long)t;
  if (t > 0.5) t -= 1;
  if (t < -0.5) t += 1;
  if (t < 0) t = -t;            /* cos is even */
  if (t > 0.25) {                /* cos(pi - a) = -cos(a) */
    t = 0.5 - t;
    sign = -1;
  }
  r = 2 * 3.14159265358979323846 * t;
  x2 = r * r;
  term = 1;
  sum = 1;
  for (k = 1; k <= 10; k++) {
    term *= -x2 / (double)((2 * k - 1) * (2 * k));
    sum += term;
  }
  return sign * sum;
}

static double sin_2pi(double t) { return cos_2pi(t - 0.25); }

/* Pure strain about the centre of disc.1, radius R: u = -A (x - xc),
 * v = A (y - yc), A = U / R: the start of Monaghan's (1994) elliptic drop. */
static void init_strain(isph_sim *s) {
  const isph_params *p = &s->prm;
  isph_real A = p->init_speed / p->disc[0][2];
  int i;
  for (i = 0; i < s->n_fluid; i++) {
    s->u[i] = -A * (s->x[i] - p->disc[0][0]);
    s->v[i] = A * (s->y[i] - p->disc[0][1]);
  }
}

/* Taylor-Green vortex of period L = domain width (Taylor & Green 1937):
 * u = -U cos(2 pi x/L) sin(2 pi y/L), v = U sin(2 pi x/L) cos(2 pi y/L). */
static void init_flow(isph_sim *s) {
  const isph_params *p = &s->prm;
  double L = (double)(p->domain[2] - p->domain[0]), U = (double)p->init_speed;
  int i;
  if (p->init_flow == ISPH_INIT_STRAIN) init_strain(s);
  if (p->init_flow != ISPH_INIT_TAYLOR_GREEN) return;
  for (i = 0; i < s->n_fluid; i++) {
    double X = ((double)s->x[i] - p->domain[0]) / L, Y = ((double)s->y[i] - p->domain[1]) / L;
    s->u[i] = (isph_real)(-U * cos_2pi(X) * sin_2pi(Y));
    s->v[i] = (isph_real)(U * sin_2pi(X) * cos_2pi(Y));
  }
}

static int wall_kind(const isph_params *p, int i, int j) {
  int di, dj;
  for (dj = -1; dj <= 1; dj++)
    for (di = -1; di <= 1; di++)
      if (classify(p, i + di, j + dj) == FLUID) return ISPH_KIND_WALL;
  return ISPH_KIND_DUMMY;
}

/* Lattice point (i, j) is open: inside the domain and not in a wall. */
static int open_point(const isph_params *p, int i, int j) {
  int nx, ny;
  lattice_size(p, &nx, &ny);
  return i >= 0 && j >= 0 && i < nx && j < ny && classify(p, i, j) != WALL;
}

/* Distance from wall point (i, j) to the face of the solid that borders open
 * space: the nearest open lattice point within 6 spacings, less half a
 * spacing (Morris, Fox & Zhu 1997 need it for the no-slip velocity). */
static isph_real wall_depth(const isph_params *p, int i, int j) {
  isph_real best2 = 1e30;
  int di, dj;
  for (dj = -6; dj <= 6; dj++)
    for (di = -6; di <= 6; di++) {
      isph_real r2 = (isph_real)(di * di + dj * dj);
      if (r2 < best2 && open_point(p, i + di, j + dj)) best2 = r2;
    }
  if (best2 > 1e29) return 6 * p->dx;
  return (isph_sqrt(best2) - ISPH_R(0.5)) * p->dx;
}

/* ---- initial concentration ----------------------------------------------- */

static int fluid_at(const isph_params *p, isph_real x, isph_real y) {
  return in_any((const isph_real(*)[4])p->fluid, p->n_fluid, x, y) &&
         !in_any((const isph_real(*)[4])p->wall, p->n_wall, x, y);
}

/* C = 3 s^2 - 2 s^3 of s = 1/2 + d / w, d the signed distance to the region's
 * edge (positive inside), clamped to [0, 1]: a C1 ramp of width w centred on
 * the edge (a polynomial in place of erf, which the core does not call). */
static isph_real ramp(isph_real d, isph_real w) {
  isph_real z = ISPH_R(0.5) + d / w;
  if (z <= 0) return 0;
  if (z >= 1) return 1;
  return z * z * (3 - 2 * z);
}

/* Signed distance from (x, y) to the edges of rectangle r that face other
 * fluid (an edge along a wall or the fluid's own boundary is no interface
 * and is not smoothed); a large value when no such edge is near. */
static isph_real interface_distance(const isph_params *p, const isph_real r[4], isph_real x, isph_real y) {
  isph_real out = p->dx / 2, cx = x < r[0] ? r[0] : x > r[2] ? r[2] : x, cy = y < r[1] ? r[1] : y > r[3] ? r[3] : y;
  isph_real d = ISPH_R(1e30);
  if (!in_rect(r, x, y)) /* outside: the distance to the nearest point of the rectangle, negative */
    return -isph_sqrt((x - cx) * (x - cx) + (y - cy) * (y - cy));
  if (fluid_at(p, r[0] - out, y) && x - r[0] < d) d = x - r[0];
  if (fluid_at(p, r[2] + out, y) && r[2] - x < d) d = r[2] - x;
  if (fluid_at(p, x, r[1] - out) && y - r[1] < d) d = y - r[1];
  if (fluid_at(p, x, r[3] + out) && r[3] - y < d) d = r[3] - y;
  return d;
}

/* C at t = 0: 1 inside the scalar.N regions, 0 outside, or the ramp of width
 * scalar.width across their interfaces (a diffuse interface of miscible
 * fluids; a sharp step puts the density jump between two particle rows, and
 * the pairs that straddle it off-centre force a tank at rest,
 * tests/measured/two_fluids.md). The largest value over the regions. */
static isph_real initial_c(const isph_params *p, isph_real x, isph_real y) {
  isph_real c = 0;
  int k;
  for (k = 0; k < p->n_scalar; k++) {
    isph_real ck;
    if (p->scalar_width <= 0) ck = in_rect(p->scalar[k], x, y) ? 1 : 0;
    else ck = ramp(interface_distance(p, p->scalar[k], x, y), p->scalar_width);
    if (ck > c) c = ck;
  }
  return c;
}

static void lay_out(isph_sim *s) {
  const isph_params *p = &s->prm;
  int nx, ny, i, j, k, kf = 0, kw = s->n_fluid;
  isph_real mass = p->rho * p->dx * p->dx;
  lattice_size(p, &nx, &ny);
  for (j = 0; j < ny; j++)
    for (i = 0; i < nx; i++) {
      point c = classify(p, i, j);
      if (c == EMPTY) continue;
      k = c == FLUID ? kf++ : kw++;
      lattice_point(p, i, j, &s->x[k], &s->y[k]);
      s->kind[k] = (unsigned char)(c == FLUID ? ISPH_KIND_FLUID : wall_kind(p, i, j));
      if (c == WALL) s->depth[k - s->n_fluid] = wall_depth(p, i, j);
      s->rho[k] = p->rho;
      s->m[k] = mass;
      if (s->c && c == FLUID) {
        isph_real ck = initial_c(p, s->x[k], s->y[k]);
        if (ck > 0) { /* rho = rho_1 + (rho_2 - rho_1) C, mass fixed from here on (tests/measured/two_fluids.md) */
          s->c[k] = ck;
          s->rho[k] = ck == 1 ? p->scalar_rho : p->rho + (p->scalar_rho - p->rho) * ck;
          s->m[k] = s->rho[k] * p->dx * p->dx;
        }
      }
      /* inside a porous zone the lattice cell holds fluid in its pores only:
       * m = eta rho dx^2, so that V = m / (eta rho) = dx^2 (the paper's varying representative volume) */
      if (s->eta && c == FLUID) s->m[k] *= isph_porosity_at(p, s->kern.h, s->x[k], s->y[k], NULL);
    }
  if (s->eta) isph_porosity_fill(p, s->kern.h, s->n, s->n_fluid, s->x, s->y, s->eta);
  for (k = 0; s->dfac && k < s->n_fluid; k++) s->dfac[k] = 1;
  for (k = 0; k < s->n_fluid; k++) s->mass0 += (double)s->m[k];
}

void isph_scene_lay_out(isph_sim *s) {
  lay_out(s);
  init_flow(s);
}
