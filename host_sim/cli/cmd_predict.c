/* cmd_predict.c - `crashsim predict MODEL --v0 40,48,56,64,72 [--json]`:
 * the model's maximum crush, its time and the ASI at each impact speed.
 * Prediction uses F.6 (piecewise curves continued beyond the calibration
 * knots, clamped at zero) unless the model file says `extrapolate = 0`. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli/cli.h"
#include "cli/cmd.h"
#include "cli/run.h"
#include "io/json_out.h"
#include "io/out.h"
#include "report/report.h"
#include "models/model_file.h"
#include "models/sim.h"

#define MAX_SPEEDS 64

typedef struct {
    int n;
    double v[MAX_SPEEDS];
} speeds_t;

/* --v0: comma-separated speeds in (0, 300] km/h (cli_opt_t parse). */
static int parse_speeds(const char *cmd, const char *opt, const char *s, void *dst)
{
    speeds_t *sp = dst;
    double *v = sp->v;
    int n = 0;
    (void)cmd, (void)opt;
    while (*s) {
        char *end;
        errno = 0;
        double x = strtod(s, &end);
        if (end == s || errno || !isfinite(x) || !(x > 0) || x > 300 || n == MAX_SPEEDS || (*end && *end != ',')) {
            fprintf(stderr, "crashsim predict: --v0: bad speed list (km/h, comma-separated, at most %d, in (0, 300])\n", MAX_SPEEDS);
            return -1;
        }
        v[n++] = x;
        s = *end ? end + 1 : end;
        if (*end && !*s) {
            fprintf(stderr, "crashsim predict: --v0: bad speed list (trailing comma)\n");
            return -1;
        }
    }
    if (n == 0) {
        fprintf(stderr, "crashsim predict: --v0: no speeds\n");
        return -1;
    }
    sp->n = n;
    return CS_EXIT_OK;
}

typedef struct {
    double v0_kmh;
    sim_result_t r;
} row_t;

int cmd_predict(int argc, char **argv)
{
    const char *path = NULL, *report = NULL;
    int json = 0, n;
    static speeds_t sp;
    static row_t rows[MAX_SPEEDS];
    model_t m;
    char err[1024];
    const cli_opt_t opts[] = {
        CLI_CALL("--v0", "KMH[,KMH...]", &sp, parse_speeds, "km/h", "none: required",
                 "impact speeds, comma-separated (at most 64, each in (0, 300])"),
        CLI_FLAG("--json", &json, "one JSON object instead of the table"),
        CLI_REPORT(&report),
        CLI_END};
    const cli_cmd_t cmd = {"predict", "MODEL --v0 KMH[,KMH...] [options]",
                           "A model's maximum crush, its time and the ASI at each impact speed.", opts, 1, 1, &path,
                           "Uses F.6 (curves continued beyond the knots, clamped at 0) unless the model file\n"
                           "says extrapolate = 0.\n", NULL};
    sp.n = 0;
    int rc = cli_parse(&cmd, argc, argv);
    if (rc != CLI_RUN) return rc;
    if (sp.n == 0) {
        fprintf(stderr, "crashsim predict: --v0 KMH[,KMH...] is required\n");
        return cli_usage(&cmd);
    }
    n = sp.n;
    const double *v = sp.v;
    if (report && out_dir_ready(report, err, sizeof err)) return cli_fail("predict", CS_EXIT_OUTPUT, err);
    if (model_file_read(&m, path, err, sizeof err)) return cli_fail("predict", CS_EXIT_INPUT, err);
    int ix = model_param_index(m.kind, "extrapolate");
    if (ix >= 0 && m.p[ix] == -1) m.p[ix] = 1;      /* auto -> F.6 */
    for (int k = 0; k < n; k++) {
        model_sys_t sys;
        sim_opts_t o = sim_opts_default();
        rows[k].v0_kmh = v[k];
        if (model_set_v0(&m, v[k])) {
            fprintf(stderr, "crashsim predict: %s: model %s has no v0_kmh\n", path, m.kind->name);
            return CS_EXIT_INPUT;
        }
        if (model_build(&m, &sys, err, sizeof err) || sim_run(&sys, &o, &rows[k].r, err, sizeof err)) {
            fprintf(stderr, "crashsim predict: %s at %g km/h: %s\n", path, v[k], err);
            for (int j = 0; j < k; j++) sim_free(&rows[j].r);
            return CS_EXIT_INPUT;
        }
    }
    if (report) {
        const sim_result_t *rr[MAX_SPEEDS];
        for (int k = 0; k < n; k++) rr[k] = &rows[k].r;
        if (report_predict(report, path, &m, n, v, rr, err, sizeof err)) {
            for (int k = 0; k < n; k++) sim_free(&rows[k].r);
            return cli_fail("predict", CS_EXIT_OUTPUT, err);
        }
    }
    if (json) {
        printf("{\"model\": \"%s\", \"extrapolate\": %s, \"predictions\": [", m.kind->name,
               ix >= 0 && m.p[ix] == 0 ? "false" : "true");
        for (int k = 0; k < n; k++) {
            const sim_result_t *r = &rows[k].r;
            printf("%s{\"v0_kmh\": %.9g, \"max_crush_m\": ", k ? ", " : "", rows[k].v0_kmh);
            json_put_g(stdout, r->mass[0].max_crush_m, 9);
            printf(", \"t_max_crush_s\": ");
            json_put_g(stdout, r->mass[0].t_max_crush_s, 9);
            printf(", \"asi\": ");
            json_put_g(stdout, r->asi, 9);
            printf(", \"masses\": [");
            for (int i = 0; i < r->n_mass; i++) {
                printf("%s", i ? ", " : "");
                cli_mass_json(stdout, &r->mass[i]);
            }
            printf("]}");
        }
        printf("]}\n");
    } else {
        printf("%s: model %s, %s (%s)\n", path, m.kind->name,
               ix >= 0 && m.p[ix] == 0 ? "F.5 (curves held beyond the knots)" : "F.6 (curves extrapolated, clamped at 0)",
               rows[0].r.mass[0].name);
        printf("  v0 km/h   max crush m   t_m s    ASI\n");
        for (int k = 0; k < n; k++)
            printf("  %7.1f   %11.4f   %6.4f   %5.2f\n", rows[k].v0_kmh, rows[k].r.mass[0].max_crush_m,
                   rows[k].r.mass[0].t_max_crush_s, rows[k].r.asi);
    }
    for (int k = 0; k < n; k++) sim_free(&rows[k].r);
    return CS_EXIT_OK;
}
