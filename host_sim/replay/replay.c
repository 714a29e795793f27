/* replay.c - the logger over a record_t through the host HAL (see replay.h). */
#include <stdio.h>
#include <string.h>
#include "cs_real.h"
#include "replay/replay.h"

/* The record read back from the store must be the report, to float precision
 * (the store keeps IEEE float32; the double build rounds once). */
static int same_as_stored(const logger_report_t *a, const logger_report_t *b)
{
    const cs_real *x[] = {&a->asi, &a->delta_v_kmh, &a->max_crush_m, &a->trigger_time_s, &a->peak_g};
    const cs_real *y[] = {&b->asi, &b->delta_v_kmh, &b->max_crush_m, &b->trigger_time_s, &b->peak_g};
    for (int i = 0; i < 5; i++)
        if ((float)*x[i] != (float)*y[i]) return 0;
    return a->seq == b->seq && a->onset_index == b->onset_index && a->faults == b->faults &&
           a->pulse_n == b->pulse_n && a->crush_known == b->crush_known;
}

void replay_arrays(hal_host_arrays_t *a, const record_t *r, const uint32_t *flags)
{
    const int three = r->axes == 3;
    *a = (hal_host_arrays_t){r->n, 1.0 / r->dt_s, {r->ch[REC_AX], three ? r->ch[REC_AY] : NULL, three ? r->ch[REC_AZ] : NULL}, flags, 0, r->t0_s, 1};  /* t = 0: first contact */
}

/* The logger over feed, r's description (replay_run, replay_stream). */
static int replay_feed(const record_t *r, const hal_host_feed_t *feed, const replay_opts_t *o, replay_result_t *out,
                       char *err, size_t errlen)
{
    static logger_t lg;   /* ~30 KB at the host's 50 kHz capacity: keep it off the stack */
    memset(out, 0, sizeof *out);
    hal_host_opts_t ho = {.v0_ms = r->v0_kmh > 0 ? r->v0_kmh / CS_KMH_PER_MS : 0.0, .range_g = o->range_g,
                          .realtime = o->realtime, .faults = o->faults, .n_faults = o->n_faults};
    const char *file = *r->path ? r->path : r->name;
    if (r->n == 0 || hal_host_open(feed, &ho) != 0) {
        snprintf(err, errlen, "%s: nothing to replay (no samples)", file);
        return -1;
    }
    hal_source_t src;
    logger_cfg_t cfg;
    hal_source(&src);
    logger_cfg_default(&cfg, &src);
    cfg.t0_s = r->t0_s;
    if (o->customize) o->customize(&cfg, o->ctx);
    if (logger_init(&lg, &cfg) != 0) {
        snprintf(err, errlen, "%s: the logger cannot run at %.6g Hz with %d axes (it needs 1800..%d Hz: 10 x CFC 180 up to its buffers)", file,
                 1.0 / r->dt_s, r->axes, CS_MAX_RATE_HZ);
        hal_host_close();
        return -1;
    }
    uint32_t seen = 0;
    int state;
    do {
        state = logger_tick(&lg);
        if (!hal_host_powered()) break;   /* an injected power cut: the logger stops with it */
        out->ticks++;
        if (lg.reports != seen) {
            if (seen++ == 0) {
                out->report = lg.report;
                logger_report_t back;
                out->record_ok = lg.report.stored &&
                                 logger_rec_decode(hal_host_store(), LOGGER_SLOT_BYTES, &back, NULL, 0) ==
                                     (int)lg.report.pulse_n &&
                                 same_as_stored(&lg.report, &back);
            }
        }
    } while (state != LOGGER_DONE);
    out->events = seen;
    out->samples = logger_samples(&lg);
    if (!hal_host_powered()) {
        /* what a restart finds: the record in the event's slot, as it was cut */
        out->power_cut = 1;
        logger_report_t back;
        uint32_t slot = lg.slots ? ((lg.seq ? lg.seq : 1u) - 1u) % lg.slots : 0;
        if (lg.seq && lg.slots &&
            logger_rec_decode(hal_host_store() + (size_t)slot * LOGGER_SLOT_BYTES, LOGGER_SLOT_BYTES, &back, NULL, 0) >= 0) {
            out->report = back;
            out->events = back.seq;   /* the event the record is of */
        } else
            logger_report_idle(&lg, &out->report);
    } else if (!seen) {
        logger_report_idle(&lg, &out->report);
    }
    out->meta.source = r->name;
    out->meta.t0_s = r->t0_s;
    out->meta.mass_kg = r->mass_kg;
    out->meta.samples = out->samples;
    out->meta.events = out->events;
    hal_host_close();
    return 0;
}

static const replay_opts_t defaults;

int replay_run(const record_t *r, const replay_opts_t *o, replay_result_t *out, char *err, size_t errlen)
{
    if (!o) o = &defaults;
    hal_host_arrays_t arr;
    hal_host_feed_t feed;
    replay_arrays(&arr, r, o->flags ? o->flags : r->flags);   /* the file's missing samples, or injected faults */
    hal_host_feed_arrays(&feed, &arr);
    if (!r->ch[REC_AX]) {
        memset(out, 0, sizeof *out);
        snprintf(err, errlen, "%s: nothing to replay (no samples)", *r->path ? r->path : r->name);
        return -1;
    }
    return replay_feed(r, &feed, o, out, err, errlen);
}

/* The stream as a feed: a bad row ends it, remembered. */
typedef struct {
    rec_stream_t *s;
    const uint32_t *flags;
    size_t i;
    int failed;
    char *err;
    size_t errlen;
} stream_feed_t;

static int stream_next(void *ctx, double accel_g[3], uint32_t *flags)
{
    stream_feed_t *f = ctx;
    int got = f->failed ? 0 : record_stream_next(f->s, accel_g, f->err, f->errlen);
    if (got < 0) f->failed = 1;
    if (got != 1) return 0;
    *flags = f->flags ? f->flags[f->i] : HAL_SAMPLE_OK;
    f->i++;
    return 1;
}

int replay_stream(const record_t *r, rec_stream_t *s, const replay_opts_t *o, replay_result_t *out, char *err,
                  size_t errlen)
{
    if (!o) o = &defaults;
    stream_feed_t f = {s, o->flags, 0, 0, err, errlen};
    const hal_host_feed_t feed = {1.0 / r->dt_s, r->axes == 3 ? 3 : 1, stream_next, &f, r->t0_s, 1};
    int rc = replay_feed(r, &feed, o, out, err, errlen);
    double rest[3];
    while (!f.failed && stream_next(&f, rest, &(uint32_t){0})) continue;   /* what the logger left: checked too */
    return f.failed ? -1 : rc;
}
