/* test_faults - a faulty channel on the shipped recording (NHTSA 10146,
 * 10 kHz, one axis), through the host HAL's injection (hal/host/hal_fault.h)
 * into the logger core: each fault is found, counted by kind, put in the
 * event when it touches it, and the figures are either the clean run's
 * (the fault was repaired: an offset removed, a spike replaced, a repeat
 * dropped, a short gap or run of missing samples filled) or marked
 * unreliable. The reference is the same record replayed without the fault
 * (same core, same samples: any difference is the fault's); tolerances are
 * argued case by case.
 *
 * Before the fault handling of the input stage these cases read: stuck from 30 ms ASI -74 %, delta-V -88 %, no fault counted;
 * clip at +-40 g ASI -19 %, none; +5 g offset: triggered on the first
 * sample, delta-V 2.6 km/h; in-range bit flips ASI +12.5 %; a -1999 g sample
 * in quiet data a crash of 7 km/h; 100 samples lost delta-V -7.6 %; missing
 * samples over the first 10 ms the trigger 5.8 ms late, crush -10 %, "0 in
 * the event"; a record all faulty "No impact detected". */
#include <math.h>
#include <string.h>
#include "check.h"
#include "logger.h"
#include "replay/replay.h"

static record_t rec;
static replay_result_t clean;

static int inject(const char *spec, replay_result_t *out)
{
    hal_host_fault_t f;
    char err[256];
    if (hal_host_fault_parse(spec, &f, err, sizeof err)) {
        printf("  %s: %s\n", spec, err);
        return -1;
    }
    replay_opts_t o = {.faults = &f, .n_faults = 1};
    return replay_run(&rec, &o, out, err, sizeof err);
}

static double rel(double a, double b) { return fabs(a - b) / fabs(b); }

static int unreliable(const logger_report_t *r)
{
    return (r->unreliable & (LOGGER_UNREL_ASI | LOGGER_UNREL_DV)) == (LOGGER_UNREL_ASI | LOGGER_UNREL_DV);
}

static void show(const char *what, const replay_result_t *r)
{
    const logger_report_t *p = &r->report;
    printf("  %-18s ASI %.4f (%+.2f%%), dv %.3f km/h (%+.2f%%), crush %.4f m (%+.2f%%), faults %u (%u in the event)\n",
           what, (double)p->asi, 100 * ((double)p->asi / (double)clean.report.asi - 1), (double)p->delta_v_kmh,
           100 * ((double)p->delta_v_kmh / (double)clean.report.delta_v_kmh - 1), (double)p->max_crush_m,
           100 * ((double)p->max_crush_m / (double)clean.report.max_crush_m - 1), p->faults, p->event_faults);
}

/* A stuck sensor from 30 ms: its blocks without any change are found (the
 * channel showed noise at rest), in the event; nothing can restore them. */
static void stuck_case(void)
{
    static replay_result_t r;
    CHECK(inject("stuck@0.030", &r) == 0 && r.report.triggered, "stuck from 30 ms: an event");
    const logger_report_t *p = &r.report;
    show("stuck from 30 ms", &r);
    /* from 30 ms to the close every whole block is still: at least the
     * blocks of 30..250 ms (32 samples each) */
    CHECK(p->event_fault_count[LOGGER_FK_STUCK] >= 2200 / LOGGER_BLOCK * LOGGER_BLOCK,
          "stuck samples in the event: %u (from 30 ms to the close)", p->event_fault_count[LOGGER_FK_STUCK]);
    CHECK(unreliable(p), "ASI and delta-V marked unreliable");
    CHECK(clean.report.event_fault_count[LOGGER_FK_STUCK] == 0 && !clean.report.unreliable,
          "the clean record: no stuck block, nothing unreliable");
}

/* Clipping at +-40 g: the channel's full scale is 40 g. Reference: a loop
 * over the raw record here, the samples in runs of two or more at or beyond
 * 40 g less 1/512 (the rails); 159 of them in NHTSA 10146 (awk: runs beyond
 * 40 g of 1..8 samples, 26 of them single). */
static void clip_case(void)
{
    static replay_result_t r;
    CHECK(inject("clip=40", &r) == 0 && r.report.triggered, "clip at 40 g: an event");
    const logger_report_t *p = &r.report;
    show("clip at +-40 g", &r);
    uint32_t want = 0, run = 0;
    for (size_t i = 0; i <= rec.n; i++) {
        if (i < rec.n && fabs(rec.ch[REC_AX][i]) >= 40.0 - 40.0 / 512.0) {
            run++;
            continue;
        }
        want += run >= 2 ? run : 0;
        run = 0;
    }
    CHECK(want == 159 && p->event_fault_count[LOGGER_FK_CLIP] == want, "clipped samples in the event: %u, want %u",
          p->event_fault_count[LOGGER_FK_CLIP], want);
    CHECK(unreliable(p), "ASI and delta-V marked unreliable");
}

/* +5 g on x from the first sample: the zero level is learnt from the first
 * block (steady, noisy, beyond learn_g) and removed from every figure; the
 * offset is counted and reported, and nothing is unreliable. Tolerance: the
 * level learnt is the mean of noisy samples (0.1 g rms: its error over the
 * 500 pre-trigger samples is ~0.005 g; 0.01 g over the 0.1 s pulse is
 * 0.035 km/h of 66, 0.05 %); the ASI's 50 ms mean moves by the same
 * 0.01 g of ~28 g. */
static void offset_case(void)
{
    static replay_result_t r;
    CHECK(inject("offset=5", &r) == 0 && r.report.triggered, "+5 g offset: an event");
    const logger_report_t *p = &r.report;
    show("+5 g offset", &r);
    CHECK(rel(p->delta_v_kmh, clean.report.delta_v_kmh) < 0.002, "delta-V as without the offset");
    CHECK(rel(p->asi, clean.report.asi) < 0.002, "ASI as without the offset");
    CHECK(rel(p->max_crush_m, clean.report.max_crush_m) < 0.002, "crush as without the offset");
    CHECK(fabs((double)p->trigger_time_s - (double)clean.report.trigger_time_s) < 1e-4, "first contact where it was");
    CHECK(fabs((double)p->offset_g[0] - 5.0 - (double)clean.report.offset_g[0]) < 0.02,
          "the zero level found: %.3f g (clean %.3f + 5)", (double)p->offset_g[0], (double)clean.report.offset_g[0]);
    CHECK(p->event_fault_count[LOGGER_FK_OFFSET] == 1 && !p->unreliable && p->event_faults == 0,
          "counted as an offset, removed: nothing unreliable");
}

/* In-range bit flips of a 16-bit converter (2000 g full scale, one flip per
 * 100 samples): every flip from bit 9 (31 g) up is found and replaced by its
 * neighbours' mean; the lower ones (<= 16 g, one sample) stay, and move the
 * ASI by < 0.1 % and delta-V by their sum (about 20 x 8 g x 0.1 ms). */
static void bitflip_case(void)
{
    static replay_result_t r;
    CHECK(inject("bitflip=0.01", &r) == 0 && r.report.triggered, "bit flips: an event");
    const logger_report_t *p = &r.report;
    show("bit flips 1/100", &r);
    CHECK(p->fault_count[LOGGER_FK_BITFLIP] >= 10 && p->fault_count[LOGGER_FK_SPIKE] >= p->fault_count[LOGGER_FK_BITFLIP],
          "flips found: %u (as spikes %u)", p->fault_count[LOGGER_FK_BITFLIP], p->fault_count[LOGGER_FK_SPIKE]);
    CHECK(rel(p->asi, clean.report.asi) < 0.005, "ASI within 0.5 %% of the clean record");
    CHECK(rel(p->delta_v_kmh, clean.report.delta_v_kmh) < 0.03, "delta-V within 3 %%");
    CHECK(unreliable(p), "ASI and delta-V marked unreliable");
}

/* One sample of -1999 g, 30 ms before contact (quiet data): replaced, no
 * trace in the figures; and in a record of quiet noise alone it makes no
 * crash (before: a 7 km/h one). */
static void spike_case(void)
{
    static replay_result_t r;
    CHECK(inject("spike=-1999@-0.030", &r) == 0 && r.report.triggered, "spike: an event");
    const logger_report_t *p = &r.report;
    show("-1999 g at -30 ms", &r);
    CHECK(p->fault_count[LOGGER_FK_SPIKE] == 1 && p->event_faults == 0 && !p->unreliable,
          "one spike, before the event: nothing unreliable");
    CHECK(rel(p->delta_v_kmh, clean.report.delta_v_kmh) < 1e-4 && rel(p->asi, clean.report.asi) < 1e-4,
          "figures as clean (its neighbours' mean stands in for it)");

    /* quiet noise: the first 40 ms of the recording, repeated for 1 s */
    record_t q = rec;
    static double ax[10000];
    for (int i = 0; i < 10000; i++) ax[i] = rec.ch[REC_AX][i % 400];
    q.n = 10000;
    q.ch[REC_AX] = ax;
    q.t0_s = -0.5;
    hal_host_fault_t f;
    char err[256];
    CHECK(hal_host_fault_parse("spike=-1999@0.0", &f, err, sizeof err) == 0, "parse");
    replay_opts_t o = {.faults = &f, .n_faults = 1};
    CHECK(replay_run(&q, &o, &r, err, sizeof err) == 0, "quiet record: %s", err);
    CHECK(!r.report.triggered && r.events == 0 && r.report.fault_count[LOGGER_FK_SPIKE] == 1,
          "quiet noise with a -1999 g sample: no crash, one spike (events %u)", r.events);
}

/* 100 samples lost at 20 ms, the stream after them shifted: the tick
 * counter shows the gap; the logger fills it (a straight line between the
 * samples around it) and keeps its time base. The line misses the pulse's
 * shape over those 10 ms: delta-V within 4 % (10 ms of a ~110 ms pulse),
 * every time where it was. */
static void dropout_case(void)
{
    static replay_result_t r;
    CHECK(inject("dropout=100@0.020", &r) == 0 && r.report.triggered, "dropout: an event");
    const logger_report_t *p = &r.report;
    show("100 lost at 20 ms", &r);
    CHECK(p->event_fault_count[LOGGER_FK_GAP] == 100 && unreliable(p), "100 samples of gap in the event, unreliable");
    CHECK(r.samples == clean.samples, "the time base kept: %u samples (the record's %u)", r.samples, clean.samples);
    CHECK(fabs((double)p->t_peak_s - (double)clean.report.t_peak_s) < 5e-4 &&
              fabs((double)p->t_max_crush_s - (double)clean.report.t_max_crush_s) < 2e-3,
          "times of peak and maximum crush where they were");
    CHECK(rel(p->delta_v_kmh, clean.report.delta_v_kmh) < 0.04, "delta-V within 4 %%");
}

/* The first 10 ms of the pulse missing (flagged, no value): the run is
 * filled when the next sample comes, so the trigger and the integrals see
 * a straight line from contact to 10 ms instead of nothing; counted in the
 * event (which starts at contact). Tolerances: the trigger within 1 ms;
 * crush within 1 % (the line over the pulse's first 10 ms, where it rises
 * to ~10 g, misses a fraction of a km/h of a 66 km/h change). */
static void missing_case(void)
{
    static replay_result_t r;
    CHECK(inject("missing=100@0.0", &r) == 0 && r.report.triggered, "missing: an event");
    const logger_report_t *p = &r.report;
    show("first 10 ms missing", &r);
    CHECK(p->event_fault_count[LOGGER_FK_MISSING] == 100 && unreliable(p),
          "the 100 missing samples counted in the event (%u), unreliable", p->event_fault_count[LOGGER_FK_MISSING]);
    CHECK(p->trigger_index <= clean.report.trigger_index + 10, "trigger at sample %u (clean %u)", p->trigger_index,
          clean.report.trigger_index);
    CHECK(rel(p->max_crush_m, clean.report.max_crush_m) < 0.01 && rel(p->delta_v_kmh, clean.report.delta_v_kmh) < 0.01,
          "crush and delta-V within 1 %%");
}

/* Repeats are dropped (bit for bit the clean report); jitter of 10 us is
 * noise below any check (no fault), the figures within 0.5 %. */
static void harmless_cases(void)
{
    static replay_result_t r;
    CHECK(inject("repeat=3@0.010", &r) == 0 && r.report.fault_count[LOGGER_FK_REPEAT] == 3 && r.report.faults == 0 &&
              r.report.asi == clean.report.asi && r.report.delta_v_kmh == clean.report.delta_v_kmh &&
              r.report.max_crush_m == clean.report.max_crush_m,
          "three repeats dropped: the clean figures exactly, no faulty sample");
    CHECK(inject("jitter=10", &r) == 0 && r.report.faults == 0 && rel(r.report.asi, clean.report.asi) < 0.005 &&
              rel(r.report.delta_v_kmh, clean.report.delta_v_kmh) < 0.005,
          "jitter of 10 us: no fault, figures within 0.5 %%");
}

/* Every sample faulty: the report says so (all_faulty; replay exits 3). */
static void all_faulty_case(void)
{
    static replay_result_t r;
    CHECK(inject("missing=100000", &r) == 0, "all missing runs");
    CHECK(r.report.all_faulty && !r.report.triggered && r.report.fault_count[LOGGER_FK_MISSING] == rec.n,
          "every sample missing: all_faulty, %u missing", r.report.fault_count[LOGGER_FK_MISSING]);
    CHECK(!clean.report.all_faulty, "the clean record is not");
}

int main(void)
{
    char err[512];
    if (record_read(&rec, "tests/data/nhtsa-10146/v10146.EV5", err, sizeof err) != 0) {
        printf("FAIL %s\n", err);
        return check_done("test_faults") | 1;
    }
    CHECK(replay_run(&rec, NULL, &clean, err, sizeof err) == 0 && clean.report.triggered && clean.report.faults == 0,
          "the clean record: one event, no fault");
    stuck_case();
    clip_case();
    offset_case();
    bitflip_case();
    spike_case();
    dropout_case();
    missing_case();
    harmless_cases();
    all_faulty_case();
    record_free(&rec);
    return check_done("test_faults");
}
