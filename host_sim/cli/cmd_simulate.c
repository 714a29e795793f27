/* cmd_simulate.c - `crashsim simulate MODEL [--v0 KMH] [-o OUT.csv] [--json]
 * [--dt S] [--t-end S]`: integrate a model file, write its time histories,
 * print its crash summary (sim.h). */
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
#include "models/sim_drive.h"

static void write_csv(FILE *f, const sim_result_t *r)
{
    fprintf(f, "time_s");
    for (int i = 0; i < r->n_mass; i++) {
        const char *p = r->n_mass > 1 ? r->mass[i].name : "", *u = r->n_mass > 1 ? "_" : "";
        fprintf(f, ",%s%sx_m,%s%sv_ms,%s%sa_g", p, u, p, u, p, u);
    }
    fprintf(f, ",contact_force_n\n");
    for (size_t n = 0; n < r->n; n++) {
        fprintf(f, "%.9g", (double)n * r->dt_s);
        for (int i = 0; i < r->n_mass; i++)
            fprintf(f, ",%.9g,%.9g,%.9g", r->x_m[i][n], r->v_ms[i][n], r->a_g[i][n]);
        fprintf(f, ",%.9g\n", r->contact_n[n]);
    }
}

static void print_json(const model_t *m, const model_sys_t *sys, const sim_result_t *r)
{
    int iv = model_param_index(m->kind, "v0_kmh");
    printf("{\"model\": \"%s\", ", m->kind->name);
    if (iv >= 0) { printf("\"v0_kmh\": "); json_put_g(stdout, m->p[iv], 9); printf(", "); }
    printf("\"dt_s\": %.9g, \"t_end_s\": %.9g, \"masses\": [", r->dt_s, (double)(r->n - 1) * r->dt_s);
    for (int i = 0; i < r->n_mass; i++) {
        printf("%s", i ? ", " : "");
        cli_mass_json(stdout, &r->mass[i]);
    }
    printf("], \"sensor\": \"%s\", \"asi\": ", r->mass[sys->sensor].name);
    json_put_g(stdout, r->asi, 9);
    printf(", \"t_separation_s\": ");
    json_put_g(stdout, r->t_separation_s >= 0 ? r->t_separation_s : NAN, 9);
    printf("}\n");
}

static void print_text(const char *path, const model_t *m, const model_sys_t *sys, const sim_result_t *r)
{
    int iv = model_param_index(m->kind, "v0_kmh");
    printf("%s: model %s", path, m->kind->name);
    if (iv >= 0) printf(", v0 %.4g km/h", m->p[iv]);
    printf(", %.4g s at %.3g s steps\n", (double)(r->n - 1) * r->dt_s, r->dt_s);
    for (int i = 0; i < r->n_mass; i++)
        printf("  %-12s max crush %.4f m at %.4f s, rebound %.2f km/h\n", r->mass[i].name,
               r->mass[i].max_crush_m, r->mass[i].t_max_crush_s, r->mass[i].rebound_kmh);
    printf("  ASI %.3f (%s acceleration)\n", r->asi, r->mass[sys->sensor].name);
    if (r->t_separation_s >= 0) printf("  contact ends at %.4f s\n", r->t_separation_s);
    else printf("  contact does not end within the run\n");
}

int cmd_simulate(int argc, char **argv)
{
    const char *path = NULL, *out = NULL, *report = NULL;
    int json = 0;
    double v0 = 0;
    sim_opts_t o = sim_opts_default();
    const cli_opt_t opts[] = {
        CLI_NUM("--v0", "KMH", &v0, 0.1, 300, "km/h", "the model file's", "impact speed"),
        CLI_PATH("--output", "-o", "OUT", &out, "none",
                 "write the time histories as CSV (- = standard output, then no summary)"),
        CLI_FLAG("--json", &json, "the summary as one JSON object instead of text"),
        CLI_NUM("--dt", "S", &o.dt_s, 1e-7, 0.01, "s", NULL, "step of the written histories (integration <= 10 us)"),
        CLI_NUM("--t-end", "S", &o.t_end_s, 1e-4, 10, "s", "after every mass has passed its maximum and contact ended",
                "end of the run"),
        CLI_REPORT(&report),
        CLI_END};
    const cli_cmd_t cmd = {"simulate", "MODEL [options]",
                           "Integrate a model file; print its crash summary, write its time histories.", opts, 1, 1,
                           &path,
                           "CSV: time_s,x_m,v_ms,a_g,contact_force_n (per mass, prefixed by its name, for several).\n",
                           NULL};
    int rc = cli_parse(&cmd, argc, argv);
    if (rc != CLI_RUN) return rc;
    if (out && !strcmp(out, "-") && json) {
        fprintf(stderr, "crashsim simulate: -o - and --json both want standard output\n");
        return cli_usage(&cmd);
    }
    o.substeps = sim_substeps(sim_pace_max_h(1e-5, 1e-9), o.dt_s);   /* integrate at <= 10 us */
    model_t m;
    model_sys_t sys;
    sim_result_t r;
    char err[1024];
    if ((out && out_path_ready(out, err, sizeof err)) || (report && out_dir_ready(report, err, sizeof err)))
        return cli_fail("simulate", CS_EXIT_OUTPUT, err);
    if (model_file_read(&m, path, err, sizeof err)) return cli_fail("simulate", CS_EXIT_INPUT, err);
    if (v0 > 0 && model_set_v0(&m, v0)) {
        fprintf(stderr, "crashsim simulate: %s: model %s has no v0_kmh\n", path, m.kind->name);
        return CS_EXIT_INPUT;
    }
    if (model_build(&m, &sys, err, sizeof err) || sim_run(&sys, &o, &r, err, sizeof err)) {
        fprintf(stderr, "crashsim simulate: %s: %s\n", path, err);
        return CS_EXIT_INPUT;
    }
    if (report && report_simulate(report, path, &m, &r, err, sizeof err)) {
        sim_free(&r);
        return cli_fail("simulate", CS_EXIT_OUTPUT, err);
    }
    if (out) {
        out_t f;
        if (out_open(&f, out, err, sizeof err) == 0) {
            write_csv(f.f, &r);
            if (out_close(&f, err, sizeof err) == 0) rc = CS_EXIT_OK; else rc = CS_EXIT_OUTPUT;
        } else rc = CS_EXIT_OUTPUT;
        if (rc) {
            sim_free(&r);
            return cli_fail("simulate", rc, err);
        }
    }
    if (json) print_json(&m, &sys, &r);
    else if (!out) print_text(path, &m, &sys, &r);
    sim_free(&r);
    return CS_EXIT_OK;
}
