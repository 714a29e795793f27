/* cli.c - command-line helpers (cli.h). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli/cli.h"

int cli_number(const char *cmd, const char *opt, const char *s, double lo, double hi, double *out)
{
    char *end = NULL;
    double v = 0;
    errno = 0;
    if (s) v = strtod(s, &end);
    if (!s || !*s || *end || errno || !isfinite(v) || v < lo || v > hi) {
        fprintf(stderr, "crashsim %s: %s: '%s' is not a number in [%g, %g]\n", cmd, opt, s ? s : "", lo, hi);
        return -1;
    }
    *out = v;
    return 0;
}

int cli_limit(const char *cmd, const char *opt, const char *s, lim_kind_t k, double *out)
{
    char why[200];
    double v;
    if (cli_number(cmd, opt, s, -HUGE_VAL, HUGE_VAL, &v)) return -1;
    if (lim_check(k, v, opt, why, sizeof why) != 0) {
        fprintf(stderr, "crashsim %s: %s\n", cmd, why);
        return -1;
    }
    *out = v;
    return 0;
}

static int word(const char *cmd, const char *opt, const char *s, const char *const *names, int n, int *out)
{
    for (int k = 1; k < n; k++)
        if (s && !strcmp(s, names[k])) { *out = k; return 0; }
    fprintf(stderr, "crashsim %s: %s: '%s' is not one of", cmd, opt, s ? s : "");
    for (int k = 1; k < n; k++) fprintf(stderr, " %s", names[k]);
    fprintf(stderr, "\n");
    return -1;
}

int cli_parse_mass(const char *cmd, const char *opt, const char *val, void *dst)
{
    return cli_limit(cmd, opt, val, LIM_MASS, dst);
}

int cli_parse_speed(const char *cmd, const char *opt, const char *val, void *dst)
{
    return cli_limit(cmd, opt, val, LIM_SPEED, dst);
}

int cli_parse_test(const char *cmd, const char *opt, const char *val, void *dst)
{
    static const char *const tests[] = {"unknown", "barrier", "vehicle", "other"};
    return word(cmd, opt, val, tests, 4, dst);
}

int cli_parse_barrier(const char *cmd, const char *opt, const char *val, void *dst)
{
    static const char *const barriers[] = {"unknown", "rigid", "loadcell", "deformable"};
    return word(cmd, opt, val, barriers, 4, dst);
}

/* A reader's outcome rc on stderr: its error, or the record's warnings. */
static int said(const char *cmd, int rc, const record_t *r, const char *err)
{
    if (rc < 0) fprintf(stderr, "crashsim %s: %s\n", cmd, err);
    else if (rc > 0 && *r->warn) fprintf(stderr, "crashsim %s: warning: %s\n", cmd, r->warn);
    return rc;
}

int cli_read(const char *cmd, record_t *r, const char *path, const rec_opts_t *o)
{
    char err[1024];
    return said(cmd, record_read_opts(r, path, o, err, sizeof err) ? -1 : 1, r, err) < 0 ? -1 : 0;
}

int cli_stream(const char *cmd, rec_stream_t **s, record_t *r, const char *path, const rec_opts_t *o)
{
    char err[1024];
    return said(cmd, record_stream_open(s, r, path, o, err, sizeof err), r, err);
}
