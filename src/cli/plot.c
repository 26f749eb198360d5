/* isph plot DIR (cli.h): the plots of DIR/series.csv (isph/pictures.h).
 * This file reads the arguments and owns the memory; the library reads and
 * draws. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static int usage(const char *msg, const char *arg) {
  fprintf(stderr, "isph plot: %s%s%s\nTry 'isph --help'.\n", msg, arg ? " " : "", arg ? arg : "");
  return 2;
}

static int report(const isph_error *e) {
  if (e->file[0] && e->line > 0) fprintf(stderr, "isph:%s:%d: %s\n", e->file, e->line, e->message);
  else fprintf(stderr, "isph: %s\n", e->message);
  return e->code == ISPH_E_IO || e->code == ISPH_E_CAPACITY ? 1 : 2;
}

/* "S[:LABEL]": the scale into *scale, the label (or NULL) into *label. */
static int scale_arg(const char *opt, char *arg, double *scale, const char **label) {
  char *end, *colon = strchr(arg, ':');
  if (colon) *colon = '\0';
  *scale = strtod(arg, &end);
  if (end == arg || *end || !(*scale != 0 && *scale == *scale)) {
    fprintf(stderr, "isph plot: %s takes S[:LABEL] with S a non-zero number, got '%s'\nTry 'isph --help'.\n", opt,
            arg);
    return 2;
  }
  *label = colon ? colon + 1 : NULL;
  return 0;
}

static int parse(int argc, char **argv, isph_plot_request *r) {
  int i;
  memset(r, 0, sizeof *r);
  r->svg = r->png = 1;
  for (i = 0; i < argc; i++) {
    const char *o = argv[i], *next = i + 1 < argc ? argv[i + 1] : NULL;
    if (strcmp(o, "--y") == 0 && next) r->ycols = argv[++i];
    else if (strcmp(o, "--x") == 0 && next) r->xcol = argv[++i];
    else if ((strcmp(o, "-o") == 0 || strcmp(o, "--output") == 0) && next) r->out = argv[++i];
    else if (strcmp(o, "--title") == 0 && next) r->title = argv[++i];
    else if (strcmp(o, "--xscale") == 0 && next) {
      if (scale_arg(o, argv[++i], &r->xscale, &r->xlabel)) return 2;
    } else if (strcmp(o, "--yscale") == 0 && next) {
      if (scale_arg(o, argv[++i], &r->yscale, &r->ylabel)) return 2;
    } else if (strcmp(o, "--ref") == 0 && next) {
      if (r->nrefs == ISPH_PLOT_MAX_REFS) return usage("too many --ref options", NULL);
      r->refs[r->nrefs++] = argv[++i];
    } else if (strcmp(o, "--format") == 0 && next) {
      const char *f = argv[++i];
      r->svg = strstr(f, "svg") != NULL;
      r->png = strstr(f, "png") != NULL;
      if (!r->svg && !r->png) return usage("--format takes svg, png or svg,png, got", f);
    } else if (strcmp(o, "--quiet") == 0 || strcmp(o, "-q") == 0) {
      r->quiet = 1;
    } else if (o[0] == '-') {
      return usage("unknown option or missing value:", o);
    } else if (!r->dir) {
      r->dir = o;
    } else {
      return usage("unexpected argument", o);
    }
  }
  if (!r->dir) return usage("missing output folder (isph plot DIR)", NULL);
  return 0;
}

int cli_plot(int argc, char **argv) {
  isph_plot_request r;
  isph_error err;
  size_t bytes = 0;
  void *buf;
  int rc = parse(argc, argv, &r);
  if (rc) return rc;
  isph_error_clear(&err);
  if (isph_plots_bytes(&r, &bytes, &err) != ISPH_OK) return report(&err);
  buf = malloc(bytes);
  if (!buf) return fprintf(stderr, "isph: cannot allocate the %lu bytes the plots need\n", (unsigned long)bytes), 1;
  if (isph_plots_write(&r, buf, bytes, NULL, &err) != ISPH_OK) rc = report(&err);
  free(buf);
  return rc;
}
