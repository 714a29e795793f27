/* run.c - shared command steps (run.h). */
#include <stdio.h>
#include "cli/run.h"
#include "io/json_out.h"

int cli_fail(const char *cmd, int status, const char *msg)
{
    fprintf(stderr, "crashsim %s: %s\n", cmd, msg);
    return status;
}

void cli_mass_json(FILE *f, const sim_mass_t *m)
{
    fprintf(f, "{\"name\": ");
    json_put_str(f, m->name);
    fprintf(f, ", \"max_crush_m\": ");
    json_put_g(f, m->max_crush_m, 9);
    fprintf(f, ", \"t_max_crush_s\": ");
    json_put_g(f, m->t_max_crush_s, 9);
    fprintf(f, ", \"rebound_kmh\": ");
    json_put_g(f, m->rebound_kmh, 9);
    fprintf(f, "}");
}
