/* logger_cases.h - the logger state machine on analytic pulses; included by
 * test_logger.c (double core) and test_logger_f32.c (float core, as on the
 * target). References are closed forms of the raw pulse, never our output:
 *
 * Half-sine a(t) = -A sin(pi t / T) on 0 <= t <= T, quiet before and after,
 * impact speed v0 < the pulse's velocity change (so the car stops and
 * rebounds):
 *   delta-V      dv = 2 A g T / pi
 *   max crush at tm: cos(pi tm / T) = 1 - v0 pi / (A g T)
 *                xm = v0 tm - (A g T / pi) (tm - (T/pi) sin(pi tm / T))
 *   rebound      dv - v0
 *   ASI          max 50 ms mean, centred on the peak:
 *                A (2T / (pi d)) sin(pi d / (2T)) / 12, window from T/2 - d/2
 *   peak         -A at T/2
 * Constant pulses: 20 g for 100 ms gives ASI 20/12 (EN 1317 closed form);
 * (-12, 9, 10) g on three axes gives sqrt(3).
 * The causal CFC 180 filter changes these only slightly for pulses of tens of
 * milliseconds (its band edge is near 300 Hz); the tolerances below allow for
 * it and for sample resolution (0.1 ms at 10 kHz).
 */
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "cs_math.h"
#include "host/hal_host.h"
#include "logger.h"
#include "replay/replay.h"

#define FS 10000.0
#define A_G 20.0
#define T_S 0.100
#define V0_KMH 40.0
#define PRE_S 0.100

static record_t make_record(double dur_s, double t0_s, int axes)
{
    record_t r;
    memset(&r, 0, sizeof r);
    r.n = (size_t)(dur_s * FS + 0.5);
    r.dt_s = 1.0 / FS;
    r.t0_s = t0_s;
    r.axes = axes;
    for (int a = 0; a < (axes == 3 ? 3 : 1); a++) r.ch[a] = calloc(r.n, sizeof(double));
    snprintf(r.name, sizeof r.name, "synthetic");
    return r;
}

/* -A sin(pi t / T) from contact time tc (record time) on. */
static void add_half_sine(record_t *r, double tc, double amp_g, double dur_s)
{
    for (size_t i = 0; i < r->n; i++) {
        double t = record_time(r, i) - tc;
        if (t >= 0 && t <= dur_s) r->ch[REC_AX][i] += -amp_g * sin(CS_PI * t / dur_s);
    }
}

static void add_box(record_t *r, int axis, double from, double to, double g)
{
    for (size_t i = 0; i < r->n; i++) {
        double t = record_time(r, i);
        if (t >= from - 1e-9 && t < to - 1e-9) r->ch[axis][i] += g;
    }
}

/* dur_s of record from t = -PRE_S at v0 = V0_KMH, the A_G, T_S half-sine from tc on. */
static record_t crash_record(double dur_s, double tc)
{
    record_t r = make_record(dur_s, -PRE_S, 1);
    r.v0_kmh = V0_KMH;
    add_half_sine(&r, tc, A_G, T_S);
    return r;
}

static double dv_ref_kmh(void) { return 2 * A_G * CS_G * T_S / CS_PI * 3.6; }

static double t_star(void)
{
    return T_S / CS_PI * acos(1 - V0_KMH / 3.6 * CS_PI / (A_G * CS_G * T_S));
}

static double crush_ref(void)
{
    double t = t_star(), k = A_G * CS_G * T_S / CS_PI;
    return V0_KMH / 3.6 * t - k * (t - T_S / CS_PI * sin(CS_PI * t / T_S));
}

static double asi_ref(double amp, double dur)
{
    double d = 0.050;
    return amp * (2 * dur / (CS_PI * d)) * sin(CS_PI * d / (2 * dur)) / 12.0;
}

static logger_t lg;   /* large (the ASI window): static */

/* Run the logger over r tick by tick, recording the state transitions. */
typedef struct {
    int n;
    int state[16];
    uint32_t at[16];    /* samples consumed when the state was entered */
    uint32_t report_ticks;
    size_t max_ops;     /* store operations in the busiest tick */
} trace_t;

static int run_trace_cfg(record_t *r, trace_t *tr, const uint32_t *flags, void (*tweak)(logger_cfg_t *))
{
    hal_host_opts_t ho = {.v0_ms = r->v0_kmh / 3.6};
    static hal_host_arrays_t arr;
    static hal_host_feed_t feed;
    replay_arrays(&arr, r, flags);
    hal_host_feed_arrays(&feed, &arr);
    if (hal_host_open(&feed, &ho) != 0) return -1;
    hal_source_t src;
    logger_cfg_t cfg;
    hal_source(&src);
    logger_cfg_default(&cfg, &src);
    cfg.t0_s = r->t0_s;
    if (tweak) tweak(&cfg);
    if (logger_init(&lg, &cfg) != 0) return -1;
    memset(tr, 0, sizeof *tr);
    int prev = lg.state;
    tr->state[tr->n] = prev;
    tr->at[tr->n++] = 0;
    for (uint32_t guard = 0; guard < 10u * (uint32_t)r->n + 1000u; guard++) {
        size_t ops = hal_host_store_ops();
        int s = logger_tick(&lg);
        if (hal_host_store_ops() - ops > tr->max_ops) tr->max_ops = hal_host_store_ops() - ops;
        if (s == LOGGER_REPORT) tr->report_ticks++;
        if (s != prev && tr->n < 16) {
            tr->state[tr->n] = s;
            tr->at[tr->n++] = logger_samples(&lg);
        }
        prev = s;
        if (s == LOGGER_DONE) return 0;
    }
    return -1;
}

static int run_trace(record_t *r, trace_t *tr, const uint32_t *flags)
{
    return run_trace_cfg(r, tr, flags, NULL);
}

static void short_tail(logger_cfg_t *c) { c->post_s = (cs_real)0.005; }

/* A tail shorter than the ASI window is stretched to it: otherwise a 50 ms
 * window still holding the pulse could be cut off by the report. */
static void short_tail_case(void)
{
    record_t r = make_record(0.6, -PRE_S, 1);
    add_half_sine(&r, 0.0, A_G, T_S);
    trace_t tr;
    CHECK(run_trace_cfg(&r, &tr, NULL, short_tail) == 0 && tr.n >= 4, "short tail: runs");
    CHECK(tr.n >= 4 && tr.state[3] == LOGGER_REPORT && tr.at[3] - tr.at[2] == 500,
          "POST_EVENT lasts the 500-sample ASI window, not 5 ms (%u)", tr.n >= 4 ? tr.at[3] - tr.at[2] : 0);
    record_free(&r);
}

static void half_sine_case(void)
{
    record_t r = crash_record(0.6, 0.0);
    trace_t tr;
    CHECK(run_trace(&r, &tr, NULL) == 0, "half-sine: logger reaches DONE");
    static const int want[] = {LOGGER_ARMED, LOGGER_IN_EVENT, LOGGER_POST_EVENT, LOGGER_REPORT, LOGGER_ARMED, LOGGER_DONE};
    CHECK(tr.n == 6, "half-sine: %d states visited, want 6", tr.n);
    for (int i = 0; i < 6 && i < tr.n; i++)
        CHECK(tr.state[i] == want[i], "transition %d: %s, want %s", i, logger_state_name(tr.state[i]),
              logger_state_name(want[i]));
    if (tr.n >= 5) {
        double contact = PRE_S * FS;   /* sample of t = 0 */
        /* trigger: raw 3 g at (T/pi) asin(3/20) = 4.8 ms, + 1.2 ms filter
         * delay + 0.5 ms persistence */
        CHECK(tr.at[1] >= contact + 0.002 * FS && tr.at[1] <= contact + 0.010 * FS,
              "trigger at sample %u, want 2..10 ms after contact %g", tr.at[1], contact);
        /* pulse over: below 1 g at T - (T/pi) asin(1/20) = 98.4 ms, + delay, + quiet 10 ms */
        double post = contact + (T_S - T_S / CS_PI * asin(1.0 / A_G) + 0.0012 + 0.010) * FS;
        CHECK(fabs((double)tr.at[2] - post) <= 0.002 * FS, "POST_EVENT at sample %u, want %g +- 2 ms",
              tr.at[2], post);
        CHECK(tr.at[3] - tr.at[2] == lg.post_need, "REPORT %u samples after POST_EVENT, want post_need %u",
              tr.at[3] - tr.at[2], lg.post_need);
        CHECK(lg.post_need >= lg.asi.n, "tail %u covers the ASI window %u", lg.post_need, lg.asi.n);
        /* the last pulse frame, 4 figure steps, the summary frames, the
         * seal, the next slot's erase units, 6 pieces of text, one each */
        uint32_t steps = 1 + 4 + LREC_SUMMARY_FRAMES + 1 + LOGGER_SLOT_BYTES / HAL_HOST_ERASE + 6 + 1;
        CHECK(tr.report_ticks == steps, "REPORT spread over %u ticks, want %u (one step each)", tr.report_ticks, steps);
        CHECK(tr.max_ops == 1, "at most one store operation in any tick (%zu)", tr.max_ops);
    }
    const logger_report_t *p = &lg.report;
    CHECK(lg.reports == 1 && p->triggered && p->seq == 1, "one report");
    CHECK_NEAR(p->trigger_time_s, 0.0, 0.001, "trigger time at first contact (t = 0)");
    CHECK_REL(p->delta_v_kmh, dv_ref_kmh(), 0.003, "delta-V = 2 A g T / pi");
    CHECK(p->crush_known && p->separated, "crush known, separation seen");
    /* counted from the contact switch (the record's t = 0): only the
     * filter's distortion and the sampling remain */
    CHECK(p->origin == LOGGER_ORIGIN_CONTACT && p->trigger_time_s == 0, "t = 0 from the contact switch, exactly");
    CHECK_REL(p->max_crush_m, crush_ref(), 0.001, "max crush, closed form");
    CHECK_NEAR(p->t_max_crush_s, t_star(), 0.0005, "time of max crush, closed form");
    CHECK_NEAR(p->rebound_kmh, dv_ref_kmh() - V0_KMH, 0.15, "rebound = dv - v0");
    CHECK_REL(p->asi, asi_ref(A_G, T_S), 0.003, "ASI of the half-sine, closed form");
    CHECK_NEAR(p->asi_time_s, T_S / 2 - 0.025, 0.002, "ASI window centred on the peak");
    CHECK_REL(p->peak_g, -A_G, 0.005, "peak -A");
    CHECK_NEAR(p->t_peak_s, T_S / 2, 0.001, "peak at T/2");
    CHECK(p->faults == 0 && p->end_reason == LOGGER_END_QUIET, "no faults, closed by quiet");
    CHECK(strcmp(p->asi_class, "B") == 0 || strcmp(p->asi_class, "C") == 0,
          "class of ASI %.3f: %s (closed form 1.50 -> C)", (double)p->asi, p->asi_class);

    /* the event record in the store */
    logger_report_t back;
    static cs_real pulse[LOGGER_PULSE_MAX];
    int np = logger_rec_decode(hal_host_store(), LOGGER_SLOT_BYTES, &back, pulse, LOGGER_PULSE_MAX);
    CHECK(np > 0 && (uint32_t)np == p->pulse_n, "event record decodes, %d pulse samples", np);
    CHECK(back.seq == 1 && back.onset_index == p->onset_index, "record: seq, onset");
    CHECK((float)back.asi == (float)p->asi && (float)back.delta_v_kmh == (float)p->delta_v_kmh &&
              (float)back.max_crush_m == (float)p->max_crush_m,
          "record figures equal the report in float32");
    CHECK(p->pulse_n == (p->event_samples + p->pulse_decim - 1) / p->pulse_decim,
          "pulse: %u samples for %u event samples at 1/%u", p->pulse_n, p->event_samples, p->pulse_decim);
    double worst = 0;
    for (int k = 0; k < np; k++) {
        double t = r.t0_s + (double)(p->trigger_index + (uint32_t)k * p->pulse_decim) / FS - (double)p->delay_s;
        double ref = t >= 0 && t <= T_S ? -A_G * sin(CS_PI * t / T_S) : 0.0;
        if (fabs((double)pulse[k] - ref) > worst) worst = fabs((double)pulse[k] - ref);
    }
    CHECK(worst < 0.3, "stored pulse follows the half-sine within 0.3 g (worst %.3f g)", worst);
    CHECK(!back.cut && back.stored, "the record is sealed");
    /* a flipped bit ends the record at its frame: the third pulse frame
     * (frames: ID, head, pulse...; kind in the top 4 bits of the tag) */
    static uint8_t copy[LOGGER_SLOT_BYTES];
    memcpy(copy, hal_host_store(), sizeof copy);
    int f = 0, pulses = 0;
    while (f < (int)LOGGER_SLOT_FRAMES && !((copy[16 * f + 1] >> 4) == EVREC_PULSE && ++pulses == 3)) f++;
    copy[16 * f + 5] ^= 0x10;
    CHECK(logger_rec_decode(copy, sizeof copy, &back, pulse, LOGGER_PULSE_MAX) == 12 && back.cut &&
              back.onset_index == p->onset_index && back.asi == 0,
          "a flipped bit in pulse frame %d: read as cut after 2 pulse frames (%u samples), head kept, no summary",
          f, back.pulse_n);
    memcpy(copy, hal_host_store(), sizeof copy);
    copy[5] ^= 0x01;
    CHECK(logger_rec_decode(copy, sizeof copy, &back, NULL, 0) == -1, "a flipped bit in the ID frame: no record");
    size_t dropped;
    const char *con = hal_host_console(&dropped);
    CHECK(strstr(con, "logger: event 1: contact t=") && strstr(con, "ASI 1.50") && strchr(con, '\n'),
          "console summary written: '%s'", con);
    record_free(&r);
}

static void no_contact(logger_cfg_t *c) { c->contact = 0; }

/* The same half-sine counted from the contact switch, from the detected
 * onset (the switch ignored), and with a switch that closed 200 ms before
 * the pulse (not this impact's). Reference: free travel, v0 times the time
 * from contact to the onset, is what the onset's crush misses (the pulse
 * before the onset is below 0.2 g: its integral is < 0.1 mm). */
static void contact_case(void)
{
    record_t r = crash_record(0.6, 0.0);
    trace_t tr;
    CHECK(run_trace(&r, &tr, NULL) == 0, "contact: runs");
    logger_report_t with = lg.report;
    CHECK(run_trace_cfg(&r, &tr, NULL, no_contact) == 0, "switch ignored: runs");
    logger_report_t without = lg.report;
    CHECK(with.origin == LOGGER_ORIGIN_CONTACT && without.origin == LOGGER_ORIGIN_ONSET, "origins: contact, onset");
    CHECK(without.trigger_time_s > 0 && without.trigger_time_s < 0.002, "detected onset %.5f s after contact",
          (double)without.trigger_time_s);
    double missed = V0_KMH / 3.6 * (double)without.trigger_time_s;
    CHECK_NEAR(with.max_crush_m - without.max_crush_m, missed, 0.1 * missed + 2e-4,
               "the onset's crush misses the free travel v0 * t_onset");
    CHECK_NEAR(with.t_max_crush_s, without.t_max_crush_s, 2e-4, "time of maximum crush: the same instant");
    CHECK_REL(with.delta_v_kmh, without.delta_v_kmh, 0.002, "delta-V: the same pulse");
    record_free(&r);

    r = crash_record(0.8, 0.2);   /* contact at t = 0, the pulse at 0.2 s */
    CHECK(run_trace(&r, &tr, NULL) == 0, "early switch: runs");
    logger_report_t early = lg.report;
    CHECK(run_trace_cfg(&r, &tr, NULL, no_contact) == 0, "early switch ignored: runs");
    CHECK(early.origin == LOGGER_ORIGIN_ONSET_NO_CONTACT, "a switch 200 ms before the pulse is not used (origin %u)",
          early.origin);
    CHECK(early.max_crush_m == lg.report.max_crush_m && early.trigger_time_s == lg.report.trigger_time_s,
          "... and the figures are those without it, bit for bit");
    record_free(&r);
}

static void faults_case(void)
{
    record_t r = crash_record(0.6, 0.0);
    uint32_t *flags = calloc(r.n, sizeof *flags);
    size_t c = (size_t)(PRE_S * FS);
    r.ch[REC_AX][100] = NAN;                                  /* before the event */
    for (size_t i = c + 300; i < c + 305; i++) r.ch[REC_AX][i] = NAN;
    r.ch[REC_AX][c + 350] = INFINITY;
    for (size_t i = c + 400; i < c + 403; i++) r.ch[REC_AX][i] = 5000;   /* beyond 2000 g */
    flags[c + 500] = flags[c + 501] = HAL_SAMPLE_MISSING;
    flags[c + 502] = HAL_SAMPLE_OVERLOAD;
    trace_t tr;
    CHECK(run_trace(&r, &tr, flags) == 0, "faulty samples: the logger keeps running to DONE");
    const logger_report_t *p = &lg.report;
    CHECK(lg.reports == 1 && p->triggered, "faulty samples: event still reported");
    CHECK(p->faults == 13, "faults counted: %u, want 13", p->faults);
    CHECK(p->event_faults == 12, "faults in the event: %u, want 12", p->event_faults);
    CHECK(p->fault_kinds == (LOGGER_FAULT_MISSING | LOGGER_FAULT_OVERLOAD | LOGGER_FAULT_NONFINITE | LOGGER_FAULT_RANGE),
          "all four fault kinds flagged: %#x", p->fault_kinds);
    /* holding the last good value over 12 of 1000 pulse samples moves dv by
     * well under 1% on a smooth pulse */
    CHECK_REL(p->delta_v_kmh, dv_ref_kmh(), 0.01, "delta-V with faults replaced");
    CHECK_REL(p->asi, asi_ref(A_G, T_S), 0.01, "ASI with faults replaced");
    CHECK(cs_finite(p->max_crush_m) && cs_finite(p->asi), "no NaN leaks into the figures");
    free(flags);
    record_free(&r);
}

static void constant_cases(void)
{
    static replay_result_t res;
    char err[256];
    record_t r = make_record(0.5, -0.1, 1);
    add_box(&r, REC_AX, 0.0, 0.1, -20.0);
    CHECK(replay_run(&r, NULL, &res, err, sizeof err) == 0, "replay: %s", err);
    CHECK(res.events == 1, "constant 20 g: %u events", res.events);
    CHECK_REL(res.report.asi, 20.0 / 12.0, 0.002, "20 g for 100 ms: ASI 20/12");
    CHECK_REL(res.report.delta_v_kmh, 20 * CS_G * 0.1 * 3.6, 0.003, "20 g for 100 ms: dv = a t");
    CHECK(!res.report.crush_known, "no v0: crush unknown");
    CHECK(res.record_ok, "event record read back");
    record_free(&r);

    r = make_record(0.5, -0.1, 3);
    add_box(&r, REC_AX, 0.0, 0.1, -12.0);
    add_box(&r, REC_AY, 0.0, 0.1, 9.0);
    add_box(&r, REC_AZ, 0.0, 0.1, 10.0);
    CHECK(replay_run(&r, NULL, &res, err, sizeof err) == 0, "replay 3 axes: %s", err);
    CHECK(res.report.axes == 3, "three axes");
    CHECK_REL(res.report.asi, sqrt(3.0), 0.002, "(-12, 9, 10) g: ASI sqrt(3)");
    record_free(&r);

    r = make_record(0.5, 0, 1);   /* nothing happens */
    CHECK(replay_run(&r, NULL, &res, err, sizeof err) == 0 && res.events == 0 && !res.report.triggered,
          "quiet record: no event");
    CHECK(res.samples == r.n, "quiet record: every sample consumed (%u of %zu)", res.samples, r.n);
    record_free(&r);

    r = make_record(2.0, -0.1, 1);   /* -5 g that never ends */
    add_box(&r, REC_AX, 0.0, 2.0, -5.0);
    CHECK(replay_run(&r, NULL, &res, err, sizeof err) == 0 && res.events >= 1, "long pulse reported");
    CHECK(res.report.end_reason == LOGGER_END_MAX_LENGTH, "long pulse closed at max_event_s");
    CHECK(fabs((double)res.report.event_samples - FS) <= 1, "event length %u, want 1 s", res.report.event_samples);
    record_free(&r);

    r = make_record(0.05, -0.01, 1);   /* ends inside the pulse */
    add_half_sine(&r, 0.0, A_G, T_S);
    CHECK(replay_run(&r, NULL, &res, err, sizeof err) == 0 && res.events == 1, "truncated record reported");
    CHECK(res.report.end_reason == LOGGER_END_SOURCE, "closed by the end of the source");
    record_free(&r);
}

static void rearm_case(void)
{
    record_t r = crash_record(1.2, 0.0);
    add_half_sine(&r, 0.5, 10.0, T_S);
    trace_t tr;
    CHECK(run_trace(&r, &tr, NULL) == 0, "two pulses: DONE");
    CHECK(lg.reports == 2 && lg.report.seq == 2, "two events reported (%u)", lg.reports);
    CHECK_NEAR(lg.report.trigger_time_s, 0.5, 0.001, "second contact at 0.5 s");
    CHECK_REL(lg.report.asi, asi_ref(10.0, T_S), 0.003, "second event's own ASI (max reset)");
    logger_report_t back;
    CHECK(logger_rec_decode(hal_host_store() + LOGGER_SLOT_BYTES, LOGGER_SLOT_BYTES, &back, NULL, 0) >= 0 &&
              back.seq == 2,
          "second event in the second slot");
    CHECK(logger_rec_decode(hal_host_store(), LOGGER_SLOT_BYTES, &back, NULL, 0) >= 0 && back.seq == 1,
          "first event kept in the first slot");
    record_free(&r);
}

static void bad_config(void)
{
    hal_source_t src = {.rate_hz = (cs_real)FS, .axes = 1, .v0_ms = 0, .range_g = 2000, .contact = 0};
    logger_cfg_t c;
    logger_cfg_default(&c, &src);
    c.rate_hz = (cs_real)(CS_MAX_RATE_HZ * 2.0);
    CHECK(logger_init(&lg, &c) == -1, "rate above capacity refused");
    logger_cfg_default(&c, &src);
    c.axes = 0;
    CHECK(logger_init(&lg, &c) == -1, "zero axes refused");
    logger_cfg_default(&c, &src);
    c.rate_hz = 1000;   /* below 10 x CFC 180 */
    CHECK(logger_init(&lg, &c) == -1, "rate below 10 x CFC refused");
}

static void run_logger_cases(void)
{
    half_sine_case();
    contact_case();
    short_tail_case();
    faults_case();
    constant_cases();
    rearm_case();
    bad_config();
}
