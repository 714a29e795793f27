/* kin.c - impact onset, delta-V, displacement and crush (see kin.h). */
#include "kin.h"
#include "cs_math.h"

#define KMH_PER_MS ((cs_real)3.6)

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
}

static void track_restart(kin_track_t *t, uint32_t n)
{
    t->quiet = n;
    t->run = 0;
    t->sv = t->sx = 0;
    t->peak = 0;
    t->peak_i = n;
}

void kin_rearm(kin_t *k)
{
    static const kin_result_t none;
    uint32_t last = k->n - 1;   /* the latest sample counts as quiet */
    for (int j = 0; j < 2; j++) {
        track_restart(&k->tr[j], last);
        k->tr[j].above = 0;
    }
    k->state = KIN_ARMED;
    k->sv = k->sx = 0;
    k->close_prev = k->cfg.v0_ms;
    k->quiet_run = 0;
    k->close_run = k->dv_run = k->t_run = 0;
    k->grew = 0;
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
    double dt = 1.0 / fs_hz;
    k->cfg = *c;
    k->dt = (cs_real)dt;
    k->kv = (cs_real)(CS_G * dt / 2.0);          /* sum of (a[i-1] + a[i]) in g -> m/s */
    k->kx = (cs_real)(CS_G * dt * dt / 4.0);     /* sum of (sv[i-1] + sv[i]) -> m */
    k->n = 0;
    k->a_prev = 0;
    k->faults = 0;
    kin_rearm(k);   /* sample -1 (before the first) is the first quiet one */
    return 0;
}

/* Before the trigger: both pulse directions, O(1). Returns 1 on trigger. */
static int armed(kin_t *k, uint32_t n, cs_real ap, cs_real a)
{
    const kin_config_t *c = &k->cfg;
    for (int j = 0; j < 2; j++) {
        kin_track_t *t = &k->tr[j];
        cs_real pa = j ? a : -a;
        if (pa <= c->onset_g || t->run >= c->max_pre_n) {
            track_restart(t, n);
        } else {
            cs_real sv = t->sv + (ap + a);
            t->sx += t->sv + sv;
            t->sv = sv;
            t->run++;
            if (pa > t->peak) {
                t->peak = pa;
                t->peak_i = n;
            }
        }
        if (pa > c->trigger_g) {
            if (++t->above >= c->trigger_n) {
                kin_result_t *r = &k->r;
                r->triggered = 1;
                r->pol = j ? 1 : -1;
                r->onset_index = t->quiet;
                r->trigger_index = n;
                r->trigger_s = (cs_real)(n - t->quiet) * k->dt;
                r->peak_g = j ? t->peak : -t->peak;
                r->t_peak_s = (cs_real)(t->peak_i - t->quiet) * k->dt;
                r->crush_known = c->v0_ms > 0;
                k->sv = t->sv;
                k->sx = t->sx;
                k->state = KIN_EVENT;
                return 1;
            }
        } else {
            t->above = 0;
        }
    }
    return 0;
}

/* After the trigger: results of sample n from the sums (already including n). */
static void update(kin_t *k, uint32_t n, cs_real a)
{
    const kin_config_t *c = &k->cfg;
    kin_result_t *r = &k->r;
    cs_real p = (cs_real)r->pol;
    cs_real t = (cs_real)(n - r->onset_index) * k->dt;
    cs_real dv = k->sv * k->kv;
    cs_real pa = p * a;
    r->t_s = t;
    r->dv_ms = dv;
    r->dx_m = k->sx * k->kx;
    if (pa > p * r->peak_g) {
        r->peak_g = a;
        r->t_peak_s = t;
    }
    int quiet = pa <= c->onset_g;
    cs_real close = 0;
    if (r->crush_known) {
        close = c->v0_ms - p * dv;
        r->crush_m = c->v0_ms * t - p * r->dx_m;
        if (r->crush_m > r->max_crush_m) {
            r->max_crush_m = r->crush_m;
            r->t_max_crush_s = t;
            k->grew = 1;
        }
        if (k->close_prev > 0 && close <= 0 && k->grew) {
            /* closing velocity zero between the two samples */
            r->t_max_crush_s = t - k->dt + k->dt * (k->close_prev / (k->close_prev - close));
            r->crush_done = 1;
            k->grew = 0;
        }
        k->close_prev = close;
        quiet = quiet && r->crush_done;   /* separation only after max crush */
    }
    if (!r->separated) {
        if (quiet) {
            if (k->quiet_run++ == 0) {
                k->close_run = close;
                k->dv_run = dv;
                k->t_run = t;
            }
            if (k->quiet_run >= c->sep_n) {
                r->separated = 1;
                r->t_sep_s = k->t_run;
                dv = k->dv_run;
                close = k->close_run;
            }
        } else {
            k->quiet_run = 0;
        }
        r->delta_v_kmh = (dv < 0 ? -dv : dv) * KMH_PER_MS;
        r->rebound_kmh = r->crush_known ? close * KMH_PER_MS : (cs_real)0;
    }
}

int kin_step(kin_t *k, cs_real a)
{
    if (!cs_finite(a)) {
        a = k->a_prev;
        k->faults++;
    }
    uint32_t n = k->n++;
    cs_real ap = k->a_prev;
    k->a_prev = a;
    if (k->state == KIN_ARMED) {
        if (!armed(k, n, ap, a))
            return KIN_ARMED;
    } else {
        cs_real sv = k->sv + (ap + a);
        k->sx += k->sv + sv;
        k->sv = sv;
    }
    update(k, n, a);
    return KIN_EVENT;
}

const kin_result_t *kin_result(const kin_t *k)
{
    return &k->r;
}
