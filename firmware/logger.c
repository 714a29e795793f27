/* logger.c - the logger state machine (see logger.h). */
#include "cs_real.h"
#include "logger_rec.h"
#include "logger_in.h"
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
    c->offset_g = (cs_real)1.0;       /* a calibrated crash channel sits within a few tenths of a g */
    c->t0_s = 0.0;
    kin_config_default(&c->kin, (double)src->rate_hz, src->v0_ms);
    c->model = 0;
}

int logger_init(logger_t *lg, const logger_cfg_t *c)
{
    static const logger_report_t none;
    double fs = (double)c->rate_hz;
    if (!(fs > 0) || (c->axes != 1 && c->axes != 3)) return -1;   /* logger.h: 1 or 3 axes */
    if (!(c->quiet_g > 0) || !(c->quiet_s > 0) || !(c->max_event_s > 0) || !(c->post_s >= 0) || !(c->offset_g > 0))
        return -1;
    lg->cfg = *c;
    lg->cfg.kin.v0_ms = c->v0_ms;   /* one impact speed for the whole logger */
    if (cfc_design(&lg->coef, c->cfc, fs, CFC_SAE) != 0) return -1;
    if (asi_init(&lg->asi, fs) != 0) return -1;
    if (kin_init(&lg->kin, &lg->cfg.kin, fs) != 0) return -1;
    cfc_bank_init(&lg->filt, &lg->coef, (cs_real)0);
    lg->range_g = c->range_g > 0 ? c->range_g : (cs_real)FLT_MAX;   /* 0 = no range check */
    /* what enters the filters is within range_g (faults are replaced), so
     * what leaves them is within its l1 gain times that (1% for float) */
    asi_bound(&lg->asi, lg->range_g < (cs_real)FLT_MAX ? 1.01 * cfc_l1_gain(&lg->coef) * (double)lg->range_g : 1e300);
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
    lg->faults = lg->fault_kinds = lg->event_faults = lg->event_fault_kinds = 0;
    for (int k = 0; k < LOGGER_FK_KINDS; k++) lg->fault_count[k] = lg->event_fault_count[k] = 0;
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
    lin_init(lg);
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
        if (r->event_faults) {
            n += put_str(p + n, " (");
            n += put_uint(p + n, r->event_faults);
            n += put_str(p + n, " in the event: ASI and dv unreliable)");
        }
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
    lg->event_start = lg->kin.n - 1;
    lg->quiet_n = lg->post_n = 0;
    lg->pulse_left = 1;
    asi_reset_max(&lg->asi);
    predict_reset(&lg->pred);   /* PREDICT HOOK */
    logger_report_t *r = &lg->rec;   /* cleared when the last report was done */
    r->seq = lg->seq;
    r->triggered = 1;
    r->rate_hz = lg->cfg.rate_hz;
    r->axes = lg->cfg.axes;
    r->v0_kmh = lg->cfg.v0_ms * (cs_real)CS_KMH_PER_MS;
    r->delay_s = lg->delay_s;
    r->pulse_decim = lg->pulse_decim;
    r->onset_index = k->onset_index;
    r->trigger_index = k->trigger_index;
    r->origin = k->origin == KIN_ORIGIN_CONTACT ? LOGGER_ORIGIN_CONTACT
              : lg->cfg.contact ? LOGGER_ORIGIN_ONSET_NO_CONTACT : LOGGER_ORIGIN_ONSET;
    lg->head_step = 0;
    lin_trigger(lg);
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
    lg->rec.samples = lg->kin.n;
    lg->rec.event_samples = lg->kin.n - lg->event_start;
    lin_report(lg, &lg->rec);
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

/* The common path's one test (logger.h "Faults"), inline for 1 and for 3
 * axes: the flags and the tick counter as expected, and on the sums over
 * the axes of |a| and of the change d from the latest sample,
 * sum|a| + w sum|d| <= rails, which bounds every axis inside the rails and
 * the change within the slew limit (w = rails / L; +inf while the input
 * stage is busy) and fails for inf and NaN. Passed: the waiting sample goes
 * into x, the new one waits, each axis's change adds to its block's sum
 * (the same arithmetic as logger_in.c's). */
#if defined(__ARM_FP) && !defined(CS_REAL_DOUBLE) && CS_AXES == 3
/* On the M4F the same arithmetic in the same order, the hot words in and out
 * by one VLDM / VSTM (the compiler moves them one by one), a refusal a
 * branch out of the block. */
#define USUAL_TEST                                                              \
    "eor %[t], %[t], %[n1]\n\t"                                                  \
    "orrs %[t], %[t], %[f], lsl #29\n\t"   /* flags 0-2 and the tick */           \
    "bne %l[refused]\n\t"                                                       \
    "vcmpe.f32 s17, s1\n\t"                                                     \
    "vmrs APSR_nzcv, fpscr\n\t"                                                 \
    "bhi %l[refused]\n\t"                  /* > rails, or NaN */
static inline __attribute__((always_inline)) int usual(logger_t *lg, const hal_sample_t *s, int axes,
                                                       cs_real x[CS_AXES])
{
    register float p0 __asm__("s2"), p1 __asm__("s3"), p2 __asm__("s4");
    uint32_t f, t, n1 = lg->kin.n + 1u;
    if (axes == CS_AXES) {
        __asm__ goto("vldmia %[h], {s0-s7}\n\t"        /* w, rails, p0-p2, v0-v2 */
                     "vldmia %[s], {s8-s10}\n\t"       /* a0-a2 */
                     "ldrd %[f], %[t], [%[s], #12]\n\t"
                     "vsub.f32 s14, s8, s2\n\t"
                     "vsub.f32 s15, s9, s3\n\t"
                     "vsub.f32 s16, s10, s4\n\t"
                     "vabs.f32 s14, s14\n\t"
                     "vabs.f32 s15, s15\n\t"
                     "vabs.f32 s16, s16\n\t"
                     "vadd.f32 s11, s5, s14\n\t"       /* v += |d| */
                     "vadd.f32 s12, s6, s15\n\t"
                     "vadd.f32 s13, s7, s16\n\t"
                     "vadd.f32 s17, s14, s15\n\t"      /* t = sum |d| */
                     "vadd.f32 s17, s17, s16\n\t"
                     "vabs.f32 s18, s8\n\t"            /* m = sum |a| */
                     "vabs.f32 s19, s9\n\t"
                     "vadd.f32 s18, s18, s19\n\t"
                     "vabs.f32 s19, s10\n\t"
                     "vadd.f32 s18, s18, s19\n\t"
                     "vmul.f32 s17, s17, s0\n\t"
                     "vadd.f32 s17, s18, s17\n\t"      /* m + t w */
                     USUAL_TEST
                     "vstmia %[pv], {s8-s13}"            /* p = a, v */
                     : "=t"(p0), "=t"(p1), "=t"(p2), [f] "=&r"(f), [t] "=&r"(t), "+m"(lg->in_hot)
                     : [h] "r"(lg->in_hot), [s] "r"(s), [n1] "r"(n1), [pv] "r"(&lg->in_hot[2]), "m"(*s)
                     : "s0", "s1", "s5", "s6", "s7", "s8", "s9", "s10", "s11", "s12", "s13", "s14", "s15",
                       "s16", "s17", "s18", "s19", "cc"
                     : refused);
        x[0] = p0;
        x[1] = p1;
        x[2] = p2;
    } else {
        __asm__ goto("vldmia %[h], {s0-s3}\n\t"        /* w, rails, p0, v0 */
                     "vldr.32 s8, [%[s]]\n\t"          /* a0 */
                     "ldrd %[f], %[t], [%[s], #12]\n\t"
                     "vsub.f32 s14, s8, s2\n\t"
                     "vabs.f32 s14, s14\n\t"
                     "vadd.f32 s9, s3, s14\n\t"        /* v += |d| */
                     "vabs.f32 s18, s8\n\t"
                     "vmul.f32 s17, s14, s0\n\t"
                     "vadd.f32 s17, s18, s17\n\t"      /* |a| + |d| w */
                     USUAL_TEST
                     "vstmia %[pv], {s8-s9}"             /* p = a, v */
                     : "=t"(p0), [f] "=&r"(f), [t] "=&r"(t), "+m"(lg->in_hot)
                     : [h] "r"(lg->in_hot), [s] "r"(s), [n1] "r"(n1), [pv] "r"(&lg->in_hot[2]), "m"(*s)
                     : "s0", "s1", "s3", "s8", "s9", "s14", "s17", "s18", "cc"
                     : refused);
        x[0] = p0;
    }
    return 1;
refused:
    return 0;
}
#else
static inline __attribute__((always_inline)) int usual(logger_t *lg, const hal_sample_t *s, int axes,
                                                       cs_real x[CS_AXES])
{
    cs_real *h = lg->in_hot, a[CS_AXES], v[CS_AXES], m = 0, t = 0;
#pragma GCC unroll 3
    for (int i = 0; i < axes; i++) {
        a[i] = s->accel_g[i];
        cs_real d = cs_fabs(a[i] - h[2 + i]);
        v[i] = h[2 + axes + i] + d;
        m = i ? m + cs_fabs(a[i]) : cs_fabs(a[i]);
        t = i ? t + d : d;
    }
    if (__builtin_expect((s->flags << 29 | (s->tick ^ (lg->kin.n + 1u))) != 0 || !(m + t * h[LIN_W] <= h[LIN_RAILS]), 0))
        return 0;
#pragma GCC unroll 3
    for (int i = 0; i < axes; i++) {
        x[i] = h[2 + i];
        h[2 + i] = a[i];
        h[2 + axes + i] = v[i];
    }
    return 1;
}
#endif

/* Is any active axis loud (filtered |a| >= quiet_g)? In the pulse the x
 * axis usually is: tested first. */
static inline int loud_now(const logger_t *lg, const cs_real f[CS_AXES])
{
    const cs_real q = lg->cfg.quiet_g;
    if (cs_fabs(f[0]) >= q) return 1;
    return lg->cfg.axes == CS_AXES && (cs_fabs(f[1]) >= q || cs_fabs(f[2]) >= q);
}

/* One sample x through the chain into f: filters, kinematics (also in
 * REPORT: kin's sample count stays the logger's), the ASI window (its
 * maximum only in the event: start_event resets it), the prediction, and
 * every LOGGER_BLOCK samples the input stage's block checks. Returns the
 * state after it. */
static inline __attribute__((always_inline)) int take_sample(logger_t *lg, const cs_real x[CS_AXES], int axes,
                                                             cs_real f[CS_AXES])
{
    f[1] = f[2] = 0;
    cfc_bank_step(&lg->filt, axes, x, f);
    int st = lg->state;
    if (kin_step(&lg->kin, f[0]) != KIN_ARMED && st == LOGGER_ARMED && lg->kin.r.triggered) {
        start_event(lg);
        lg->state = st = LOGGER_IN_EVENT;
    }
    if (st == LOGGER_IN_EVENT || st == LOGGER_POST_EVENT) {
        if (axes == CS_AXES) asi_step(&lg->asi, f);
        else asi_step1(&lg->asi, f[0]);
        if (lg->predicting)   /* PREDICT HOOK */
            predict_step(&lg->pred, kin_result(&lg->kin), &lg->asi);
    } else if (axes == CS_AXES) {
        asi_push(&lg->asi, f);
    } else {
        asi_push1(&lg->asi, f[0]);
    }
    if (!(lg->kin.n & (LOGGER_BLOCK - 1u))) lin_block(lg);   /* (it leaves the state alone) */
    return st;
}

/* The event states' transitions; got = a sample came this tick. */
static void event_tick(logger_t *lg, int got, const cs_real f[CS_AXES])
{
    if (got) pulse_sample(lg, f[0]);
    if (!got) {
        freeze(lg, LOGGER_END_SOURCE);
        lg->state = LOGGER_REPORT;
    } else if (lg->kin.n - lg->event_start >= lg->max_event_n) {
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

/* DONE: every later sample takes the input stage's path (+inf slew
 * weight), which goes no further (slow_tick). */
static void done(logger_t *lg)
{
    lg->state = LOGGER_DONE;
    lg->in_hot[LIN_W] = __builtin_inff();
}

static void report_tick(logger_t *lg)
{
    if (report_step(lg)) {
        if ((lg->ended && !logger_pending(lg)) || !lg->cfg.rearm) {
            done(lg);
        } else {
            kin_rearm(&lg->kin);
            lg->state = LOGGER_ARMED;
        }
    }
}

__attribute__((flatten)) void lg_process(logger_t *lg, const cs_real x[CS_AXES], uint32_t flags)
{
    /* contact: the origin for the kinematics, if the event has not begun
     * (this sample is kin's next; the filter delays it by delay_s) */
    if ((flags & HAL_SAMPLE_CONTACT) && lg->cfg.contact && lg->state == LOGGER_ARMED)
        kin_contact(&lg->kin, lg->kin.n + lg->contact_delay_n, lg->contact_lag_s);
    cs_real f[CS_AXES];
    lg->pred.hold = 1;   /* the input stage's own work takes the forecast's share of this tick */
    if (lg->cfg.axes == CS_AXES)
        take_sample(lg, x, CS_AXES, f);
    else
        take_sample(lg, x, 1, f);
    lg->pred.hold = 0;
    if (lg->state == LOGGER_IN_EVENT || lg->state == LOGGER_POST_EVENT) {
        event_tick(lg, 1, f);
        lg->in.event_ran = 1;
    }
}

void lg_skip(logger_t *lg, uint32_t m)
{
    kin_skip(&lg->kin, m);
    asi_skip(&lg->asi, m);
}

/* The rest of a tick the input stage took: a REPORT step unless an event
 * step (its store operation) ran. */
static __attribute__((noinline)) int slow_tick(logger_t *lg, const hal_sample_t *s)
{
    if (lg->state == LOGGER_DONE) return LOGGER_DONE;
    lin_tick(lg, s);
    if (lg->state == LOGGER_REPORT && !lg->in.event_ran) report_tick(lg);
    return lg->state;
}

/* The source has ended: what the input stage holds, then close what is open. */
static __attribute__((noinline)) int end_tick(logger_t *lg)
{
    static const cs_real none[CS_AXES];
    lg->ended = 1;
    if (lg->state == LOGGER_DONE) return LOGGER_DONE;
    if (lin_flush(lg)) {
        if (lg->state == LOGGER_REPORT && !lg->in.event_ran) report_tick(lg);
        return lg->state;
    }
    if (lg->state == LOGGER_ARMED) done(lg);
    else if (lg->state == LOGGER_REPORT) report_tick(lg);
    else event_tick(lg, 0, none);
    return lg->state;
}

/* flatten: the chain's inline steps (filters, kinematics, ASI) in the one
 * function, for each number of axes */
__attribute__((flatten)) int logger_tick(logger_t *lg)
{
    /* DONE: the source ended (end_tick says so), or, rearm off, the
     * report is done and every sample refused (done()) */
    hal_sample_t s;
    if (!hal_sample_read(&s)) return end_tick(lg);   /* (and stays ended: hal.h) */
    cs_real x[CS_AXES], f[CS_AXES];   /* the sample into the filters, and out */
    int st;
    if (lg->cfg.axes == CS_AXES) {
        if (!usual(lg, &s, CS_AXES, x)) return slow_tick(lg, &s);
        st = take_sample(lg, x, CS_AXES, f);
    } else {
        if (!usual(lg, &s, 1, x)) return slow_tick(lg, &s);
        st = take_sample(lg, x, 1, f);
    }
    if (st == LOGGER_ARMED) return st;
    if (st == LOGGER_REPORT) report_tick(lg);
    else event_tick(lg, 1, f);
    return lg->state;
}

void logger_report_idle(const logger_t *lg, logger_report_t *r)
{
    static const logger_report_t none;
    *r = none;
    r->rate_hz = lg->cfg.rate_hz;
    r->axes = lg->cfg.axes;
    r->v0_kmh = lg->cfg.v0_ms * (cs_real)CS_KMH_PER_MS;
    r->delay_s = lg->delay_s;
    r->samples = lg->kin.n;
    lin_report(lg, r);
}
