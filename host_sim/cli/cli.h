/* cli.h - command-line helpers shared by the crashsim subcommands. */
#ifndef CLI_H
#define CLI_H

#include "cli/opt.h"
#include "io/limits.h"
#include "io/record.h"

/* Parse s as a finite number in [lo, hi] into *out. On failure print
 * "crashsim CMD: OPT: 'S' is not a number in [LO, HI]" on stderr and return -1. */
int cli_number(const char *cmd, const char *opt, const char *s, double lo, double hi, double *out);

/* Parse s as a quantity of the limits table (io/limits.h), refused as a
 * file's value would be: "crashsim CMD: OPT = 1e+30 kg is outside ...". */
int cli_limit(const char *cmd, const char *opt, const char *s, lim_kind_t k, double *out);

/* cli_opt_t parsers (CLI_CALL) of the limits table's mass and speed, and of
 * the set-up's words (REC_TEST_*, REC_BARRIER_*). */
int cli_parse_mass(const char *cmd, const char *opt, const char *val, void *dst);
int cli_parse_speed(const char *cmd, const char *opt, const char *val, void *dst);
int cli_parse_test(const char *cmd, const char *opt, const char *val, void *dst);
int cli_parse_barrier(const char *cmd, const char *opt, const char *val, void *dst);

/* The options of every command that reads a record, in one place: a block
 * of a command's option table (cli_cmd_t.opt2) filling rec_opts_t *o. */
#define CLI_RECORD_OPTS(o)                                                                                       \
    CLI_STR("--channel", NULL, "SEL", &(o)->channel, "the test's vehicle x channel",                           \
            "the channel: EV5 curve number, LOC:AXIS, ISO-MME code or a glob on it"),                          \
    CLI_FLAG("--force-channel", &(o)->force, "take a channel that is not vehicle structure x, or a failed one"), \
    CLI_CALL("--mass", "KG", &(o)->mass_kg, cli_parse_mass, "kg", "the header's",                              \
             "vehicle mass (test weight), " CLI_STRINGIFY(LIM_MASS_LO) " to " CLI_STRINGIFY(LIM_MASS_HI) " kg"),   \
    CLI_CALL("--v0", "KMH", &(o)->v0_kmh, cli_parse_speed, "km/h", "the header's",                              \
             "impact speed, " CLI_STRINGIFY(LIM_SPEED_LO) " to " CLI_STRINGIFY(LIM_SPEED_HI) " km/h"),             \
    CLI_CALL("--other-mass", "KG", &(o)->other_kg, cli_parse_mass, "kg", "the header's",                        \
             "the other vehicle's or moving barrier's mass"),                                                  \
    CLI_CALL("--test", "barrier|vehicle|other", &(o)->test, cli_parse_test, "-", "the header's",                \
             "the test's configuration"),                                                                      \
    CLI_CALL("--barrier", "rigid|loadcell|deformable", &(o)->barrier, cli_parse_barrier, "-", "the header's",   \
             "the barrier of a vehicle-into-barrier test"),                                                    \
    CLI_STR("--time-col", NULL, "C", &(o)->time_col, "the header's time column", "CSV: time column, name or number"), \
    CLI_STR("--accel-col", NULL, "C", &(o)->accel_col, "the header's acceleration column",                     \
            "CSV: acceleration column, name or number"),                                                       \
    CLI_STR("--time-unit", NULL, "s|ms", &(o)->time_unit, "the header's (else s)", "CSV: unit of the time column"), \
    CLI_STR("--accel-unit", NULL, "g|m/s^2", &(o)->accel_unit, "the header's (else g)",                         \
            "CSV: unit of the acceleration column")
#define CLI_RECORD_MORE "FILE - reads standard input (CSV).\n"

/* Read one record with o; its warnings go to stderr ("crashsim CMD: warning:
 * ..."), an error too. Returns 0, or -1 after printing the error. */
int cli_read(const char *cmd, record_t *r, const char *path, const rec_opts_t *o);
/* The same as a stream where the path streams (io/record.h): 1 with *s
 * open, 0 when it does not (read it whole), -1 after printing the error. */
int cli_stream(const char *cmd, rec_stream_t **s, record_t *r, const char *path, const rec_opts_t *o);

#endif
