/* run.h - the steps the commands share around their work: print an error
 * the one way, a simulated mass as JSON. */
#ifndef CLI_RUN_H
#define CLI_RUN_H

#include <stdio.h>
#include "models/sim.h"

/* "crashsim CMD: MSG" on stderr; returns status. */
int cli_fail(const char *cmd, int status, const char *msg);

/* One mass of a simulation as a JSON object: name, max_crush_m,
 * t_max_crush_s, rebound_kmh (9 digits; null when not finite). */
void cli_mass_json(FILE *f, const sim_mass_t *m);

#endif
