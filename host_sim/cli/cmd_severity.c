/* cmd_severity.c - `crashsim severity FILE [--json] [--asi-method 1998|2010]
 * [--v0 KMH] [--no-zero]`: the EN 1317 / MASH / J211 figures of a recording
 * (host_sim/severity.h). Unknown figures print as null (JSON) or "-" with
 * the reason. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli/cli.h"
#include "cli/cmd.h"
#include "cli/run.h"
#include "io/record.h"
#include "io/json_out.h"
#include "io/out.h"
#include "report/report.h"
#include "standards/severity.h"

static void print_json(const sev_result_t *s, const record_t *rec)
{
    sev_row_t r[SEV_MAX_ROWS];
    int n = sev_rows(s, r);
    char setup[400];
    printf("{\"file\": ");
    json_put_str(stdout, rec->name);
    printf(", \"setup\": {\"test\": \"%s\", \"barrier\": \"%s\", \"mass_kg\": ", rec_test_name(rec->setup.test),
           rec_barrier_name(rec->setup.barrier));
    json_put_num(stdout, rec->mass_kg > 0 ? rec->mass_kg : NAN);
    printf(", \"other_kg\": ");
    json_put_num(stdout, rec->setup.other_kg > 0 ? rec->setup.other_kg : NAN);
    printf(", \"text\": ");
    json_put_str(stdout, record_setup_text(rec, setup, sizeof setup));
    printf("}");
    printf(", \"asi_method\": %d", s->asi_method);
    for (int i = 0; i < n; i++) {
        printf(", \"%s\": ", r[i].key);
        json_put_num(stdout, r[i].fig->why ? NAN : r[i].fig->v);
        if (i == 0) {
            printf(", \"asi_class\": ");
            if (s->asi_class) json_put_str(stdout, s->asi_class); else printf("null");
        }
    }
    printf(", \"asi_clamped\": %u", s->asi_clamped);
    printf(", \"v0_kmh\": ");
    json_put_num(stdout, s->v0_kmh > 0.0 ? s->v0_kmh : NAN);
    printf(", \"offset_g\": [");
    for (int k = REC_AX; k <= REC_AZ; k++) {
        printf("%s", k ? ", " : "");
        json_put_num(stdout, s->offset[k]);
    }
    printf("], \"offset_yaw_dps\": ");
    json_put_num(stdout, s->offset[REC_YAW]);
    printf(", \"cfc\": {\"asi\": %d, \"thiv\": %d, \"phd\": %d, \"oiv\": %d, \"ora\": %d, \"delta_v\": %d, "
           "\"crush\": %d, \"rebound\": %d, \"peak\": %d, \"separation\": %d}",
           s->cfc_asi, s->cfc_flail, s->cfc_flail, s->cfc_flail, s->cfc_flail, s->cfc_kin, s->cfc_kin,
           s->cfc_kin, s->cfc_peak, s->cfc_peak);
    printf(", \"asi_filter\": ");
    json_put_str(stdout, s->asi_method == 2010 ? "CFC 180, then 4-pole phaseless Butterworth 13 Hz (EN 1317-1:2010)"
                                           : "CFC 180, then 50 ms moving mean (EN 1317-1:1998)");
    printf(", \"null_reasons\": {");
    int first = 1;
    for (int i = 0; i < n; i++) {
        if (!r[i].fig->why) continue;
        printf("%s\"%s\": ", first ? "" : ", ", r[i].key);
        json_put_str(stdout, r[i].fig->why);
        first = 0;
    }
    printf("}}\n");
}

static void print_text(const sev_result_t *s, const record_t *rec)
{
    sev_row_t r[SEV_MAX_ROWS];
    int n = sev_rows(s, r);
    char setup[400];
    printf("%s\n  %-20s %s\n", rec->name, "set-up", record_setup_text(rec, setup, sizeof setup));
    printf("  %-20s %s\n", "asi method", s->asi_method == 2010 ? "EN 1317-1:2010 (CFC 180 + 13 Hz phaseless Butterworth)"
                                                                 : "EN 1317-1:1998 (CFC 180 + 50 ms moving mean)");
    for (int i = 0; i < n; i++) {
        if (r[i].fig->why)
            printf("  %-20s %-12s  (CFC %d)  %s\n", r[i].key, "-", r[i].cfc, r[i].fig->why);
        else
            printf("  %-20s %-12.6g  (CFC %d)  %s\n", r[i].key, r[i].fig->v, r[i].cfc, r[i].unit);
        if (i == 0) printf("  %-20s %s\n", "asi_class", s->asi_class ? s->asi_class : "-");
        if (i == 0 && s->asi_clamped)
            printf("  %-20s %u samples saturated the 50 ms window (|a| beyond its range): ASI is a lower bound\n",
                   "asi_clamped", s->asi_clamped);
    }
    if (s->v0_kmh > 0.0) printf("  %-20s %.6g km/h\n", "v0_kmh", s->v0_kmh);
    else printf("  %-20s -  (unknown: crush needs it)\n", "v0_kmh");
    printf("  %-20s x %.4g g, y %.4g g, z %.4g g, yaw %.4g deg/s (pre-impact mean)\n", "zero offset",
           s->offset[REC_AX], s->offset[REC_AY], s->offset[REC_AZ], s->offset[REC_YAW]);
}

int cmd_severity(int argc, char **argv)
{
    const char *path = NULL, *report = NULL;
    int json = 0, method = 0;
    rec_opts_t ro = {0};
    sev_opts_t o;
    sev_opts_default(&o);
    const cli_opt_t opts[] = {
        CLI_FLAG("--json", &json, "one JSON object on standard output instead of text"),
        CLI_WORD("--asi-method", "1998|2010", &method, "-",
                 "ASI filter: 1998 the 50 ms moving mean, 2010 the 13 Hz phaseless Butterworth (EN 1317-1)"),
        CLI_FLAG("--no-zero", &o.no_zero, "keep the channels' zero as recorded (no pre-impact mean taken off)"),
        CLI_REPORT(&report),
        CLI_END};
    const cli_opt_t rec_opts[] = {CLI_RECORD_OPTS(&ro), CLI_END};
    const cli_cmd_t cmd = {"severity", "FILE [options]",
                           "The EN 1317 / MASH / SAE J211 severity figures of a recording.", opts, 1, 1, &path,
                           "Unknown figures are null in JSON (\"-\" in text) with the reason in null_reasons. " CLI_RECORD_MORE,
                           rec_opts};
    int rc = cli_parse(&cmd, argc, argv);
    if (rc != CLI_RUN) return rc;
    o.asi_method = method ? 2010 : 1998;

    record_t rec;
    char err[1024];
    if (report && out_dir_ready(report, err, sizeof err)) return cli_fail("severity", CS_EXIT_OUTPUT, err);
    if (cli_read("severity", &rec, path, &ro) != 0) return CS_EXIT_INPUT;
    sev_result_t s;
    if (sev_compute(&s, &rec, &o, err, sizeof err) != 0) {
        record_free(&rec);
        return cli_fail("severity", CS_EXIT_INPUT, err);
    }
    rpt_id_t id = {path, &rec};
    rc = CS_EXIT_OK;
    if (report && report_severity(report, &id, &s, &o, err, sizeof err)) rc = cli_fail("severity", CS_EXIT_OUTPUT, err);
    else if (json) print_json(&s, &rec);
    else print_text(&s, &rec);
    record_free(&rec);
    return rc;
}
