/* kin.h - impact kinematics: onset, velocity change, displacement, crush.
 *
 * Input: one acceleration per tick along the impact axis, in g, SAE J211
 * signs (a frontal impact decelerates: a < 0), normally the CFC-180 filtered
 * x axis (J211 recommends CFC 180 for integration).
 *
 * Zero offset. While armed the module learns the channel's zero level
 * (sensor offset, gravity on a tilted mount, noise mean): the running mean
 * of the samples within learn_g of it, for the first base_s, then an
 * exponential mean with time constant base_s. The level removed at the
 * trigger is the one of 10 to 20 ms earlier (two snapshots, KIN_BASE_LAG_S
 * apart), so the rising edge of the pulse itself never enters it; it stays
 * frozen through the event, and everything below (quiet test, integrals,
 * peak) is of e = a - base, as J211 analysis removes the pre-test zero.
 * Without it an offset above onset_g would leave no quiet sample and put
 * t = 0 up to max_pre_n samples early. learn_g = 0 turns it off.
 *
 * Onset (t = 0 at first contact, found back without a buffer). For each
 * pulse direction p (-1: the usual frontal pulse, +1: the axis reversed) a
 * sample is "quiet" while p*e <= onset_g: the vehicle is still in free travel.
 * The module keeps, for both directions, the index of the last quiet sample
 * and the velocity and displacement integrals since it; the integrals restart
 * at every quiet sample. The trigger fires when p*e > trigger_g for
 * trigger_n consecutive samples; the onset is then that direction's last
 * quiet sample (the vehicle was at rest relative to its travel there; contact
 * lies between it and the next sample), and the integrals already hold
 * everything since it. Every tick, trigger included, is O(1): nothing loops
 * over past samples, and there is no sample buffer at all
 * (tests/firmware/core_o1_test.sh counts the trigger tick's instructions after 27 and
 * after 800 pre-trigger samples: the same). Pre-trigger float work is bounded: the integrals restart
 * at each quiet sample, and a non-quiet run longer than max_pre_n samples
 * (an offset or vibration above onset_g) restarts them too, so they never
 * integrate a long record.
 *
 * Levels (kin_config_default, all configurable): onset_g 0.2 g is about
 * 6 sigma of a crash accelerometer's noise after CFC 180 (NHTSA 10146: 0.11 g
 * rms raw at 2.8 kHz bandwidth, ~0.035 g after CFC 180) yet only a fraction
 * of a millisecond into any barrier pulse. The onset is late by the time the
 * pulse takes to rise through onset_g (a 20 g, 100 ms half-sine: 0.3 ms);
 * the integrals miss less than onset_g times that, and crush misses v0 times
 * it. A lone noise spike above onset_g costs nothing: the next quiet sample
 * restarts the integrals. trigger_g 3 g is out of reach of driving and
 * braking (< 1.5 g) yet reached within milliseconds of contact; trigger_n
 * (0.5 ms) rejects single-sample spikes; sep_n is 5 ms, max_pre_n 100 ms;
 * learn_g 1 g takes any mounting tilt and offset yet no pulse, base_s 1 s
 * follows thermal drift but not the few milliseconds before a trigger.
 * The trigger level only decides *whether* an impact happened; *when* it
 * began comes from onset_g, or from the contact switch when there is one.
 *
 * Contact (kin_contact). A logger with a contact switch knows when contact
 * happened: the caller names the sample of the filtered stream at or just
 * before it and how long after that sample it came (lag, under a sample:
 * the switch's time plus the filter delay, in samples, has a fraction). A
 * third track then sums the samples from that origin on, never restarting,
 * and the trigger takes it instead of its direction's last quiet sample
 * (result.origin = KIN_ORIGIN_CONTACT): the few centimetres the vehicle
 * travelled between contact and the pulse reaching the sensor (a few ms at
 * v0) are then counted. The detected onset may even lie a little before the
 * delayed contact (a causal filter's step response starts at once, its
 * delay is a low-frequency figure): the switch is still the better origin.
 * A contact whose origin the stream has not reached by the trigger, or that
 * lies more than max_pre_n samples before it (not this impact's), is not
 * used. While the track runs every sample takes the full path
 * (kin_step_full): a few milliseconds per event.
 * Times and crush count from the origin sample; contact came
 * result.origin_lag_s later, so crush from contact is crush - v0 * lag
 * (kin_crush_from_contact), and times after contact are t - lag.
 *
 * Time base: sample indices count kin_step calls since kin_init; times are
 * seconds after the onset sample. Behind a causal CFC the whole stream lags
 * the raw signal by up to cfc_delay_s (CFC 180: 1.2 ms); since the onset is
 * found in the same stream, times after onset are late by less than that.
 *
 * Integration (trapezoid, from the onset sample, in the float of the target):
 *   dv[n] = dv[n-1] + g*dt*(e[n-1] + e[n])/2         m/s, J211 sign
 *   dx[n] = dx[n-1] + dt*(dv[n-1] + dv[n])/2         m,   displacement change
 *   crush = v0*t - p*dx     closing = v0 - p*dv      (v0 > 0, impact speed)
 * Maximum dynamic crush: the largest crush, and its time where the closing
 * velocity crosses zero (interpolated within the sample). Separation: the
 * first of sep_n consecutive quiet samples after maximum crush; the rebound
 * velocity is the closing velocity there (km/h, negative = moving away),
 * or at the latest sample before separation. Crush and rebound need v0; with
 * v0 unknown (0) they are reported unknown. A non-finite sample repeats the
 * previous one (counted in faults).
 */
#ifndef KIN_H
#define KIN_H

#include <stdint.h>
#include "cs_real.h"
#include "cs_math.h"

#define KIN_BASE_LAG_S 0.010   /* age of the zero level taken at the trigger: 10-20 ms */

typedef struct {
    cs_real onset_g;     /* quiet while p*e <= onset_g */
    cs_real trigger_g;   /* trigger when p*e > trigger_g ... */
    uint32_t trigger_n;  /* ... for this many consecutive samples (>= 1) */
    uint32_t sep_n;      /* quiet samples after max crush = separation (>= 1) */
    uint32_t max_pre_n;  /* longest pre-trigger non-quiet run integrated */
    cs_real v0_ms;       /* impact speed, m/s (> 0); 0 = unknown */
    cs_real learn_g;     /* zero level learnt from |a - base| <= learn_g; 0 = off */
    cs_real base_s;      /* its averaging time, s */
} kin_config_t;

/* Per pulse direction, before the trigger. */
typedef struct {
    uint32_t quiet;      /* index of the last quiet sample */
    uint32_t above;      /* consecutive samples beyond the trigger level */
    cs_real sv, sx;      /* unscaled sums of the raw a since quiet */
    cs_real peak;        /* largest raw p*a since quiet, and its sample */
    uint32_t peak_i;
} kin_track_t;

enum { KIN_ARMED = 0, KIN_EVENT = 1 };
enum { KIN_ORIGIN_ONSET = 0, KIN_ORIGIN_CONTACT = 1 };
enum { KIN_CT_NONE = 0, KIN_CT_PENDING, KIN_CT_LIVE };

typedef struct {
    int triggered;          /* 1 once the trigger fired */
    int pol;                /* pulse direction p: -1 (frontal, a < 0) or +1 */
    int origin;             /* KIN_ORIGIN_*: what onset_index is */
    cs_real origin_lag_s;   /* contact came this long after onset_index (0 for the onset) */
    uint32_t onset_index;   /* origin sample: t = 0 (0-based since kin_init) */
    uint32_t trigger_index; /* sample at which the trigger fired */
    cs_real trigger_s;      /* trigger time after onset */
    cs_real t_s;            /* time of the latest sample after onset */
    cs_real dv_ms;          /* velocity change since onset, J211 sign */
    cs_real delta_v_kmh;    /* |dv| at separation (or now), km/h */
    cs_real dx_m;           /* displacement change since onset, J211 sign */
    cs_real peak_g;         /* largest p*e seen, signed (frontal: most negative) */
    cs_real base_g;         /* the zero level removed (frozen at the trigger) */
    cs_real t_peak_s;
    int crush_known;        /* 0 when v0 is unknown: crush, rebound invalid */
    cs_real crush_m;        /* crush now */
    cs_real max_crush_m;    /* maximum dynamic crush so far */
    cs_real t_max_crush_s;  /* its time (closing velocity = 0) */
    int crush_done;         /* 1 once the closing velocity crossed zero */
    int separated;          /* 1 once separation was seen */
    cs_real t_sep_s;        /* time of separation */
    cs_real rebound_kmh;    /* closing velocity at separation (or now), km/h */
} kin_result_t;

typedef struct {
    kin_config_t cfg;
    cs_real kv, kx, dt;     /* sum -> m/s, sum -> m, sample step */
    uint32_t n;             /* samples seen (index of the next sample) */
    cs_real a_prev;         /* previous input (repeated for a non-finite one) */
    cs_real base, alpha;    /* zero level (frozen in event), its update weight */
    uint32_t learn_m, learn_n;  /* samples learnt (until learn_n), base_s * fs */
    cs_real base_a, base_b; /* snapshots of base, one and two lags old */
    uint32_t snap_left, snap_n; /* samples to the next snapshot, lag in samples */
    int state;              /* KIN_ARMED / KIN_EVENT */
    kin_track_t tr[2];      /* [0]: p = -1, [1]: p = +1 */
    cs_real quiet_g;        /* kin_step's quiet level: onset_g, or -1 while a
                             * contact track runs (every sample takes the full path) */
    kin_track_t ct;         /* the contact track: quiet = its origin sample */
    int ct_state;           /* KIN_CT_* */
    uint32_t ct_at;         /* pending: the origin sample to start at */
    cs_real ct_lag;         /* contact came this long after it */
    cs_real sv, sx;         /* in event: unscaled sums since onset */
    cs_real p, ppeak;       /* pulse direction, largest p*a */
    cs_real close_prev;     /* closing velocity at the previous sample */
    uint32_t quiet_run;     /* in event: consecutive quiet samples */
    cs_real close_run;      /* closing velocity, dv and time at its start */
    cs_real dv_run, t_run;
    uint32_t faults;        /* non-finite samples */
    kin_result_t r;
} kin_t;

/* Defaults above for sampling rate fs_hz and impact speed v0_ms (0 = unknown). */
void kin_config_default(kin_config_t *c, double fs_hz, cs_real v0_ms);

/* Arm at sample 0 (zero level 0, learning). Returns 0, or -1 for a bad
 * config (levels not 0 <= onset_g < trigger_g, counts 0, v0 < 0,
 * learn_g < 0, base_s <= 0 with learning on, fs_hz <= 0). */
int kin_init(kin_t *k, const kin_config_t *c, double fs_hz);

/* One sample. Returns KIN_ARMED or KIN_EVENT (the tick that triggers
 * already returns KIN_EVENT; kin_t.r.triggered tells the first). Inline:
 * the usual armed tick (a quiet sample) and the event ticks are done here,
 * the others (trigger search, faults) in kin.c. */
static inline int kin_step(kin_t *k, cs_real a_g);

/* The results so far (valid once r.triggered). */
const kin_result_t *kin_result(const kin_t *k);

/* Back to armed, keeping the sample count (the next event starts afresh). */
void kin_rearm(kin_t *k);

/* The contact switch closed: first contact lies lag_s (0 <= lag_s < one
 * sample) after sample `at` of this stream (at >= the next sample's index).
 * Armed only, and only the first closure until the track ends (a trigger,
 * or max_pre_n samples without one). */
void kin_contact(kin_t *k, uint32_t at, cs_real lag_s);

/* Armed: the zero level starts again from `level` (learning restarts),
 * the input having stood at it: the logger seeds it from the first sample
 * when that lies beyond learn_g (an offset the level could never learn). */
void kin_seed(kin_t *k, cs_real level);

/* Armed, could one of the next two samples fire the trigger (a track's run
 * beyond the trigger level that near trigger_n)? A caller that processes
 * two samples in a tick does so only when not, so that the trigger's work
 * is the only extra in its tick. With trigger_n 1 or 2 any pair could: 0
 * (the caller's budget then carries it). */
static inline int kin_trigger_near(const kin_t *k)
{
    const uint32_t n = k->cfg.trigger_n;
    return k->state == KIN_ARMED && n > 2u && (k->tr[0].above + 2u >= n || k->tr[1].above + 2u >= n);
}

/* m samples that will never come (a gap the logger could not fill): the
 * sample count, and so every later index and time, moves on by m. */
static inline void kin_skip(kin_t *k, uint32_t m) { k->n += m; }

/* Maximum crush counted from contact rather than from the origin sample. */
static inline cs_real kin_crush_from_contact(const kin_result_t *r, cs_real v0_ms)
{
    return r->max_crush_m - v0_ms * r->origin_lag_s;
}

/* ---- inline implementation ----------------------------------------------- */

#define KIN_KMH_PER_MS ((cs_real)CS_KMH_PER_MS)

int kin_step_full(kin_t *k, cs_real a_g);   /* any sample (kin.c) */
void kin_separation(kin_t *k, cs_real t, cs_real dv, cs_real close, int quiet);   /* kin.c */

/* In event: the sums with sample a (previous ap, zero level b). */
static inline void kin_sums(kin_t *k, cs_real ap, cs_real a, cs_real b)
{
    cs_real sv = k->sv + ((ap + a) - (b + b));
    k->sx += k->sv + sv;
    k->sv = sv;
}

/* After the trigger: results of sample n from the sums (already including
 * n). Straight-line while the vehicle closes in: the worst-case tick. */
static inline void kin_update(kin_t *k, uint32_t n, cs_real a)
{
    kin_result_t *r = &k->r;
    const cs_real p = k->p, v0 = k->cfg.v0_ms;
    const cs_real t = (cs_real)(n - r->onset_index) * k->dt;
    const cs_real dv = k->sv * k->kv, dx = k->sx * k->kx;
    const cs_real pa = p * a;
    r->t_s = t;
    r->dv_ms = dv;
    r->dx_m = dx;
    if (pa > k->ppeak) {
        k->ppeak = pa;
        r->peak_g = a;
        r->t_peak_s = t;
    }
    if (!r->crush_known) {
        if (!r->separated)
            kin_separation(k, t, dv, 0, pa <= k->cfg.onset_g);
        return;
    }
    const cs_real close = v0 - p * dv, crush = v0 * t - p * dx;
    r->crush_m = crush;
    if (crush > r->max_crush_m) {       /* still (or again) compressing */
        r->max_crush_m = crush;
        r->t_max_crush_s = t;
        r->crush_done = 0;
    }
    if (!r->crush_done) {
        if (close <= 0) {
            /* closing velocity zero between the two samples */
            cs_real cp = k->close_prev;
            if (cp > 0)
                r->t_max_crush_s = t - k->dt + k->dt * (cp / (cp - close));
            r->crush_done = 1;
        }
        k->close_prev = close;
        if (!r->separated) {
            r->delta_v_kmh = cs_fabs(dv) * KIN_KMH_PER_MS;
            r->rebound_kmh = close * KIN_KMH_PER_MS;
        }
        return;
    }
    k->close_prev = close;
    if (!r->separated)
        kin_separation(k, t, dv, close, pa <= k->cfg.onset_g);
}


/* Armed: learn the zero level from e = a - base (|e| = ae), and take the
 * snapshots. */
static inline void kin_learn(kin_t *k, cs_real b, cs_real e, cs_real ae)
{
    if (ae <= k->cfg.learn_g) {
        /* running mean for the first learn_n samples, then exponential */
        if (k->learn_m < k->learn_n)
            k->alpha = (cs_real)1 / (cs_real)++k->learn_m;
        k->base = b + e * k->alpha;
    }
    if (--k->snap_left == 0) {
        k->base_b = k->base_a;
        k->base_a = k->base;
        k->snap_left = k->snap_n;
    }
}

static inline int kin_step(kin_t *k, cs_real a)
{
    if (k->state == KIN_ARMED) {
        cs_real b = k->base, e = a - b, ae = cs_fabs(e);
        if (ae <= k->quiet_g) {   /* quiet both ways (so finite): the usual tick */
            uint32_t n = k->n++;
            k->a_prev = a;
            kin_learn(k, b, e, ae);
            k->tr[0].quiet = k->tr[1].quiet = n;
            return KIN_ARMED;
        }
    } else if (cs_finite(a)) {   /* in event: every tick of the pulse */
        cs_real ap = k->a_prev, b = k->base;
        uint32_t n = k->n++;
        k->a_prev = a;
        kin_sums(k, ap, a, b);
        kin_update(k, n, a - b);
        return KIN_EVENT;
    }
    return kin_step_full(k, a);
}

#endif
