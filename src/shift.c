/* Fickian particle shifting (Lind, Xu, Stansby & Rogers 2012).
 *
 * dr_i = -D grad C_i,  grad C_i = sum_j V_j [1 + R (W_ij / W(dx))^4] grad_i W_ij
 * (Lind, Xu, Stansby & Rogers 2012, R = 0.2, n = 4), D = A h |u_i| dt
 * (Skillen et al. 2013). On the free surface only the tangential part is kept
 * (Lind et al. 2012 sec. 3.3). |dr| is capped at shift.max * dx. The
 * concentration is Taylor-corrected, C_i += (grad C)_i . dr_i (grad C over
 * fluid neighbours: walls carry no C), with the solute it gains or loses
 * given back (conserve_solute); so, unless shift.correct_velocity = 0, are
 * the velocities, u_i += (grad u)_i . dr_i (Xu et al. 2009 eq. 34), grad u
 * by the difference form with walls at rest.
 *
 * The velocity's Taylor step is an interpolation: across a shear layer (the
 * lock exchange's interface, where u jumps by sqrt(g' H) over a few
 * particles) it carries momentum from one current to the other as a
 * viscosity would, and it changes sum m u. Without it the lock exchange's
 * front runs at Fr = 0.450 instead of 0.423 (free surface, H/20) and under
 * the rigid lid at 0.449 instead of 0.439 (tests/measured/two_fluids.md); the dam
 * break's impact on the far wall needs it (without, a particle at the
 * wall's foot blows up at t = 0.258 s), so it stays the default and the two
 * lock-exchange cases switch it off.
 *
 * Two choices keep shifting from making energy (tests/measured/energy.md):
 * shift.keep_centre takes the mass-weighted mean out of the displacements
 * (shifting moves particles, not fluid: no work against gravity), and
 * shift.energy_bound scales the velocity corrections by one factor lambda in
 * [0, 1] so that together they add no kinetic energy,
 * sum m (u . du lambda + |du|^2 lambda^2 / 2) <= 0. The particles whose
 * shift was cut to shift.max are counted (series.csv shift_capped).
 *
 * All displacements are computed from the unshifted state, then applied, so
 * the result does not depend on the particle order. The shifts are stored in
 * us/vs and the velocity corrections in ax/ay, which are free at this point
 * of the step. */
#include "par.h"
#include "physics.h"

#define TENSILE_R ISPH_R(0.2)

typedef struct shift_sums {
  isph_real cx, cy;             /* grad C */
  isph_real uxx, uxy, uyx, uyy; /* grad u: d u / d x, d u / d y, d v / d x, d v / d y */
  isph_real ccx, ccy;           /* grad of the concentration, fluid neighbours only */
  isph_real cmin, cmax;         /* its range over the neighbours, self included */
} shift_sums;

static shift_sums sums(const isph_sim *s, int i, isph_real w_dx) {
  const isph_grid *g = &s->grid;
  shift_sums a = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  isph_real rmax2 = s->kern.support * s->kern.support;
  long k;
  if (s->c) a.cmin = a.cmax = s->c[i];
  for (k = g->row[i]; k < g->row[i + 1]; k++) {
    int j = g->col[k];
    isph_real dx, dy, r2, r, f, vj, ratio, t, du, dv;
    if (j == i) continue;
    isph_grid_delta(g, s->x[i], s->y[i], s->x[j], s->y[j], &dx, &dy);
    r2 = dx * dx + dy * dy;
    if (r2 >= rmax2) continue;
    r = isph_sqrt(r2);
    f = isph_kernel_f(&s->kern, r);
    vj = isph_sim_volume(s, j);
    ratio = isph_kernel_w(&s->kern, r) / w_dx;
    ratio *= ratio;
    t = vj * f * (1 + TENSILE_R * ratio * ratio);
    a.cx += t * dx;
    a.cy += t * dy;
    if (s->prm.shift_correct_u) { /* grad u, for the velocity's Taylor step only */
      du = (j < s->n_fluid ? s->u[j] : 0) - s->u[i];
      dv = (j < s->n_fluid ? s->v[j] : 0) - s->v[i];
      a.uxx += vj * du * f * dx;
      a.uxy += vj * du * f * dy;
      a.uyx += vj * dv * f * dx;
      a.uyy += vj * dv * f * dy;
    }
    if (s->c && j < s->n_fluid) {
      a.ccx += vj * (s->c[j] - s->c[i]) * f * dx;
      a.ccy += vj * (s->c[j] - s->c[i]) * f * dy;
      if (s->c[j] < a.cmin) a.cmin = s->c[j];
      if (s->c[j] > a.cmax) a.cmax = s->c[j];
    }
  }
  return a;
}

static void displacement(const isph_sim *s, int i, const shift_sums *a, isph_real dt, isph_real *sx,
                         isph_real *sy, int *capped) {
  isph_real speed = isph_sqrt(s->u[i] * s->u[i] + s->v[i] * s->v[i]);
  if (ISPH_SIM_POROUS(s)) speed /= s->eta[i]; /* particles move with the seepage velocity */
  isph_real d = s->prm.shift_coef * s->kern.h * speed * dt + s->prm.shift_rest * s->kern.h * s->kern.h, len,
            cap = s->prm.shift_max * s->prm.dx;
  isph_real x = -d * a->cx, y = -d * a->cy;
  if (s->surface[i]) { /* keep the part normal to n = grad C / |grad C| out */
    isph_real c2 = a->cx * a->cx + a->cy * a->cy;
    if (c2 > 0) {
      isph_real dot = (x * a->cx + y * a->cy) / c2;
      x -= dot * a->cx;
      y -= dot * a->cy;
    }
  }
  len = isph_sqrt(x * x + y * y);
  if (len > cap) {
    x *= cap / len;
    y *= cap / len;
    *capped = 1;
  }
  *sx = x;
  *sy = y;
}

/* The Taylor step of C is not conservative: sum m C would drift (4e-10 of it
 * per second in a tank at rest, more in a flow). The change of solute it
 * makes, dS = sum m (C_new - C), is taken back from the particles in
 * proportion to the size of their own correction, |C_new - C| (a global
 * conservation fixer, as semi-Lagrangian transport schemes use), so that
 * sum m C stays constant to round-off; C is then kept in [0, 1]. */
static void conserve_solute(isph_sim *s) {
  isph_real ds = 0, w = 0;
  int i, nf = s->n_fluid;
  for (i = 0; i < nf; i++) {
    isph_real d = s->rhs[i] - s->c[i];
    ds += s->m[i] * d;
    w += s->m[i] * isph_fabs(d);
  }
  if (!(w > 0)) return;
  for (i = 0; i < nf; i++) {
    isph_real cn = s->rhs[i] - ds * isph_fabs(s->rhs[i] - s->c[i]) / w;
    s->rhs[i] = cn < 0 ? 0 : cn > 1 ? 1 : cn;
  }
}

/* Shifting moves particles, not fluid: the displacements are made to leave
 * the fluid's centre of mass where it is (their mass-weighted mean taken
 * out), so that shifting does no work against gravity. Without this the
 * shifts of the rows below a free surface, pushed toward the surface's
 * missing neighbours, raised the centre of mass of the dam break: +0.1 J/m,
 * 0.2 % of its available energy, by t = 0.25 s (the energy ledger's e_shift). */
static void keep_centre(isph_sim *s) {
  double mx = 0, my = 0, mass = 0;
  int i;
  for (i = 0; i < s->n_fluid; i++) {
    mx += (double)s->m[i] * s->us[i];
    my += (double)s->m[i] * s->vs[i];
    mass += (double)s->m[i];
  }
  if (!(mass > 0)) return;
  for (i = 0; i < s->n_fluid; i++) {
    s->us[i] -= (isph_real)(mx / mass);
    s->vs[i] -= (isph_real)(my / mass);
  }
}

/* The velocity's Taylor step du_i = (grad u)_i . dr_i interpolates the
 * velocity to the shifted position; it is not a conservative remap and
 * |du|^2 > 0 makes kinetic energy: in the dam break it was the largest
 * source of energy, 0.4-0.7 J/m per 25 ms at the impact on the far wall
 * (ledger e_shift), which the run-up jet carried up the wall. The corrections
 * are scaled by one factor lambda in [0, 1] so that together they add no
 * kinetic energy: sum m (u . du lambda + |du|^2 lambda^2 / 2) <= 0, i.e.
 * lambda = 1 when that holds, else the largest lambda that gives 0. */
static isph_real energy_factor(const isph_sim *s) {
  double a = 0, b = 0;
  int i;
  for (i = 0; i < s->n_fluid; i++) {
    a += (double)s->m[i] * ((double)s->u[i] * s->ax[i] + (double)s->v[i] * s->ay[i]);
    b += (double)s->m[i] * ((double)s->ax[i] * s->ax[i] + (double)s->ay[i] * s->ay[i]);
  }
  if (!(b > 0) || a + b / 2 <= 0) return 1;
  return a < 0 ? (isph_real)(-2 * a / b) : 0;
}

void isph_shift_apply(isph_sim *s, isph_real dt) {
  isph_real w_dx = isph_kernel_w(&s->kern, s->prm.dx), lambda;
  int i, nf = s->n_fluid, capped_count = 0;
  s->stats.shift_capped = 0;
  if (!s->prm.shifting || (s->prm.shift_coef <= 0 && s->prm.shift_rest <= 0)) return;
  ISPH_PARALLEL_FOR_COUNT(nf, capped_count)
  for (i = 0; i < nf; i++) {
    shift_sums a = sums(s, i, w_dx);
    isph_real sx, sy;
    int capped = 0;
    displacement(s, i, &a, dt, &sx, &sy, &capped);
    capped_count += capped;
    s->us[i] = sx;
    s->vs[i] = sy;
    if (s->prm.shift_correct_u) {
      s->ax[i] = a.uxx * sx + a.uxy * sy;
      s->ay[i] = a.uyx * sx + a.uyy * sy;
    }
    if (s->c) { /* the new C, kept within the neighbours' range: across a sharp
                 * front the Taylor step would overshoot and make spurious densities */
      isph_real cn = s->c[i] + a.ccx * sx + a.ccy * sy;
      s->rhs[i] = cn < a.cmin ? a.cmin : cn > a.cmax ? a.cmax : cn; /* rhs is free until the PPE */
    }
  }
  s->stats.shift_capped = capped_count;
  if (s->c) conserve_solute(s);
  if (s->prm.shift_keep_centre) keep_centre(s);
  lambda = s->prm.shift_correct_u && s->prm.shift_energy_bound ? energy_factor(s) : 1;
  for (i = 0; i < nf; i++) {
    isph_real x0 = s->x[i], y0 = s->y[i];
    s->x[i] += s->us[i];
    s->y[i] += s->vs[i];
    s->stats.ledger.shift += isph_ledger_pe(s->m[i], s->prm.gravity, s->x[i] - x0, s->y[i] - y0);
    if (s->prm.shift_correct_u) {
      isph_real u0 = s->u[i], v0 = s->v[i];
      s->u[i] += lambda * s->ax[i];
      s->v[i] += lambda * s->ay[i];
      s->stats.ledger.shift += isph_ledger_ke(s->m[i], u0, v0, s->u[i], s->v[i]);
    }
    if (s->c) { /* C Taylor-corrected too: shifting must not diffuse the density field */
      s->c[i] = s->rhs[i];
      s->rho[i] = s->prm.rho + (s->prm.scalar_rho - s->prm.rho) * s->c[i];
    }
  }
}
