/* Reference decoders for the picture tests (tests/support/refdecode.h). Tests may
 * allocate and call the shell. */
#define _POSIX_C_SOURCE 200809L
#include "refdecode.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void scratch(char *path, size_t n, const char *what) {
  static int counter;
  const char *tmp = getenv("TMPDIR");
  snprintf(path, n, "%s/isph-test-%ld-%d-%s", tmp && tmp[0] ? tmp : "/tmp", (long)getpid(), counter++, what);
}

static int put(const char *path, const void *bytes, size_t n) {
  FILE *f = fopen(path, "wb");
  int ok = f && fwrite(bytes, 1, n, f) == n;
  if (f && fclose(f) != 0) ok = 0;
  return ok ? 0 : -1;
}

static unsigned char *get(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  unsigned char *buf = NULL;
  size_t cap = 0, n = 0;
  if (!f) return NULL;
  for (;;) {
    size_t got;
    if (n == cap) {
      unsigned char *nb = realloc(buf, cap = cap * 2 + 65536);
      if (!nb) break;
      buf = nb;
    }
    got = fread(buf + n, 1, cap - n, f);
    n += got;
    if (got == 0) break;
  }
  fclose(f);
  *len = n;
  return buf;
}

/* Run cmd; its first output line into msg; returns the exit status. */
static int run(const char *cmd, char *msg, size_t msglen) {
  char line[512];
  FILE *p = popen(cmd, "r");
  int st;
  if (msg && msglen) msg[0] = '\0';
  if (!p) return -1;
  while (fgets(line, sizeof line, p))
    if (msg && msglen && !msg[0]) snprintf(msg, msglen, "%s", line);
  st = pclose(p);
  return st == -1 ? -1 : (st >> 8) & 0xFF;
}

int ref_have_python(void) { return run("python3 -c 'import zlib, xml.etree.ElementTree' 2>&1", NULL, 0) == 0; }

int ref_png(const void *png, size_t n, unsigned char **rgb, size_t *len, int *width, int *height, int *frames,
            int *delays, int max_frames, char *msg, size_t msglen) {
  char in[512], out[512], txt[600], cmd[2048];
  FILE *f;
  int k, rc = -1;
  *rgb = NULL;
  scratch(in, sizeof in, "in.png");
  scratch(out, sizeof out, "out.raw");
  snprintf(txt, sizeof txt, "%s.txt", out);
  if (put(in, png, n) != 0) return -1;
  snprintf(cmd, sizeof cmd, "python3 tests/support/pngdecode.py png '%s' '%s' 2>&1", in, out);
  if (run(cmd, msg, msglen) == 0 && (f = fopen(txt, "r")) != NULL) {
    if (fscanf(f, "%d %d %d", width, height, frames) == 3) {
      rc = 0;
      for (k = 0; k < *frames; k++) {
        int x, y, w, h, dn, dd, dop, bop;
        if (fscanf(f, "%d %d %d %d %d %d %d %d", &x, &y, &w, &h, &dn, &dd, &dop, &bop) != 8) rc = -1;
        if (k < max_frames && delays) delays[k] = dd > 0 ? (int)(1000.0 * dn / dd + 0.5) : 10 * dn;
      }
    }
    fclose(f);
    if (rc == 0 && !(*rgb = get(out, len))) rc = -1;
  }
  remove(in);
  remove(out);
  remove(txt);
  return rc;
}

int ref_inflate(const void *z, size_t n, unsigned char **out, size_t *len, char *msg, size_t msglen) {
  char in[512], o[512], cmd[1200];
  int rc = -1;
  *out = NULL;
  scratch(in, sizeof in, "in.z");
  scratch(o, sizeof o, "out.bin");
  if (put(in, z, n) != 0) return -1;
  snprintf(cmd, sizeof cmd, "python3 tests/support/pngdecode.py inflate '%s' '%s' 2>&1", in, o);
  if (run(cmd, msg, msglen) == 0 && (*out = get(o, len)) != NULL) rc = 0;
  remove(in);
  remove(o);
  return rc;
}

int ref_pngcheck(const void *png, size_t n, char *msg, size_t msglen) {
  char in[512], cmd[1200];
  int st;
  if (run("command -v pngcheck >/dev/null 2>&1", NULL, 0) != 0) return -1;
  scratch(in, sizeof in, "check.png");
  if (put(in, png, n) != 0) return 1;
  snprintf(cmd, sizeof cmd, "pngcheck -q '%s' 2>&1", in);
  st = run(cmd, msg, msglen);
  remove(in);
  return st == 0 ? 0 : 1;
}

int ref_svg_count(const void *svg, size_t n, const char *tag, char *msg, size_t msglen) {
  char in[512], cmd[1200], line[1024];
  const char *p;
  int st, count = 0;
  scratch(in, sizeof in, "plot.svg");
  if (put(in, svg, n) != 0) return -1;
  snprintf(cmd, sizeof cmd, "python3 tests/support/pngdecode.py svg '%s' 2>&1", in);
  st = run(cmd, line, sizeof line);
  remove(in);
  if (msg && msglen) snprintf(msg, msglen, "%s", line);
  if (st != 0) return -1;
  for (p = line; (p = strstr(p, tag)) != NULL; p++)
    if ((p == line || p[-1] == ' ') && p[strlen(tag)] == '=') {
      count = atoi(p + strlen(tag) + 1);
      break;
    }
  return count;
}
