/* isph check on a state file (cli.h): alone, or against the case that would
 * continue from it. */
#include <stdio.h>
#include <stdlib.h>

#include "cli.h"

int cli_check_state(const char *name, isph_error *err) {
  isph_state_info i;
  if (isph_state_verify(name, &i, err) != ISPH_OK) return cli_report(err);
  cli_print_escaped(stdout, name);
  printf(": ok: isph state version %lu, %lu-byte reals, step %ld, t = %.9g s, dt = %.3g s, %d particles (%d fluid), "
         "%ld taken out (%.6g kg/m), model arrays %lu, %llu bytes, checksum %016llx\n",
         i.version, i.real_bytes, i.step, i.t, i.dt, i.n, i.n_fluid, i.n_out, i.mass_out, i.models,
         (unsigned long long)i.bytes, (unsigned long long)i.checksum);
  return 0;
}

int cli_check_restart(const cli *c, const isph_params *p, isph_error *err) {
  isph_sim *sim;
  isph_view v;
  size_t bytes;
  void *arena;
  isph_status st = isph_sim_bytes(p, &bytes, err);
  if (st) return cli_report(err);
  arena = malloc(bytes);
  if (!arena) return fprintf(stderr, "isph: cannot allocate the %lu-byte arena\n", (unsigned long)bytes), 1;
  st = isph_sim_init(&sim, p, arena, bytes, err);
  if (!st) st = isph_state_read(sim, c->restart, err);
  if (st) {
    free(arena);
    return cli_report(err);
  }
  isph_sim_view(sim, &v);
  cli_print_escaped(stdout, c->case_file);
  fputs(": ok; ", stdout);
  cli_print_escaped(stdout, c->restart);
  printf(": ok, a state of this case at step %ld, t = %.9g s\n", v.step, v.t);
  free(arena);
  return 0;
}
