/* Status codes and the caller-owned error record (no global error state).
 * 0 is success, negatives are failures (lwIP err.h, CMSIS-DSP arm_status). */
#ifndef ISPH_STATUS_H
#define ISPH_STATUS_H

#include <stdarg.h>
#include "isph/config.h"

typedef int isph_status;

#define ISPH_OK 0
#define ISPH_E_CAPACITY (-1) /* a fixed pool is full */
#define ISPH_E_INPUT (-2)    /* bad case file, key or value */
#define ISPH_E_NUMERIC (-3)  /* NaN or infinity in a field */
#define ISPH_E_SOLVER (-4)   /* CG breakdown or no convergence */
#define ISPH_E_DOMAIN (-5)   /* a particle left the domain */
#define ISPH_E_DT (-6)       /* time step fell below its floor */
#define ISPH_E_IO (-7)       /* a byte sink failed (full disk, no directory) */
#define ISPH_E_ARG (-8)      /* a function was called with invalid arguments */
#define ISPH_E_LOCKED (-9)   /* the output folder is in use by another run (its lock) */

typedef struct isph_error {
  isph_status code;
  char message[ISPH_MSG_MAX]; /* what happened and what to do about it */
  char file[ISPH_PATH_MAX];   /* case file, when one applies, else "" */
  int line;                   /* its line (1-based), 0 when none applies */
} isph_error;

/* Clear the record (code ISPH_OK, empty message). err may be NULL. */
void isph_error_clear(isph_error *err);

/* Fill the record with code and a printf-style message; returns code, so that
 * `return isph_error_set(err, ISPH_E_CAPACITY, "...", ...);` reads as one
 * statement. err may be NULL (then only the code is returned). */
isph_status isph_error_set(isph_error *err, isph_status code, const char *fmt, ...);

/* As isph_error_set, with the case file and line the error is about. */
isph_status isph_error_at(isph_error *err, isph_status code, const char *file, int line,
                          const char *fmt, ...);

/* The name of a status code, e.g. "capacity" for ISPH_E_CAPACITY. */
const char *isph_status_name(isph_status code);

#endif
