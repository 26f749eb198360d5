/* isph: the whole public API in one include. A program that embeds the
 * solver includes this and links libisph.a and a port (libisph_port.a:
 * port/posix on a host). See tests/tools/embed_example.c. */
#ifndef ISPH_ISPH_H
#define ISPH_ISPH_H

#include "isph/config.h"   /* capacities and switches */
#include "isph/ledger.h"   /* the energy ledger of a step */
#include "isph/output.h"   /* what a run writes: formats, options, run state */
#include "isph/params.h"   /* the parameters of a case, reading and checking a case */
#include "isph/pictures.h" /* pictures of an output folder: plots, the animation */
#include "isph/real.h"     /* isph_real: float or double */
#include "isph/run.h"      /* a whole run: frames, series, failures, restarts */
#include "isph/sim.h"      /* the simulation: set-up, memory plan, steps, view */
#include "isph/state.h"    /* the binary state: fingerprint, frames, snapshots */
#include "isph/status.h"   /* status codes and the error record */

#endif
