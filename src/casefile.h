/* A strict INI-like case-file reader driven by a table of keys (inih-style:
 * fixed line buffer, the line of the first error reported). src/casefile.c
 * reads the lines, sections and keys, src/casevalue.c the values (both on
 * the private src/casectx.h), src/casedefaults.c the defaults.
 *
 * Syntax: `# comment` or `; comment` lines; `[section]` lines set a prefix, so
 * `tolerance = 1e-8` under `[solver]` is the key `solver.tolerance`; `key = value`
 * lines, with an optional trailing `# comment`. Array keys are numbered:
 * `fluid.1 = 0 0 0.5 1`, `fluid.2 = ...` (1-based, at most `count`).
 * Every value is checked: unknown key, duplicate key, bad number, wrong number
 * of components, out-of-range value, unknown enumeration name, a line longer
 * than ISPH_CASE_MAX_LINE: each is ISPH_E_INPUT with file and line in the
 * error record and a message saying what was expected.
 *
 * Details of the syntax:
 * - Lines end with LF or CRLF; the last line needs no newline; a UTF-8 byte
 *   order mark at the start is skipped; a NUL byte is an error. A line may
 *   hold ISPH_CASE_MAX_LINE - 1 bytes (CR and LF not counted).
 * - Full-line comments start with '#' or ';'; trailing comments with '#'.
 * - Keys above the first `[section]` have no prefix; a section may be opened
 *   again later. `[name]` must be the prefix of some key ("solver" for
 *   "solver.tolerance"). The same key reached with and without a section
 *   (`solver.tolerance = 1` and `tolerance = 2` under `[solver]`) is a duplicate.
 * - Numbers: decimal only (strtod/strtol, '.' as the decimal point since the
 *   solver never calls setlocale); no nan, inf or hex; no trailing text; a
 *   value the isph_real (or int) type cannot hold is an error, as is one
 *   outside [min, max]. Components are separated by spaces or tabs.
 * - Booleans: exactly yes|no|true|false|on|off|1|0. Enumerations: exactly one
 *   of the names in `choices` (case-sensitive).
 * - Numbered keys run 1, 2, ..., N without gaps: a file that sets fluid.1 and
 *   fluid.3 but not fluid.2 is an error at the line of fluid.3, naming fluid.2.
 *   Numbers are written without leading zeros; at most `count`. */
#ifndef ISPH_CASEFILE_H
#define ISPH_CASEFILE_H

#include <stddef.h>

#include "casekeys.h"
#include "isph/status.h"

/* Write every default into params: def[] into each single key (REAL as
 * isph_real, INT/BOOL/ENUM as int, REALS as ncomp isph_real, components past
 * def[3] as 0); for each numbered key its count int is set to 0. */
void isph_case_defaults(const isph_key *keys, int nkeys, void *params);

/* Parse text[0..len) (a whole case file named `file`) into params, which must
 * hold the defaults already. `seen` has room for isph_case_seen_size() ints;
 * the parser clears it and stores the line each key was first set on (for
 * "duplicate key 'dx' (first set on line 12)"). A numbered key's count int
 * receives the highest number used. Stops at the first error (ISPH_E_INPUT
 * with file and line; ISPH_E_ARG if seen is NULL); params may then hold part
 * of the file. */
isph_status isph_case_parse(const isph_key *keys, int nkeys, void *params, int *seen,
                            const char *text, size_t len, const char *file, isph_error *err);

/* Apply one `KEY=VALUE` override (the command line's --set; spaces around
 * '=' allowed); the error names file "--set", line 0, and starts with
 * "--set KEY=VALUE: ". Overrides may repeat a key of the file. A numbered
 * key may replace an entry or add the next one (count + 1), not leave a gap. */
isph_status isph_case_set(const isph_key *keys, int nkeys, void *params, const char *assignment,
                          isph_error *err);

/* Write every key with its default, unit, range and help as a valid case
 * file (numbered keys as commented examples), for `isph --print-defaults`.
 * Keys without a dot come first, then one `[section]` per dotted prefix (up
 * to the last dot), in the order of first appearance in the table. Each key
 * is `# help [unit] range [min, max]` (enumerations: `one of a|b|c`) and
 * `name = default`, reals printed round-trip exact: parsing the output gives
 * back the defaults bit for bit. Errors stick in the writer (isph_writer_close). */
struct isph_writer;
void isph_case_write_defaults(const isph_key *keys, int nkeys, struct isph_writer *w);

#endif
