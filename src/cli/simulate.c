/* isph run and isph fingerprint (cli.h): the arena, the PNG buffer and the
 * copy of the last good state allocated here, the output folder made, the
 * run handed to the library. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"

/* Make dir and its parents; 0, or -1 with errno (ENOTDIR: dir is a file). */
static int make_dir(const char *dir) {
  struct stat st;
  char buf[ISPH_RUN_PATH_MAX];
  size_t i, n = strlen(dir);
  if (n >= sizeof buf) return -1;
  strcpy(buf, dir);
  for (i = 1; i <= n; i++)
    if (buf[i] == '/' || buf[i] == '\0') {
      char keep = buf[i];
      buf[i] = '\0';
      if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
      buf[i] = keep;
    }
  if (stat(dir, &st) != 0) return -1;
  if (!S_ISDIR(st.st_mode)) return errno = ENOTDIR, -1;
  return 0;
}

static void default_dir(const char *case_file, char *out, size_t n) {
  const char *base = strrchr(case_file, '/');
  size_t len;
  base = base ? base + 1 : case_file;
  len = strcspn(base, ".");
  snprintf(out, n, "out/%.*s", (int)len, base);
}

/* The run and what it says at the end; the exit status. */
static int run(const cli *c, isph_sim *sim, isph_run_options *o, isph_error *err, int fingerprint) {
  static isph_run_state rs; /* large: not on the stack */
  isph_view v;
  if (isph_run(sim, o, &rs, err) != ISPH_OK) return cli_report(err);
  isph_sim_view(sim, &v);
  if (fingerprint)
    printf("%016llx step %ld t %.17g\n", (unsigned long long)isph_state_fingerprint(sim), v.step, v.t);
  else if (!c->quiet)
    fprintf(stderr, "isph: done: %ld steps to t = %.6g s, %ld CG iterations; output in %s\n", v.step, v.t,
            v.stats->cg_iterations_total, o->dir);
  return 0;
}

int cli_simulate(const cli *c, const isph_params *p, isph_error *err, int fingerprint) {
  isph_sim *sim;
  isph_run_options o;
  char dir[ISPH_RUN_PATH_MAX];
  size_t bytes;
  void *arena, *backup = NULL;
  int rc = 0;
  isph_status st;
  if (c->out_dir && strlen(c->out_dir) > ISPH_RUN_DIR_MAX) { /* before a folder of it is made */
    fprintf(stderr,
            "isph: output folder name of %lu bytes is longer than the %d bytes allowed (ISPH_RUN_DIR_MAX: "
            "ISPH_RUN_PATH_MAX=%d less 32 for the file names): use a shorter path\n",
            (unsigned long)strlen(c->out_dir), ISPH_RUN_DIR_MAX, ISPH_RUN_PATH_MAX);
    return 2;
  }
  st = isph_sim_bytes(p, &bytes, err);
  if (st) return cli_report(err);
  arena = malloc(bytes);
  if (!arena) return fprintf(stderr, "isph: cannot allocate the %lu-byte arena\n", (unsigned long)bytes), 1;
  st = isph_sim_init(&sim, p, arena, bytes, err);
  if (!st && c->restart) st = isph_state_read(sim, c->restart, err);
  if (st) {
    free(arena);
    return cli_report(err);
  }
  memset(&o, 0, sizeof o);
  if (c->out_dir) snprintf(dir, sizeof dir, "%s", c->out_dir);
  else default_dir(c->case_file, dir, sizeof dir);
  o.dir = dir;
  o.formats = fingerprint ? 0 : c->formats;
  o.quiet = c->quiet || fingerprint;
  o.series = !fingerprint;
  o.image_bytes = (unsigned long)isph_run_image_bytes(p); /* the pixels and the PNG compressor's memory */
  o.image = (o.formats & ISPH_OUT_PNG) ? malloc(o.image_bytes) : NULL;
  o.restart = c->restart != NULL;
  o.backup_bytes = isph_state_snapshot_bytes(sim);
  o.backup = backup = fingerprint ? NULL : malloc(o.backup_bytes);
  if (((o.formats & ISPH_OUT_PNG) && !o.image) || (!fingerprint && !backup)) {
    fprintf(stderr, "isph: cannot allocate the PNG buffer (%lu bytes) and the state copy (%lu bytes)\n",
            o.image_bytes, (unsigned long)o.backup_bytes);
    rc = 1;
  } else if (!fingerprint && make_dir(dir) != 0) {
    fputs("isph: cannot create output folder ", stderr);
    cli_print_escaped(stderr, dir);
    fprintf(stderr, ": %s\n", errno == ENOTDIR ? "it or a folder above it is not a directory" : strerror(errno));
    rc = 1;
  } else {
    rc = run(c, sim, &o, err, fingerprint);
  }
  free(backup);
  free(o.image);
  free(arena);
  return rc;
}
