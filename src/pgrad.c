/* Pressure-gradient operators and the corrector of the compact projection
 * (Cummins & Rudman 1999; the operators G1-G6 as the paper names them; the
 * exact projection's gradient is projection.c's):
 *
 *   G2 difference:  (grad P)_i = sum_j V_j (P_j - P_i) grad_i W_ij
 *                   exact for linear P on a full support, not conservative;
 *   G1 symmetric:   (grad P / rho)_i = rho_i sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2) grad_i W_ij / rho_i
 *                   conserves linear momentum (Monaghan 1992).
 *
 * Walls carry P_w = P_i + rho_i q_i.(r_w - r_i) (pairs.c): in G2 their part
 * is rho_i G_i q_i, in G1 also 2 P_i S_i. G2 with the kernel-gradient
 * correction needs no wall part: L_i, taken over the fluid neighbours only,
 * makes the fluid sum alone exact for a linear pressure, and leaving the
 * ghosts out keeps their lagged tangential gradient from feeding back on
 * itself (a jet climbing a wall blew up when it did).
 * With the implicit free surface, the difference form also sees the virtual
 * particles that complete a truncated support (pairs.c: virtual_sums): their
 * part of sum_j V_j (P_j - P_i) grad W is -P_i (B_full - B_i) n_i / delta_i,
 * the same completion the PPE uses; in a porous scene, whose steps are those
 * of the reduced pressure P - rho g . r, their gravity part adds
 * -(B_full - B_i) g (pairs.c: virtual_gravity).
 *
 * Then u^{n+1} = u* - dt (grad P)_i / rho_i and x^{n+1} = x^n + dt u^{n+1}
 * (semi-implicit Euler: the position moves with the divergence-free velocity). */
#include "par.h"
#include "physics.h"
#include "porous.h"

typedef struct grad {
  isph_real x, y;
} grad;

/* (P_j - P_i) - rhobar_ij g . (r_j - r_i): the pair's step of the reduced
 * pressure of a porous scene (ppe.c: gravity goes with the pressure). */
static isph_real reduced_step(const isph_sim *s, int i, int j) {
  isph_real dx, dy; /* r_i - r_j */
  isph_grid_delta(&s->grid, s->x[i], s->y[i], s->x[j], s->y[j], &dx, &dy);
  return s->p[j] - s->p[i] + (s->rho[i] + s->rho[j]) / 2 * (s->prm.gravity[0] * dx + s->prm.gravity[1] * dy);
}

/* G_i q_i: the walls' part of sum_w V_w (P_w - P_i) grad W / rho_i. */
static grad wall_part(const isph_sim *s, int i, isph_real dt) {
  const isph_real *G = s->gw + 4 * i;
  isph_real qx, qy;
  grad w;
  isph_pairs_wall_gradient(s, i, dt, &qx, &qy);
  w.x = G[0] * qx + G[1] * qy;
  w.y = G[2] * qx + G[3] * qy;
  return w;
}

/* The porous difference sum with the plain pressure steps P_j - P_i in place
 * of the reduced ones (the fallback of a particle without KGC support). */
static grad plain_porous_sum(const isph_sim *s, int i, isph_real mu) {
  const isph_grid *g = &s->grid;
  grad sum = {0, 0};
  long k;
  for (k = g->row[i]; k < g->row[i + 1]; k++) {
    int j = g->col[k];
    isph_real vj, w;
    if (j >= s->n_fluid) continue;
    vj = isph_sim_volume(s, j);
    w = s->rho[i] * isph_porous_pair_mobility(s, i, j) / mu;
    sum.x += vj * (s->p[j] - s->p[i]) * w * s->pgx[k];
    sum.y += vj * (s->p[j] - s->p[i]) * w * s->pgy[k];
  }
  return sum;
}

/* L_i exists (B_i well conditioned). */
static int has_l(const isph_sim *s, int i) {
  return s->kgc && (s->kgc[4 * i] != 0 || s->kgc[4 * i + 3] != 0);
}

/* G2 + KGC applies L_i, except where the implicit free surface completes the
 * support: there the PPE (ppe.c) sees the missing part of the support as
 * virtual particles (pairs.c: virtual_sums), and the gradient must see the
 * same pressure field. B over the completed support is the full lattice's,
 * (div r / 2) I, so L_i over it is a scalar and the completed difference
 * form below is that KGC gradient. Taking L_i over the real neighbours
 * instead extrapolates the pressure into the air in place of the PPE's
 * completion: the still tank blew up at 0.26 s (tests/measured/free_surface.md). */
static int has_kgc(const isph_sim *s, int i) {
  return s->prm.pressure_gradient == ISPH_PGRAD_DIFFERENCE_KGC && has_l(s, i) && !isph_pairs_completes(s, i);
}

/* The completed difference form's virtual part and its KGC: sx, sy (the
 * fluid sum over rho_i plus the walls' part) gain the virtual particles'
 * -P_i (B_full - B_i) n_i / (delta_i rho_i) (pairs.c: virtual_sums) and, in
 * a porous scene, their reduced steps' gravity part -(B_full - B_i) g
 * (pairs.c: virtual_gravity); under G2 + KGC the whole is scaled by the
 * completed support's L = (2 / div r_full) I = lap_scale I (sim.c): without
 * it these rows carry 2.6 % of rho g unbalanced, 2.6 times the reduced
 * gravity of a 1 % lock exchange. */
static void complete_sum(const isph_sim *s, int i, isph_real *sx, isph_real *sy) {
  *sx -= s->p[i] * s->fsv[3 * i + 1] / s->rho[i];
  *sy -= s->p[i] * s->fsv[3 * i + 2] / s->rho[i];
  if (s->fsg) {
    *sx -= s->fsg[3 * i + 1];
    *sy -= s->fsg[3 * i + 2];
  }
  if (s->prm.pressure_gradient == ISPH_PGRAD_DIFFERENCE_KGC) {
    *sx *= s->lap_scale;
    *sy *= s->lap_scale;
  }
}

/* -(grad P)_i / rho_i by G2; *fluid gets the fluid neighbours' own estimate
 * of grad P / rho (L_i applied where there is one), which the wall ghosts of
 * the next step continue along the wall (pairs.c). */
static grad difference(const isph_sim *s, int i, int complete, isph_real dt, grad *fluid) {
  const isph_grid *g = &s->grid;
  isph_real sx = 0, sy = 0;
  const int porous = ISPH_SIM_POROUS(s);
  const isph_real mu = isph_sim_mobility(s, i);
  grad a;
  long k;
  for (k = g->row[i]; k < g->row[i + 1]; k++) {
    int j = g->col[k];
    isph_real vj, dp;
    if (j >= s->n_fluid) continue; /* walls: G_i q_i */
    vj = isph_sim_volume(s, j);
    /* the pair's pressure step taken with the PPE's mobility, (grad P / rho)_i =
     * sum_j V_j kbar_ij (P_j - P_i) grad W_ij, kbar_ij = 2 / (rho_i + rho_j)
     * (ppe.c; Cleary & Monaghan 1999), written here as rho_i kbar_ij (P_j - P_i)
     * before the division by rho_i below: the corrector then balances the
     * Laplacian's interface flux. With (P_j - P_i) / rho_i a stratified tank at
     * rest got -g (1 - rho_smeared / rho_i), +-0.027 m/s^2 on the two rows next
     * to a 1 % density step, every step (the smoothed gradient of the kinked
     * hydrostatic P over the particle's own density), and that forcing grew a
     * row-wise mode the divergence does not see. Exactly 1 at one density. */
    if (porous) /* the same with the reduced gradient grad P - rho g (ppe.c) and the porous
                 * pair mobility, per unit mobility mu_i (the corrector multiplies by it):
                 * mu_i times this sum is sum_j V_j kbar_ij (step of P - rho g.r) grad W, the
                 * flux the PPE balances, continuous across a porous interface where grad P
                 * jumps by the mobility ratio (with a plain gradient the column of
                 * cases/darcy_column.case lost 5 % of its flux on the plug's faces) */
      dp = reduced_step(s, i, j) * (s->rho[i] * isph_porous_pair_mobility(s, i, j) / mu);
    else
      dp = (s->p[j] - s->p[i]) * (2 * s->rho[i] / (s->rho[i] + s->rho[j]));
    sx += vj * dp * s->pgx[k];
    sy += vj * dp * s->pgy[k];
  }
  sx /= s->rho[i];
  sy /= s->rho[i];
  /* the fluid's own estimate, L_i sum_j V_j (P_j - P_i) grad W_ij where L_i
   * exists (exact for a linear P): the gradient itself under G2 + KGC, and
   * what the walls' ghosts continue under every form (the plain fluid sum
   * misses the wall's part of the support; a column along a side wall sank
   * on it) */
  fluid->x = sx;
  fluid->y = sy;
  if (has_l(s, i)) {
    const isph_real *L = s->kgc + 4 * i;
    fluid->x = L[0] * sx + L[1] * sy;
    fluid->y = L[2] * sx + L[3] * sy;
  }
  if (has_kgc(s, i)) {
    a.x = -fluid->x;
    a.y = -fluid->y;
    return a;
  }
  if (porous && complete) { /* the reduced gradient over the completed support: gravity is in it */
    grad w = wall_part(s, i, dt);
    sx += w.x;
    sy += w.y;
    complete_sum(s, i, &sx, &sy);
    a.x = -sx;
    a.y = -sy;
    return a;
  }
  if (porous) {
    /* no usable fluid support (a few neighbours, or none: a splash drop): the
     * reduced steps would leave the particle without gravity, so the plain
     * pressure gradient, the walls' ghosts P_w - P_i = rho_i (q_i + g).(r_w - r_i)
     * and gravity itself */
    const isph_real *G = s->gw + 4 * i;
    grad w = wall_part(s, i, dt), plain = plain_porous_sum(s, i, mu);
    isph_real gx = s->prm.gravity[0], gy = s->prm.gravity[1], px = plain.x / s->rho[i], py = plain.y / s->rho[i];
    fluid->x = px - gx;
    fluid->y = py - gy;
    a.x = -(px + w.x + G[0] * gx + G[1] * gy) + gx;
    a.y = -(py + w.y + G[2] * gx + G[3] * gy) + gy;
    return a;
  }
  {
    grad w = wall_part(s, i, dt);
    sx += w.x;
    sy += w.y;
  }
  if (complete) complete_sum(s, i, &sx, &sy);
  a.x = -sx;
  a.y = -sy;
  return a;
}

/* -(grad P)_i / rho_i by G1. */
static grad symmetric(const isph_sim *s, int i, isph_real dt, grad *fluid) {
  const isph_grid *g = &s->grid;
  isph_real sx = 0, sy = 0, pi = s->p[i] / (s->rho[i] * s->rho[i]);
  grad a, w = wall_part(s, i, dt);
  long k;
  for (k = g->row[i]; k < g->row[i + 1]; k++) {
    int j = g->col[k];
    isph_real c;
    if (j >= s->n_fluid) continue;
    c = s->m[j] * (pi + s->p[j] / (s->rho[j] * s->rho[j]));
    sx += c * s->pgx[k];
    sy += c * s->pgy[k];
  }
  fluid->x = sx;
  fluid->y = sy;
  a.x = -sx - 2 * s->p[i] / s->rho[i] * s->swx[i] - w.x;
  a.y = -sy - 2 * s->p[i] / s->rho[i] * s->swy[i] - w.y;
  return a;
}

/* The conservative pair operators, as -(1/m_i) sum_j S_ij grad W_ij with a
 * symmetric pair weight S_ij (so sum_i m_i a_i = 0 between fluid particles):
 *   G3 sum form (Grenier et al. 2009; Chen et al. 2015): S = m_i m_j (P_i + P_j)/(rho_i rho_j)
 *   G5 density-weighted (Hu & Adams 2009): S = (V_i^2 + V_j^2) Pt_ij,
 *      Pt_ij = (rho_j P_i + rho_i P_j)/(rho_i + rho_j)
 *   G6 the paper's modified density-weighted operator, reconstructed with
 *      porosity (the paper's formula is not in the part of it available):
 *      S = eta_i eta_j (V_i^2 + V_j^2) Pt_ij with V = m/(eta rho); eta = 1
 *      until porous zones exist, where it equals G5.
 * Walls (ghost density rho_i, volume taken as V_i) add 2 P_i S_i / rho_i + G_i q_i
 * as for G1. */
static isph_real pair_weight(const isph_sim *s, int kind, int i, int j) {
  isph_real ri = s->rho[i], rj = s->rho[j], vi, vj, pt;
  if (kind == ISPH_PGRAD_SUM) return s->m[i] * s->m[j] * (s->p[i] + s->p[j]) / (ri * rj);
  pt = (rj * s->p[i] + ri * s->p[j]) / (ri + rj);
  if (kind == ISPH_PGRAD_DENSITY_WEIGHTED && ISPH_SIM_POROUS(s)) { /* G6 */
    vi = isph_sim_volume(s, i);
    vj = isph_sim_volume(s, j);
    return s->eta[i] * s->eta[j] * (vi * vi + vj * vj) * pt;
  }
  vi = s->m[i] / ri;
  vj = s->m[j] / rj;
  return (vi * vi + vj * vj) * pt; /* G5; G6 with eta_i = eta_j = 1 */
}

static grad conservative(const isph_sim *s, int kind, int i, isph_real dt, grad *fluid) {
  const isph_grid *g = &s->grid;
  isph_real sx = 0, sy = 0;
  grad a, w = wall_part(s, i, dt);
  long k;
  for (k = g->row[i]; k < g->row[i + 1]; k++) {
    int j = g->col[k];
    isph_real c;
    if (j >= s->n_fluid || j == i) continue;
    c = pair_weight(s, kind, i, j);
    sx += c * s->pgx[k];
    sy += c * s->pgy[k];
  }
  sx /= s->m[i];
  sy /= s->m[i];
  if (kind == ISPH_PGRAD_DENSITY_WEIGHTED && ISPH_SIM_POROUS(s)) {
    /* G6 is -(eta/rho) grad P: per unit eta_i, and gravity, which a porous
     * scene keeps out of u* (ppe.c), added: -(grad P / rho - g); the walls'
     * ghosts continue the reduced gradient q_i (pairs.c), P_w - P_i =
     * rho_i (q_i + g).(r_w - r_i) */
    const isph_real *G = s->gw + 4 * i;
    sx /= s->eta[i];
    sy /= s->eta[i];
    w.x += G[0] * s->prm.gravity[0] + G[1] * s->prm.gravity[1];
    w.y += G[2] * s->prm.gravity[0] + G[3] * s->prm.gravity[1];
    fluid->x = sx - s->prm.gravity[0];
    fluid->y = sy - s->prm.gravity[1];
    a.x = -sx - 2 * s->p[i] / s->rho[i] * s->swx[i] - w.x + s->prm.gravity[0];
    a.y = -sy - 2 * s->p[i] / s->rho[i] * s->swy[i] - w.y + s->prm.gravity[1];
    return a;
  }
  fluid->x = sx;
  fluid->y = sy;
  a.x = -sx - 2 * s->p[i] / s->rho[i] * s->swx[i] - w.x;
  a.y = -sy - 2 * s->p[i] / s->rho[i] * s->swy[i] - w.y;
  return a;
}

/* -(grad P)_i / rho_i by the chosen operator (fluid: the fluid part alone). */
static grad operator_accel(const isph_sim *s, int i, isph_real dt, grad *fluid);

static grad operator_accel(const isph_sim *s, int i, isph_real dt, grad *fluid) {
  switch (s->prm.pressure_gradient) {
  case ISPH_PGRAD_SYMMETRIC: return symmetric(s, i, dt, fluid);
  case ISPH_PGRAD_SUM:
  case ISPH_PGRAD_HU_ADAMS:
  case ISPH_PGRAD_DENSITY_WEIGHTED: return conservative(s, s->prm.pressure_gradient, i, dt, fluid);
  default: return difference(s, i, isph_pairs_completes(s, i), dt, fluid);
  }
}

/* The corrector's acceleration: -(mu_i / rho_i) grad P, mu = eta d in a
 * porous scene (seed eq. 1b, drag folded in), 1 otherwise. */
static grad corrector_accel(const isph_sim *s, int i, isph_real dt, grad *fluid) {
  grad a = operator_accel(s, i, dt, fluid);
  if (ISPH_SIM_POROUS(s)) {
    isph_real mu = isph_sim_mobility(s, i);
    a.x *= mu;
    a.y *= mu;
  }
  return a;
}

void isph_pgrad_accel(const isph_sim *s, isph_real dt, isph_real *ax, isph_real *ay) {
  int i;
  for (i = 0; i < s->n_fluid; i++) {
    grad fluid, a = corrector_accel(s, i, dt, &fluid);
    ax[i] = a.x;
    ay[i] = a.y;
  }
}

/* Wrap a coordinate into [lo, lo + L) on a periodic axis. */
static isph_real wrap(isph_real c, isph_real lo, isph_real len) {
  if (c < lo) return c + len;
  if (c >= lo + len) return c - len;
  return c;
}

void isph_pgrad_correct_and_move(isph_sim *s, isph_real dt) {
  const isph_grid *g = &s->grid;
  int i, nf = s->n_fluid;
  /* ax, ay take the pressure acceleration first: all of it is computed from
   * the pressures before any particle moves. */
  if (s->prm.projection == ISPH_PROJ_EXACT) {
    isph_projection_accel(s);
    for (i = 0; i < nf; i++) {
      s->gpx[i] = -s->rho[i] * s->ax[i];
      s->gpy[i] = -s->rho[i] * s->ay[i];
    }
  }
  if (s->prm.projection != ISPH_PROJ_EXACT) {
    ISPH_PARALLEL_FOR(nf)
    for (i = 0; i < nf; i++) { /* row i reads its own gpx, gpy (pairs.c: the walls' ghosts) */
      grad fluid;
      grad a = corrector_accel(s, i, dt, &fluid);
      s->ax[i] = a.x;
      s->ay[i] = a.y;
      /* grad P for the walls' ghosts of the next step: the fluid's own estimate
       * only, so that a ghost gradient never feeds back on itself */
      s->gpx[i] = s->rho[i] * fluid.x;
      s->gpy[i] = s->rho[i] * fluid.y;
    }
  }
  for (i = 0; i < nf; i++) {
    isph_real un = s->us[i] + dt * s->ax[i], vn = s->vs[i] + dt * s->ay[i], x0 = s->x[i], y0 = s->y[i];
    s->ax[i] = (un - s->u[i]) / dt; /* total acceleration, for the next dt */
    s->ay[i] = (vn - s->v[i]) / dt;
    s->stats.ledger.projection += isph_ledger_ke(s->m[i], s->us[i], s->vs[i], un, vn);
    if (ISPH_SIM_POROUS(s)) { /* with the seepage velocity u_d / eta (seed eq. 1b: u is the Darcy velocity; eta^n) */
      s->x[i] += dt * un / s->eta[i];
      s->y[i] += dt * vn / s->eta[i];
    } else {
      s->x[i] += dt * un;
      s->y[i] += dt * vn;
    }
    /* the move's potential energy, from the positions as stored (x - x0 is exact) */
    s->stats.ledger.gravity += isph_ledger_pe(s->m[i], s->prm.gravity, s->x[i] - x0, s->y[i] - y0);
    s->u[i] = un;
    s->v[i] = vn;
    if (g->periodic[0]) s->x[i] = wrap(s->x[i], g->lo[0], g->length[0]);
    if (g->periodic[1]) s->y[i] = wrap(s->y[i], g->lo[1], g->length[1]);
  }
}
