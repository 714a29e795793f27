/* mktape.c - write the bench tape (hal/cortexm/tape.h) the emulated logger
 * replays:  mktape IN OUT [--v0 KMH] [--mass KG] [--model FILE] [--inject FAULT]...
 *
 * The samples and the source description go through the host HAL exactly as
 * in `crashsim-f32 replay` (record_read, hal_host_open with the same
 * options, hal_source, hal_sample_read), so the tape holds the very float
 * values the host float build feeds its core, and its contact switch: the
 * host HAL's, closing at t = 0 of the record. The model (--model) is built
 * by the same code as `crashsim replay --model`; --inject faults the
 * samples as `crashsim replay --inject` does (hal/host/hal_fault.h), so the
 * tape holds what the faulty channel delivered. Errors: message on stderr,
 * exit 1, no output file (written to OUT.tmp, then renamed).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "hal.h"
#include "host/hal_host.h"
#include "io/record.h"
#include "tape.h"
#include "replay/predict_model.h"
#include "replay/replay.h"

#define USAGE "usage: mktape IN OUT [--v0 KMH] [--mass KG] [--model FILE] [--inject FAULT]..."

static int fail(const char *msg, const char *tmp)
{
    fprintf(stderr, "mktape: %s\n", msg);
    if (tmp) remove(tmp);
    return 1;
}

int main(int argc, char **argv)
{
    const char *in = NULL, *outp = NULL, *model = NULL;
    double v0 = -1, mass = -1;
    hal_host_fault_t faults[HAL_HOST_FAULTS];
    int n_faults = 0;
    char err[512], tmp[1024];
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--v0") && i + 1 < argc) v0 = atof(argv[++i]);
        else if (!strcmp(argv[i], "--mass") && i + 1 < argc) mass = atof(argv[++i]);
        else if (!strcmp(argv[i], "--model") && i + 1 < argc) model = argv[++i];
        else if (!strcmp(argv[i], "--inject") && i + 1 < argc) {
            if (n_faults == HAL_HOST_FAULTS) return fail("too many --inject", NULL);
            if (hal_host_fault_parse(argv[++i], &faults[n_faults++], err, sizeof err)) return fail(err, NULL);
        }
        else if (argv[i][0] == '-') return fail(USAGE, NULL);
        else if (!in) in = argv[i];
        else if (!outp) outp = argv[i];
        else return fail("one IN and one OUT", NULL);
    }
    if (!in || !outp) return fail(USAGE, NULL);

    record_t r;
    if (record_read(&r, in, err, sizeof err) != 0) return fail(err, NULL);
    if (mass > 0) r.mass_kg = mass;
    if (v0 > 0) r.v0_kmh = v0;
    lpm_model_t m;
    if (model && predict_model_load(model, &m, err, sizeof err) != 0) return fail(err, NULL);
    /* as replay_run opens the host HAL */
    hal_host_opts_t ho = {.v0_ms = r.v0_kmh > 0 ? r.v0_kmh / 3.6 : 0.0};
    ho.faults = faults;
    ho.n_faults = n_faults;
    hal_host_arrays_t arr;
    hal_host_feed_t feed;
    replay_arrays(&arr, &r, NULL);
    hal_host_feed_arrays(&feed, &arr);
    if (hal_host_open(&feed, &ho) != 0) return fail("nothing to replay (no samples)", NULL);
    hal_source_t src;
    hal_source(&src);

    snprintf(tmp, sizeof tmp, "%s.tmp", outp);
    FILE *f = fopen(tmp, "wb");
    if (!f) return fail("cannot write the output file", NULL);
    uint8_t h[TAPE_HEADER_BYTES] = {0};
    memcpy(h, TAPE_MAGIC, 8);
    tape_put_u32(h + 8, (uint32_t)r.n);
    tape_put_f32(h + 12, (float)src.rate_hz);
    tape_put_u32(h + 16, src.axes);
    tape_put_f32(h + 20, (float)src.v0_ms);
    tape_put_f32(h + 24, (float)src.range_g);
    memcpy(h + 28, &r.t0_s, 8);
    tape_put_u32(h + 36, (model ? TAPE_MODEL : 0u) | (src.contact ? TAPE_CONTACT : 0u));
    memcpy(h + 40, &r.mass_kg, 8);
    size_t nl = strlen(r.name);
    memcpy(h + 48, r.name, nl < TAPE_NAME_BYTES - 1 ? nl : TAPE_NAME_BYTES - 1);
    int ok = fwrite(h, 1, sizeof h, f) == sizeof h;
    if (model) {
        uint8_t mb[TAPE_MODEL_BYTES];
        tape_put_model(mb, &m);
        ok = ok && fwrite(mb, 1, sizeof mb, f) == sizeof mb;
    }
    hal_sample_t s;
    size_t n = 0;
    while (ok && hal_sample_read(&s)) {
        uint8_t b[TAPE_SAMPLE_BYTES];
        for (int i = 0; i < 3; i++) tape_put_f32(b + 4 * i, (float)s.accel_g[i]);
        tape_put_u32(b + 12, s.flags);
        tape_put_u32(b + 16, s.tick);
        ok = fwrite(b, 1, sizeof b, f) == sizeof b;
        n++;
    }
    /* the samples handed out (lost or repeated ones change the count) */
    tape_put_u32(h + 8, (uint32_t)n);
    ok = ok && fseek(f, 0, SEEK_SET) == 0 && fwrite(h, 1, sizeof h, f) == sizeof h;
    hal_host_close();
    record_free(&r);
    if (fclose(f) != 0 || !ok) return fail("write failed", tmp);
    if (rename(tmp, outp) != 0) return fail("cannot rename the output file", tmp);
    return 0;
}
