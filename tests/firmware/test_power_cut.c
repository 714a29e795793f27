/* test_power_cut - the event record survives a power cut at any moment.
 *
 * One crash (a 20 g, 100 ms half-sine at 40 km/h, 10 kHz) runs through the
 * logger and the host HAL once without a cut: the reference. Then the same
 * run is cut by the host HAL (hal_host_power_cut: the power fails before a
 * given sample; the logger stops, the store keeps its bytes):
 *   - before every tick from just before the trigger to the end of the
 *     report: the slot holds no record before the trigger tick, and after it
 *     a record that decodes, says it was cut until the seal was written, has
 *     the reference's identity, every field either as in the reference or
 *     not yet written (0), the head fields from its sixth pulse tick on, and
 *     a pulse that is the reference's pulse up to the cut: all but the at
 *     most 5 samples that waited in RAM for their frame;
 *   - in the middle of every store operation of the event, its report and
 *     the next slot's erase, torn after 0, 1, 8, 14 or 15 bytes
 *     (hal_host_power_cut_op): the torn frame is not read, so the record is
 *     what it was before that operation (or, torn after 15 bytes, after it,
 *     when the missing byte was meant to stay 0xFF);
 *   - and after a cut the logger restarts on the same store (hal_host_reopen):
 *     the next event goes to the next slot with the next sequence number and
 *     the cut record is still there, unchanged.
 * References: the uncut run (same core, same samples: every frame written
 * before the cut is the same frame) and the schedule of logger.h (one pulse
 * sample every pulse_decim ticks from the trigger, six per frame).
 */
#include <math.h>
#include <string.h>
#include "check.h"
#include "cs_math.h"
#include "host/hal_host.h"
#include "logger.h"

#define FS 10000.0
#define PRE 200             /* samples before contact */
#define N 4000
#define V0_KMH 40.0

static double ax[N];
static logger_t lg;

typedef struct {
    int np;                       /* decode's return */
    logger_report_t r;
    uint32_t words[LOGGER_REC_FIELDS_N];
    cs_real pulse[LOGGER_PULSE_MAX];
} rec_t;

static void decode(rec_t *d, const uint8_t *slot)
{
    memset(d, 0, sizeof *d);
    d->np = logger_rec_decode(slot, LOGGER_SLOT_BYTES, &d->r, d->pulse, LOGGER_PULSE_MAX);
    fields_put(logger_rec_fields, 0, LOGGER_REC_FIELDS_N, &d->r, d->words);
}

static int same(const rec_t *a, const rec_t *b)
{
    return a->np == b->np && a->r.cut == b->r.cut && a->r.seq == b->r.seq &&
           !memcmp(a->words, b->words, sizeof a->words) &&
           (a->np <= 0 || !memcmp(a->pulse, b->pulse, (size_t)a->np * sizeof a->pulse[0]));
}

static int start(int reopen)
{
    static hal_host_arrays_t arr;
    static hal_host_feed_t feed;
    arr = (hal_host_arrays_t){N, FS, {ax, NULL, NULL}, NULL, 0, -PRE / FS, 1};   /* a contact switch at t = 0 */
    hal_host_feed_arrays(&feed, &arr);
    hal_host_opts_t o = {.v0_ms = V0_KMH / 3.6};
    if ((reopen ? hal_host_reopen(&feed, &o) : hal_host_open(&feed, &o)) != 0) return -1;
    hal_source_t src;
    logger_cfg_t cfg;
    hal_source(&src);
    logger_cfg_default(&cfg, &src);
    cfg.t0_s = -PRE / FS;
    return logger_init(&lg, &cfg);
}

/* Run until DONE or the power fails (the logger stops with it). */
static void run(void)
{
    while (hal_host_powered() && logger_tick(&lg) != LOGGER_DONE) {}
}

/* The reference run, tick by tick: samples the record has taken after
 * each tick (its pulse samples, written or waiting), the tick that sealed
 * it, the tick after which its head was complete. */
static struct {
    rec_t rec;
    uint32_t taken[N + 64];
    uint32_t trigger, seal, head_done, last_op_tick, ticks;
    size_t first_op, last_op;      /* store operations of the event, report and erase */
} ref;

static void reference(void)
{
    CHECK(start(0) == 0, "reference: logger starts");
    size_t ops0 = hal_host_store_ops();
    uint32_t t = 0;
    int st;
    ref.seal = ref.head_done = 0;
    do {
        size_t before = hal_host_store_ops();
        st = logger_tick(&lg);
        ref.taken[t] = lg.rec_w.pulse_n + lg.rec_w.fill;
        if (lg.state != LOGGER_ARMED && lg.seq == 1 && !ref.trigger) ref.trigger = t;
        if (!ref.head_done && lg.seq == 1 && lg.head_step > LREC_HEAD_FRAMES + 1u) ref.head_done = t;
        if (hal_host_store_ops() != before) ref.last_op_tick = t;
        if (!ref.seal && lg.rec.stored) ref.seal = t;
        t++;
    } while (st != LOGGER_DONE && t < N + 64);
    ref.ticks = t;
    ref.first_op = ops0;
    ref.last_op = hal_host_store_ops();
    decode(&ref.rec, hal_host_store());
    CHECK(ref.rec.np > 0 && !ref.rec.r.cut && ref.rec.r.seq == 1 && lg.reports == 1,
          "reference: one sealed record, %d pulse samples", ref.rec.np);
    CHECK(ref.trigger > PRE && ref.seal > ref.trigger && ref.head_done > ref.trigger,
          "reference: trigger at tick %u, head done at %u, sealed at %u", ref.trigger, ref.head_done, ref.seal);
}

/* Every field of d is the reference's or not written (0). */
static int fields_prefix(const rec_t *d)
{
    for (int k = 0; k < LOGGER_REC_FIELDS_N; k++)
        if (d->words[k] != ref.rec.words[k] && d->words[k] != 0) return 0;
    return 1;
}

static void cut_every_tick(void)
{
    int bad_none = 0, bad_cut = 0, bad_fields = 0, bad_head = 0, bad_pulse = 0, runs = 0, reported = 0;
    static rec_t d;
    for (uint32_t T = ref.trigger - 2; T <= ref.last_op_tick + 2; T++, runs++) {
        start(0);
        hal_host_power_cut(T);   /* ticks 0 .. T-1 ran */
        run();
        decode(&d, hal_host_store());
        if (T <= ref.trigger) {
            bad_none += d.np != -1;
            continue;
        }
        uint32_t taken = ref.taken[T - 1];
        int sealed = T > ref.seal;
        bad_cut += d.np < 0 || d.r.seq != 1 || d.r.cut != !sealed;
        bad_fields += !fields_prefix(&d) || (sealed && !same(&d, &ref.rec));
        if (T > ref.head_done)
            bad_head += d.r.onset_index != ref.rec.r.onset_index || d.r.trigger_index != ref.rec.r.trigger_index ||
                        d.r.trigger_time_s != ref.rec.r.trigger_time_s || d.r.rate_hz != ref.rec.r.rate_hz ||
                        d.r.v0_kmh != ref.rec.r.v0_kmh;
        bad_pulse += d.np < 0 || (uint32_t)d.np > taken || (uint32_t)d.np + 5u < taken ||
                     memcmp(d.pulse, ref.rec.pulse, (size_t)(d.np > 0 ? d.np : 0) * sizeof d.pulse[0]);
        if (!reported && bad_cut + bad_fields + bad_head + bad_pulse) {
            printf("  first bad cut: before tick %u (np %d, taken %u, cut %d)\n", T, d.np, taken, d.r.cut);
            reported = 1;
        }
    }
    printf("  %d cuts, before ticks %u..%u (trigger %u, head written by %u, sealed at %u)\n", runs, ref.trigger - 2,
           ref.last_op_tick + 2, ref.trigger, ref.head_done, ref.seal);
    CHECK(bad_none == 0, "cut before the trigger tick: no record in the slot (%d bad)", bad_none);
    CHECK(bad_cut == 0, "cut at every tick of the event and report (%d cuts): decodes, says cut until sealed (%d bad)",
          runs, bad_cut);
    CHECK(bad_fields == 0, "every field as in the reference or not yet written; all of them once sealed (%d bad)",
          bad_fields);
    CHECK(bad_head == 0, "head fields (onset, trigger, contact time, rate, v0) from the sixth pulse tick on (%d bad)",
          bad_head);
    CHECK(bad_pulse == 0, "pulse: the reference's up to the cut, at most 5 samples short (%d bad)", bad_pulse);
}

static void cut_every_write(void)
{
    static const size_t torn[] = {0, 1, 8, 14, 15};
    static rec_t before, after, d;
    int bad = 0, runs = 0, later = 0;
    for (size_t op = ref.first_op; op < ref.last_op; op++) {
        start(0);
        hal_host_power_cut_op(op, 0);
        run();
        decode(&before, hal_host_store());
        start(0);
        hal_host_power_cut_op(op + 1, 0);
        run();
        decode(&after, hal_host_store());
        for (size_t k = 1; k < sizeof torn / sizeof torn[0]; k++, runs++) {
            start(0);
            hal_host_power_cut_op(op, torn[k]);
            run();
            decode(&d, hal_host_store());
            int ok = same(&d, &before) || (torn[k] == 15 && same(&d, &after));
            later += !same(&d, &before);
            if (!ok && !bad++) printf("  first bad tear: operation %zu after %zu bytes\n", op, torn[k]);
        }
    }
    printf("  %d tears over store operations %zu..%zu\n", runs, ref.first_op, ref.last_op - 1);
    CHECK(runs > 0 && bad == 0,
          "a write or erase torn part way (%d tears over %zu operations): the record as before it (%d bad; %d read "
          "as after it, torn after 15 bytes)",
          runs, ref.last_op - ref.first_op, bad, later);
}

static void restart_after_cut(void)
{
    const uint32_t T[3] = {ref.trigger + 400, ref.seal - 3, ref.seal + 1};   /* mid-event, mid-report, after the seal */
    static rec_t cut, kept, second;
    int ok = 1;
    for (int i = 0; i < 3; i++) {
        start(0);
        hal_host_power_cut(T[i]);
        run();
        decode(&cut, hal_host_store());
        CHECK(start(1) == 0, "restart on the kept store");
        run();
        decode(&kept, hal_host_store());
        decode(&second, hal_host_store() + LOGGER_SLOT_BYTES);
        ok &= same(&kept, &cut) && second.np > 0 && !second.r.cut && second.r.seq == 2 && lg.report.seq == 2;
    }
    CHECK(ok, "after a cut (mid-event, mid-report, after the seal) a restart records the next event in the next "
              "slot as seq 2, and the cut record stays as it was");
}

int main(void)
{
    for (int i = 0; i < N; i++) {
        double t = (i - PRE) / FS;
        ax[i] = t >= 0 && t <= 0.1 ? -20.0 * sin(CS_PI * t / 0.1) : 0.0;
    }
    reference();
    cut_every_tick();
    cut_every_write();
    restart_after_cut();
    return check_done("test_power_cut");
}
