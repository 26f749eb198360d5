/* isph on a board: the built-in case (bare.h, generated from a case file at
 * build time) parsed into a static parameter set, the arena a static buffer
 * of ISPH_BARE_ARENA_BYTES, a fixed number of steps, then the fingerprint of
 * the final state (the same hash `isph fingerprint CASE --steps N` prints on a
 * host) and what the run cost: the board's clock, stack, heap, arena and the
 * neighbour pool's high-water mark.
 *
 * Command line (semihosting SYS_GET_CMDLINE; qemu: -semihosting-config
 * arg=isph,arg=--steps,arg=N): --steps N (0: to the case's time.end),
 * --set KEY=VALUE (a case key, as on the host, with ',' between the
 * components of a vector: --set gravity=0,-9.81; repeatable), --trace (one
 * trace line per step, isph_state_trace), --info (the memory plan only), --state FILE
 * (write the final binary state to FILE on the host).
 * Exit status as the host command: 0 ok, 1 the run failed, 2 usage or case.
 * Like the host's command (src/cli/), it sees only the library's public
 * headers; the board's services (console, command line, RAM files, stack
 * and heap use) are the bare port's (port/bare/bare.h). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bare.h"
#include "isph/isph.h"
#include "port.h"

/* The arena [bytes]: the largest scene the image can run. */
#ifndef ISPH_BARE_ARENA_BYTES
#define ISPH_BARE_ARENA_BYTES 3145728
#endif
/* Steps run when the command line does not say (0: to time.end). */
#ifndef ISPH_BARE_STEPS
#define ISPH_BARE_STEPS 250
#endif
#define PROGRESS_EVERY 50
#define CMDLINE_MAX 512
#define MAX_SETS 8
#define STATE_RAM "ram:final.bin"

typedef struct options {
  long steps;
  int trace, info, nsets;
  const char *state;
  const char *sets[MAX_SETS];
} options;

static double arena[(ISPH_BARE_ARENA_BYTES + sizeof(double) - 1) / sizeof(double)]; /* 8-aligned */
static int lines[ISPH_PARAMS_LINES]; /* the line of each case key */
static isph_params prm;
static isph_sim *sim;
static char cmdline[CMDLINE_MAX];

static void out(int stream, const char *fmt, ...) {
  char line[ISPH_TRACE_MAX + 2];
  va_list ap;
  int k;
  va_start(ap, fmt);
  k = vsnprintf(line, sizeof line - 1, fmt, ap);
  va_end(ap);
  if (k < 0) return;
  if ((size_t)k > sizeof line - 2) k = (int)sizeof line - 2;
  line[k] = '\n';
  isph_bare_console_write(stream, line, (size_t)k + 1);
}

static int report(const isph_error *e) {
  if (e->file[0] && e->line > 0) out(2, "isph:%s:%d: %s", e->file, e->line, e->message);
  else if (e->file[0]) out(2, "isph:%s: %s", e->file, e->message);
  else out(2, "isph: %s", e->message);
  return e->code == ISPH_E_INPUT || e->code == ISPH_E_ARG ? 2 : 1;
}

static void hex64(char *buf, uint64_t h) {
  sprintf(buf, "%08lx%08lx", (unsigned long)(h >> 32), (unsigned long)(h & 0xFFFFFFFFu));
}

/* Words of the command line after the program's name. */
static int parse_options(options *o) {
  char *w;
  o->steps = ISPH_BARE_STEPS;
  o->trace = o->info = o->nsets = 0;
  o->state = NULL;
  if (isph_bare_cmdline(cmdline, sizeof cmdline) != 0) return 0;
  w = strtok(cmdline, " ");
  for (w = w ? strtok(NULL, " ") : NULL; w; w = strtok(NULL, " ")) {
    char *end;
    if (strcmp(w, "--trace") == 0) o->trace = 1;
    else if (strcmp(w, "--info") == 0) o->info = 1;
    else if (strcmp(w, "--state") == 0 && (o->state = strtok(NULL, " ")) != NULL) continue;
    else if (strcmp(w, "--set") == 0 && o->nsets < MAX_SETS && (w = strtok(NULL, " ")) != NULL) {
      for (end = w; *end; end++) /* the words cannot hold spaces: ',' separates components */
        if (*end == ',') *end = ' ';
      o->sets[o->nsets++] = w;
    }
    else if (strcmp(w, "--steps") == 0 && (w = strtok(NULL, " ")) != NULL) {
      o->steps = strtol(w, &end, 10);
      if (*end || o->steps < 0) return out(2, "isph: --steps takes a count >= 0, got '%s'", w), 2;
    } else {
      return out(2, "isph: unknown or incomplete option '%s' (--steps N, --set KEY=VALUE "
                "(at most %d), --trace, --info, --state FILE)", w, MAX_SETS), 2;
    }
  }
  return 0;
}

static int load_case(const options *o, isph_error *err) {
  static const char *sets[MAX_SETS + 1];
  static char steps[48];
  int k, n = 0;
  for (k = 0; k < o->nsets; k++) sets[n++] = o->sets[k];
  if (o->steps > 0) { /* as `isph ... --steps N` */
    snprintf(steps, sizeof steps, "time.max_steps=%ld", o->steps);
    sets[n++] = steps;
  }
  if (isph_params_load(&prm, lines, (const char *)isph_bare_case_text, isph_bare_case_len, isph_bare_case_name, sets,
                       n, err) != ISPH_OK)
    return report(err);
  return 0;
}

static int plan(size_t *bytes, isph_error *err) {
  int nf, nw;
  isph_status st = isph_sim_count(&prm, &nf, &nw, err);
  if (!st) st = isph_sim_bytes(&prm, bytes, err);
  if (st) return report(err);
  out(1, "cortex-m case %s: %d particles (%d fluid, %d wall), %s, capacity.neighbours %d, capacity.wall_neighbours %d "
         "(0: from the kernel)", isph_bare_case_name, nf + nw, nf, nw, ISPH_REAL_NAME, prm.neighbours, prm.wall_neighbours);
  out(1, "cortex-m arena %lu bytes (%.1f bytes per particle) of ISPH_BARE_ARENA_BYTES %lu", (unsigned long)*bytes,
      (double)*bytes / (double)(nf + nw), (unsigned long)sizeof arena);
  if (*bytes > sizeof arena) {
    out(2, "isph: the case needs a %lu-byte arena > ISPH_BARE_ARENA_BYTES = %lu: rebuild with "
           "make cross CROSS_ARENA=%lu if the board's RAM holds it, or coarsen dx", (unsigned long)*bytes,
        (unsigned long)sizeof arena, (unsigned long)*bytes);
    return 1;
  }
  return 0;
}

static void trace(const options *o) {
  char line[ISPH_TRACE_MAX];
  if (!o->trace) return;
  isph_state_trace(sim, line, sizeof line);
  out(1, "%s", line);
}

/* Steps to the end; the neighbour pool's fullest use goes to *pool_max. */
static int run(const options *o, long *pool_max, isph_error *err) {
  static isph_view v; /* static, as the rest of the board's state: the stack is small */
  trace(o);
  *pool_max = 0;
  while (!isph_sim_finished(sim)) {
    isph_status st = isph_step(sim, err);
    isph_sim_view(sim, &v);
    if (st) {
      out(2, "isph: step %ld, t = %.9g s failed", v.step, v.t);
      return report(err) == 2 ? 2 : 1;
    }
    if (v.neighbours > *pool_max) *pool_max = v.neighbours;
    trace(o);
    if (v.step % PROGRESS_EVERY == 0)
      out(2, "step %ld  t %.5g s  dt %.3g s  cg %d it (res %.1e)  max|u| %.3g m/s", v.step, v.t, (double)v.dt,
          v.stats->cg_iterations, (double)v.stats->cg_residual, (double)v.stats->max_speed);
  }
  return 0;
}

/* The state through the RAM sink: its bytes must hash to the fingerprint. */
static int check_ram_state(uint64_t fp, isph_error *err) {
  size_t len = 0;
  const unsigned char *b;
  char h[17];
  if (ISPH_BARE_RAM_FILES == 0 || isph_state_bytes(sim) > ISPH_BARE_RAM_FILE_BYTES) {
    out(1, "cortex-m ram sink check skipped: the state takes %lu bytes; ISPH_BARE_RAM_FILES = %d of %lu bytes",
        (unsigned long)isph_state_bytes(sim), ISPH_BARE_RAM_FILES, (unsigned long)ISPH_BARE_RAM_FILE_BYTES);
    return 0;
  }
  if (isph_state_write(sim, STATE_RAM, err) != ISPH_OK) return report(err);
  b = isph_bare_ram_file(STATE_RAM, &len);
  if (!b || isph_state_image_hash(b, len) != fp) {
    out(2, "isph: the state written to %s does not hash to the fingerprint", STATE_RAM);
    return 1;
  }
  hex64(h, fp);
  out(1, "cortex-m ram sink %s: %lu bytes, hash %s (= fingerprint)", STATE_RAM, (unsigned long)len, h);
  return 0;
}

int main(void) {
  options o;
  static isph_view v;
  isph_error err;
  size_t bytes;
  long pool_max, steps;
  double t0, t1;
  char h[17];
  int rc;
  uint64_t fp;
  isph_error_clear(&err);
  if ((rc = parse_options(&o)) != 0 || (rc = load_case(&o, &err)) != 0 || (rc = plan(&bytes, &err)) != 0)
    return rc;
  if (o.info) return 0;
  if (isph_sim_init(&sim, &prm, arena, sizeof arena, &err) != ISPH_OK) return report(&err);
  t0 = isph_port_clock();
  rc = run(&o, &pool_max, &err);
  t1 = isph_port_clock();
  if (rc) return rc;
  isph_sim_view(sim, &v);
  steps = v.step ? v.step : 1;
  fp = isph_state_fingerprint(sim);
  hex64(h, fp);
  out(1, "cortex-m fingerprint %s steps %ld t %.17g", h, v.step, v.t);
  out(1, "cortex-m time %.3f s on the board's clock: %.2f ms per step, %.2f us per particle-step, "
         "%ld CG iterations", t1 - t0, 1e3 * (t1 - t0) / (double)steps,
      1e6 * (t1 - t0) / ((double)steps * (double)v.n), v.stats->cg_iterations_total);
  out(1, "cortex-m neighbour pool high-water %ld of %ld entries (%.1f per particle; %d per fluid and %d per wall "
         "particle carved)", pool_max, v.neighbour_pool, (double)pool_max / (double)v.n, v.row_fluid, v.row_wall);
  if ((rc = check_ram_state(fp, &err)) != 0) return rc;
  if (o.state && isph_state_write(sim, o.state, &err) != ISPH_OK) return report(&err);
  if (o.state) out(1, "cortex-m state written to %s (semihosting)", o.state);
  out(1, "cortex-m stack %lu bytes used, C library heap %lu bytes", (unsigned long)isph_bare_stack_used(),
      (unsigned long)isph_bare_heap_used());
  return 0;
}
