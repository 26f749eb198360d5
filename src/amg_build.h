/* The AMG preconditioner's files share these (private to src/amg_*.c):
 *   amg_carve.c    the memory plan and the carving of the hierarchy
 *   amg_coarsen.c  one level's aggregates, prolongation P and restriction R = P^T
 *   amg_setup.c    the Galerkin product P^T A P, the coarsest level's Cholesky
 *                  factor, the set-up of the whole hierarchy
 *   amg_cycle.c    the V-cycle (isph_amg_apply)
 * The method and its sources are described in amg.h and at the top of each file. */
#ifndef ISPH_AMG_BUILD_H
#define ISPH_AMG_BUILD_H

#include "amg.h"

/* Packed lower triangle of the coarsest level's factor, j <= i. */
#define TRI(i, j) ((long)(i) * ((i) + 1) / 2 + (j))

/* Entry (i, col) of the row being built in a sparse accumulator: acc holds
 * the values by column, mark the column's place in list (-1: not yet in the
 * row), list the row's columns in the order they first appeared. */
static inline void accumulate(isph_real *acc, int *mark, int *list, int *len, int col, isph_real v) {
  if (mark[col] < 0) {
    mark[col] = *len;
    list[(*len)++] = col;
    acc[col] = v;
  } else {
    acc[col] += v;
  }
}

/* amg_coarsen.c: the aggregates of level L (L->agg; returns their count), its
 * prolongation P to nc aggregates (0 when P does not fit the carving), and
 * R = P^T into m->r_*. */
int isph_amg_aggregate(isph_amg *m, const isph_amg_level *L);
int isph_amg_prolongation(isph_amg *m, isph_amg_level *L, int nc);
void isph_amg_restriction(isph_amg *m, const isph_amg_level *L, int nc);

#endif
