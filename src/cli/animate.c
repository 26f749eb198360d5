/* isph animate DIR (cli.h): the PNG frames listed in DIR/frames.csv as one
 * animated PNG, DIR/animation.png (isph/pictures.h); what a run with PNG
 * frames does at its end, again, for example after a restart or with
 * another delay. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static int usage(const char *msg, const char *arg) {
  fprintf(stderr, "isph animate: %s%s%s\nTry 'isph --help'.\n", msg, arg ? " " : "", arg ? arg : "");
  return 2;
}

int cli_animate(int argc, char **argv) {
  const char *dir = NULL, *out = NULL;
  double delay = 0.2;
  int i, n = 0, quiet = 0;
  isph_error err;
  for (i = 0; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--delay") == 0 && i + 1 < argc) {
      char *end;
      delay = strtod(argv[++i], &end);
      if (*end || !(delay >= 0.01 && delay <= 60)) return usage("--delay takes seconds in [0.01, 60], got", argv[i]);
    } else if ((strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) && i + 1 < argc) {
      out = argv[++i];
    } else if (strcmp(a, "--quiet") == 0 || strcmp(a, "-q") == 0) {
      quiet = 1;
    } else if (a[0] == '-') {
      return usage("unknown option or missing value:", a);
    } else if (!dir) {
      dir = a;
    } else {
      return usage("unexpected argument", a);
    }
  }
  if (!dir) return usage("missing output folder (isph animate DIR)", NULL);
  isph_error_clear(&err);
  if (isph_animation_write(dir, out, delay, &n, &err) != ISPH_OK) {
    fprintf(stderr, "isph: %s\n", err.message);
    return err.code == ISPH_E_IO ? 1 : 2;
  }
  if (!quiet) fprintf(stderr, "isph: %s/%s: %d frames, %g s each\n", dir, out ? out : "animation.png", n, delay);
  return 0;
}
