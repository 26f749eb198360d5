/* The exact projection (solver.projection = exact): the pressure Poisson
 * equation is built from the divergence D and the pressure gradient G
 * themselves, G the adjoint of D, so that one projection removes exactly the
 * part of u* that G p can remove and never adds kinetic energy.
 *
 * Divergence (difference form; walls at rest, u_w = 0), for every fluid
 * particle and every wall particle with a fluid neighbour:
 *   D_r(u) = c sum_k V_k (u_k - u_r) . grad_r W_rk
 * Pressure gradient, its adjoint G = -M^-1 D^T V (summation by parts):
 *   (G p)_i = (c / rho_i) sum_k V_k (p_i + p_k) grad_i W_ik      (fluid i)
 * a sum form: pairwise antisymmetric, so it conserves linear momentum. c is
 * sim.lap_scale, which makes both exact for linear fields on the initial
 * lattice. Wall particles carry pressures of their own (unknowns with
 * divergence rows), so no wall pressure is extrapolated and the pair stays
 * adjoint at the walls.
 *
 * With u = u* - dt G p and D u = 0 the pressure solves
 *   K p = -V D u* / dt,   K = -V D G = (V D) M^-1 (V D)^T   (symmetric, >= 0),
 * and the step's change of KE + PE (gravity in u*) is
 *   dE = dt^2 <p, V (L - D G) p> - dt^2 / 2 sum m |G p - g|^2
 * for a Laplacian L; with L = D G exactly it can only fall. K is applied
 * without being stored (two passes over the pairs), in a CG preconditioned
 * as solver.preconditioner says (projection_pc.c: by default one AMG
 * V-cycle on the compact Laplacian that K + eps A approximates, about 40
 * iterations per step at any size; Jacobi's count grows like sqrt(N)).
 * The preconditioner changes the iterates within the tolerance, never the
 * operator. A compact Laplacian
 * eps A (ppe.c's form, over the same unknowns, zero flux to the particles
 * that are not unknowns) is added: K + eps A is definite (K alone leaves the
 * checkerboard modes of a lattice undetermined) and, being larger than K,
 * keeps dE <= 0 for any eps >= 0 (solver.stabilisation; 0.05). The
 * implicit free surface's virtual neighbours (pairs.c) enter eps A only, as a
 * diagonal: they too only add to the operator. Left out on purpose, because
 * each would add energy: a volume-relaxation source (ppe.c has one), and a
 * hydrostatic continuation of the pressure into the deep walls (it made
 * +0.56 J/m in one step of the dam break's plunging breaker).
 *
 * Measured (tests/measured/energy.md): a projection never raised the kinetic energy of
 * 1000 random fields (tests/unit/test_projection.c); the dam break with walls
 * at 1.2 m runs to T = 12 with KE + PE rising at most 0.08 % of its available
 * energy above its running minimum and no particle lost; the Buchner tank's
 * P1 plateau is 12.4 % over the measured one with its case's Jacobi CG
 * (9.6 % with AMG: the impact is sensitive to differences below the CG
 * tolerance; tests/validation/test_impact.c; the compact projection's was
 * 33 % under it).
 * Its weakness is a tank at rest: a smooth near-bed circulation grows to
 * 5e-2 m/s in cases/hydrostatic.case within 0.2 s (the compact projection
 * holds it at 1e-4 m/s), so the default stays compact and the violent cases
 * choose this one. */
#include <string.h>

#include "physics.h"

/* Is row r an unknown? Fluid particles with at least
 * solver.min_fluid_neighbours fluid neighbours (fewer: a drop, at P = 0 as
 * in ppe.c), walls with a fluid neighbour (walls without one meet no fluid
 * row). */
static void mark_unknowns(isph_sim *s) {
  const isph_grid *g = &s->grid;
  int r;
  for (r = 0; r < s->n; r++) {
    int fluid = 0;
    long k;
    for (k = g->row[r]; k < g->row[r + 1]; k++) {
      int j = g->col[k];
      if (j != r && j < s->n_fluid && (s->pgx[k] != 0 || s->pgy[k] != 0)) fluid++;
    }
    s->pact[r] = (unsigned char)(r < s->n_fluid ? fluid >= s->prm.min_fluid_neighbours && fluid > 0 : fluid > 0);
  }
  if (s->prm.free_surface == ISPH_FS_EXPLICIT)
    for (r = 0; r < s->n_fluid; r++)
      if (s->surface[r]) s->pact[r] = 0;
}

/* The pair cache of the wall rows (pairs.c fills the fluid rows). */
static void wall_pairs(isph_sim *s) {
  const isph_grid *g = &s->grid;
  isph_real rmax2 = s->kern.support * s->kern.support, h = s->kern.h, eps2 = ISPH_R(0.01) * h * h;
  int r;
  for (r = s->n_fluid; r < s->n; r++) {
    long k;
    for (k = g->row[r]; k < g->row[r + 1]; k++) {
      int j = g->col[k];
      isph_real dx, dy, r2, f;
      isph_grid_delta(g, s->x[r], s->y[r], s->x[j], s->y[j], &dx, &dy);
      r2 = dx * dx + dy * dy;
      if (j == r || r2 >= rmax2) {
        s->pgx[k] = s->pgy[k] = s->plf[k] = 0;
        continue;
      }
      f = isph_kernel_f(&s->kern, isph_sqrt(r2));
      s->pgx[k] = f * dx;
      s->pgy[k] = f * dy;
      s->plf[k] = s->lap_scale * f * r2 / (r2 + eps2);
    }
  }
}

static isph_real vol(const isph_sim *s, int j) { return s->pvol[j]; }

/* The implicit free surface's virtual neighbours in the compact Laplacian
 * (pairs.c: M_i / delta_i per unit mobility, ppe.c). */
static isph_real completion(const isph_sim *s, int r) {
  return r < s->n_fluid && s->fsv ? s->fsv[3 * r] : 0;
}

/* S_r = sum_k V_k grad W_rk over every neighbour, and the diagonal of K + eps A + Delta. */
static void row_sums(isph_sim *s, isph_real eps) {
  const isph_grid *g = &s->grid;
  const isph_real c = s->lap_scale;
  int r;
  for (r = 0; r < s->n; r++) {
    isph_real sx = 0, sy = 0, kd = 0, ad = 0, vr = vol(s, r);
    long k;
    for (k = g->row[r]; k < g->row[r + 1]; k++) {
      int j = g->col[k];
      isph_real vj = vol(s, j), gx = s->pgx[k], gy = s->pgy[k];
      if (j == r) continue;
      sx += vj * gx;
      sy += vj * gy;
      if (j < s->n_fluid) kd += vj / s->rho[j] * (gx * gx + gy * gy);
      ad -= s->mat[k]; /* mat holds -V_r a_rj */
    }
    s->psx[r] = sx;
    s->psy[r] = sy;
    if (r < s->n_fluid) kd += (sx * sx + sy * sy) / s->m[r];
    s->pdiag[r] = vr * vr * c * c * kd + eps * (ad + vr * completion(s, r));
  }
}

/* g = G p over the fluid (p masked by the unknowns). */
static void gradient(const isph_sim *s, const isph_real *p, isph_real *gx, isph_real *gy) {
  const isph_grid *g = &s->grid;
  const isph_real c = s->lap_scale;
  int i;
  for (i = 0; i < s->n_fluid; i++) {
    isph_real sx = 0, sy = 0, pi = s->pact[i] ? p[i] : 0;
    long k;
    for (k = g->row[i]; k < g->row[i + 1]; k++) {
      int j = g->col[k];
      isph_real w;
      if (j == i) continue;
      w = vol(s, j) * (pi + (s->pact[j] ? p[j] : 0));
      sx += w * s->pgx[k];
      sy += w * s->pgy[k];
    }
    gx[i] = c * sx / s->rho[i];
    gy[i] = c * sy / s->rho[i];
  }
}

/* D_r(u) for row r, u given on the fluid (walls at rest). */
static isph_real divergence(const isph_sim *s, int r, const isph_real *ux, const isph_real *uy) {
  const isph_grid *g = &s->grid;
  isph_real d = 0;
  long k;
  for (k = g->row[r]; k < g->row[r + 1]; k++) {
    int j = g->col[k];
    if (j == r || j >= s->n_fluid) continue;
    d += vol(s, j) * (ux[j] * s->pgx[k] + uy[j] * s->pgy[k]);
  }
  if (r < s->n_fluid) d -= ux[r] * s->psx[r] + uy[r] * s->psy[r];
  return s->lap_scale * d;
}

typedef struct op_ctx {
  isph_sim *s;
  isph_real eps;
} op_ctx;

/* (A x)_r, the compact Laplacian of ppe.c over the unknowns (zero flux to the
 * others): V_r sum_j a_rj (x_r - x_j), the pair factors as -V_r a_rj in
 * s->mat (pair_factors), the matrix's off-diagonal entries; the own slot
 * (x_r - x_r = 0) may hold the preconditioner's diagonal (projection_pc.c). */
static isph_real compact(const isph_sim *s, int r, const isph_real *x) {
  const isph_grid *g = &s->grid;
  isph_real a = 0;
  long k;
  for (k = g->row[r]; k < g->row[r + 1]; k++) a += s->mat[k] * (x[g->col[k]] - x[r]);
  return a;
}

/* -V_r a_rj = 2 V_r V_j (2 / (rho_r + rho_j)) F_rj (F_rj < 0) for unknown pairs, 0 otherwise. */
static void pair_factors(isph_sim *s) {
  const isph_grid *g = &s->grid;
  int r;
  for (r = 0; r < s->n; r++) {
    long k;
    for (k = g->row[r]; k < g->row[r + 1]; k++) {
      int j = g->col[k];
      s->mat[k] = j != r && s->pact[r] && s->pact[j]
                      ? 2 * vol(s, r) * vol(s, j) * (2 / (s->rho[r] + s->rho[j])) * s->plf[k]
                      : 0;
    }
  }
}

/* y = (K + eps A + Delta) x on the unknowns, y = x elsewhere. */
static void apply(const op_ctx *o, const isph_real *x, isph_real *y) {
  isph_sim *s = o->s;
  int r;
  gradient(s, x, s->ax, s->ay);
  for (r = 0; r < s->n; r++) {
    isph_real vr;
    if (!s->pact[r]) {
      y[r] = x[r];
      continue;
    }
    vr = vol(s, r);
    y[r] = -vr * divergence(s, r, s->ax, s->ay) + o->eps * (compact(s, r, x) + vr * completion(s, r) * x[r]);
  }
}

static isph_real dot(const isph_real *a, const isph_real *b, int n) {
  isph_real t = 0;
  int i;
  for (i = 0; i < n; i++) t += a[i] * b[i];
  return t;
}

/* Preconditioned CG on the masked operator (Saad alg. 9.1), M from
 * solver.preconditioner (projection_pc.c). */
static isph_status pcg(const op_ctx *o, const isph_real *b, isph_real *x, int *its, isph_real *resid,
                       isph_error *err) {
  isph_sim *s = o->s;
  isph_cg_work *w = &s->cg;
  int n = s->n, i, it = 0;
  isph_real bb = dot(b, b, n), rz, rr, tol = s->prm.cg_tolerance;
  isph_status st;
  if (tol < (isph_real)(100 * ISPH_REAL_EPS)) tol = (isph_real)(100 * ISPH_REAL_EPS);
  *its = 0;
  *resid = 0;
  if (!isph_finite(bb)) /* cg.c's message: the culprit search (ppe.c) names the particle */
    return isph_error_set(err, ISPH_E_SOLVER,
                          "CG: the right-hand side is not finite (the PPE source, i.e. the velocity divergence, "
                          "holds a NaN/infinity: a blown-up step; reduce the time step)");
  if (!(bb > 0)) {
    for (i = 0; i < n; i++) x[i] = 0;
    return ISPH_OK;
  }
  for (i = 0; i < n; i++)
    if (!s->pact[i]) x[i] = 0;
  st = isph_projection_pc_setup(s, err);
  if (st) return st;
  apply(o, x, w->q);
  rz = rr = 0;
  for (i = 0; i < n; i++) {
    w->r[i] = b[i] - w->q[i];
    rr += w->r[i] * w->r[i];
  }
  isph_projection_pc_apply(s, w->r, w->z); /* z = M^-1 r (projection_pc.c) */
  for (i = 0; i < n; i++) {
    w->p[i] = w->z[i];
    rz += w->r[i] * w->z[i];
  }
  if (!isph_finite(rr))
    return isph_error_set(err, ISPH_E_SOLVER,
                          "CG: NaN or infinity in the initial residual b - A x (the start x, the pressure of "
                          "the last step, or the operator holds one: a blown-up step; reduce the time step)");
  while (rr > tol * tol * bb) {
    isph_real pq, alpha, rz1 = 0;
    if (it == s->prm.cg_max_iterations)
      return isph_error_set(err, ISPH_E_SOLVER,
                            "CG did not converge in %d iterations: relative residual %.3e > tolerance %.3e "
                            "(raise solver.max_iterations or loosen solver.tolerance)",
                            it, (double)isph_sqrt(rr / bb), (double)tol);
    apply(o, w->p, w->q);
    pq = dot(w->p, w->q, n);
    if (!(pq > 0) || !isph_finite(pq))
      return isph_error_set(err, ISPH_E_SOLVER, "CG breakdown in iteration %d: p.Ap = %.3e", it + 1, (double)pq);
    alpha = rz / pq;
    rr = 0;
    for (i = 0; i < n; i++) {
      x[i] += alpha * w->p[i];
      w->r[i] -= alpha * w->q[i];
      rr += w->r[i] * w->r[i];
    }
    isph_projection_pc_apply(s, w->r, w->z);
    for (i = 0; i < n; i++) rz1 += w->r[i] * w->z[i];
    it++;
    if (!isph_finite(rr))
      return isph_error_set(err, ISPH_E_SOLVER, "CG: NaN or infinity in the residual in iteration %d", it);
    for (i = 0; i < n; i++) w->p[i] = w->z[i] + rz1 / rz * w->p[i];
    rz = rz1;
  }
  *its = it;
  *resid = isph_sqrt(rr / bb);
  return ISPH_OK;
}

isph_status isph_projection_solve(isph_sim *s, isph_real dt, isph_error *err) {
  op_ctx o;
  isph_status st;
  int r, its;
  isph_real resid;
  o.s = s;
  o.eps = s->prm.stabilisation;
  for (r = 0; r < s->n; r++) s->pvol[r] = s->m[r] / s->rho[r];
  wall_pairs(s);
  mark_unknowns(s);
  pair_factors(s);
  row_sums(s, o.eps);
  for (r = 0; r < s->n; r++) {
    if (s->pact[r] && !(s->pdiag[r] > 0)) s->pact[r] = 0;
    s->rhs[r] = s->pact[r] ? -vol(s, r) * divergence(s, r, s->us, s->vs) / dt : 0;
  }
  st = pcg(&o, s->rhs, s->p, &its, &resid, err);
  s->stats.cg_iterations = its;
  s->stats.cg_residual = resid;
  s->stats.cg_iterations_total += its;
  for (r = 0; r < s->n; r++)
    if (!s->pact[r]) s->p[r] = 0;
  return st;
}

/* -(G p)_i, the pressure acceleration, into ax, ay. */
void isph_projection_accel(isph_sim *s) {
  int i;
  gradient(s, s->p, s->ax, s->ay);
  for (i = 0; i < s->n_fluid; i++) {
    s->ax[i] = -s->ax[i];
    s->ay[i] = -s->ay[i];
  }
}
