/* The isph command (src/cli/): options, the case, the commands. It is the
 * one part of src/ that may allocate and use stdio, and it sees only the
 * library's public headers (isph/isph.h). */
#ifndef ISPH_CLI_H
#define ISPH_CLI_H

#include <stdio.h>

#include "isph/isph.h"

#define ISPH_VERSION "0.1.0"

/* The command line, parsed. */
typedef struct cli {
  const char *command, *case_file, *out_dir, *restart;
  const char *sets[ISPH_CLI_MAX_SETS]; /* --set KEY=VALUE, --until, --every, --steps in order */
  int nsets, formats, quiet;
} cli;

/* The usage text of --help. */
extern const char cli_usage[];

/* Parse argv into c: 0, or 2 after printing the usage error. */
int cli_parse(int argc, char **argv, cli *c);

/* Print the error record as "isph:FILE:LINE: message" (control characters
 * escaped as \xNN); the exit status it calls for: 2 for a case-file or
 * argument error and a locked output folder, 1 otherwise. */
int cli_report(const isph_error *e);

/* text to f with control characters written as \xNN. */
void cli_print_escaped(FILE *f, const char *text);

/* isph check FRAME.bin: the state file on its own (isph_state_verify). */
int cli_check_state(const char *name, isph_error *err);

/* isph check CASE --restart FRAME.bin: the case, and the state as a restart
 * of it would read it. */
int cli_check_restart(const cli *c, const isph_params *p, isph_error *err);

/* isph info: the memory plan, models and capacities of the case. */
int cli_info(const cli *c, const isph_params *p, isph_error *err);

/* isph run (fingerprint 0) and isph fingerprint (1). */
int cli_simulate(const cli *c, const isph_params *p, isph_error *err, int fingerprint);

/* The commands on an output folder rather than a case: each takes the
 * arguments after its name and returns the exit status (0 ok, 1 failed,
 * 2 usage or input): isph plot DIR (plot.c), isph animate DIR (animate.c). */
int cli_plot(int argc, char **argv);
int cli_animate(int argc, char **argv);

#endif
