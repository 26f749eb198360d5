/* The preconditioner of the exact projection's CG (projection.c), chosen by
 * solver.preconditioner.
 *
 * The operator is K + eps A (+ the completion's diagonal), K = (V D) M^-1
 * (V D)^T with a two-ring stencil, applied without being stored. Jacobi
 * (M = its diagonal) needs no more; its count grows like sqrt(N) (86 / 197 /
 * 370 iterations per step at 4k / 25k / 94k particles,
 * tests/measured/speed.md). SSOR and AMG instead work on a compact
 * surrogate, the Laplacian the operator approximates on smooth fields, over
 * the same unknowns and in the neighbour list's pattern:
 *   S_rj = -V_r a_rj                         (r, j unknowns, j != r)
 *   S_rr =  sum_j V_r a_rj + V_r Delta_r     (j over every fluid neighbour)
 *   S_rr = 1, no couplings                   (rows that are not unknowns)
 * with V_r a_rj = 2 V_r V_j (2 / (rho_r + rho_j)) (-F_rj) the pair factor
 * of eps A (projection.c) and Delta_r the implicit free surface's virtual
 * neighbours. The pairs to fluid particles that are not unknowns (P = 0)
 * enter S_rr as Dirichlet fluxes, like the truncated supports in K (where
 * G's sum form carries p_i S_i, a P = 0 continuation). S is symmetric,
 * weakly diagonally dominant and strictly so at the surface and the drops:
 * positive definite. A scene with no such row (a closed box) has the
 * constant in S's null space; its first unknown is then pinned (S_rr
 * doubled), as the compact PPE pins particle 0 (ppe.c).
 * On smooth fields K ~ A ~ S, so K + eps A ~ (1 + eps) S; on the lattice's
 * checkerboard modes, which G p nearly ignores, K + eps A ~ eps S. The
 * preconditioned spectrum then lies in about [eps, 1 + eps] whatever N: a
 * count that stays flat as the scene grows. S^-1 is approximated by one AMG
 * V-cycle (amg.h; the rows that are not unknowns left out of its sweeps,
 * isph_amg_carve_coupled) or one SSOR sweep pair, both symmetric positive
 * definite, so CG keeps its theory.
 * Measured (tests/measured/speed.md, the dam break of make bench-dambreak):
 * AMG 43.7 / 42.4 / 38.3 iterations per step at 4k / 25k / 94k particles;
 * six V-cycles in place of one (S^-1 nearly exact) take the same count, so
 * the surrogate sets it, not the cycle. SSOR on S is no better than Jacobi
 * (81 against 80 at 4k). Tried and left: the exact K + eps A truncated to
 * the neighbour pattern, the dropped couplings lumped on the diagonal, as S
 * (52-55 iterations against the surrogate's 38, 10 steps at 4k), and the
 * surrogate scaled to K's diagonal (44 against 39).
 *
 * S's values live in the pair array s->mat, which projection.c fills with
 * -V_r a_rj (compact() reads them), its diagonal in each row's own slot,
 * where compact() multiplies it by x_r - x_r = 0. */
#include "physics.h"

/* M_i / delta_i of pairs.c, the implicit free surface's virtual neighbours (0 without). */
static isph_real completion(const isph_sim *s, int r) {
  return r < s->n_fluid && s->fsv ? s->fsv[3 * r] : 0;
}

/* S_rr of an unknown row; *bounded gets 1 when the row has a Dirichlet
 * flux or a completion term. */
static isph_real surrogate_diagonal(const isph_sim *s, int r, int *bounded) {
  const isph_grid *g = &s->grid;
  const isph_real vr = s->pvol[r];
  isph_real d = 0, edge = 0;
  long k;
  for (k = g->row[r]; k < g->row[r + 1]; k++) {
    const int j = g->col[k];
    if (j == r) continue;
    if (s->pact[j]) d -= s->mat[k];
    else if (j < s->n_fluid)
      edge += 2 * vr * s->pvol[j] * (2 / (s->rho[r] + s->rho[j])) * -s->plf[k];
  }
  edge += vr * completion(s, r);
  if (edge > 0) *bounded = 1;
  d += edge;
  return d > 0 && isph_finite(d) ? d : s->pdiag[r]; /* pdiag > 0 on unknowns (projection.c) */
}

/* The own slot of row r in the neighbour list (grid.h: every row holds its particle). */
static long self_slot(const isph_grid *g, int r) {
  long k;
  for (k = g->row[r]; k < g->row[r + 1]; k++)
    if (g->col[k] == r) return k;
  return -1;
}

static void surrogate(isph_sim *s) {
  const isph_grid *g = &s->grid;
  isph_real *inv = s->cg.inv_diag;
  long first = -1;
  int r, bounded = 0;
  for (r = 0; r < s->n; r++) {
    const long k = self_slot(g, r);
    const isph_real d = s->pact[r] ? surrogate_diagonal(s, r, &bounded) : 1;
    if (k < 0) continue; /* not reached: the grid lists every particle in its own row */
    if (s->pact[r] && first < 0) first = k;
    s->mat[k] = d;
    inv[r] = 1 / d;
  }
  if (!bounded && first >= 0) {
    r = g->col[first];
    s->mat[first] *= 2;
    inv[r] = 1 / s->mat[first];
  }
}

/* One SSOR application z = M^-1 r on S with factor w, M = (D + wL) D^-1
 * (D + wU) / (w (2 - w)) (Saad §10.2), rows swept in index order over
 * whole rows as in cg.c: z is zeroed first, so the forward sweep meets 0 at
 * and above the diagonal, and the backward sweep multiplies the lower
 * triangle by 0. */
static void ssor(const isph_sim *s, isph_real w, const isph_real *restrict r, isph_real *restrict z) {
  const long *restrict row = s->grid.row;
  const int *restrict col = s->grid.col;
  const isph_real *restrict val = s->mat, *restrict inv = s->cg.inv_diag;
  const int n = s->n;
  int i;
  for (i = 0; i < n; i++) z[i] = 0;
  for (i = 0; i < n; i++) { /* (D + wL) y = r, y in z */
    isph_real t = 0;
    long k;
    for (k = row[i]; k < row[i + 1]; k++) t += val[k] * z[col[k]];
    z[i] = (r[i] - w * t) * inv[i];
  }
  for (i = n - 1; i >= 0; i--) { /* (D + wU) z = D y */
    isph_real t = 0;
    long k;
    for (k = row[i]; k < row[i + 1]; k++) t += (isph_real)(col[k] > i) * val[k] * z[col[k]];
    z[i] -= w * t * inv[i];
  }
  for (i = 0; i < n; i++) z[i] *= w * (2 - w);
}

isph_status isph_projection_pc_setup(isph_sim *s, isph_error *err) {
  isph_csr S;
  int r;
  if (s->prm.preconditioner == ISPH_PRECOND_JACOBI) { /* M = diag(K + eps A) */
    for (r = 0; r < s->n; r++) s->cg.inv_diag[r] = s->pact[r] && s->pdiag[r] > 0 ? 1 / s->pdiag[r] : 1;
    return ISPH_OK;
  }
  surrogate(s);
  if (s->prm.preconditioner != ISPH_PRECOND_AMG) return ISPH_OK;
  S.n = s->n;
  S.ncols = s->n;
  S.row = s->grid.row;
  S.col = s->grid.col;
  S.val = s->mat;
  return isph_amg_setup(&s->amg, &S, s->cg.inv_diag, err);
}

void isph_projection_pc_apply(isph_sim *s, const isph_real *r, isph_real *z) {
  int i;
  if (s->prm.preconditioner == ISPH_PRECOND_AMG) {
    isph_amg_apply(&s->amg, r, z);
  } else if (s->prm.preconditioner == ISPH_PRECOND_SSOR) {
    ssor(s, s->prm.ssor_omega, r, z);
  } else {
    for (i = 0; i < s->n; i++) z[i] = s->cg.inv_diag[i] * r[i];
  }
}
