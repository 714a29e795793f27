/* kin.c - impact onset, delta-V, displacement and crush (see kin.h). */
#include "kin.h"


static uint32_t samples(double fs_hz, double s)
{
    double n = fs_hz * s + 0.5;
    return n < 1.0 ? 1u : (uint32_t)n;
}

void kin_config_default(kin_config_t *c, double fs_hz, cs_real v0_ms)
{
    c->onset_g = (cs_real)0.2;
    c->trigger_g = (cs_real)3.0;
    c->trigger_n = samples(fs_hz, 0.0005);
    c->sep_n = samples(fs_hz, 0.005);
    c->max_pre_n = samples(fs_hz, 0.1);
    c->v0_ms = v0_ms;
    c->learn_g = (cs_real)1.0;
    c->base_s = (cs_real)1.0;
}

static inline void track_restart(kin_track_t *t, uint32_t n)
{
    t->quiet = n;
    t->above = 0;
    t->sv = t->sx = 0;
    t->peak = 0;
}

void kin_rearm(kin_t *k)
{
    static const kin_result_t none;
    uint32_t last = k->n - 1;   /* the latest sample counts as quiet */
    for (int j = 0; j < 2; j++) {
        track_restart(&k->tr[j], last);
        k->tr[j].peak_i = last;
    }
    k->state = KIN_ARMED;
    k->ct_state = KIN_CT_NONE;
    k->quiet_g = k->cfg.onset_g;
    k->sv = k->sx = 0;
    k->close_prev = k->cfg.v0_ms;
    k->quiet_run = 0;
    k->close_run = k->dv_run = k->t_run = 0;
    k->r = none;
}

int kin_init(kin_t *k, const kin_config_t *c, double fs_hz)
{
    if (!(fs_hz > 0.0) || !(fs_hz < 1e9))
        return -1;
    if (!(c->onset_g >= 0) || !(c->trigger_g > c->onset_g) || !cs_finite(c->trigger_g))
        return -1;
    if (c->trigger_n < 1 || c->sep_n < 1 || c->max_pre_n < 1)
        return -1;
    if (!(c->v0_ms >= 0) || !cs_finite(c->v0_ms))
        return -1;
    if (!(c->learn_g >= 0) || (c->learn_g > 0 && !(c->base_s > 0 && c->base_s * fs_hz < 4e9)))
        return -1;
    double dt = 1.0 / fs_hz;
    k->cfg = *c;
    k->dt = (cs_real)dt;
    k->kv = (cs_real)(CS_G * dt / 2.0);          /* sum of (a[i-1] + a[i]) in g -> m/s */
    k->kx = (cs_real)(CS_G * dt * dt / 4.0);     /* sum of (sv[i-1] + sv[i]) -> m */
    k->n = 0;
    k->a_prev = 0;
    k->base = k->base_a = k->base_b = 0;
    k->alpha = 1;
    k->learn_m = 0;
    k->learn_n = c->learn_g > 0 ? samples(fs_hz, (double)c->base_s) : 1;
    k->snap_n = k->snap_left = samples(fs_hz, KIN_BASE_LAG_S);
    k->faults = 0;
    kin_rearm(k);   /* sample -1 (before the first) is the first quiet one */
    return 0;
}

void kin_seed(kin_t *k, cs_real level)
{
    if (k->state != KIN_ARMED) return;
    k->base = k->base_a = k->base_b = level;
    k->a_prev = level;
    k->alpha = 1;
    k->learn_m = 0;
}

void kin_contact(kin_t *k, uint32_t at, cs_real lag_s)
{
    if (k->state != KIN_ARMED || k->ct_state != KIN_CT_NONE) return;
    k->ct_state = KIN_CT_PENDING;
    k->ct_at = at;
    k->ct_lag = lag_s;
    k->quiet_g = -1;
}

static void contact_end(kin_t *k)
{
    k->ct_state = KIN_CT_NONE;
    k->quiet_g = k->cfg.onset_g;
}

/* The contact track over sample n: from its origin on, the sums of the raw
 * a (as a direction's track, but never restarted by a quiet sample). */
static void contact_step(kin_t *k, uint32_t n, cs_real ap, cs_real a)
{
    kin_track_t *t = &k->ct;
    if (k->ct_state == KIN_CT_PENDING) {
        if ((int32_t)(n - k->ct_at) < 0) return;
        k->ct_state = KIN_CT_LIVE;
        t->quiet = n;
        t->sv = t->sx = 0;
        return;
    }
    uint32_t run = n - t->quiet;
    if (run > k->cfg.max_pre_n) {   /* no trigger this long after contact: not this impact's */
        contact_end(k);
        return;
    }
    cs_real sv = t->sv + (ap + a);   /* from 0 at the origin: the trapezoid sums of kin.h */
    t->sx += t->sv + sv;
    t->sv = sv;
}

/* Before the trigger: both pulse directions, O(1). The quiet test is on the
 * offset-removed e; the sums and the peak are of the raw a, and the trigger
 * takes the zero level out of them exactly (for a constant b over j
 * samples: sv -= 2 j b, sx -= 2 j^2 b). A quiet sample only notes its index;
 * the sums restart at the first non-quiet sample after it. Returns 1 on
 * trigger. */
static int armed(kin_t *k, uint32_t n, cs_real ap, cs_real a, cs_real e)
{
    const kin_config_t *c = &k->cfg;
    for (int j = 0; j < 2; j++) {
        kin_track_t *t = &k->tr[j];
        cs_real pe = j ? e : -e, pa = j ? a : -a;
        if (pe <= c->onset_g) {
            t->quiet = n;
            continue;
        }
        /* n - quiet - 1 earlier non-quiet samples; too many: start afresh */
        uint32_t run = n - t->quiet;
        if (run > c->max_pre_n) {
            track_restart(t, n);
            continue;
        }
        if (run == 1) {   /* first sample out of the quiet band */
            t->sv = ap + a;
            t->sx = t->sv;
            t->peak = pa;
            t->peak_i = n;
            t->above = 0;
        } else {
            cs_real sv = t->sv + (ap + a);
            t->sx += t->sv + sv;
            t->sv = sv;
            if (pa > t->peak) {
                t->peak = pa;
                t->peak_i = n;
            }
        }
        if (!(pe > c->trigger_g)) {
            t->above = 0;
        } else if (++t->above >= c->trigger_n) {
            /* the origin: the contact switch's, else this direction's last
             * quiet sample */
            const kin_track_t *o = t;
            kin_result_t *r = &k->r;
            if (k->ct_state == KIN_CT_LIVE) {
                o = &k->ct;
                r->origin = KIN_ORIGIN_CONTACT;
                r->origin_lag_s = k->ct_lag;
            }
            contact_end(k);
            cs_real b = k->base_b, jr = (cs_real)(n - o->quiet);
            k->base = b;   /* frozen for the event */
            r->triggered = 1;
            r->pol = j ? 1 : -1;
            k->p = (cs_real)r->pol;
            r->onset_index = o->quiet;
            r->trigger_index = n;
            r->trigger_s = jr * k->dt;
            k->ppeak = t->peak - k->p * b;
            r->peak_g = k->p * k->ppeak;
            r->t_peak_s = (cs_real)(t->peak_i - o->quiet) * k->dt;
            r->crush_known = c->v0_ms > 0;
            r->base_g = b;
            k->sv = o->sv - (jr + jr) * b;
            k->sx = o->sx - (jr + jr) * jr * b;
            k->state = KIN_EVENT;
            return 1;
        }
    }
    return 0;
}

/* Separation: the first of sep_n consecutive quiet samples (after maximum
 * crush where crush is known); delta-V and rebound are taken there. */
void kin_separation(kin_t *k, cs_real t, cs_real dv, cs_real close, int quiet)
{
    kin_result_t *r = &k->r;
    if (!quiet) {
        k->quiet_run = 0;
    } else if (k->quiet_run++ == 0) {
        k->close_run = close;
        k->dv_run = dv;
        k->t_run = t;
    } else if (k->quiet_run >= k->cfg.sep_n) {
        r->separated = 1;
        r->t_sep_s = k->t_run;
        dv = k->dv_run;
        close = k->close_run;
    }
    r->delta_v_kmh = cs_fabs(dv) * KIN_KMH_PER_MS;
    r->rebound_kmh = r->crush_known ? close * KIN_KMH_PER_MS : (cs_real)0;
}

int kin_step_full(kin_t *k, cs_real a)
{
    if (!cs_finite(a)) {
        a = k->a_prev;
        k->faults++;
    }
    cs_real ap = k->a_prev;
    k->a_prev = a;
    uint32_t n = k->n++;
    cs_real b = k->base;
    if (k->state == KIN_ARMED) {
        cs_real e = a - b, ae = cs_fabs(e);
        kin_learn(k, b, e, ae);
        if (k->ct_state) contact_step(k, n, ap, a);
        if (ae <= k->cfg.onset_g) {   /* quiet both ways */
            k->tr[0].quiet = k->tr[1].quiet = n;
            return KIN_ARMED;
        }
        if (!armed(k, n, ap, a, e))
            return KIN_ARMED;
    } else {
        kin_sums(k, ap, a, b);
    }
    kin_update(k, n, a - k->base);
    return KIN_EVENT;
}

const kin_result_t *kin_result(const kin_t *k)
{
    return &k->r;
}
