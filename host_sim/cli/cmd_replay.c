/* cmd_replay.c - `crashsim replay FILE [--json] [--mass KG] [--v0 KMH] [--realtime]
 * [--model FILE] [--inject FAULT]...`: the firmware logger core run over a
 * recording through the host HAL; --model gives the logger a vehicle model to
 * predict with (firmware/predict.h; the report's `predictions`); --inject has
 * the host HAL deliver the recording as a faulty channel would
 * (hal/host/hal_fault.h). Exit 3 when every sample was faulty. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli/cli.h"
#include "cli/cmd.h"
#include "host/hal_host.h"
#include "replay/replay.h"
#include "replay/predict_model.h"
#include "replay/vs_standard.h"

static int usage(void)
{
    fprintf(stderr,
            "usage: crashsim replay FILE [--json] [--mass KG] [--v0 KMH] [--realtime] [--model FILE] [--vs-standard]\n"
            "                        [--inject KIND[=VALUE][@T]]...\n"
            "  FILE: CSV (time_s,accel_g[,ay_g,az_g]), NHTSA .EV5/.NNN, ISO-MME folder or .mme\n"
            "  --inject: the host HAL delivers the record as a faulty channel would, from time T (s, on the\n"
            "    record's axis; default its first sample); repeatable. KIND, VALUE (default):\n"
            "      dropout=N (100)   N samples lost, the tick counter jumps over them\n"
            "      missing=N (100)   N samples flagged MISSING, no value\n"
            "      repeat=N (1)      one sample handed out N more times\n"
            "      stuck=N (to end)  x keeps its value for N samples\n"
            "      clip=G (40)       full scale G g: every axis clipped at +-G\n"
            "      offset=G (5)      G g added to x\n"
            "      spike=G (-1999)   one sample of x reads G g\n"
            "      bitflip=P (0.001) x through a 16-bit converter, a random bit flipped with probability P\n"
            "      jitter=US (10)    sampling instants up to US microseconds early or late\n"
            "      power-cut         the power fails at T: the record as a restart reads it\n"
            "  exit: 0 report written, 1 error, 2 usage, 3 every sample was faulty (no usable data)\n");
    return 2;
}

/* --model: the logger predicts with this model (PREDICT HOOK) */
static void set_model(logger_cfg_t *cfg, void *ctx) { cfg->model = ctx; }

int cmd_replay(int argc, char **argv)
{
    const char *path = NULL, *model_path = NULL;
    int json = 0, realtime = 0, vs = 0, n_faults = 0;
    double mass = -1, v0 = -1;
    hal_host_fault_t faults[HAL_HOST_FAULTS];
    char err[512];
    for (int i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--json")) json = 1;
        else if (!strcmp(argv[i], "--realtime")) realtime = 1;
        else if (!strcmp(argv[i], "--vs-standard")) vs = 1;   /* host_sim/vs_standard.h */
        else if (!strcmp(argv[i], "--model")) {
            if (i + 1 >= argc) { fprintf(stderr, "crashsim replay: --model needs a model file\n"); return 2; }
            model_path = argv[++i];
        }
        else if (!strcmp(argv[i], "--inject")) {
            if (i + 1 >= argc) { fprintf(stderr, "crashsim replay: --inject needs KIND[=VALUE][@T]\n"); return 2; }
            if (n_faults == HAL_HOST_FAULTS) {
                fprintf(stderr, "crashsim replay: at most %d --inject\n", HAL_HOST_FAULTS);
                return 2;
            }
            if (hal_host_fault_parse(argv[++i], &faults[n_faults], err, sizeof err)) {
                fprintf(stderr, "crashsim replay: --inject: %s\n", err);
                return 2;
            }
            n_faults++;
        }
        else if (!strcmp(argv[i], "--mass")) {
            if (cli_number("replay", "--mass", i + 1 < argc ? argv[++i] : NULL, 1, 1e6, &mass)) return 2;
        } else if (!strcmp(argv[i], "--v0")) {
            if (cli_number("replay", "--v0", i + 1 < argc ? argv[++i] : NULL, 0.1, 400, &v0)) return 2;
        } else if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
            usage();
            return 0;
        } else if (argv[i][0] == '-' && argv[i][1]) {
            fprintf(stderr, "crashsim replay: unknown option '%s'\n", argv[i]);
            return usage();
        } else if (path) {
            fprintf(stderr, "crashsim replay: one FILE only ('%s' and '%s')\n", path, argv[i]);
            return usage();
        } else {
            path = argv[i];
        }
    }
    if (!path) return usage();

    record_t rec;
    static lpm_model_t model;
    if (model_path && predict_model_load(model_path, &model, err, sizeof err) != 0) {
        fprintf(stderr, "crashsim replay: %s\n", err);
        return 1;
    }
    if (record_read(&rec, path, err, sizeof err) != 0) {
        fprintf(stderr, "crashsim replay: %s\n", err);
        return 1;
    }
    if (mass > 0) rec.mass_kg = mass;
    if (v0 > 0) rec.v0_kmh = v0;
    if (vs) {
        int rc = vs_standard_cmd(&rec, json);
        record_free(&rec);
        return rc;
    }
    replay_opts_t opt = {0};
    opt.realtime = realtime;
    opt.faults = faults;
    opt.n_faults = n_faults;
    if (model_path) { opt.customize = set_model; opt.ctx = &model; }
    static replay_result_t res;
    if (replay_run(&rec, &opt, &res, err, sizeof err) != 0) {
        fprintf(stderr, "crashsim replay: %s\n", err);
        record_free(&rec);
        return 1;
    }
    static char out[8192];
    int n = json ? report_json(out, sizeof out, &res.report, &res.meta)
                 : report_text(out, sizeof out, &res.report, &res.meta);
    if (n < 0) {
        fprintf(stderr, "crashsim replay: report longer than %zu bytes\n", sizeof out);
        record_free(&rec);
        return 1;
    }
    fputs(out, stdout);
    if (!json) {
        size_t dropped;
        const char *console = hal_host_console(&dropped);
        if (*console) printf("\nLogger console (what the firmware wrote through hal_out_write)\n%s", console);
    }
    record_free(&rec);
    return res.report.all_faulty ? 3 : 0;
}
