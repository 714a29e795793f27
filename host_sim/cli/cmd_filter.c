/* cmd_filter.c - `crashsim filter --cfc {60|180|600|1000} FILE [-o OUT]
 * [--iso6487]`: the phaseless SAE J211-1 filter (standards/j211.h) on every
 * channel of a recording, written as our CSV on the same time base
 * (time_s,accel_g[,ay_g,az_g][,yaw_dps]; a yaw-rate channel is filtered with
 * the same class). The output appears complete or not at all (io/out.h).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli/cli.h"
#include "cli/cmd.h"
#include "cli/run.h"
#include "io/mme_write.h"
#include "io/out.h"
#include "report/report.h"
#include "standards/j211.h"
#include "io/record.h"

static void write_csv(FILE *f, const record_t *r, double *const ch[REC_CHANNELS])
{
    static const char *names[REC_CHANNELS] = {"accel_g", "ay_g", "az_g", "yaw_dps"};
    fprintf(f, "time_s");
    for (int c = 0; c < REC_CHANNELS; c++)
        if (ch[c]) fprintf(f, ",%s", names[c]);
    fputc('\n', f);
    for (size_t i = 0; i < r->n; i++) {
        fprintf(f, "%.10g", record_time(r, i));
        for (int c = 0; c < REC_CHANNELS; c++)
            if (ch[c]) fprintf(f, ",%.9g", ch[c][i]);
        fputc('\n', f);
    }
}

/* The filtered channels as an ISO-MME test named after the folder. */
static int write_mme(const char *dir, const record_t *r, double *const ch[REC_CHANNELS], int cfc, char *err,
                     size_t errlen)
{
    static const char *const what[REC_CHANNELS] = {"vehicle acceleration X", "vehicle acceleration Y",
                                                    "vehicle acceleration Z", "vehicle yaw rate"};
    static const char *const dim[REC_CHANNELS] = {"ACX", "ACY", "ACZ", "AVZ"};
    char test[256], title[300], names[REC_CHANNELS][200];
    size_t len = strlen(dir);
    while (len > 1 && dir[len - 1] == '/') len--;
    const char *base = dir + len;
    while (base > dir && base[-1] != '/') base--;
    snprintf(test, sizeof test, "%.*s", (int)(dir + len - base), base);
    snprintf(title, sizeof title, "%s, SAE J211 CFC %d", r->name, cfc);
    mme_channel_t c[REC_CHANNELS];
    int n = 0;
    for (int k = 0; k < REC_CHANNELS; k++) {
        if (!ch[k]) continue;
        /* an ISO-MME input keeps its channel's code (its axis for y, z); others get the vehicle's */
        if (strlen(r->chan.code) == 16 && k != REC_YAW) {
            memcpy(c[n].code, r->chan.code, 17);
            c[n].code[14] = "XYZ"[k];
        } else {
            snprintf(c[n].code, sizeof c[n].code, "10VEHC000000%s?", dim[k]);
        }
        c[n].code[15] = mme_filter_letter(cfc);
        snprintf(names[n], sizeof names[n], "%s, CFC %d", k == REC_AX && *r->chan.what ? r->chan.what : what[k], cfc);
        c[n].name = names[n];
        c[n].unit = k == REC_YAW ? "deg/s" : "g";
        c[n].y = ch[k];
        c[n].cfc = cfc;
        n++;
    }
    mme_test_t t = {test, title, r->mass_kg, r->v0_kmh, r->n, r->dt_s, r->t0_s, c, n};
    return mme_write(dir, &t, err, errlen);
}

int cmd_filter(int argc, char **argv)
{
    static const int classes[] = {60, 180, 600, 1000};
    const char *path = NULL, *out = "-", *report = NULL;
    int k = -1, iso = 0, mme = 0;
    rec_opts_t ro = {0};
    const cli_opt_t opts[] = {
        {"--cfc", NULL, "60|180|600|1000", CLI_WORD_T, &k, 0, 0, "60|180|600|1000", "Hz", "none: required",
         "the channel frequency class (SAE J211-1)", NULL},
        CLI_PATH("--output", "-o", "OUT", &out, "-: standard output", "the filtered record (a CSV file, or the folder with --format mme)"),
        CLI_WORD("--format", "csv|mme", &mme, "-", "csv: our CSV; mme: an ISO-MME test folder (-o DIR: DIR/NAME.mme, DIR/Channel/)"),
        CLI_FLAG("--iso6487", &iso, "the ISO 6487 design frequency instead of SAE J211's"),
        CLI_REPORT(&report),
        CLI_END};
    const cli_opt_t rec_opts[] = {CLI_RECORD_OPTS(&ro), CLI_END};
    const cli_cmd_t cmd = {"filter", "--cfc N FILE [options]",
                           "The phaseless SAE J211-1 filter on every channel of a recording, on its time base.",
                           opts, 1, 1, &path,
                           "Output CSV: time_s,accel_g[,ay_g,az_g][,yaw_dps]. A rate below 10 x CFC is refused. " CLI_RECORD_MORE,
                           rec_opts};
    int rc = cli_parse(&cmd, argc, argv);
    if (rc != CLI_RUN) return rc;
    if (k < 0) {
        fprintf(stderr, "crashsim filter: --cfc N is required\n");
        return cli_usage(&cmd);
    }
    int cfc = classes[k], variant = iso ? J211_ISO6487 : J211_SAE;
    char err[1024];
    if (mme && !strcmp(out, "-")) {
        fprintf(stderr, "crashsim filter: --format mme writes a folder: give -o DIR\n");
        return cli_usage(&cmd);
    }
    if ((mme ? out_dir_ready(out, err, sizeof err) : out_path_ready(out, err, sizeof err)) ||
        (report && out_dir_ready(report, err, sizeof err)))
        return cli_fail("filter", CS_EXIT_OUTPUT, err);

    record_t r;
    if (cli_read("filter", &r, path, &ro) != 0) return CS_EXIT_INPUT;
    double fs = 1.0 / r.dt_s;
    if (!(fs >= 10.0 * cfc)) {
        fprintf(stderr, "crashsim filter: %s: sampling rate %.6g Hz is too low for CFC %d "
                "(SAE J211-1 needs at least 10 x CFC = %d Hz)\n", path, fs, cfc, 10 * cfc);
        record_free(&r);
        return CS_EXIT_INPUT;
    }
    double *ch[REC_CHANNELS] = {NULL, NULL, NULL, NULL};
    rc = CS_EXIT_OK;
    for (int c = 0; c < REC_CHANNELS && rc == 0; c++) {
        if (!r.ch[c] || (c != REC_AX && c != REC_YAW && r.axes < 3)) continue;
        ch[c] = malloc(r.n * sizeof(double));
        if (!ch[c] || j211_filter(ch[c], r.ch[c], r.n, fs, cfc, variant) != 0) {
            fprintf(stderr, "crashsim filter: %s: out of memory\n", path);
            rc = CS_EXIT_INPUT;
        }
    }
    rpt_id_t id = {path, &r};
    if (rc == 0 && report && report_filter(report, &id, cfc, ch, err, sizeof err)) rc = cli_fail("filter", CS_EXIT_OUTPUT, err);
    out_t o;
    if (rc == 0 && mme) {
        if (write_mme(out, &r, ch, cfc, err, sizeof err)) rc = cli_fail("filter", CS_EXIT_OUTPUT, err);
    } else if (rc == 0) {
        if (out_open(&o, out, err, sizeof err) != 0) rc = CS_EXIT_OUTPUT;
        else {
            write_csv(o.f, &r, ch);
            if (out_close(&o, err, sizeof err) != 0) rc = CS_EXIT_OUTPUT;
        }
        if (rc) cli_fail("filter", rc, err);
    }
    for (int c = 0; c < REC_CHANNELS; c++) free(ch[c]);
    record_free(&r);
    return rc;
}
