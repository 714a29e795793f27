/* fuzz_logger.c - the logger (firmware/logger.c) fed arbitrary sample streams
 * through the host HAL, with HAL fault flags; built on the double and on the
 * float core (fuzz_logger_f32, the target's arithmetic).
 *
 * Input: 4 configuration bytes (rate, axes, impact speed, full scale, each
 * an index into a table that includes refused values; bit 2 of the axes
 * byte: the logger uses the contact switch), then runs of samples: flags
 * byte (HAL_SAMPLE_* in bits 0-2, bit 2 the contact switch closing; bits 3-7
 * are flags the HAL does not define and must be ignored), a repeat count,
 * and one 16-bit code
 * per axis: 0x7FF0..0x7FFF are special values (NaN, +-inf, huge, +-full
 * scale and just beyond, denormals, -0), anything else (int16) x 0.05 g.
 *
 * Invariants, against a count made here from the stream alone: every tick
 * consumes one sample, which the logger processes or holds back
 * (logger_samples + logger_pending); the run ends (DONE) within a bounded
 * number of ticks with every sample processed; the samples with a MISSING
 * or OVERLOAD flag, or an active axis NaN, inf or beyond the full scale, are
 * exactly fault_count[] of those kinds, each counted in faults (which also
 * counts the faults found from the signal: spikes, clipping, stuck axes),
 * faults <= samples; every report is finite, its figures unreliable when
 * its event counts a fault, (crush and rebound only when v0 is known,
 * else exactly 0 and crush_known = 0), its indices ordered, its first
 * contact the sample of a closing of the switch when that is its origin
 * (else the detected onset), and its stored event record decodes back to the
 * same figures.
 */
#include "fuzz_util.h"
#include <float.h>
#include "host/hal_host.h"
#include "logger.h"

/* The most samples an input may drive (5 s at 10 kHz: several events);
 * FZ_MAX_SAMPLES in the environment lowers it, so that a long run reaches
 * its executions (make fuzz: a million inputs of at most 4096 samples, one
 * event at 10 kHz or several at 1.8 kHz, then the long inputs). */
#define FZ_MAX_SAMPLES 50000

static size_t max_samples(void)
{
    static size_t m;
    if (!m) {
        const char *e = getenv("FZ_MAX_SAMPLES");
        long v = e ? strtol(e, NULL, 10) : 0;
        m = v > 0 && v < FZ_MAX_SAMPLES ? (size_t)v : FZ_MAX_SAMPLES;
    }
    return m;
}

static const double rates[8] = {10000, 20000, 1800, 5000, 50000, 1000, 60000, 12345.5};
static const double v0s[4] = {0, 15.86, 0.5, 120};
static const double ranges[4] = {2000, 100, 0.001, 20000};

static double code_value(unsigned u, double range)
{
    if (u < 0x7FF0u || u > 0x7FFFu) return (double)(int16_t)u * 0.05;
    static const double special[16] = {NAN, INFINITY, -INFINITY, 1e30, -1e30, FLT_MAX, -FLT_MAX, 1e300,
                                       -1e300, 0, 0, 0, 0, 1e-310, -0.0, 1e-45};
    unsigned k = u - 0x7FF0u;
    if (k == 9) return range;
    if (k == 10) return -range;
    if (k == 11) return range * (1 + 1e-6);
    if (k == 12) return -range * 1.5;
    return special[k];
}

/* Is the value as the core sees it (cs_real) a fault at full scale `range`? */
static uint32_t value_fault(double v, cs_real range)
{
    cs_real x = (cs_real)v;
    if (isnan(x) || isinf(x)) return LOGGER_FAULT_NONFINITE;
    return fabs((double)x) > (double)range ? LOGGER_FAULT_RANGE : 0;
}

static int finite_real(cs_real x) { return isfinite((double)x); }

static void check_report(const logger_t *lg, const logger_report_t *r, const uint32_t *flags)
{
    FZ_CHECK(r->event_faults <= r->faults, "event faults %u > faults %u", r->event_faults, r->faults);
    FZ_CHECK(r->faults <= r->samples, "faults %u > samples %u", r->faults, r->samples);
    FZ_CHECK(!r->event_faults || (r->unreliable & (LOGGER_UNREL_ASI | LOGGER_UNREL_DV)) == (LOGGER_UNREL_ASI | LOGGER_UNREL_DV),
             "%u faults in the event, unreliable %#x", r->event_faults, r->unreliable);
    if (!r->triggered) return;
    /* the onset is at most one sample before the record (sample -1 = UINT32_MAX) */
    const uint32_t pre = r->trigger_index - r->onset_index;
    FZ_CHECK(pre <= r->trigger_index + 1u && r->trigger_index <= r->samples, "onset %u trigger %u samples %u",
             r->onset_index, r->trigger_index, r->samples);
    /* its time: t0 (0 here) - filter delay + index / rate, to float
     * resolution; from the switch, its closing sample's time */
    const double fs = (double)lg->cfg.rate_hz;
    double t_on = ((double)r->trigger_index - (double)pre) / fs - (double)r->delay_s;
    const int onset_origin = lg->cfg.contact ? LOGGER_ORIGIN_ONSET_NO_CONTACT : LOGGER_ORIGIN_ONSET;
    FZ_CHECK(r->origin == onset_origin || (r->origin == LOGGER_ORIGIN_CONTACT && lg->cfg.contact),
             "origin %u with the switch %s", r->origin, lg->cfg.contact ? "on" : "off");
    if (r->origin == LOGGER_ORIGIN_CONTACT) {
        uint32_t c = r->onset_index - lg->contact_delay_n;
        FZ_CHECK(c <= r->trigger_index && (flags[c] & HAL_SAMPLE_CONTACT),
                 "contact origin at sample %u: no closing", c);
        t_on = (double)c / fs;
    }
    FZ_CHECK(fabs((double)r->trigger_time_s - t_on) <= 1e-6 * (1 + fabs(t_on)), "onset time %g, want %g (onset %u)",
             (double)r->trigger_time_s, t_on, r->onset_index);
    FZ_CHECK(r->event_samples <= r->samples, "event %u of %u samples", r->event_samples, r->samples);
    const cs_real f[] = {r->trigger_time_s, r->asi, r->asi_time_s, r->delta_v_kmh, r->max_crush_m,
                         r->t_max_crush_s, r->peak_g, r->t_peak_s, r->rebound_kmh, r->delay_s, r->v0_kmh};
    for (size_t i = 0; i < sizeof f / sizeof *f; i++)
        FZ_CHECK(finite_real(f[i]), "report figure %zu = %g", i, (double)f[i]);
    FZ_CHECK(r->asi >= 0 && r->delta_v_kmh >= 0, "asi %g, delta-v %g", (double)r->asi, (double)r->delta_v_kmh);
    FZ_CHECK(!strcmp(r->asi_class, asi_class(r->asi)), "class `%s` for ASI %g", r->asi_class, (double)r->asi);
    if (!(lg->cfg.v0_ms > 0))
        FZ_CHECK(!r->crush_known && r->max_crush_m == 0 && r->rebound_kmh == 0, "crush without v0");
    if (r->stored) {
        static cs_real pulse[LOGGER_PULSE_MAX];
        logger_report_t d;
        uint32_t slots = hal_store_size() / LOGGER_SLOT_BYTES;
        const uint8_t *slot = hal_host_store() + (size_t)((r->seq - 1) % slots) * LOGGER_SLOT_BYTES;
        int np = logger_rec_decode(slot, LOGGER_SLOT_BYTES, &d, pulse, LOGGER_PULSE_MAX);
        FZ_CHECK(np >= 0 && (uint32_t)np == r->pulse_n, "stored record decodes to %d (pulse %u)", np, r->pulse_n);
        FZ_CHECK(d.seq == r->seq && d.faults == r->faults && d.event_faults == r->event_faults &&
                 d.fault_kinds == r->fault_kinds && d.trigger_index == r->trigger_index &&
                 d.samples == r->samples && d.crush_known == r->crush_known,
                 "stored record differs from the report (seq %u)", r->seq);
        FZ_CHECK((float)d.asi == (float)r->asi && (float)d.delta_v_kmh == (float)r->delta_v_kmh,
                 "stored ASI / delta-v differ");
        for (int i = 0; i < np; i++) FZ_CHECK(finite_real(pulse[i]), "pulse %d", i);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 4) return 0;
    const double rate = rates[data[0] & 7], v0 = v0s[data[2] & 3], range = ranges[data[3] & 3];
    const int axes = data[1] & 3;    /* 0 and 2 must be refused */
    const int contact = (data[1] >> 2) & 1;
    const size_t rec = 2 + 2 * (size_t)(axes ? axes : 1);
    /* decode the runs into a record (and a flag per sample) */
    size_t n = 0;
    for (size_t p = 4; p + rec <= size; p += rec) n += 1 + data[p + 1];
    if (n == 0 || n > max_samples()) return 0;
    record_t r;
    memset(&r, 0, sizeof r);
    uint32_t *flags = malloc(n * sizeof *flags);
    for (int a = 0; a < 3; a++) r.ch[a] = calloc(n, sizeof(double));
    if (!flags || !r.ch[0] || !r.ch[1] || !r.ch[2]) abort();
    r.n = n;
    r.dt_s = 1.0 / rate;
    r.axes = axes == 3 ? 3 : 1;
    size_t i = 0;
    for (size_t p = 4; p + rec <= size; p += rec)
        for (int k = 0; k <= data[p + 1]; k++, i++) {
            flags[i] = data[p];
            for (int a = 0; a < (axes ? axes : 1); a++)
                r.ch[a][i] = code_value((unsigned)data[p + 2 + 2 * a] | (unsigned)data[p + 3 + 2 * a] << 8, range);
        }
    hal_host_opts_t o = {.v0_ms = v0, .range_g = range, .realtime = 0};
    hal_host_arrays_t arr;
    hal_host_feed_t feed;
    const int three = r.axes == 3;
    arr = (hal_host_arrays_t){r.n, 1.0 / r.dt_s, {r.ch[0], three ? r.ch[1] : NULL, three ? r.ch[2] : NULL}, flags, 0,
                              0, 0};
    hal_host_feed_arrays(&feed, &arr);
    FZ_CHECK(hal_host_open(&feed, &o) == 0, "hal_host_open");
    hal_source_t src;
    FZ_CHECK(hal_source(&src) == 0, "hal_source");
    logger_cfg_t cfg;
    logger_cfg_default(&cfg, &src);
    cfg.axes = (uint8_t)axes;
    cfg.contact = contact;
    static logger_t lg;
    int init = logger_init(&lg, &cfg);
    const int valid = (axes == 1 || axes == 3) && (cs_real)rate >= (cs_real)1800 && rate <= CS_MAX_RATE_HZ;
    FZ_CHECK((init == 0) == valid, "logger_init %d at %g Hz, %d axes", init, rate, axes);
    if (getenv("FZ_VERBOSE")) fprintf(stderr, "%zu samples at %g Hz, %d axes: init %d\n", n, rate, axes, init);
    if (init == 0) {
        const cs_real fs_range = lg.range_g;
        uint32_t want_faults = 0, want_kinds = 0, want_count[4] = {0, 0, 0, 0}, reports = 0;
        size_t ticks = 0, limit = n + 100000;
        int st;
        do {
            size_t before = hal_host_position();
            st = logger_tick(&lg);
            ticks++;
            size_t at = hal_host_position();
            FZ_CHECK(at == before || at == before + 1, "a tick took %zu samples", at - before);
            if (at == before + 1) {
                uint32_t k = 0;
                if (flags[before] & HAL_SAMPLE_MISSING) k |= LOGGER_FAULT_MISSING;
                if (flags[before] & HAL_SAMPLE_OVERLOAD) k |= LOGGER_FAULT_OVERLOAD;
                for (int a = 0; a < axes; a++) k |= value_fault(r.ch[a][before], fs_range);
                want_faults += k != 0;
                want_kinds |= k;
                for (int j = 0; j < 4; j++) want_count[j] += k >> j & 1u;
            }
            FZ_CHECK(logger_samples(&lg) + logger_pending(&lg) == at, "logger has %u samples and %u waiting, the HAL gave %zu",
                     logger_samples(&lg), logger_pending(&lg), at);
            if (lg.reports != reports) {
                reports = lg.reports;
                check_report(&lg, &lg.report, flags);
                if (getenv("FZ_VERBOSE"))
                    fprintf(stderr,
                            "event %u: triggered %d, origin %u, ASI %g, dv %g km/h, crush %g m, faults %u / %u, "
                            "stored %d\n",
                            lg.report.seq, lg.report.triggered, lg.report.origin, (double)lg.report.asi,
                            (double)lg.report.delta_v_kmh, (double)lg.report.max_crush_m, lg.report.event_faults,
                            lg.report.faults, lg.report.stored);
            }
        } while (st != LOGGER_DONE && ticks < limit);
        FZ_CHECK(st == LOGGER_DONE, "not done after %zu ticks for %zu samples", ticks, n);
        FZ_CHECK(hal_host_position() == n && logger_samples(&lg) == n, "consumed %zu, processed %u of %zu",
                 hal_host_position(), logger_samples(&lg), n);
        for (int j = 0; j < 4; j++)
            FZ_CHECK(lg.fault_count[j] == want_count[j], "%s: %u samples, counted %u", logger_fault_name(j),
                     lg.fault_count[j], want_count[j]);
        FZ_CHECK((lg.fault_kinds & want_kinds) == want_kinds && lg.faults >= want_faults && lg.faults <= n,
                 "faults %u kinds %#x, counted %u kinds %#x in %zu samples", lg.faults, lg.fault_kinds, want_faults,
                 want_kinds, n);
        size_t dropped;
        const char *con = hal_host_console(&dropped);
        FZ_CHECK(!strstr(con, "nan") && !strstr(con, "inf"), "console prints a non-number:\n%s", con);
    }
    hal_host_close();
    for (int a = 0; a < 3; a++) free(r.ch[a]);
    free(flags);
    return 0;
}
