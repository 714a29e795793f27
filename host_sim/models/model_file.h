/* model_file.h - model files: `key = value` text, one pair per line.
 *
 *   # comment (anywhere after '#'), blank lines allowed
 *   model = pwlpm          first key, names the kind (host_sim/model.h)
 *   mass_kg = 1739         then every parameter of the kind, each once
 *   ...
 * Values are decimal numbers (strtod, finite; a subnormal is a number).
 * Every error names the file and line: first key not `model`, unknown kind,
 * unknown key, duplicate key, a value that is not a number, a line without
 * '=', a missing key (reported at the end of the file), parameters the
 * kind's builder rejects (knots out of order, ...) and a value outside its
 * parameter's range (k1 = 1e30; the ranges take mass, speed, stiffness and
 * damping bounds from io/limits.h), each at the offending key's line; a NUL
 * byte (at its line). A UTF-8 byte order mark is skipped; a file is at most
 * 1 MB. Keys flagged MP_OPTIONAL may be left out and take their `lo` value.
 *
 * The writer prints every parameter with %.17g, so that a file read back
 * gives bit-identical parameters. It writes to a temporary file beside the
 * target and renames it: an error never leaves a half-written model file.
 */
#ifndef MODEL_FILE_H
#define MODEL_FILE_H

#include <stddef.h>
#include <stdio.h>
#include "models/model.h"

/* Read path into m. Returns 0, or -1 with "path:line: what" in err. */
int model_file_read(model_t *m, const char *path, char *err, size_t errlen);

/* Parse text (the contents of a file called `name` in messages). */
int model_file_parse(model_t *m, const char *text, const char *name, char *err, size_t errlen);

/* Print m to f; `comment` (may be NULL, may hold several lines) goes first
 * as # lines. Returns 0, or -1 on a write error. */
int model_file_print(FILE *f, const model_t *m, const char *comment);

/* Write m to path (temporary file + rename). Returns 0, or -1 with err. */
int model_file_write(const char *path, const model_t *m, const char *comment, char *err, size_t errlen);

#endif
