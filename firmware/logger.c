/* logger.c - the logger state machine (see logger.h). */
#include "logger_rec.h"
#include <float.h>
#include "cs_math.h"

static uint32_t samples_of(double fs_hz, double s)
{
    double n = fs_hz * s + 0.5;
    return n < 1.0 ? 1u : (uint32_t)n;
}

const char *logger_state_name(int state)
{
    switch (state) {
    case LOGGER_ARMED: return "armed";
    case LOGGER_IN_EVENT: return "in event";
    case LOGGER_POST_EVENT: return "post event";
    case LOGGER_REPORT: return "report";
    case LOGGER_DONE: return "done";
    default: return "?";
    }
}

void logger_cfg_default(logger_cfg_t *c, const hal_source_t *src)
{
    c->rate_hz = src->rate_hz;
    c->axes = src->axes;
    c->v0_ms = src->v0_ms;
    c->range_g = src->range_g;
    c->contact = src->contact;
    c->cfc = 180;
    /* 1 g: above the ringing of a stopped car's structure after CFC 180,
     * below any crash pulse; held 10 ms (a few periods of body modes). */
    c->quiet_g = (cs_real)1.0;
    c->quiet_s = (cs_real)0.010;
    c->post_s = (cs_real)0.060;       /* the 50 ms ASI window plus margin */
    c->max_event_s = (cs_real)1.0;    /* barrier impacts with sliding last < 1 s */
    c->rearm = 1;
    c->t0_s = 0.0;
    kin_config_default(&c->kin, (double)src->rate_hz, src->v0_ms);
    c->model = 0;
}

int logger_init(logger_t *lg, const logger_cfg_t *c)
{
    static const logger_report_t none;
    double fs = (double)c->rate_hz;
    if (!(fs > 0) || (c->axes != 1 && c->axes != 3)) return -1;   /* logger.h: 1 or 3 axes */
    if (!(c->quiet_g > 0) || !(c->quiet_s > 0) || !(c->max_event_s > 0) || !(c->post_s >= 0)) return -1;
    lg->cfg = *c;
    lg->cfg.kin.v0_ms = c->v0_ms;   /* one impact speed for the whole logger */
    if (cfc_design(&lg->coef, c->cfc, fs, CFC_SAE) != 0) return -1;
    if (asi_init(&lg->asi, fs) != 0) return -1;
    if (kin_init(&lg->kin, &lg->cfg.kin, fs) != 0) return -1;
    cfc_bank_init(&lg->filt, &lg->coef, (cs_real)0);
    for (int a = 0; a < CS_AXES; a++) lg->last_good[a] = 0;
    lg->range_g = c->range_g > 0 ? c->range_g : (cs_real)FLT_MAX;   /* 0 = no range check */
    lg->delay_s = (cs_real)cfc_delay_s(&lg->coef, fs);
    lg->t_base = c->t0_s - (double)lg->delay_s;
    lg->inv_fs = 1.0 / fs;
    /* sample 0's time in samples, snapped to a whole number when t0 lies on
     * the sample grid (to 1e-6 of a sample): (t0_n + i) / fs is then exactly
     * 0 at the sample of t = 0 */
    double n0 = c->t0_s * fs, whole = (double)(int64_t)(n0 < 0 ? n0 - 0.5 : n0 + 0.5);
    lg->t0_n = n0 - whole < 1e-6 && whole - n0 < 1e-6 ? whole : n0;
    /* the filtered stream shows the switch's sample delay_s * fs samples
     * later: a whole number of them, and a lag within the next */
    double d = (double)lg->delay_s * fs;
    lg->contact_delay_n = (uint32_t)d;
    lg->contact_lag_s = (cs_real)((d - (double)lg->contact_delay_n) / fs);
    lg->state = LOGGER_ARMED;
    lg->ended = 0;
    lg->n = 0;
    lg->faults = lg->fault_kinds = lg->event_faults = 0;
    lg->quiet_n = lg->post_n = 0;
    lg->quiet_need = samples_of(fs, (double)c->quiet_s);
    lg->post_need = samples_of(fs, (double)c->post_s);
    if (lg->post_need < lg->asi.n) lg->post_need = lg->asi.n;  /* the window must pass the pulse */
    lg->max_event_n = samples_of(fs, (double)c->max_event_s);
    lg->event_start = 0;
    lg->pulse_decim = samples_of(fs, 1.0 / LOGGER_PULSE_HZ);
    lg->pulse_left = 1;
    lg->head_step = LREC_HEAD_FRAMES + 2;
    lg->step = 0;
    lg->erase_n = 0;
    lg->line_n = 0;
    lg->reports = 0;
    lg->report = lg->rec = none;
    lrec_init(lg);
    /* PREDICT HOOK: off (-1) when v0 is unknown or the rate does not fit */
    lg->predicting = predict_init(&lg->pred, c->model, c->v0_ms, fs) == 0 && lg->pred.m;
    return 0;
}

/* ---- the event record (logger_rec.c writes it) ----------------------------- */

/* The record's head, one step per pulse tick from the trigger on: none in
 * the trigger tick (its ID frame is written then), the time of first
 * contact (double arithmetic), then the HEAD fields' frames. */
static void head_step(logger_t *lg)
{
    uint32_t s = lg->head_step++;
    if (s == 0) return;
    if (s > 1) {
        lrec_frame(lg, LREC_HEAD, s - 2u);
        return;
    }
    /* first contact: the switch's own sample when it is the origin (its
     * origin sample in the filtered stream came the rest of the delay
     * before), else the onset, counted back from the trigger modulo 2^32
     * (sample -1, UINT32_MAX, when the pulse is on from the first sample) */
    const kin_result_t *k = kin_result(&lg->kin);
    if (k->origin == KIN_ORIGIN_CONTACT) {
        double t = (lg->t0_n + (double)(k->onset_index - lg->contact_delay_n)) * lg->inv_fs;
        lg->onset_abs = t - (double)lg->contact_lag_s;
        lg->rec.trigger_time_s = (cs_real)t;
    } else {
        uint32_t pre = k->trigger_index - k->onset_index;
        lg->onset_abs = lg->t_base + ((double)k->trigger_index - (double)pre) * lg->inv_fs;
        lg->rec.trigger_time_s = (cs_real)lg->onset_abs;
    }
    lg->origin_t = (cs_real)lg->onset_abs;
}

static int head_pending(const logger_t *lg) { return lg->head_step <= LREC_HEAD_FRAMES + 1u; }

/* A pulse tick (every pulse_decim-th of the event): the sample into the
 * record, then one record step: the head while it is pending, else a pulse
 * frame when six samples wait. */
static __attribute__((noinline)) void pulse_take(logger_t *lg, cs_real fx)
{
    int full = lrec_pulse(lg, fx);
    if (head_pending(lg)) head_step(lg);
    else if (full) lrec_pulse_flush(lg);
}

static inline void pulse_sample(logger_t *lg, cs_real fx)
{
    if (--lg->pulse_left) return;
    lg->pulse_left = lg->pulse_decim;
    pulse_take(lg, fx);
}

/* ---- console text without stdio ------------------------------------------ */

static uint32_t put_str(char *p, const char *s)
{
    uint32_t n = 0;
    while (s[n]) { p[n] = s[n]; n++; }
    return n;
}

static uint32_t put_uint(char *p, uint32_t v)
{
    char tmp[10];
    uint32_t k = 0, n = 0;
    do { tmp[k++] = (char)('0' + v % 10u); v /= 10u; } while (v);
    while (k) p[n++] = tmp[--k];
    return n;
}

/* x with `dec` decimals (|x| < 4e9 / 10^dec), rounded half away from zero. */
static uint32_t put_fixed(char *p, cs_real x, int dec, int plus)
{
    uint32_t n = 0, scale = 1;
    for (int i = 0; i < dec; i++) scale *= 10u;   /* dec <= 4 */
    if (x < 0) { p[n++] = '-'; x = -x; }
    else if (plus) p[n++] = '+';
    cs_real v = x * (cs_real)scale + (cs_real)0.5;   /* no soft double on the target */
    if (!(v < (cs_real)4e9)) return n + put_str(p + n, "overflow");
    uint32_t u = (uint32_t)v;
    n += put_uint(p + n, u / scale);
    if (dec) {
        p[n++] = '.';
        uint32_t f = u % scale;
        for (uint32_t s = scale / 10u; s; s /= 10u) { p[n++] = (char)('0' + f / s); f %= s; }
    }
    return n;
}

/* The step-th piece of the console summary into lg->line; 0 when done. */
static uint32_t summary_piece(logger_t *lg, uint32_t step)
{
    const logger_report_t *r = &lg->rec;
    char *p = lg->line;
    uint32_t n = 0;
    switch (step) {
    case 0:
        n += put_str(p, "logger: event ");
        n += put_uint(p + n, r->seq);
        n += put_str(p + n, ": contact t=");
        n += put_fixed(p + n, r->trigger_time_s, 4, 1);
        n += put_str(p + n, " s");
        break;
    case 1:
        n += put_str(p, ", ASI ");
        n += put_fixed(p + n, r->asi, 3, 0);
        n += put_str(p + n, " (");
        n += put_str(p + n, r->asi_class);
        n += put_str(p + n, ")");
        break;
    case 2:
        n += put_str(p, ", dv ");
        n += put_fixed(p + n, r->delta_v_kmh, 2, 0);
        n += put_str(p + n, " km/h");
        break;
    case 3:
        if (r->crush_known) {
            n += put_str(p, ", crush ");
            n += put_fixed(p + n, r->max_crush_m, 3, 0);
            n += put_str(p + n, " m at ");
            n += put_fixed(p + n, r->t_max_crush_s, 4, 1);
            n += put_str(p + n, " s");
        } else {
            n += put_str(p, ", crush unknown (no v0)");
        }
        break;
    case 4:
        n += put_str(p, ", peak ");
        n += put_fixed(p + n, r->peak_g, 1, 0);
        n += put_str(p + n, " g");
        break;
    case 5:
        n += put_str(p, ", faults ");
        n += put_uint(p + n, r->faults);
        n += put_str(p + n, "\n");
        break;
    default:
        return 0;
    }
    return n;
}

/* ---- the event ------------------------------------------------------------ */

/* The trigger tick: the event's state, and its record opened with the HEAD
 * fields known now (copies; the time of contact follows in head_step). */
static void start_event(logger_t *lg)
{
    const kin_result_t *k = kin_result(&lg->kin);
    lg->seq++;
    lg->event_start = lg->n - 1;
    lg->event_faults = 0;
    lg->quiet_n = lg->post_n = 0;
    lg->pulse_left = 1;
    asi_reset_max(&lg->asi);
    predict_reset(&lg->pred);   /* PREDICT HOOK */
    logger_report_t *r = &lg->rec;   /* cleared when the last report was done */
    r->seq = lg->seq;
    r->triggered = 1;
    r->rate_hz = lg->cfg.rate_hz;
    r->axes = lg->cfg.axes;
    r->v0_kmh = lg->cfg.v0_ms * (cs_real)3.6;
    r->delay_s = lg->delay_s;
    r->pulse_decim = lg->pulse_decim;
    r->onset_index = k->onset_index;
    r->trigger_index = k->trigger_index;
    r->origin = k->origin == KIN_ORIGIN_CONTACT ? LOGGER_ORIGIN_CONTACT
              : lg->cfg.contact ? LOGGER_ORIGIN_ONSET_NO_CONTACT : LOGGER_ORIGIN_ONSET;
    lg->head_step = 0;
    lrec_open(lg);
}

/* The tick that closes the event: copies only (the figures must not move
 * while the report is written; the chain keeps running meanwhile). */
static void freeze(logger_t *lg, int reason)
{
    lg->snap = *kin_result(&lg->kin);
    lg->snap_asi = asi_max(&lg->asi);
    lg->snap_asi_start = lg->asi.max_index - (lg->asi.n - 1u);
    lg->snap_reason = (uint8_t)reason;
    lg->rec.samples = lg->n;
    lg->rec.event_samples = lg->n - lg->event_start;
    lg->rec.faults = lg->faults;
    lg->rec.event_faults = lg->event_faults;
    lg->rec.fault_kinds = lg->fault_kinds;
    lg->erase_n = lg->cfg.rearm && !lg->ended ? lg->erase_units : 0;   /* room for the next event */
    lg->step = 0;
}

/* Report step 0: the figures that need no arithmetic. */
static void fill_report(logger_t *lg)
{
    const kin_result_t *k = &lg->snap;
    logger_report_t *r = &lg->rec;
    r->end_reason = lg->snap_reason;
    r->crush_known = k->crush_known;
    r->separated = k->separated;
    r->asi = lg->snap_asi;
    lrec_class(r);
    r->delta_v_kmh = k->delta_v_kmh;
    r->max_crush_m = k->crush_known ? kin_crush_from_contact(k, lg->cfg.v0_ms) : (cs_real)0;
    r->peak_g = k->peak_g;
    r->rebound_kmh = k->crush_known ? -k->rebound_kmh : (cs_real)0;
}

/* Report steps 1-2: times, in double for hours-long runs (a float of t at
 * 3600 s resolves 0.24 ms), multiplications only (no soft division). The
 * time of contact, lg->onset_abs, came with the record's head. */
static void report_times(logger_t *lg, uint32_t step)
{
    const kin_result_t *k = &lg->snap;
    logger_report_t *r = &lg->rec;
    if (step == 1) {
        r->asi_time_s = (cs_real)(lg->t_base + (double)lg->snap_asi_start * lg->inv_fs);
    } else {
        r->t_max_crush_s = k->crush_known ? (cs_real)(lg->onset_abs + (double)k->t_max_crush_s) : (cs_real)0;
        r->t_peak_s = (cs_real)(lg->onset_abs + (double)k->t_peak_s);
    }
}

/* Report step 3: predictions. */
static void report_predictions(logger_t *lg)
{
    logger_report_t *r = &lg->rec;
    /* PREDICT HOOK: at_s stays time after the origin; the predicted time of
     * maximum crush goes to the report's time base (float add: no soft
     * double in this tick), its crush counts from contact (kin.h) */
    const cs_real behind = lg->cfg.v0_ms * lg->snap.origin_lag_s;
    r->n_pred = (uint8_t)predict_count(&lg->pred);
    for (int i = 0; i < r->n_pred; i++) {
        r->pred[i] = *predict_get(&lg->pred, i);
        r->pred[i].t_max_crush_s += lg->origin_t;
        r->pred[i].max_crush_m -= behind;
    }
    r->n_forecasts = predict_made(&lg->pred);
    if (r->n_forecasts) {
        r->pred_latest = *predict_latest(&lg->pred);
        r->pred_latest.t_max_crush_s += lg->origin_t;
        r->pred_latest.max_crush_m -= behind;
    }
}

/* One REPORT step; returns 1 when the report is complete. First what the
 * event left of its record (the head, if the event was that short, and the
 * waiting pulse samples), then the figures, the SUMMARY frames, the seal,
 * the next slot's erase, the console text. */
static int report_step(logger_t *lg)
{
    if (head_pending(lg)) { head_step(lg); return 0; }
    if (lg->rec_w.fill) { lrec_pulse_flush(lg); return 0; }
    uint32_t s = lg->step++;
    if (s == 0) { fill_report(lg); return 0; }
    if (s <= 2) { report_times(lg, s); return 0; }
    if (s == 3) { report_predictions(lg); return 0; }
    s -= 4;
    if (s < LREC_SUMMARY_FRAMES) { lrec_frame(lg, LREC_SUMMARY, s); return 0; }
    if (s == LREC_SUMMARY_FRAMES) { lrec_seal(lg); return 0; }
    s -= LREC_SUMMARY_FRAMES + 1u;
    if (s < lg->erase_n) { lrec_erase(lg, s); return 0; }
    uint32_t n = summary_piece(lg, s - lg->erase_n);
    if (n) {
        hal_out_write(lg->line, n);
        return 0;
    }
    static const logger_report_t none;
    lg->report = lg->rec;
    lg->rec = none;
    lg->reports++;
    return 1;
}

/* ---- the tick ------------------------------------------------------------- */

/* An unusual sample: the contact switch closed, or a fault (HAL flags, or
 * an axis beyond range, inf or NaN): the counts, and lg->last_good becomes
 * the sample to filter (the good axes' new values, the last good ones of
 * the others; once a fault is seen, the later axes of the sample are held
 * as well). Rare: out of the hot path. */
static __attribute__((noinline)) void unusual(logger_t *lg, const hal_sample_t *s)
{
    /* contact: the origin for the kinematics, if the event has not begun
     * (this sample is kin's next; the filter delays it by delay_s) */
    if ((s->flags & HAL_SAMPLE_CONTACT) && lg->cfg.contact && lg->state == LOGGER_ARMED)
        kin_contact(&lg->kin, lg->kin.n + lg->contact_delay_n, lg->contact_lag_s);
    uint32_t kinds = 0;
    if (s->flags & HAL_SAMPLE_MISSING) kinds |= LOGGER_FAULT_MISSING;
    if (s->flags & HAL_SAMPLE_OVERLOAD) kinds |= LOGGER_FAULT_OVERLOAD;
    for (int i = 0; i < lg->cfg.axes; i++) {
        cs_real v = s->accel_g[i];
        uint32_t k = kinds;
        if (!(cs_fabs(v) <= lg->range_g))   /* one compare: beyond range, inf and NaN all fail it */
            k |= cs_finite(v) ? LOGGER_FAULT_RANGE : LOGGER_FAULT_NONFINITE;
        if (k)
            kinds |= k;
        else
            lg->last_good[i] = v;
    }
    if (kinds) {
        lg->faults++;
        lg->fault_kinds |= kinds;
        if (lg->state == LOGGER_IN_EVENT || lg->state == LOGGER_POST_EVENT) lg->event_faults++;
    }
}

/* Check, substitute and filter the axes of one sample into f. Inline twice,
 * for 1 and for 3 axes. One test
 * for the usual sample: the rounded sum of the magnitudes is at least the
 * largest one, and fails for inf and NaN too; unusual() sorts out the rest. */
static inline __attribute__((always_inline)) void filter_axes(logger_t *lg, const hal_sample_t *s, int axes,
                                                              cs_real f[CS_AXES])
{
    cs_real x[CS_AXES], mag = 0;
#pragma GCC unroll 3
    for (int i = 0; i < axes; i++) {
        x[i] = s->accel_g[i];
        mag = i ? mag + cs_fabs(x[i]) : cs_fabs(x[i]);
    }
    if (__builtin_expect((s->flags & (HAL_SAMPLE_MISSING | HAL_SAMPLE_OVERLOAD | HAL_SAMPLE_CONTACT)) ||
                             !(mag <= lg->range_g), 0)) {
        unusual(lg, s);
#pragma GCC unroll 3
        for (int i = 0; i < axes; i++) x[i] = lg->last_good[i];
    } else {
#pragma GCC unroll 3
        for (int i = 0; i < axes; i++) lg->last_good[i] = x[i];
    }
    cfc_bank_step(&lg->filt, axes, x, f);
}

/* Is any active axis loud (filtered |a| >= quiet_g)? In the pulse the x
 * axis usually is: tested first. */
static inline int loud_now(const logger_t *lg, const cs_real f[CS_AXES])
{
    const cs_real q = lg->cfg.quiet_g;
    if (cs_fabs(f[0]) >= q) return 1;
    return lg->cfg.axes == CS_AXES && (cs_fabs(f[1]) >= q || cs_fabs(f[2]) >= q);
}

/* One sample through the chain into f: filters, kinematics (also in REPORT:
 * kin's sample count stays the logger's), the ASI window (its maximum only
 * in the event: start_event resets it), the prediction. */
static inline __attribute__((always_inline)) void take_sample(logger_t *lg, const hal_sample_t *s, cs_real f[CS_AXES])
{
    f[1] = f[2] = 0;
    if (lg->cfg.axes == CS_AXES)
        filter_axes(lg, s, CS_AXES, f);
    else
        filter_axes(lg, s, 1, f);
    lg->n++;
    int st = lg->state;
    if (kin_step(&lg->kin, f[0]) != KIN_ARMED && st == LOGGER_ARMED && lg->kin.r.triggered) {
        start_event(lg);
        lg->state = st = LOGGER_IN_EVENT;
    }
    if (st == LOGGER_IN_EVENT || st == LOGGER_POST_EVENT) {
        asi_step(&lg->asi, f);
        if (lg->predicting)   /* PREDICT HOOK */
            predict_step(&lg->pred, kin_result(&lg->kin), &lg->asi);
    } else {
        asi_push(&lg->asi, f);
    }
}

/* The event states' transitions; got = a sample came this tick. */
static void event_tick(logger_t *lg, int got, const cs_real f[CS_AXES])
{
    if (got) pulse_sample(lg, f[0]);
    if (!got) {
        freeze(lg, LOGGER_END_SOURCE);
        lg->state = LOGGER_REPORT;
    } else if (lg->n - lg->event_start >= lg->max_event_n) {
        freeze(lg, LOGGER_END_MAX_LENGTH);
        lg->state = LOGGER_REPORT;
    } else if (loud_now(lg, f)) {
        lg->quiet_n = lg->post_n = 0;
        lg->state = LOGGER_IN_EVENT;
    } else if (lg->state == LOGGER_IN_EVENT) {
        if (++lg->quiet_n >= lg->quiet_need) {
            lg->state = LOGGER_POST_EVENT;
            lg->post_n = 0;
        }
    } else if (++lg->post_n >= lg->post_need) {
        freeze(lg, LOGGER_END_QUIET);
        lg->state = LOGGER_REPORT;
    }
}

static void report_tick(logger_t *lg)
{
    if (report_step(lg)) {
        if (lg->ended || !lg->cfg.rearm) {
            lg->state = LOGGER_DONE;
        } else {
            kin_rearm(&lg->kin);
            lg->state = LOGGER_ARMED;
        }
    }
}

/* The source has ended: close what is open. */
static __attribute__((noinline)) int end_tick(logger_t *lg)
{
    static const cs_real none[CS_AXES];
    lg->ended = 1;
    if (lg->state == LOGGER_ARMED) lg->state = LOGGER_DONE;
    else if (lg->state == LOGGER_REPORT) report_tick(lg);
    else if (lg->state != LOGGER_DONE) event_tick(lg, 0, none);
    return lg->state;
}

int logger_tick(logger_t *lg)
{
    if (lg->state == LOGGER_DONE) return LOGGER_DONE;
    hal_sample_t s;
    if (lg->ended || !hal_sample_read(&s)) return end_tick(lg);
    cs_real f[CS_AXES];   /* the filtered sample */
    take_sample(lg, &s, f);
    int st = lg->state;
    if (st == LOGGER_ARMED) return st;
    if (st == LOGGER_REPORT) report_tick(lg);
    else event_tick(lg, 1, f);
    return lg->state;
}
