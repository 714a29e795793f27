/* run.h - the steps every command takes around its work: read the record
 * with the command line's overrides, and print an error the one way. */
#ifndef CLI_RUN_H
#define CLI_RUN_H

#include "cli/opt.h"
#include "io/record.h"
#include "models/sim.h"

/* Read path into r and apply o's overrides (o may be NULL). 0, or -1
 * after printing "crashsim CMD: the reader's error". */
int cli_read_record(const char *cmd, record_t *r, const char *path, const cli_rec_t *o);

/* "crashsim CMD: MSG" on stderr; returns status. */
int cli_fail(const char *cmd, int status, const char *msg);

/* One mass of a simulation as a JSON object: name, max_crush_m,
 * t_max_crush_s, rebound_kmh (9 digits; null when not finite). */
void cli_mass_json(FILE *f, const sim_mass_t *m);

#endif
