/* isph: the command line (POSIX). It reads the case file, sizes and
 * allocates the one arena, and hands everything else to the library through
 * its public headers (cli.h); the commands on an output folder (isph plot,
 * isph animate) take their own arguments. Exit status: 0 ok, 1 run failed, 2 usage or
 * case-file error. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "cli.h"

/* The whole file, or NULL with errno set (a folder is EISDIR: fopen takes one). */
static char *read_file(const char *name, size_t *len) {
  FILE *f = fopen(name, "rb");
  struct stat st;
  char *buf = NULL;
  size_t cap = 0, n = 0;
  int bad = 0;
  if (!f) return NULL;
  if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
    fclose(f);
    errno = EISDIR;
    return NULL;
  }
  for (;;) {
    if (n + 4096 > cap) {
      char *nb = realloc(buf, cap = 2 * cap + 8192);
      if (!nb) {
        bad = ENOMEM;
        break;
      }
      buf = nb;
    }
    {
      size_t got = fread(buf + n, 1, cap - n, f);
      n += got;
      if (got == 0) break;
    }
  }
  if (!bad && ferror(f)) bad = errno ? errno : EIO;
  fclose(f);
  if (bad) {
    free(buf);
    errno = bad;
    return NULL;
  }
  *len = n;
  return buf;
}

static int load_case(const cli *c, isph_params *p, isph_error *err) {
  static int lines[ISPH_PARAMS_LINES];
  size_t len = 0;
  char *text = read_file(c->case_file, &len);
  isph_status st;
  if (!text) {
    fputs("isph: cannot read case file ", stderr);
    cli_print_escaped(stderr, c->case_file);
    fprintf(stderr, ": %s\n", strerror(errno));
    return 2;
  }
  st = isph_params_load(p, lines, text, len, c->case_file, c->sets, c->nsets, err);
  free(text);
  return st ? cli_report(err) : 0;
}

/* The file starts as a state file does ("ISPHSTAT"): isph check verifies it alone. */
static int is_state_file(const char *name) {
  char magic[8];
  FILE *f = fopen(name, "rb");
  int yes;
  if (!f) return 0;
  yes = fread(magic, 1, 8, f) == 8 && memcmp(magic, "ISPHSTAT", 8) == 0;
  fclose(f);
  return yes;
}

int main(int argc, char **argv) {
  cli c;
  isph_params p;
  isph_error err;
  int i, rc;
  for (i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) return fputs(cli_usage, stdout), 0;
    if (strcmp(argv[i], "--version") == 0) {
#ifdef _OPENMP /* make THREADS=1 */
      return printf("isph %s (%s precision, OpenMP: %d threads)\n", ISPH_VERSION, ISPH_REAL_NAME,
                    omp_get_max_threads()),
             0;
#else
      return printf("isph %s (%s precision)\n", ISPH_VERSION, ISPH_REAL_NAME), 0;
#endif
    }
    if (strcmp(argv[i], "--print-defaults") == 0)
      return isph_params_write_defaults("/dev/stdout", &err) == ISPH_OK ? 0 : cli_report(&err);
  }
  if (argc > 1 && strcmp(argv[1], "plot") == 0) return cli_plot(argc - 2, argv + 2);
  if (argc > 1 && strcmp(argv[1], "animate") == 0) return cli_animate(argc - 2, argv + 2);
  rc = cli_parse(argc, argv, &c);
  if (rc) return rc;
  isph_error_clear(&err);
  if (strcmp(c.command, "check") == 0 && is_state_file(c.case_file)) return cli_check_state(c.case_file, &err);
  rc = load_case(&c, &p, &err);
  if (rc) return rc;
  if (strcmp(c.command, "check") == 0 && c.restart) return cli_check_restart(&c, &p, &err);
  if (strcmp(c.command, "check") == 0) return printf("%s: ok\n", c.case_file), 0;
  if (strcmp(c.command, "info") == 0) return cli_info(&c, &p, &err);
  return cli_simulate(&c, &p, &err, strcmp(c.command, "fingerprint") == 0);
}
