/* pulse.c - a recording prepared for calibration (see pulse.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cs_real.h"
#include "standards/j211.h"
#include "fit/pulse.h"

#define PRE_MIN_S 0.005     /* pre-impact record needed to estimate the zero */
#define PRE_GUARD_S 0.005   /* the phaseless filter spreads the onset this far back */
#define END_SHARE 0.05      /* pulse over when the deceleration < 5% of peak */
#define END_MARGIN_S 0.020  /* default window: pulse end + 20 ms */

void pulse_free(pulse_t *p)
{
    free(p->a_ms2);
    free(p->v_ms);
    free(p->x_m);
    free(p->a_g);
    memset(p, 0, sizeof *p);
}

static int alloc(pulse_t *p, size_t n)
{
    p->a_ms2 = malloc(sizeof(double) * n);
    p->v_ms = malloc(sizeof(double) * n);
    p->x_m = malloc(sizeof(double) * n);
    p->a_g = malloc(sizeof(double) * n);
    return p->a_ms2 && p->v_ms && p->x_m && p->a_g ? 0 : -1;
}

static void integrate(pulse_t *p)
{
    double h = p->dt_s;
    p->v_ms[0] = p->v0_ms;
    p->x_m[0] = 0;
    for (size_t i = 0; i < p->n; i++) p->a_g[i] = p->a_ms2[i] / CS_G;
    for (size_t i = 1; i < p->n; i++) {
        p->v_ms[i] = p->v_ms[i - 1] + 0.5 * h * (p->a_ms2[i - 1] + p->a_ms2[i]);
        p->x_m[i] = p->x_m[i - 1] + 0.5 * h * (p->v_ms[i - 1] + p->v_ms[i]);
    }
}

/* Peak, maximum crush, end of pulse, rebound and N_eff over p->n samples. */
static void figures(pulse_t *p)
{
    size_t n = p->n, imc = n, isep = n;
    double peak = 0;
    for (size_t i = 0; i < n; i++) peak = fmax(peak, fabs(p->a_ms2[i]));
    for (size_t i = 1; i < n && imc == n; i++)
        if (p->v_ms[i] <= 0) imc = p->x_m[i] >= p->x_m[i - 1] ? i : i - 1;
    if (imc < n)
        for (size_t i = imc; i < n && isep == n; i++)
            if (p->a_ms2[i] > -END_SHARE * peak) isep = i;
    p->peak_g = peak / CS_G;
    p->t_end_s = (double)(n - 1) * p->dt_s;
    if (imc < n) {
        p->max_crush_m = p->x_m[imc];
        p->t_max_crush_s = (double)imc * p->dt_s;
    } else { /* still moving forward at the end: the deepest point so far */
        p->max_crush_m = p->x_m[n - 1];
        p->t_max_crush_s = p->t_end_s;
    }
    p->t_sep_s = isep < n ? (double)isep * p->dt_s : p->t_end_s;
    p->rebound_ms = p->v_ms[isep < n ? isep : n - 1];
    double bw_hz = p->cfc / 0.6;
    p->n_eff = fmin((double)n, (double)n * 2 * bw_hz * p->dt_s);
}

int pulse_from_accel(pulse_t *p, const double *a_ms2, size_t n, double dt_s, double v0_ms,
                     double mass_kg, int cfc, char *err, size_t errlen)
{
    memset(p, 0, sizeof *p);
    if (n < 10 || !(dt_s > 0)) {
        snprintf(err, errlen, "pulse: need at least 10 samples at a positive interval");
        return -1;
    }
    if (alloc(p, n)) {
        pulse_free(p);
        snprintf(err, errlen, "pulse: out of memory");
        return -1;
    }
    p->n = n;
    p->dt_s = dt_s;
    p->v0_ms = v0_ms;
    p->mass_kg = mass_kg;
    p->cfc = cfc > 0 ? cfc : 60;
    memcpy(p->a_ms2, a_ms2, sizeof(double) * n);
    integrate(p);
    figures(p);
    return 0;
}

int pulse_prepare(pulse_t *p, const record_t *r, const pulse_opts_t *o, char *err, size_t errlen)
{
    static const pulse_opts_t none = {0};
    if (!o) o = &none;
    memset(p, 0, sizeof *p);
    int ch = o->channel;
    int cfc = o->cfc > 0 ? o->cfc : 60;
    double v0_kmh = o->v0_given || o->v0_kmh > 0 ? o->v0_kmh : r->v0_kmh;
    if (ch < REC_AX || ch > REC_AZ || !r->ch[ch]) {
        snprintf(err, errlen, "no acceleration channel %c", "xyz"[ch < 0 || ch > 2 ? 0 : ch]);
        return -1;
    }
    if (o->v0_given ? !(v0_kmh >= 0) : !(v0_kmh > 0)) {
        snprintf(err, errlen, "impact speed unknown (give --v0 KMH)");
        return -1;
    }
    if (!(r->dt_s > 0) || r->n == 0) {
        snprintf(err, errlen, "no samples");
        return -1;
    }
    double fs = 1 / r->dt_s;
    if (fs < 10.0 * cfc) {
        snprintf(err, errlen, "sampling rate %.0f Hz is below 10 x CFC %d", fs, cfc);
        return -1;
    }
    size_t i0 = record_index(r, 0.0);
    if (i0 + 10 > r->n) {
        snprintf(err, errlen, "fewer than 10 samples at t >= 0");
        return -1;
    }
    const double *a = r->ch[ch];
    double zero = 0;
    if ((double)i0 * r->dt_s >= PRE_MIN_S) {
        for (size_t i = 0; i < i0; i++) zero += a[i];
        zero /= (double)i0;
    }
    double *y = malloc(sizeof(double) * r->n);
    if (!y) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (size_t i = 0; i < r->n; i++) y[i] = (a[i] - zero) * CS_G;
    if (j211_filter(y, y, r->n, fs, cfc, J211_SAE)) {
        free(y);
        snprintf(err, errlen, "CFC %d filter failed", cfc);
        return -1;
    }
    double noise = 0;
    size_t guard = (size_t)(PRE_GUARD_S / r->dt_s), npre = i0 > guard ? i0 - guard : 0;
    if ((double)npre * r->dt_s >= PRE_MIN_S) {
        for (size_t i = 0; i < npre; i++) noise += y[i] * y[i];
        noise = sqrt(noise / (double)npre) / CS_G;
    }
    char e2[64];
    int rc = pulse_from_accel(p, y + i0, r->n - i0, r->dt_s, v0_kmh / CS_KMH_PER_MS,
                              o->mass_kg > 0 ? o->mass_kg : r->mass_kg, cfc, e2, sizeof e2);
    free(y);
    if (rc) {
        snprintf(err, errlen, "%s", e2);
        return -1;
    }
    /* Cut the window: t_end given, or the end of the pulse plus a margin. */
    double t_end = o->t_end_s > 0 ? o->t_end_s
                 : p->t_sep_s < p->t_end_s ? p->t_sep_s + END_MARGIN_S : p->t_end_s;
    size_t nw = (size_t)floor(t_end / p->dt_s + 1e-9) + 1;
    if (nw < 10) {
        snprintf(err, errlen, "window 0..%g s holds fewer than 10 samples", t_end);
        pulse_free(p);
        return -1;
    }
    if (nw < p->n) {
        p->n = nw;
        figures(p);
    }
    p->zero_g = zero;
    p->noise_g = noise;
    snprintf(p->name, sizeof p->name, "%s", r->name);
    return 0;
}
