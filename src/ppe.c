/* The pressure Poisson equation of the compact projection (solver.projection
 * = compact, the default; Cummins & Rudman 1999: the divergence of
 * u^{n+1} = u* - dt grad P / rho set to zero):
 *
 *   div((1/rho) grad P) = div(u*) / dt
 *
 * with the Laplacian of Cleary & Monaghan (1999) / Shao & Lo (2003),
 *   sum_j a_ij (P_i - P_j) = -div(u*)_i / dt,  a_ij = -2 V_j kbar_ij F_ij >= 0,
 *   kbar_ij = 2 / (rho_i + rho_j) (harmonic mean of 1/rho),
 * and the velocity divergence in difference form
 *   div(u*)_i = sum_j V_j (u*_j - u*_i) . grad_i W_ij.
 * Each row is scaled by V_i, which makes the matrix symmetric (V_i a_ij =
 * -2 V_i V_j kbar_ij F_ij, F_ij symmetric in i and j).
 * Wall neighbours carry P_w = P_i + rho_i q_i.(r_w - r_i) (pairs.c): their
 * P_i parts cancel and the rest, q_i . H_i, is known, so walls
 * add no unknowns and no matrix entries (a Neumann condition). Because the
 * wall enters through this condition, it does not enter the divergence a
 * second time: wall neighbours are left out of div(u*) (they move with u*_i).
 *
 * Free surface:
 *  - explicit: rows of flagged particles are P = 0 (unit diagonal, zero row
 *    and column, so the matrix stays symmetric);
 *  - implicit: every fluid particle keeps its row; where the support is
 *    truncated (div r < solver.fs_implicit_limit) the missing neighbours are
 *    virtual particles carrying the linear pressure that vanishes on the
 *    surface (pairs.c: virtual_sums; tests/measured/free_surface.md), which adds
 *    M_i / delta_i >= 0 to the diagonal;
 *  - none: a closed box; the right-hand side is projected on zero mean, the
 *    pressure of particle 0 is held at 0 (its row and column eliminated, as a
 *    Dirichlet row) and the solution is then given zero mean. The constant is
 *    the null space of the Neumann problem: without the pinned unknown, CG in
 *    float drifts along it until p.Ap turns negative (a periodic box broke
 *    down at step 24 in float).
 * In every case the matrix is symmetric positive (semi-)definite and CG
 * applies.
 *
 * Rows with a full support (div r >= solver.fs_implicit_limit) add the volume
 * source gamma (phi_i - phi0) / (phi0 dt tau), gamma = solver.volume_relaxation
 * (the relaxed density-invariance term of Asai et al. 2012, on the kernel sum
 * phi = sum V W so that it holds with two fluids), tau the step the flow alone
 * allows (dtctl.c: dt_flow >= dt): with tau = dt it grew without bound as a
 * high viscosity shrank dt (interior_row). A fluid particle with fewer than
 * solver.min_fluid_neighbours fluid neighbours is a drop: its row is P = 0. */
#include "par.h"
#include "physics.h"
#include "porous.h"

/* Porous scenes: gravity shares the factor eta with the pressure in seed eq.
 * (1b), -(eta/rho) grad P + eta g = -(eta/rho)(grad P - rho g), and the
 * projection works on the reduced gradient grad P - rho g, taken pairwise,
 *   (P_j - P_i) - rhobar_ij g . (r_j - r_i),  rhobar_ij = (rho_i + rho_j)/2,
 * in the PPE and in the corrector (pgrad.c): u** carries no gravity, so
 *   sum_j a_ij [(P_i - P_j) - rhobar_ij g . (r_i - r_j)] = -div(u**)_i / dt,
 * and the pair's gravity part moves to the right-hand side (returned here).
 * The hydrostatic pressure then solves the PPE exactly across any porous
 * interface and a porous layer at rest stays at rest; with gravity in u** as
 * dt eta d g, non-uniform across the interface, the difference-form
 * divergence and the Laplacian disagree there and drive a flow. The walls'
 * ghosts continue the reduced gradient (pairs.c), so they add mu_i q_i . H_i
 * as without porosity. Pairwise differences keep a column periodic along g
 * well defined. */
static isph_real porous_gravity(const isph_sim *s, int i, int j, isph_real a) {
  isph_real dx, dy;
  isph_grid_delta(&s->grid, s->x[i], s->y[i], s->x[j], s->y[j], &dx, &dy);
  return a * (s->rho[i] + s->rho[j]) / 2 * (s->prm.gravity[0] * dx + s->prm.gravity[1] * dy);
}

static void dirichlet_row(isph_sim *s, int i) {
  const isph_grid *g = &s->grid;
  long k;
  for (k = g->row[i]; k < g->row[i + 1]; k++) s->mat[k] = g->col[k] == i ? 1 : 0;
  s->rhs[i] = 0;
  s->p[i] = 0;
}

/* Pair coefficient kbar_ij: 2 / (rho_i + rho_j), the harmonic mean of 1/rho;
 * in a porous scene the harmonic mean of the mobilities eta d / rho
 * (porous.c), which keeps the normal flux continuous across a diffuse porous
 * interface (the harmonic mean of Cleary & Monaghan 1999). */
static isph_real pair_mobility(const isph_sim *s, int i, int j) {
  if (ISPH_SIM_POROUS(s)) return isph_porous_pair_mobility(s, i, j);
  return 2 / (s->rho[i] + s->rho[j]);
}

static void interior_row(isph_sim *s, int i, isph_real dt) {
  const isph_grid *g = &s->grid;
  const int explicit_fs = s->prm.free_surface == ISPH_FS_EXPLICIT;
  const int pinned = s->prm.free_surface == ISPH_FS_NONE; /* column 0 eliminated */
  isph_real vi = isph_sim_volume(s, i), diag = 0, qx, qy, grav = 0, divu;
  int graded = 0; /* porous: the porosity varies over the support */
  int nfl = 0;    /* fluid neighbours in the support */
  long k, kd = g->row[i];
  for (k = g->row[i]; k < g->row[i + 1]; k++) {
    int j = g->col[k];
    isph_real a;
    if (j == i) {
      kd = k;
      continue;
    }
    a = -2 * isph_sim_volume(s, j) * pair_mobility(s, i, j) * s->plf[k];
    if (j >= s->n_fluid) { /* wall: no unknown, see H_i */
      s->mat[k] = 0;
      continue;
    }
    diag += vi * a;
    if (a > 0) nfl++;
    if (ISPH_SIM_POROUS(s)) {
      grav += porous_gravity(s, i, j, a);
      if (isph_fabs(s->eta[j] - s->eta[i]) > ISPH_R(1e-3)) graded = 1;
    }
    s->mat[k] = (explicit_fs && s->surface[j]) || (pinned && j == 0) ? 0 : -vi * a;
  }
  /* implicit free surface: the virtual neighbours, at the particle's own
   * mobility (1 / rho_i, folded into fsv; eta_i d_i / rho_i in a porous scene) */
  if (s->fsv) diag += vi * s->fsv[3 * i] * (ISPH_SIM_POROUS(s) ? isph_sim_mobility(s, i) : 1);
  /* a drop: too few fluid neighbours to carry a divergence (a lone particle
   * hugging a wall under the dam break's run-up jet had one, and its row,
   * a tiny diagonal against the walls' Neumann term, gave it -6e5 Pa and
   * 116 m/s in one step): it moves freely at P = 0 */
  if (!(diag > 0) || nfl < s->prm.min_fluid_neighbours) {
    dirichlet_row(s, i);
    return;
  }
  s->mat[kd] = diag;
  isph_pairs_wall_gradient(s, i, dt, &qx, &qy);
  divu = isph_pairs_divergence(s, s->us, s->vs, i); /* div(u*)_i */
  if (ISPH_SIM_POROUS(s)) { /* gravity as above; the wall ghosts carry mu_i q_i (pairs.c); the
                             * volume source moves particles by dt^2 grad P / (rho (1 + dt c)),
                             * eta_i times less than the mobility says */
    isph_real mu = isph_sim_mobility(s, i);
    /* with the implicit free surface the virtual neighbours' gravity part,
     * mu_i g . m_i (pairs.c: virtual_gravity), goes to the right as well */
    if (s->fsg) grav += mu * s->fsg[3 * i];
    s->rhs[i] = vi * (-divu / dt + grav + mu * (qx * s->hwx[i] + qy * s->hwy[i]));
    /* not on a porous interface: there the kernel sum of a well-spaced set is
     * not phi_full (V_j = m_j / (eta_j rho_j) varies over the support), and the
     * source pushed the particles crossing a plug out of Darcy's law (10-20 %) */
    if (s->divr[i] >= s->prm.fs_implicit_limit && !graded)
      s->rhs[i] += vi * s->eta[i] * s->prm.volume_relaxation * (s->phi[i] - s->phi_full) /
                   (s->phi_full * dt * (s->dt_flow > dt ? s->dt_flow : dt));
    return;
  }
  s->rhs[i] = vi * (-divu / dt + qx * s->hwx[i] + qy * s->hwy[i]);
  /* full support: the volume source gamma (phi - phi0) / (phi0 dt tau), tau the
   * step the flow alone allows (dtctl.c: dt_flow, at least dt). With tau = dt
   * (the old 1/dt^2 form) the source grew without bound as a high viscosity
   * shrank dt: fluid.nu = 100 failed in step 1 (1e-4 volume error = 2e11
   * 1/s^2 at dt = 2e-8 s); with tau the volume is relaxed at the flow's own
   * rate whatever bounds dt, and where the flow bounds dt it is the old form. */
  if (s->divr[i] >= s->prm.fs_implicit_limit)
    s->rhs[i] += vi * s->prm.volume_relaxation * (s->phi[i] - s->phi_full) / (s->phi_full * dt * (s->dt_flow > dt ? s->dt_flow : dt));
}

/* Pure Neumann problem: make the right-hand side orthogonal to the null
 * space (constants), summing in index order. */
static void project_mean(isph_real *v, int n) {
  isph_real sum = 0;
  int i;
  for (i = 0; i < n; i++) sum += v[i];
  sum /= (isph_real)n;
  for (i = 0; i < n; i++) v[i] -= sum;
}

isph_status isph_ppe_solve(isph_sim *s, isph_real dt, isph_error *err) {
  isph_csr A;
  isph_cg_options opt;
  isph_cg_result res;
  isph_status st;
  int i, nf = s->n_fluid;
  ISPH_PARALLEL_FOR(nf)
  for (i = 0; i < nf; i++) {
    if (s->prm.free_surface == ISPH_FS_EXPLICIT && s->surface[i]) dirichlet_row(s, i);
    else interior_row(s, i, dt);
  }
  if (s->prm.free_surface == ISPH_FS_NONE) {
    project_mean(s->rhs, nf);
    dirichlet_row(s, 0);
  }
  A.n = nf;
  A.ncols = s->n;
  A.row = s->grid.row;
  A.col = s->grid.col;
  A.val = s->mat;
  /* a relative residual below ~100 eps cannot be reached in the working
   * precision (float: 1.2e-5): the requested tolerance is raised to it */
  opt.tolerance = s->prm.cg_tolerance;
  if (opt.tolerance < (isph_real)(100 * ISPH_REAL_EPS)) opt.tolerance = (isph_real)(100 * ISPH_REAL_EPS);
  opt.max_iterations = s->prm.cg_max_iterations;
  opt.ssor_omega = s->prm.preconditioner == ISPH_PRECOND_SSOR ? s->prm.ssor_omega : 0;
  opt.amg = s->prm.preconditioner == ISPH_PRECOND_AMG ? &s->amg : NULL;
  st = isph_cg_solve(&A, s->rhs, s->p, &s->cg, &opt, &res, err);
  s->stats.cg_iterations = res.iterations;
  s->stats.cg_residual = res.residual;
  s->stats.cg_iterations_total += res.iterations;
  if (st) return st;
  if (s->prm.free_surface == ISPH_FS_NONE) project_mean(s->p, nf);
  return ISPH_OK;
}

int isph_ppe_culprit(const isph_sim *s, const char **how) {
  isph_real worst = -1;
  int i, bad = isph_diag_first_nonfinite(s, 0, s->n_fluid);
  *how = "first non-finite value";
  if (bad >= 0) return bad;
  *how = "first non-finite PPE right-hand side";
  for (i = 0; i < s->n_fluid; i++)
    if (!isph_finite(s->rhs[i])) return i;
  *how = "largest CG residual";
  if (!s->cg.r || s->cg.cap < s->n_fluid) return -1;
  for (i = 0; i < s->n_fluid; i++)
    if (isph_fabs(s->cg.r[i]) > worst) {
      worst = isph_fabs(s->cg.r[i]);
      bad = i;
    }
  return bad;
}
