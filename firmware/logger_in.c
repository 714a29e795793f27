/* logger_in.c - the logger's input stage: a sample that fails the common
 * test, the queue, fills, spikes, the block checks and the fault counts
 * (logger.h "Faults"). */
#include "logger_in.h"
#include <float.h>
#include "cs_math.h"

/* Kinds that make a sample unusable (it becomes part of a hole). */
#define UNUSABLE (LOGGER_FAULT_MISSING | LOGGER_FAULT_OVERLOAD | LOGGER_FAULT_NONFINITE | LOGGER_FAULT_RANGE)
/* Kinds that are no faulty sample of the record (a dropped repeat, a
 * channel's offset). */
#define NOT_SAMPLES (LOGGER_FAULT_REPEAT | LOGGER_FAULT_OFFSET)
#define SLEW_K ((cs_real)8.0)           /* slew limit: this many times the block's mean change */
#define SLEW_RANGE ((cs_real)(1.0 / 64.0))   /* ... and at least this much of range_g */
#define RAILS ((cs_real)(1.0 / 512.0))  /* the rails: this close to range_g */
#define FLOOR_G ((cs_real)1.0)          /* a never-live axis is stuck only beyond this */
#define OFFSET_MAX_G ((cs_real)100.0)   /* an x offset up to this is taken off the ASI window */
#define LIN_PLAIN 0x8000u               /* entry flag: judged plain on the common path */

static const char *const fault_names[LOGGER_FK_KINDS] = {
    "missing", "overload", "nonfinite", "range", "gap", "repeat", "spike", "bitflip", "clip", "stuck", "offset"
};

const char *logger_fault_name(int kind) { return kind >= 0 && kind < LOGGER_FK_KINDS ? fault_names[kind] : "?"; }

void lin_init(logger_t *lg)
{
    lin_t *in = &lg->in;
    const cs_real r = lg->range_g;
    const int checks = r < FLT_MAX;   /* without a full scale: no rails, no slew limit */
    in->head = in->count = in->queued = in->arrived = 0;
    in->fast = in->started = 0;
    in->priming = in->live = in->moved = in->block_bad = in->processed = in->event_ran = in->off_y_z = 0;
    in->block_faulty = 0;
    in->tick = 0;
    in->runs_n = 0;
    in->asi_off_q = 0;
    in->range = r;
    in->rails = checks ? r - r * RAILS : (cs_real)FLT_MAX;
    in->lsb = checks ? r * (cs_real)(1.0 / 32768.0) : 0;
    in->slew_min = in->slew = checks ? r * SLEW_RANGE : (cs_real)FLT_MAX;
    in->w = checks ? in->rails / in->slew : 0;
    for (int i = 0; i < CS_AXES; i++) {
        in->held[i] = 0;
        in->clip_n[i] = in->clip_tick[i] = 0;
    }
    for (uint32_t i = 0; i < sizeof lg->in_hot / sizeof lg->in_hot[0]; i++) lg->in_hot[i] = 0;
    lg->in_hot[LIN_W] = __builtin_inff();   /* the first sample takes the detail */
    lg->in_hot[LIN_RAILS] = in->rails;
}

/* ---- counting ------------------------------------------------------------- */

static int in_event(const logger_t *lg) { return lg->state == LOGGER_IN_EVENT || lg->state == LOGGER_POST_EVENT; }

/* n samples of `kinds` in the event, `fresh` of them not counted before. */
static void add_event(logger_t *lg, uint32_t kinds, uint32_t n, uint32_t fresh)
{
    if (kinds & ~NOT_SAMPLES) lg->event_faults += fresh;
    lg->event_fault_kinds |= kinds;
    for (uint32_t b = kinds; b; b &= b - 1u) lg->event_fault_count[__builtin_ctz(b)] += n;
}

/* Before the trigger: a run of faulty samples kept (merged with the latest
 * when it continues it). */
static void keep_run(lin_t *in, uint32_t first, uint32_t n, uint32_t kinds)
{
    if (in->runs_n) {
        lin_run_t *r = &in->runs[(in->runs_n - 1u) % LOGGER_FAULT_RUNS];
        if (r->kinds == kinds && r->first + r->n == first) {
            r->n += n;
            return;
        }
    }
    lin_run_t *r = &in->runs[in->runs_n++ % LOGGER_FAULT_RUNS];
    r->first = first;
    r->n = n;
    r->kinds = kinds;
    if (in->runs_n >= 2u * LOGGER_FAULT_RUNS) in->runs_n -= LOGGER_FAULT_RUNS;
}

/* n samples from `first` (processing index) with faults `kinds`; `fresh`
 * of them not counted faulty before (a block's verdict comes after its
 * samples). */
static void count_new(logger_t *lg, uint32_t kinds, uint32_t first, uint32_t n, uint32_t fresh)
{
    if (!kinds || !n) return;
    if (kinds & ~NOT_SAMPLES) {
        lg->faults += fresh;
        lg->in.block_faulty += fresh;
    }
    lg->fault_kinds |= kinds;
    for (uint32_t b = kinds; b; b &= b - 1u) lg->fault_count[__builtin_ctz(b)] += n;
    if (in_event(lg)) add_event(lg, kinds, n, fresh);
    else if (lg->state == LOGGER_ARMED && (kinds & ~NOT_SAMPLES) && fresh)
        keep_run(&lg->in, first + (n - fresh), fresh, kinds);   /* (a block's: its last `fresh` samples) */
}

static void count(logger_t *lg, uint32_t kinds, uint32_t first, uint32_t n) { count_new(lg, kinds, first, n, n); }

/* ---- the queue ------------------------------------------------------------ */

static lin_entry_t *entry(logger_t *lg, uint32_t k) { return &lg->in_q[(lg->in.head + k) % LOGGER_QUEUE]; }

static lin_entry_t *tail(logger_t *lg) { return lg->in.count ? entry(lg, lg->in.count - 1u) : 0; }

static void pop(lin_t *in)
{
    in->head = (in->head + 1u) % LOGGER_QUEUE;
    in->count--;
}

static int process_head(logger_t *lg, int force);

/* Room for one more entry: a full queue (it should not fill: a fill is
 * caught up in time) gives up waiting at its head. */
static lin_entry_t *push(logger_t *lg)
{
    lin_t *in = &lg->in;
    while (in->count == LOGGER_QUEUE) process_head(lg, 1);
    lin_entry_t *e = entry(lg, in->count++);
    e->run = e->skip = 0;
    e->kinds = e->flags = 0;
    return e;
}

/* n lost or unusable samples of `kinds`: into the tail's hole when it is
 * the same, else a new one; beyond LOGGER_FILL_MAX the rest is skipped. */
static void push_hole(logger_t *lg, uint32_t n, uint32_t kinds)
{
    lin_t *in = &lg->in;
    lin_entry_t *t = tail(lg);
    in->block_bad = 1;
    if (t && t->run && t->kinds == kinds && !t->skip && t->run + n <= LOGGER_FILL_MAX) {
        t->run += n;
        in->queued += n;
        return;
    }
    lin_entry_t *e = push(lg);
    e->kinds = (uint16_t)kinds;
    e->run = n < LOGGER_FILL_MAX ? n : LOGGER_FILL_MAX;
    e->skip = n - e->run;
    in->queued += e->run;
}

/* ---- the first samples: zero levels -------------------------------------- */

/* The first block has arrived (or the source ended before): an axis whose
 * samples stood steady (within learn_g of their mean), noisy (they moved:
 * a real sensor, not a constant of a generator) and beyond learn_g, a level
 * kin.h would never learn, starts its filter (and on x the zero level) on
 * that mean. */
static void prime(logger_t *lg)
{
    lin_t *in = &lg->in;
    const cs_real band = lg->cfg.kin.learn_g;
    in->priming = 0;
    for (int i = 0; i < lg->cfg.axes; i++) {
        cs_real sum = 0, lo = (cs_real)FLT_MAX, hi = -(cs_real)FLT_MAX;
        uint32_t n = 0;
        for (uint32_t k = 0; k < in->count; k++) {
            const lin_entry_t *e = entry(lg, k);
            if (e->run) continue;
            sum += e->a[i];
            lo = e->a[i] < lo ? e->a[i] : lo;
            hi = e->a[i] > hi ? e->a[i] : hi;
            n++;
        }
        if (n < LOGGER_BLOCK / 2u) continue;
        cs_real mean = sum / (cs_real)n;
        if (cs_fabs(mean) > band && hi - mean <= band && mean - lo <= band && hi > lo) {
            cfc_bank_start(&lg->filt, i, mean);
            if (i == 0) kin_seed(&lg->kin, mean);
            in->held[i] = mean;
        }
    }
}

/* The first usable sample: the reference of the next one's change, the
 * value a hole before it holds; priming when an axis lies beyond learn_g. */
static void first(logger_t *lg, const cs_real a[CS_AXES])
{
    lin_t *in = &lg->in;
    in->started = 1;
    for (int i = 0; i < lg->cfg.axes; i++) {
        LIN_P(lg, i) = in->held[i] = a[i];
        if (cs_fabs(a[i]) > lg->cfg.kin.learn_g) in->priming = 1;
    }
}

/* ---- arrival -------------------------------------------------------------- */

static void arrive(logger_t *lg, const hal_sample_t *s)
{
    lin_t *in = &lg->in;
    const int axes = lg->cfg.axes;
    uint32_t lost = 0;
    if (in->started || in->count) {
        lost = s->tick - (in->tick + 1u);
        if ((int32_t)lost < 0) {
            if (s->tick == in->tick) {   /* a repeat: dropped */
                count(lg, LOGGER_FAULT_REPEAT, lg->kin.n, 1);
                return;
            }
            lost = 0;   /* the counter ran back: taken as the next sample */
        }
    } else {
        lost = s->tick;   /* the samples before the first one delivered */
    }
    in->tick = s->tick;
    uint32_t kinds = 0;
    if (s->flags & HAL_SAMPLE_MISSING) kinds |= LOGGER_FAULT_MISSING;
    if (s->flags & HAL_SAMPLE_OVERLOAD) kinds |= LOGGER_FAULT_OVERLOAD;
    cs_real a[CS_AXES] = {0, 0, 0};
    for (int i = 0; i < axes; i++) {
        a[i] = s->accel_g[i];
        if (!(cs_fabs(a[i]) <= lg->range_g)) kinds |= cs_finite(a[i]) ? LOGGER_FAULT_RANGE : LOGGER_FAULT_NONFINITE;
    }
    if (!(kinds & UNUSABLE) && !in->started) first(lg, a);
    if (lost) push_hole(lg, lost, LOGGER_FAULT_GAP);
    if (kinds & UNUSABLE) {
        push_hole(lg, 1, kinds);
        return;
    }
    /* usable: the block's change (the common path's arithmetic), the rails */
    for (int i = 0; i < axes; i++) {
        LIN_V(lg, i) = LIN_V(lg, i) + cs_fabs(a[i] - LIN_P(lg, i));
        LIN_P(lg, i) = a[i];
        if (cs_fabs(a[i]) >= in->rails) {
            in->clip_n[i] = in->clip_n[i] && in->clip_tick[i] + 1u == s->tick ? in->clip_n[i] + 1u : 1u;
            in->clip_tick[i] = s->tick;
            if (in->clip_n[i] >= 2u) kinds |= LOGGER_FAULT_CLIP;
            lin_entry_t *t = tail(lg);
            if (in->clip_n[i] == 2u && t && !t->run) t->kinds |= LOGGER_FAULT_CLIP;   /* the run's first */
        }
    }
    lin_entry_t *e = push(lg);
    for (int i = 0; i < CS_AXES; i++) e->a[i] = a[i];
    e->kinds = (uint16_t)kinds;
    e->flags = (uint16_t)(s->flags & HAL_SAMPLE_CONTACT);
    in->queued++;
    if (in->priming && ++in->arrived >= LOGGER_BLOCK) prime(lg);
}

/* ---- processing ----------------------------------------------------------- */

static void through(logger_t *lg, const cs_real x[CS_AXES], uint32_t kinds, uint32_t flags)
{
    lin_t *in = &lg->in;
    count(lg, kinds, lg->kin.n, 1);
    lg_process(lg, x, flags);
    for (int i = 0; i < CS_AXES; i++) in->held[i] = x[i];
    in->queued--;
}

/* Is a spike's excursion (g) one bit of a 16-bit converter of range_g:
 * within 1/8 of 2^k steps, k >= 6? */
static int one_bit(const lin_t *in, cs_real dev)
{
    cs_real u = cs_fabs(dev), b = in->lsb * (cs_real)64.0;
    for (int k = 6; k < 16 && in->lsb > 0; k++, b += b)
        if (u >= b * (cs_real)0.875 && u <= b * (cs_real)1.125) return 1;
    return 0;
}

/* The queue's head through the chain: 1 when a sample went, 0 when it must
 * wait (a hole for the sample after it, a suspect for its next neighbour);
 * force: do not wait. */
static int process_head(logger_t *lg, int force)
{
    lin_t *in = &lg->in;
    const int axes = lg->cfg.axes;
    lin_entry_t *e = entry(lg, 0);
    const lin_entry_t *nx = in->count > 1u ? entry(lg, 1) : 0;
    const int wait = !force && !lg->ended && !in->priming;
    cs_real x[CS_AXES] = {0, 0, 0};
    if (e->run) {
        /* a hole: a straight line from the last sample to the next, or held */
        const int to = nx && !nx->run;
        if (!to && wait && !nx && e->run < LOGGER_FILL_MAX) return 0;
        for (int i = 0; i < axes; i++)
            x[i] = to ? in->held[i] + (nx->a[i] - in->held[i]) / (cs_real)(e->run + 1u) : in->held[i];
        uint32_t kinds = e->kinds;
        if (--e->run == 0) {
            uint32_t skip = e->skip;
            pop(in);
            through(lg, x, kinds, 0);
            if (skip) {
                count(lg, LOGGER_FAULT_GAP, lg->kin.n, skip);
                lg_skip(lg, skip);
            }
        } else {
            through(lg, x, kinds, 0);
        }
        return 1;
    }
    /* a sample: a suspect (beyond the slew limit from the last one, or on
     * the rails) is judged with its next neighbour */
    cs_real t = 0, m = 0;
    for (int i = 0; i < axes; i++) {
        x[i] = e->a[i];
        t += cs_fabs(x[i] - in->held[i]);
        m += cs_fabs(x[i]);
    }
    uint32_t kinds = e->kinds;
    if (!(e->flags & LIN_PLAIN) && !(m + t * in->w <= in->rails) && t > in->slew) {
        if (!nx && wait) return 0;
        cs_real r = 0;
        for (int i = 0; nx && !nx->run && i < axes; i++) r += cs_fabs(nx->a[i] - in->held[i]);
        if (nx && !nx->run && r <= in->slew && r + r + r + r <= t) {
            /* a spike: its neighbours agree; their mean stands in for it */
            cs_real dev = 0;
            for (int i = 0; i < axes; i++) {
                cs_real mid = (in->held[i] + nx->a[i]) * (cs_real)0.5, d = x[i] - mid;
                if (cs_fabs(d) > cs_fabs(dev)) dev = d;
                /* its excursion is no activity of the signal: out of the
                 * block's change (the slew limit would follow it) */
                cs_real v = LIN_V(lg, i) - (cs_fabs(x[i] - in->held[i]) + cs_fabs(nx->a[i] - x[i]));
                LIN_V(lg, i) = v > 0 ? v : 0;
                x[i] = mid;
            }
            kinds |= LOGGER_FAULT_SPIKE | (one_bit(in, dev) ? LOGGER_FAULT_BITFLIP : 0u);
            in->block_bad = 1;   /* its change is no sensor's noise: no verdict on this block */
        } else if (t + t > in->slew) {
            in->slew = t + t;   /* the signal moves this much: the limit follows at once */
            in->w = in->rails / in->slew;
        }
    }
    uint32_t flags = e->flags & HAL_SAMPLE_CONTACT;
    pop(in);
    through(lg, x, kinds, flags);
    return 1;
}

/* One sample this tick, two while the queue is behind (it keeps the latest
 * sample back for the next one's judgement), unless the trigger is near
 * (kin_trigger_near): a tick of two never holds the trigger's work, and a
 * state's change ends the tick's samples. */
static void drain(logger_t *lg)
{
    lin_t *in = &lg->in;
    const uint32_t keep = lg->ended ? 0u : 1u;
    const int st = lg->state;
    in->two = in->queued > keep + 1u && !(st == LOGGER_ARMED && kin_trigger_near(&lg->kin));
    while (!in->priming && in->processed < 1u + in->two && in->count && in->queued > keep) {
        if (!process_head(lg, 0)) break;
        in->processed++;
        if (lg->state != st) break;
    }
    in->two = 0;
}

/* Back to the common path when one plain sample waits, judged as that path
 * would judge it, with the tick counter in step. */
static void settle(logger_t *lg)
{
    lin_t *in = &lg->in;
    lg->in_hot[LIN_W] = __builtin_inff();
    if (in->priming || lg->ended || in->count != 1u) return;
    const lin_entry_t *e = entry(lg, 0);
    if (e->run || e->kinds || (e->flags & HAL_SAMPLE_CONTACT) || in->tick != lg->kin.n) return;
    cs_real t = 0, m = 0;
    for (int i = 0; i < lg->cfg.axes; i++) {
        t += cs_fabs(e->a[i] - in->held[i]);
        m += cs_fabs(e->a[i]);
    }
    if (!(m + t * in->w <= in->rails)) return;
    in->count = in->queued = 0;
    in->fast = 1;
    lg->in_hot[LIN_W] = in->w;
}

/* The waiting sample of the common path into the queue, its first entry
 * (it was judged plain when it came). */
static void requeue(logger_t *lg)
{
    lin_t *in = &lg->in;
    lin_entry_t *e = entry(lg, 0);
    for (int i = 0; i < CS_AXES; i++) e->a[i] = i < lg->cfg.axes ? LIN_P(lg, i) : 0;
    e->run = e->skip = 0;
    e->kinds = 0;
    e->flags = LIN_PLAIN;
    in->count = in->queued = 1;
    in->fast = 0;
    in->tick = lg->kin.n;   /* its tick (the common path keeps them in step) */
}

void lin_tick(logger_t *lg, const hal_sample_t *s)
{
    lin_t *in = &lg->in;
    in->processed = in->event_ran = 0;
    if (in->fast) requeue(lg);
    arrive(lg, s);
    drain(lg);
    settle(lg);
}

int lin_flush(logger_t *lg)
{
    lin_t *in = &lg->in;
    in->processed = in->event_ran = 0;
    if (in->fast) requeue(lg);
    if (in->priming) prime(lg);
    if (!in->count) return 0;
    drain(lg);
    return 1;
}

/* ---- every block ---------------------------------------------------------- */

void lin_block(logger_t *lg)
{
    lin_t *in = &lg->in;
    const int axes = lg->cfg.axes;
    const uint32_t all = (1u << axes) - 1u;
    cs_real *v = &LIN_V(lg, 0), act = v[0];
    uint32_t moved = v[0] > 0;
    if (axes == CS_AXES) {
        act = (act + v[1]) + v[2];
        moved |= (uint32_t)(v[1] > 0) << 1 | (uint32_t)(v[2] > 0) << 2;
        v[1] = v[2] = 0;
    }
    v[0] = 0;
    /* live: an axis that moved in two blocks in a row while the vehicle was
     * at rest (armed, x quiet at the block's end) has a sensor's noise, which
     * never stands still for a block; a generator's constant does, and a
     * pulse's first rise is one block at most */
    if (lg->state == LOGGER_ARMED && in->live != all && !in->block_bad) {
        const int rest = cs_fabs(lg->kin.a_prev - lg->kin.base) <= lg->kin.cfg.onset_g;
        in->live |= (uint8_t)(rest ? moved & in->moved : 0u);
        in->moved = (uint8_t)(rest ? moved : 0u);
    }
    if (moved != all && in->live && !in->block_bad) {
        uint32_t kinds = 0;
        for (int i = 0; i < axes; i++) {
            cs_real p = cs_fabs(LIN_P(lg, i));
            if (!(moved >> i & 1u) && ((in->live >> i & 1u) || ((moved & in->live) && p > FLOOR_G)))   /* still */
                kinds |= p >= in->rails ? LOGGER_FAULT_CLIP : LOGGER_FAULT_STUCK;
        }
        uint32_t seen = in->block_faulty < LOGGER_BLOCK ? in->block_faulty : LOGGER_BLOCK;
        count_new(lg, kinds, lg->kin.n - LOGGER_BLOCK, LOGGER_BLOCK, LOGGER_BLOCK - seen);
    }
    in->block_bad = 0;
    in->block_faulty = 0;
    if (in->slew_min < (cs_real)FLT_MAX) {
        cs_real l = act * (SLEW_K / (cs_real)LOGGER_BLOCK);
        in->slew = l > in->slew_min ? l : in->slew_min;
        in->w = in->rails / in->slew;
        if (in->fast) lg->in_hot[LIN_W] = in->w;
    }
}

/* ---- the event ------------------------------------------------------------ */

void lin_trigger(logger_t *lg)
{
    lin_t *in = &lg->in;
    const kin_result_t *k = kin_result(&lg->kin);
    lg->event_faults = lg->event_fault_kinds = 0;
    for (int j = 0; j < LOGGER_FK_KINDS; j++) lg->event_fault_count[j] = 0;
    /* the raw samples from the filter's delay before the origin on feed it */
    uint32_t back = lg->contact_delay_n + 1u, pre = k->trigger_index - k->onset_index;
    uint32_t from = pre + back <= k->trigger_index ? k->trigger_index - pre - back : 0;
    uint32_t m = in->runs_n < LOGGER_FAULT_RUNS ? in->runs_n : LOGGER_FAULT_RUNS;
    for (uint32_t i = 0; i < m; i++) {
        const lin_run_t *r = &in->runs[i];
        uint32_t end = r->first + r->n;
        uint32_t since = end - (r->first > from ? r->first : from);
        if (end > from) add_event(lg, r->kinds, since, since);
    }
    in->runs_n = 0;
    /* zero levels: x as kin.h learnt it (removed from the integrals; taken
     * off the ASI window too when it is an offset), y and z the window's */
    in->off_y_z = 0;
    for (int i = 0; i < CS_AXES; i++) {
        cs_real z = i == 0 ? k->base_g : i < lg->cfg.axes ? asi_mean_g(&lg->asi, i) : 0;
        lg->rec.offset_g[i] = z;
        if (!(cs_fabs(z) > lg->cfg.offset_g)) continue;
        lg->fault_count[LOGGER_FK_OFFSET]++;
        lg->fault_kinds |= LOGGER_FAULT_OFFSET;
        add_event(lg, LOGGER_FAULT_OFFSET, 1, 1);
        if (i) {
            in->off_y_z = 1;
        } else if (cs_fabs(z) <= OFFSET_MAX_G) {
            cs_real q = z * ASI_Q_ONE;
            int32_t c = (int32_t)(q + (q < 0 ? (cs_real)-0.5 : (cs_real)0.5));
            asi_shift(&lg->asi, 0, c - in->asi_off_q);
            in->asi_off_q = c;
        }
    }
}

void lin_report(const logger_t *lg, logger_report_t *r)
{
    r->faults = lg->faults;
    r->fault_kinds = lg->fault_kinds;
    r->event_faults = lg->event_faults;
    r->event_fault_kinds = lg->event_fault_kinds;
    for (int k = 0; k < LOGGER_FK_KINDS; k++) {
        r->fault_count[k] = lg->fault_count[k];
        r->event_fault_count[k] = lg->event_fault_count[k];
    }
    uint32_t hit = lg->event_fault_kinds & ~NOT_SAMPLES;
    r->unreliable = (uint8_t)((hit ? LOGGER_UNREL_ASI | LOGGER_UNREL_DV : 0u) | (lg->in.off_y_z ? LOGGER_UNREL_ASI : 0u));
    r->all_faulty = lg->kin.n > 0 && lg->faults >= lg->kin.n;
}
