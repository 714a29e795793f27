/* cmd_replay.c - `crashsim replay FILE [--json] [--realtime] [--model FILE]
 * [--inject FAULT]... [record options]`: the firmware logger core run over a
 * recording through the host HAL; --model gives the logger a vehicle model to
 * predict with (firmware/predict.h; the report's `predictions`); --inject has
 * the host HAL deliver the recording as a faulty channel would
 * (hal/host/hal_fault.h). Exit CS_EXIT_NO_DATA when every sample was faulty. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli/cli.h"
#include "cli/cmd.h"
#include "cli/run.h"
#include "io/out.h"
#include "report/report.h"
#include "host/hal_host.h"
#include "replay/replay.h"
#include "replay/predict_model.h"
#include "replay/vs_standard.h"

/* --model: the logger predicts with this model (PREDICT HOOK) */
static void set_model(logger_cfg_t *cfg, void *ctx) { cfg->model = ctx; }

int cmd_replay(int argc, char **argv)
{
    const char *path = NULL, *model_path = NULL, *report = NULL;
    int json = 0, realtime = 0, vs = 0, whole = 0;
    rec_opts_t ro = {0};
    cli_list_t inject = {0};
    const cli_opt_t opts[] = {
        CLI_FLAG("--json", &json, "the report as one JSON line (keys in hal/report.h) instead of text"),
        CLI_FLAG("--realtime", &realtime, "pace the samples at the recording's rate"),
        CLI_PATH("--model", NULL, "FILE", &model_path, "none",
                 "a vehicle model file the logger predicts crush, its time and ASI with"),
        CLI_FLAG("--vs-standard", &vs, "the logger's figures beside the offline standard's (reads the whole record)"),
        CLI_FLAG("--whole", &whole, "read the whole record into memory before the replay (--vs-standard and "
                                    "--report do; otherwise a CSV file or an NHTSA curve streams in constant memory)"),
        CLI_LIST("--inject", "KIND[=VALUE][@T]", &inject,
                 "the host HAL delivers the record as a faulty channel would, from time T (s; default the first "
                 "sample); repeatable. KIND (default VALUE): dropout=N (100) samples lost, the tick counter jumps; "
                 "missing=N (100) flagged missing; repeat=N (1) one sample N more times; stuck=N (to the end); "
                 "clip=G (40) full scale +-G g; offset=G (5) g added; spike=G (-1999) one sample; bitflip=P (0.001) "
                 "a 16-bit converter's bit flipped with probability P; jitter=US (10) sampling instants early or "
                 "late; power-cut: the record as a restart reads it"),
        CLI_REPORT(&report),
        CLI_END};
    const cli_opt_t rec_opts[] = {CLI_RECORD_OPTS(&ro), CLI_END};
    const cli_cmd_t cmd = {"replay", "FILE [options]",
                           "Run the firmware logger core over a recording through the host HAL.", opts, 1, 1, &path,
                           "FILE: CSV, NHTSA .EV5/.NNN, ISO-MME folder or .mme. Exit 4 when every sample was faulty. "
                           CLI_RECORD_MORE,
                           rec_opts};
    int rc = cli_parse(&cmd, argc, argv);
    if (rc != CLI_RUN) return rc;

    record_t rec;
    char err[1024];
    hal_host_fault_t faults[HAL_HOST_FAULTS];
    if (inject.n > HAL_HOST_FAULTS) {
        fprintf(stderr, "crashsim replay: at most %d --inject\n", HAL_HOST_FAULTS);
        return CS_EXIT_USAGE;
    }
    for (int k = 0; k < inject.n; k++)
        if (hal_host_fault_parse(inject.v[k], &faults[k], err, sizeof err)) {
            fprintf(stderr, "crashsim replay: --inject: %s\n", err);
            return CS_EXIT_USAGE;
        }
    if (report && out_dir_ready(report, err, sizeof err)) return cli_fail("replay", CS_EXIT_OUTPUT, err);
    static lpm_model_t model;
    if (model_path && predict_model_load(model_path, &model, err, sizeof err) != 0) {
        return cli_fail("replay", CS_EXIT_INPUT, err);
    }
    rec_stream_t *stream = NULL;
    int streamed = vs || report || whole ? 0 : cli_stream("replay", &stream, &rec, path, &ro);
    if (streamed < 0 || (!streamed && cli_read("replay", &rec, path, &ro) != 0)) return CS_EXIT_INPUT;
    if (vs) {
        rc = vs_standard_cmd(&rec, json);
        record_free(&rec);
        return rc;
    }
    replay_opts_t opt = {0};
    opt.realtime = realtime;
    opt.faults = faults;
    opt.n_faults = inject.n;
    if (model_path) { opt.customize = set_model; opt.ctx = &model; }
    static replay_result_t res;
    rc = stream ? replay_stream(&rec, stream, &opt, &res, err, sizeof err) : replay_run(&rec, &opt, &res, err, sizeof err);
    record_stream_close(stream);
    if (rc != 0) {   /* a bad row mid-stream too: the report is not written */
        fprintf(stderr, "crashsim replay: %s\n", err);
        record_free(&rec);
        return CS_EXIT_INPUT;
    }
    static char out[8192];
    int n = json ? report_json(out, sizeof out, &res.report, &res.meta)
                 : report_text(out, sizeof out, &res.report, &res.meta);
    if (n < 0) {
        fprintf(stderr, "crashsim replay: report longer than %zu bytes\n", sizeof out);
        record_free(&rec);
        return 1;
    }
    if (report) {
        const logger_report_t *g = &res.report;
        rpt_logger_t lg = {g->triggered, g->trigger_time_s, g->asi, g->asi_time_s, g->delta_v_kmh,
                           g->crush_known ? g->max_crush_m : NAN, g->crush_known ? g->t_max_crush_s : NAN,
                           g->crush_known && g->separated ? g->rebound_kmh : NAN, g->peak_g, g->t_peak_s,
                           g->asi_class, g->faults, g->event_faults};
        rpt_id_t id = {path, &rec};
        if (report_replay(report, &id, &lg, err, sizeof err)) {
            record_free(&rec);
            return cli_fail("replay", CS_EXIT_OUTPUT, err);
        }
    }
    fputs(out, stdout);
    if (!json) {   /* the report is the target's, byte for byte; the host adds after it */
        char setup[400];
        size_t dropped;
        const char *console = hal_host_console(&dropped);
        if (*console) printf("\nLogger console (what the firmware wrote through hal_out_write)\n%s", console);
        printf("\nTest set-up (the record's header; options override)\n  %s\n", record_setup_text(&rec, setup, sizeof setup));
    }
    record_free(&rec);
    return res.report.all_faulty ? CS_EXIT_NO_DATA : CS_EXIT_OK;
}
