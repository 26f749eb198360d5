/* Helpers shared by the tests and benchmarks. */
#include "testutil.h"

#include "physics.h"

#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <string.h>

void *tu_alloc(size_t bytes) {
  void *p = malloc(bytes ? bytes : 1);
  if (!p) {
    fprintf(stderr, "tests: out of memory allocating %lu bytes\n", (unsigned long)bytes);
    abort();
  }
  return p;
}

void tu_free(void *p) { free(p); }

static FILE *open_ref(const char *name) {
  char path[512];
  snprintf(path, sizeof path, "cases/ref/%s", name);
  return fopen(path, "r");
}

int tu_read_csv(const char *name, int ncol, double *values, char (*labels)[32], int max_rows) {
  char line[1024];
  int rows = 0, header_seen = 0;
  FILE *f = open_ref(name);
  if (!f) return -1;
  while (rows < max_rows && fgets(line, sizeof line, f)) {
    char *p = line, *end;
    int c;
    if (line[0] == '#' || line[0] == '\n') continue;
    if (!header_seen) {
      header_seen = 1;
      continue;
    }
    for (c = 0; c < ncol; c++) {
      double v = strtod(p, &end);
      if (end == p) { /* text cell */
        char *comma = strchr(p, ',');
        size_t len = comma ? (size_t)(comma - p) : strcspn(p, "\r\n");
        if (c == 0 && labels) {
          if (len > 31) len = 31;
          memcpy(labels[rows], p, len);
          labels[rows][len] = '\0';
        }
        values[rows * ncol + c] = NAN;
        end = p + len;
      } else {
        values[rows * ncol + c] = v;
      }
      p = end;
      if (*p == ',') p++;
    }
    rows++;
  }
  fclose(f);
  return rows;
}

/* ---- whole cases ---------------------------------------------------------- */

int tu_load_case(const char *path, const char *const *sets, int nsets, isph_params *p) {
  static int lines[ISPH_PARAMS_LINES];
  isph_error err;
  isph_status st;
  char *text;
  long len;
  FILE *f = fopen(path, "rb");
  if (!f) {
    fprintf(stderr, "tests: cannot open %s\n", path);
    return -1;
  }
  fseek(f, 0, SEEK_END);
  len = ftell(f);
  fseek(f, 0, SEEK_SET);
  text = tu_alloc((size_t)len + 1);
  if (fread(text, 1, (size_t)len, f) != (size_t)len) len = 0;
  fclose(f);
  isph_error_clear(&err);
  st = isph_params_load(p, lines, text, (size_t)len, path, sets, nsets, &err);
  tu_free(text);
  if (st) fprintf(stderr, "tests: %s:%d: %s\n", err.file, err.line, err.message);
  return st;
}

int tu_parse_case(const char *text, isph_params *p) {
  static int lines[ISPH_PARAMS_LINES];
  isph_error err;
  isph_status st = isph_params_load(p, lines, text, strlen(text), "scene", NULL, 0, &err);
  if (st) fprintf(stderr, "tests: scene:%d: %s\n", err.line, err.message);
  return st;
}

isph_sim *tu_scene(const char *text) {
  isph_params p;
  return tu_parse_case(text, &p) ? NULL : tu_sim_new(&p);
}

isph_sim *tu_sim_new(const isph_params *p) {
  isph_sim *s = NULL;
  size_t bytes;
  void *arena = NULL;
  isph_error err;
  if (isph_sim_bytes(p, &bytes, &err) || !(arena = tu_alloc(bytes)) || isph_sim_init(&s, p, arena, bytes, &err)) {
    fprintf(stderr, "tests: set-up failed: %s\n", err.message);
    tu_free(arena);
    return NULL;
  }
  return s;
}

/* The simulation's record is the start of its arena (isph_sim_init). */
isph_sim *tu_dambreak(int across, const char *projection, const char *pc) {
  char sets[7][128];
  const char *ptr[7];
  const double dx = 0.146 / across, w = 3 * dx, tank = 4 * 0.146;
  isph_params prm;
  int k;
  snprintf(sets[0], sizeof sets[0], "dx=%.17g", dx);
  snprintf(sets[1], sizeof sets[1], "domain=%.17g %.17g %.17g 0.6", -w, -w, tank + w);
  snprintf(sets[2], sizeof sets[2], "wall.1=%.17g %.17g %.17g 0", -w, -w, tank + w);
  snprintf(sets[3], sizeof sets[3], "wall.2=%.17g 0 0 0.40", -w);
  snprintf(sets[4], sizeof sets[4], "wall.3=%.17g 0 %.17g 0.40", tank, tank + w);
  snprintf(sets[5], sizeof sets[5], "solver.preconditioner=%s", pc);
  snprintf(sets[6], sizeof sets[6], "solver.projection=%s", projection);
  for (k = 0; k < 7; k++) ptr[k] = sets[k];
  if (tu_load_case("cases/dam_break.case", ptr, 7, &prm)) return NULL;
  return tu_sim_new(&prm);
}

void tu_sim_free(isph_sim *s) { tu_free(s); }

int tu_run_until(isph_sim *s, double t) {
  isph_error err;
  while (s->t < t - 1e-12) {
    isph_status st = isph_step(s, &err);
    if (st) {
      fprintf(stderr, "tests: step %ld (t = %g s) failed: %s\n", s->step, s->t, err.message);
      return st;
    }
  }
  return 0;
}

/* ---- small shared pieces of the tests --------------------------------------- */

uint64_t tu_rng(uint64_t *state) {
  uint64_t r = *state;
  r ^= r << 13;
  r ^= r >> 7;
  r ^= r << 17;
  return *state = r;
}

double tu_rng_unit(uint64_t *state) { return (double)(tu_rng(state) >> 11) / 9007199254740992.0; }

double tu_uniform(uint64_t *state) { return tu_rng_unit(state) - 0.5; }

double tu_bed_pressure(const isph_sim *s, double rho, double g) {
  double pbed = 0, ybed = 1e9;
  int i, nbed = 0;
  for (i = 0; i < s->n_fluid; i++)
    if (s->y[i] < ybed) ybed = s->y[i];
  for (i = 0; i < s->n_fluid; i++)
    if (s->y[i] < ybed + 0.25 * s->prm.dx) {
      pbed += s->p[i];
      nbed++;
    }
  return pbed / nbed + rho * g * ybed;
}

int tu_skip_program(const char *why) {
  printf("[  SKIPPED ] %s\n", why);
  return 0;
}

double tu_fluid_mass(const isph_sim *s) {
  double m = 0;
  int i;
  for (i = 0; i < s->n_fluid; i++) m += (double)s->m[i];
  return m;
}
