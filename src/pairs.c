/* Pair cache and geometry of one step (README "One time step", stage 4):
 * grad_i W_ij, F_ij = r_ij . grad_i W_ij / (r_ij^2 + 0.01 h^2), the kernel sum
 * phi_i = sum_j V_j W_ij, the position divergence div r_i =
 * -sum_j V_j r_ij . grad_i W_ij (d = 2 inside; a free-surface particle where
 * it is below solver.fs_threshold, 1.5 in 2D as Lee et al. 2008 and Lind et
 * al. 2012), the kernel-gradient correction L_i = [sum_j V_j grad_i W_ij (x)
 * (r_j - r_i)]^-1 (Bonet & Lok 1999), and the wall sums below.
 *
 * Wall neighbours w of a fluid particle i carry the ghost pressure
 *   P_w = P_i + rho_i q_i . (r_w - r_i),
 *   q_i = (u*_i . n_i) n_i / dt + (I - n_i n_i) (grad P)_i^prev / rho_i,
 * the pressure continued into the wall with the gradient the fluid has there:
 * its normal part is the projection's Neumann condition dP/dn = (rho/dt) u*.n
 * (the corrected velocity has no normal part at the wall), its tangential part
 * is the fluid's own pressure gradient of the previous step (known, so the
 * matrix stays symmetric; at the first step (u* - u)/dt stands for it). n_i is
 * the direction of the wall seen from i, S_i / |S_i|. At rest q = g and P_w is
 * the hydrostatic continuation, also along a vertical wall; a drop sliding
 * down a wall at P = 0 sees no ghost gradient along the wall and falls. Taking
 * all of u* instead would hold it up. P_w is linear in q_i, so three sums over
 * the walls of each particle, taken here, carry every wall term of the PPE
 * (ppe.c) and of the pressure gradient (pgrad.c): H_i, G_i and S_i (sim.h).
 * Walls add no unknowns and no matrix entries. */
#include "par.h"
#include "physics.h"

/* Laplacian factor F_ij = c (r_ij . grad_i W_ij) / (r_ij^2 + eps^2) with
 * eps^2 = 0.01 h^2 (Morris et al. 1997; PySPH LaminarViscosity) and c the
 * lattice normalisation sim.lap_scale (sim.c: full_lattice_divr). */
#define EPS2_FACTOR ISPH_R(0.01)

typedef struct row_sums {
  isph_real phi, divr, hx, hy, gxx, gxy, gyx, gyy, sx, sy;
  isph_real bxx, bxy, byx, byy; /* sum over fluid j of V_j grad W (x) (r_j - r_i) */
} row_sums;

/* L = B^-1 for the kernel-gradient correction (Bonet & Lok 1999), B over the
 * fluid neighbours (pgrad.c says why). B is dimensionless (I on a full
 * support). Where B is near singular (neighbours on a line, or none), L = 0
 * marks it and the plain difference form with the wall ghosts is used. */
static void invert(isph_real *L, const row_sums *a) {
  isph_real det = a->bxx * a->byy - a->bxy * a->byx;
  isph_real scale = a->bxx * a->bxx + a->bxy * a->bxy + a->byx * a->byx + a->byy * a->byy;
  if (!(det > ISPH_R(0.01) * scale)) {
    L[0] = L[1] = L[2] = L[3] = 0;
    return;
  }
  L[0] = a->byy / det;
  L[1] = -a->bxy / det;
  L[2] = -a->byx / det;
  L[3] = a->bxx / det;
}

static void wall_terms(row_sums *a, isph_real vj, isph_real lf, isph_real gx, isph_real gy, isph_real dx,
                       isph_real dy) {
  isph_real rx = -dx, ry = -dy; /* r_w - r_i */
  a->hx -= 2 * vj * lf * rx;
  a->hy -= 2 * vj * lf * ry;
  a->gxx += vj * gx * rx;
  a->gxy += vj * gx * ry;
  a->gyx += vj * gy * rx;
  a->gyy += vj * gy * ry;
  a->sx += vj * gx;
  a->sy += vj * gy;
}

static void store(isph_sim *s, int i, const row_sums *a) {
  s->phi[i] = a->phi;
  s->divr[i] = a->divr;
  if (s->gw) { /* the compact projection's wall ghosts (the exact one has wall unknowns: sim.c) */
    s->hwx[i] = a->hx;
    s->hwy[i] = a->hy;
    s->gw[4 * i] = a->gxx;
    s->gw[4 * i + 1] = a->gxy;
    s->gw[4 * i + 2] = a->gyx;
    s->gw[4 * i + 3] = a->gyy;
  }
  s->swx[i] = a->sx;
  s->swy[i] = a->sy;
  s->surface[i] = (unsigned char)(a->divr < s->prm.fs_threshold);
  if (s->kgc) invert(s->kgc + 4 * i, a);
}

static void row(isph_sim *s, int i, isph_real eps2, isph_real rmax2) {
  const isph_grid *g = &s->grid;
  row_sums a = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  long k;
  for (k = g->row[i]; k < g->row[i + 1]; k++) {
    int j = g->col[k];
    isph_real dx, dy, r2, r, f, vj, gx, gy, lf;
    isph_grid_delta(g, s->x[i], s->y[i], s->x[j], s->y[j], &dx, &dy);
    r2 = dx * dx + dy * dy;
    vj = isph_sim_volume(s, j);
    if (j == i || r2 >= rmax2) {
      s->pgx[k] = s->pgy[k] = s->plf[k] = 0;
      if (j == i) a.phi += vj * isph_kernel_w(&s->kern, 0);
      continue;
    }
    r = isph_sqrt(r2);
    f = isph_kernel_f(&s->kern, r);
    gx = f * dx;
    gy = f * dy;
    lf = s->lap_scale * f * r2 / (r2 + eps2);
    s->pgx[k] = gx;
    s->pgy[k] = gy;
    s->plf[k] = lf;
    a.phi += vj * isph_kernel_w(&s->kern, r);
    a.divr -= vj * f * r2;
    if (j >= s->n_fluid) {
      wall_terms(&a, vj, lf, gx, gy, dx, dy);
      continue;
    }
    a.bxx -= vj * gx * dx; /* fluid only; r_j - r_i = -(dx, dy) */
    a.bxy -= vj * gx * dy;
    a.byx -= vj * gy * dx;
    a.byy -= vj * gy * dy;
  }
  store(s, i, &a);
}

void isph_pairs_wall_gradient(const isph_sim *s, int i, isph_real dt, isph_real *qx, isph_real *qy) {
  isph_real sx = s->swx[i], sy = s->swy[i], s2 = sx * sx + sy * sy, un, tx, ty, tn;
  if (!(s2 > 0)) {
    *qx = *qy = 0;
    return;
  }
  if (s->step > 0) {
    tx = s->gpx[i] / s->rho[i];
    ty = s->gpy[i] / s->rho[i];
  } else {
    tx = (s->us[i] - s->u[i]) / dt;
    ty = (s->vs[i] - s->v[i]) / dt;
  }
  un = (s->us[i] * sx + s->vs[i] * sy) / (s2 * dt);
  if (ISPH_SIM_POROUS(s)) un /= isph_sim_mobility(s, i); /* u^{n+1} = u** - dt mu grad P / rho */
  tn = (tx * sx + ty * sy) / s2;
  *qx = un * sx + tx - tn * sx;
  *qy = un * sy + ty - tn * sy;
}

/* Implicit free surface (tests/measured/free_surface.md; ppe.c, pgrad.c): the
 * missing part of a truncated support is filled with virtual particles v
 * that carry the linear pressure vanishing on the surface,
 *   P_v = P_i (1 - (r_v - r_i).n_i / delta_i),
 * n_i the outward normal, delta_i the distance to the surface: half a
 * spacing beyond the outermost particle along n_i (the edge of its volume).
 * Their sums follow from the full lattice's, whose first moments vanish:
 *   PPE:      sum_v a_v (P_i - P_v) = P_i M_i / delta_i,
 *             M_i = sum_v a_v (r_v - r_i).n_i = -n_i . sum_j a_ij (r_j - r_i),
 *   gradient: sum_v V_v (P_v - P_i) grad W = -P_i (B_full - B_i) n_i / delta_i,
 * B_i = sum_j V_j grad_i W_ij (x) (r_j - r_i) over the present neighbours
 * (fluid and walls), B_full = (div r_full / 2) I = I / lap_scale, a_ij per
 * unit mobility (-2 V_j F_ij; the virtual ones take 1 / rho_i). A still tank
 * is then exactly hydrostatic with P = 0 dx/2 above its top row. Two simpler
 * completions were measured (tests/measured/free_surface.md): virtual particles at
 * P = 0 put the surface a spacing too high (the still tank drifted at 0.020
 * m/s), mirror images at -P_i are right only one spacing out (1.3e-3 m/s);
 * this one holds it at 1.0e-4 m/s.
 *
 * n_i is the normal of the surface line: the principal axis of least spread
 * of the completed particles around i (kernel-weighted, i itself included),
 * where they lie along a line (variance across < 1/4 of that along) within
 * 25 degrees of the support's deficit direction d_i = -sum_j V_j grad_i W_ij;
 * elsewhere (a jet's tip, a drop, a corner of the band) d_i itself. Between
 * the two, n_i turns from d_i to the line's normal with a weight that grows
 * from 0 at either limit to 1 for a straight line along d_i, so that n_i moves
 * continuously with the particles: switched at the limits, it jumped where a
 * disturbed surface crossed them, and each jump kicked the top row (the
 * virtual pressure's gradient turns with n_i). Those kicks did work: in the
 * free-surface lock exchange the kinetic energy reached 1.12 times the
 * buoyancy energy released by t = 7 s (0.92 with n continuous), the light
 * current's head ran along the surface at twice the lid case's speed (0.2 m/s
 * at most), and the dense front at Fr 0.452 against 0.423 (tests/validation/test_lock.c,
 * the energy budget). d_i
 * alone leans toward the side where the rows below are farther away: where
 * the second row of a still tank sagged by 0.1 mm it leaned 4e-4 rad, the
 * virtual particles then carried a surface tilted that way, the top row slid
 * down it (g n_x / 2) and sagged the row below further: the still tank's top
 * row converged on the middle at 2e-3 m/s by t = 2.5 s (1e-4 m/s at 1 s).
 * The line through the completed particles sees only the surface itself.
 * d_i is taken over the fluid and the walls below the surface: a wall whose
 * ghost pressure (the last gradient continued, pairs.c) is negative is air
 * for it. Counted, it tilted the normal of the particle in a wall's corner
 * by 16 degrees and pushed it off the wall. */
int isph_pairs_completes(const isph_sim *s, int i) {
  return s->fsv != NULL && s->divr[i] < s->prm.fs_implicit_limit;
}

typedef struct completion_sums {
  isph_real defx, defy;         /* d_i = -sum V_j grad W, walls above the surface left out */
  isph_real mx, my;             /* sum a_ij (r_j - r_i), a_ij = -2 V_j F_ij */
  isph_real pxx, pxy, pyx, pyy; /* B_i = sum V_j grad W (x) (r_j - r_i), fluid and walls */
  isph_real w, wx, wy;          /* completed fluid j and i: sum W_ij, sum W_ij (r_j - r_i) */
  isph_real wxx, wxy, wyy;      /* and sum W_ij (r_j - r_i) (x) (r_j - r_i) */
} completion_sums;

static void completion_walk(const isph_sim *s, int i, completion_sums *a) {
  const isph_grid *g = &s->grid;
  /* the last pressure gradient, for the walls' ghost pressures (hydrostatic at the start) */
  isph_real gpx = s->step > 0 ? s->gpx[i] : s->rho[i] * s->prm.gravity[0];
  isph_real gpy = s->step > 0 ? s->gpy[i] : s->rho[i] * s->prm.gravity[1];
  long k;
  if (s->step > 0 && ISPH_SIM_POROUS(s)) { /* there the reduced gradient grad P - rho g (ppe.c) */
    gpx += s->rho[i] * s->prm.gravity[0];
    gpy += s->rho[i] * s->prm.gravity[1];
  }
  a->w = isph_kernel_w(&s->kern, 0);
  for (k = g->row[i]; k < g->row[i + 1]; k++) {
    int j = g->col[k];
    isph_real dx, dy, vj = isph_sim_volume(s, j), gx = s->pgx[k], gy = s->pgy[k], lf = s->plf[k];
    if (j == i || (gx == 0 && gy == 0)) continue; /* outside the support (row() zeroed the pair) */
    isph_grid_delta(g, s->x[i], s->y[i], s->x[j], s->y[j], &dx, &dy);
    if (j < s->n_fluid || s->p[i] - gpx * dx - gpy * dy >= 0) {
      a->defx -= vj * gx;
      a->defy -= vj * gy;
    }
    a->mx += 2 * vj * lf * dx;
    a->my += 2 * vj * lf * dy;
    a->pxx -= vj * gx * dx;
    a->pxy -= vj * gx * dy;
    a->pyx -= vj * gy * dx;
    a->pyy -= vj * gy * dy;
    if (j < s->n_fluid && isph_pairs_completes(s, j)) {
      isph_real w = isph_kernel_w(&s->kern, isph_sqrt(dx * dx + dy * dy));
      a->w += w;
      a->wx += w * dx; /* the sign of r_j - r_i drops out of the spread */
      a->wy += w * dy;
      a->wxx += w * dx * dx;
      a->wxy += w * dx * dy;
      a->wyy += w * dy * dy;
    }
  }
}

/* n = the unit normal of the completed particles' line, if they lie along
 * one that is within 25 degrees (cos 0.9) of the unit deficit direction
 * d = (dirx, diry); else n = d; in between, d turned toward the line's normal
 * by w = (1 - spread / LINE_SPREAD) (|cos| - LINE_COS) / (1 - LINE_COS), spread
 * the ratio of the eigenvalues, cos the cosine of the line's normal with d. The
 * covariance C of their positions has eigenvalues c +- rad; the normal is the
 * eigenvector of c - rad. */
#define LINE_SPREAD ISPH_R(0.25) /* largest ratio of the spreads across and along a line */
#define LINE_COS ISPH_R(0.9)     /* smallest cosine of its normal with the deficit direction */

static void surface_normal(const completion_sums *a, isph_real dirx, isph_real diry, isph_real *nx, isph_real *ny) {
  isph_real mx = a->wx / a->w, my = a->wy / a->w;
  isph_real cxx = a->wxx / a->w - mx * mx, cxy = a->wxy / a->w - mx * my, cyy = a->wyy / a->w - my * my;
  isph_real c = (cxx + cyy) / 2, e = (cxx - cyy) / 2, rad = isph_sqrt(e * e + cxy * cxy), lo = c - rad;
  isph_real ux = cxy, uy = lo - cxx, vx = lo - cyy, vy = cxy, lo_max = LINE_SPREAD * (c + rad), len, cosine, w, bx, by;
  *nx = dirx;
  *ny = diry;
  if (!(lo < lo_max)) return; /* no line: a blob, or i alone (with one other: their chord) */
  if (ux * ux + uy * uy < vx * vx + vy * vy) {   /* the better conditioned of the two eigenvector forms */
    ux = vx;
    uy = vy;
  }
  len = isph_sqrt(ux * ux + uy * uy);
  if (!(len > 0)) return;
  cosine = (ux * dirx + uy * diry) / len;
  if (isph_fabs(cosine) < LINE_COS) return;
  if (cosine < 0) len = -len; /* the line's normal on d's side */
  w = (1 - lo / lo_max) * (isph_fabs(cosine) - LINE_COS) / (1 - LINE_COS);
  bx = dirx + w * (ux / len - dirx);
  by = diry + w * (uy / len - diry);
  len = isph_sqrt(bx * bx + by * by); /* at least cos(12.5 deg): d and the line normal are unit vectors within 25 degrees */
  *nx = bx / len;
  *ny = by / len;
}

/* A porous scene projects the reduced pressure, P - rho g . r (ppe.c), whose
 * pair step towards a virtual particle v is (P_v - P_i) - rho_i g.(r_v - r_i).
 * The pressure part is the completion above; the gravity part follows from
 * the same vanishing first moments of the full lattice:
 *   PPE:      sum_v a_v rho_i g.(r_i - r_v) = rho_i g . m_i,
 *             m_i = sum_j a_ij (r_j - r_i) over the present neighbours,
 *   gradient: sum_v V_v rho_i g.(r_v - r_i) grad W = rho_i (B_full - B_i) g.
 * Stored per unit density: g . m_i and (B_full - B_i) g. The still tank's
 * hydrostatic P then has zero reduced steps to its virtual particles too
 * (P_v = rho g (y_s - y_v)), and a lone drop (B_i = 0) falls with g. These
 * do not depend on the normal, so a particle without a deficit direction
 * gets them as well. */
static void virtual_gravity(isph_sim *s, int i, const completion_sums *a, isph_real bf) {
  const isph_real gx = s->prm.gravity[0], gy = s->prm.gravity[1];
  isph_real *f = s->fsg + 3 * i;
  f[0] = gx * a->mx + gy * a->my;
  f[1] = (bf - a->pxx) * gx - a->pxy * gy;
  f[2] = -a->pyx * gx + (bf - a->pyy) * gy;
}

static void virtual_sums(isph_sim *s, int i) {
  const isph_grid *g = &s->grid;
  completion_sums a = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  isph_real len, nx, ny, out = 0, delta, bf = 1 / s->lap_scale;
  isph_real *v = s->fsv + 3 * i;
  long k;
  v[0] = v[1] = v[2] = 0;
  if (s->fsg) s->fsg[3 * i] = s->fsg[3 * i + 1] = s->fsg[3 * i + 2] = 0;
  if (!isph_pairs_completes(s, i)) return;
  completion_walk(s, i, &a);
  if (s->fsg) virtual_gravity(s, i, &a, bf);
  len = isph_sqrt(a.defx * a.defx + a.defy * a.defy);
  if (!(len > 0)) return;
  surface_normal(&a, a.defx / len, a.defy / len, &nx, &ny);
  for (k = g->row[i]; k < g->row[i + 1]; k++) { /* the outermost fluid particle within dx/2 of the normal line */
    int j = g->col[k];
    isph_real dx, dy, along, across;
    if (j >= s->n_fluid || j == i) continue;
    isph_grid_delta(g, s->x[i], s->y[i], s->x[j], s->y[j], &dx, &dy);
    along = -(dx * nx + dy * ny);
    across = dx * ny - dy * nx;
    if (isph_fabs(across) < ISPH_R(0.75) * s->prm.dx && along > out) out = along;
  }
  delta = out + s->prm.dx / 2;
  v[0] = -(nx * a.mx + ny * a.my) / (s->rho[i] * delta);
  if (v[0] < 0) v[0] = 0;
  v[1] = ((bf - a.pxx) * nx - a.pxy * ny) / delta;
  v[2] = (-a.pyx * nx + (bf - a.pyy) * ny) / delta;
}

void isph_pairs_update(isph_sim *s) {
  isph_real h = s->kern.h, eps2 = EPS2_FACTOR * h * h, rmax2 = s->kern.support * s->kern.support;
  int i, ns = 0;
  ISPH_PARALLEL_FOR_COUNT(s->n_fluid, ns)
  for (i = 0; i < s->n_fluid; i++) {
    row(s, i, eps2, rmax2);
    ns += s->surface[i];
  }
  if (s->fsv) { /* after every row: the surface normal needs the neighbours' div r */
    ISPH_PARALLEL_FOR(s->n_fluid)
    for (i = 0; i < s->n_fluid; i++) virtual_sums(s, i);
  }
  s->stats.n_surface = ns;
}

/* div(u)_i = sum_j V_j (u_j - u_i) . grad_i W_ij over the fluid neighbours
 * j of row i (the pair cache of the step). Wall neighbours are left out:
 * in the PPE the wall enters through its Neumann condition (ppe.c) and the
 * diagnostic measures what the PPE drives to zero (diag.c). */
isph_real isph_pairs_divergence(const isph_sim *s, const isph_real *u, const isph_real *v, int i) {
  const isph_grid *g = &s->grid;
  isph_real d = 0;
  long k;
  for (k = g->row[i]; k < g->row[i + 1]; k++) {
    int j = g->col[k];
    isph_real vj;
    if (j >= s->n_fluid) continue;
    vj = isph_sim_volume(s, j);
    d += vj * ((u[j] - u[i]) * s->pgx[k] + (v[j] - v[i]) * s->pgy[k]);
  }
  return d;
}
