/* The isph command's options and messages (cli.h). */
#include <stdio.h>
#include <string.h>

#include "cli.h"

const char cli_usage[] =
    "Usage: isph COMMAND CASE [OPTION]...\n"
    "Incompressible SPH (projection ISPH) for free-surface flow, 2D.\n"
    "\n"
    "Commands:\n"
    "  run CASE          run the case, writing frames and series.csv\n"
    "  info CASE         memory plan (bytes, total and per particle), models, capacities\n"
    "  check CASE        read and check the case file only (with --restart FILE: and the\n"
    "                    state file against it)\n"
    "  check FRAME.bin   check a state file alone: version, length, checksum, values\n"
    "  fingerprint CASE  run and print the 64-bit hash of the final binary state\n"
    "  plot DIR          plots of DIR/series.csv against t (SVG and PNG in DIR):\n"
    "                    front, energy, energy ledger, CG iterations and residual, time step\n"
    "                    (marked by the limit that bound it), probes, gauges\n"
    "      --y COL,COL   one plot of these columns instead\n"
    "      --x COL       the column on the x axis (default t)\n"
    "      --xscale S[:LABEL], --yscale S[:LABEL]  draw x (and --y's columns) times S, the axis\n"
    "                    then named LABEL (a reference's units: t sqrt(g/H), P / (rho g H))\n"
    "      --title TEXT  the title of the --y plot\n"
    "      --ref FILE:COL[:XSCALE[:YSCALE[:LABEL]]]  overlay a reference CSV's column COL\n"
    "                    against its first column, scaled (repeatable; on the front plot)\n"
    "      --format LIST svg,png (default both)   -o DIR  where the plots go (default DIR)\n"
    "  animate DIR       DIR/animation.png from the PNG frames listed in DIR/frames.csv\n"
    "      --delay S     seconds per frame (default 0.2)\n"
    "\n"
    "Options:\n"
    "  -o, --output DIR      output folder (created if missing; default: out/<case name>)\n"
    "      --until T         end time in s (same as --set time.end=T)\n"
    "      --every DT        output interval in s (same as --set time.output_every=DT)\n"
    "      --steps N         stop after N steps (same as --set time.max_steps=N)\n"
    "      --format LIST     frame formats, comma-separated from csv,bin,vtk,png (default: all)\n"
    "      --set KEY=VALUE   override a case key (repeatable); see --print-defaults\n"
    "      --restart FILE    continue from a binary frame (frame_NNNNNN.bin, frame_failed.bin)\n"
    "                        written by a run of the same case; with the same -o folder the\n"
    "                        frame numbering, frames.pvd and series.csv go on from it\n"
    "      --quiet           no progress lines\n"
    "      --print-defaults  print every case key with its default, unit and range, as a case file\n"
    "  -h, --help            this help\n"
    "      --version         version and build precision\n"
    "\n"
    "Outputs in DIR: frame_NNNNNN.{csv,bin,vtp,png}, frames.pvd (ParaView), frames.csv,\n"
    "series.csv (one row per step), animation.png (the PNG frames animated).\n"
    "Progress and errors go to stderr.\n"
    "A failed run writes the last good state as frame_failed.bin (.csv) and the\n"
    "offending particle with its neighbours as frame_failed_particles.vtp.\n"
    "DIR/isph.lock holds the process id of the run writing there: a second run into DIR\n"
    "is refused; a lock left by a run that was killed is taken over.\n"
    "Exit status: 0 ok, 1 the run failed, 2 usage, case-file or state-file error,\n"
    "or DIR in use by another run.\n";

static int usage_error(const char *msg, const char *arg) {
  fprintf(stderr, "isph: %s%s%s\nTry 'isph --help'.\n", msg, arg ? " " : "", arg ? arg : "");
  return 2;
}

static int parse_formats(const char *list, int *formats) {
  char buf[128];
  char *tok;
  *formats = 0;
  if (strlen(list) >= sizeof buf) return -1;
  strcpy(buf, list);
  for (tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
    if (strcmp(tok, "csv") == 0) *formats |= ISPH_OUT_CSV;
    else if (strcmp(tok, "bin") == 0) *formats |= ISPH_OUT_BIN;
    else if (strcmp(tok, "vtk") == 0) *formats |= ISPH_OUT_VTK;
    else if (strcmp(tok, "png") == 0) *formats |= ISPH_OUT_PNG;
    else return -1;
  }
  return 0;
}

static char set_buf[3][64];

static int add_set(cli *c, const char *key, const char *value, int slot) {
  if (c->nsets == ISPH_CLI_MAX_SETS) return usage_error("too many --set options", NULL);
  snprintf(set_buf[slot], sizeof set_buf[slot], "%s=%s", key, value);
  c->sets[c->nsets++] = set_buf[slot];
  return 0;
}

int cli_parse(int argc, char **argv, cli *c) {
  int i, rc;
  memset(c, 0, sizeof *c);
  c->formats = ISPH_OUT_CSV | ISPH_OUT_BIN | ISPH_OUT_VTK | ISPH_OUT_PNG;
  for (i = 1; i < argc; i++) {
    const char *a = argv[i], *next = i + 1 < argc ? argv[i + 1] : NULL;
    rc = 0;
    if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
      if (!next) return usage_error("missing folder after", a);
      if (!next[0]) return usage_error("empty folder name after", a); /* not the current folder by accident */
      c->out_dir = argv[++i];
    } else if (strcmp(a, "--until") == 0 || strcmp(a, "--every") == 0 || strcmp(a, "--steps") == 0) {
      if (!next) return usage_error("missing value after", a);
      rc = add_set(c, a[2] == 'u' ? "time.end" : a[2] == 'e' ? "time.output_every" : "time.max_steps",
                   argv[++i], a[2] == 'u' ? 0 : a[2] == 'e' ? 1 : 2);
    } else if (strcmp(a, "--format") == 0) {
      if (!next || parse_formats(next, &c->formats) != 0)
        return usage_error("--format takes a comma-separated list of csv,bin,vtk,png, got", next ? next : "nothing");
      i++;
    } else if (strcmp(a, "--set") == 0) {
      if (!next) return usage_error("missing KEY=VALUE after", a);
      if (c->nsets == ISPH_CLI_MAX_SETS) return usage_error("too many --set options", NULL);
      c->sets[c->nsets++] = argv[++i];
    } else if (strcmp(a, "--restart") == 0) {
      if (!next || !next[0]) return usage_error("missing file after", a);
      c->restart = argv[++i];
    } else if (strcmp(a, "--quiet") == 0 || strcmp(a, "-q") == 0) {
      c->quiet = 1;
    } else if (a[0] == '-' && a[1]) {
      return usage_error("unknown option", a);
    } else if (!c->command) {
      c->command = a;
    } else if (!c->case_file) {
      c->case_file = a;
    } else {
      return usage_error("unexpected argument", a);
    }
    if (rc) return rc;
  }
  if (!c->command) return usage_error("missing command (run, info, check, fingerprint)", NULL);
  if (strcmp(c->command, "run") && strcmp(c->command, "info") && strcmp(c->command, "check") &&
      strcmp(c->command, "fingerprint"))
    return usage_error("unknown command", c->command);
  if (!c->case_file) return usage_error("missing case file after", c->command);
  return 0;
}

void cli_print_escaped(FILE *f, const char *text) {
  const unsigned char *t = (const unsigned char *)text;
  for (; *t; t++) {
    if (*t < 0x20 || *t == 0x7f) fprintf(f, "\\x%02x", (unsigned)*t); /* no raw escape codes on a terminal */
    else fputc(*t, f);
  }
}

int cli_report(const isph_error *e) {
  fputs("isph:", stderr);
  if (e->file[0]) cli_print_escaped(stderr, e->file);
  if (e->file[0] && e->line > 0) fprintf(stderr, ":%d", e->line);
  fputs(e->file[0] ? ": " : " ", stderr);
  cli_print_escaped(stderr, e->message);
  fputc('\n', stderr);
  return e->code == ISPH_E_INPUT || e->code == ISPH_E_ARG || e->code == ISPH_E_LOCKED ? 2 : 1;
}
