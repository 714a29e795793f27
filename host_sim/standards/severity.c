/* severity.c - the standard crash-severity figures (see severity.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "asi.h"
#include "standards/butter.h"
#include "cs_real.h"
#include "standards/criteria.h"
#include "standards/flail.h"
#include "standards/j211.h"
#include "standards/severity.h"


static const sev_fig_t unknown_fig = {NAN, "not computed"};

static sev_fig_t known(double v) { return (sev_fig_t){v, NULL}; }
static sev_fig_t unknown(const char *why) { return (sev_fig_t){NAN, why}; }

void sev_opts_default(sev_opts_t *o)
{
    o->asi_method = 1998;
    o->v0_kmh = 0.0;
    o->no_zero = 0;
}

/* Filtered copies of the channels the figures need, in one block (one
 * allocation: also spares a caller that loops over records the heap's
 * give-back and page-in of many small blocks). */
typedef struct {
    double *block;
    double *a180[3], *yaw180, *ax60, *tmp, *crush;   /* tmp: scratch, then |a| (PHD), then dv */
} chans_t;

static int chans_alloc(chans_t *c, size_t n, int axes, int yaw)
{
    memset(c, 0, sizeof *c);
    size_t k = (size_t)axes + (yaw ? 1u : 0u) + 3u;
    if (n > (size_t)-1 / sizeof(double) / k) return -1;
    double *p = c->block = malloc(k * n * sizeof(double));
    if (!p) return -1;
    for (int i = 0; i < axes; i++, p += n) c->a180[i] = p;
    if (yaw) { c->yaw180 = p; p += n; }
    c->ax60 = p; p += n;
    c->tmp = p; p += n;
    c->crush = p;
    return 0;
}

static void chans_free(chans_t *c) { free(c->block); }

/* EN 1317-1:1998: 50 ms moving means through the logger's own window. */
static void asi_1998(sev_result_t *s, chans_t *c, const record_t *r, int axes, double *series)
{
    double fs = 1.0 / r->dt_s;
    asi_t *w = malloc(sizeof *w);
    if (!w || asi_init(w, fs) != 0) {
        free(w);
        snprintf(s->note[0], sizeof s->note[0],
                 "the 50 ms window of firmware/asi.h holds at most %d Hz (this record: %.0f Hz); "
                 "use --asi-method 2010", (int)CS_MAX_RATE_HZ, fs);
        s->asi = s->asi_time_s = s->asi_end_s = unknown(s->note[0]);
        return;
    }
    for (size_t i = 0; i < r->n; i++) {
        cs_real a[CS_AXES] = {0, 0, 0};
        for (int k = 0; k < axes; k++) a[k] = (cs_real)c->a180[k][i];
        asi_step(w, a);
        if (series) series[i] = (double)asi_now(w);
    }
    s->asi_clamped = w->clamped;
    s->asi = known((double)asi_max(w));
    s->asi_time_s = known(r->t0_s + asi_max_start_s(w));
    s->asi_end_s = known(r->t0_s + asi_max_end_s(w));
    free(w);
}

/* EN 1317-1:2010: 4-pole phaseless 13 Hz Butterworth, then the maximum. */
static int asi_2010(sev_result_t *s, chans_t *c, const record_t *r, int axes, double *series)
{
    static const double lim[3] = {ASI_LIMIT_X_G, ASI_LIMIT_Y_G, ASI_LIMIT_Z_G};
    double fs = 1.0 / r->dt_s, best = -1.0;
    size_t at = 0;
    double *b[3] = {NULL, NULL, NULL};
    for (int k = 0; k < axes; k++) {
        b[k] = malloc(r->n * sizeof *b[k]);
        if (!b[k] || butter_phaseless(b[k], c->a180[k], r->n, fs, BUTTER_ASI_HZ) != 0) {
            for (int j = 0; j <= k; j++) free(b[j]);
            return -1;
        }
    }
    for (size_t i = 0; i < r->n; i++) {
        double q = 0.0;
        for (int k = 0; k < axes; k++) q += (b[k][i] / lim[k]) * (b[k][i] / lim[k]);
        if (q > best) { best = q; at = i; }
        if (series) series[i] = sqrt(q);
    }
    for (int k = 0; k < axes; k++) free(b[k]);
    s->asi = known(sqrt(best));
    s->asi_time_s = known(record_time(r, at));
    s->asi_end_s = unknown("no window in the 2010 method");
    s->asi_filter_hz = BUTTER_ASI_HZ;
    return 0;
}

static void flail_figures(sev_result_t *s, chans_t *c, const record_t *r, size_t i0, int axes)
{
    const double *ay = axes >= 3 ? c->a180[1] : NULL;
    flail_hit_t h;
    size_t at;
    double dt = r->dt_s;

    /* EN 1317-1 THIV/PHD: with the yaw rate when measured */
    if (flail_fly(&h, c->a180[0], ay, c->yaw180, r->n, dt, i0, FLAIL_DX_M, FLAIL_DY_M)) {
        s->thiv_kmh = known(h.v_ms * CS_KMH_PER_MS);
        s->thiv_time_s = known(h.t_s + record_time(r, i0));
        for (size_t i = 0; i < r->n; i++) {
            double y = ay ? ay[i] : 0.0;
            c->tmp[i] = sqrt(c->a180[0][i] * c->a180[0][i] + y * y);
        }
        double phd = flail_max_mean(c->tmp, r->n, h.after, dt, FLAIL_AVG_S, &at);
        s->phd_g = at < r->n ? known(phd) : unknown("the record ends within 10 ms of the head impact");
    } else {
        snprintf(s->note[1], sizeof s->note[1],
                 "the head never reached a surface (0.6 m ahead, 0.3 m aside) within the record: "
                 "it travelled %.3f m, %.3f m", h.x_m, h.y_m);
        s->thiv_kmh = s->thiv_time_s = s->phd_g = unknown(s->note[1]);
    }

    /* NCHRP 350 / MASH OIV/ORA: yaw neglected, components reported */
    if (flail_fly(&h, c->a180[0], ay, NULL, r->n, dt, i0, FLAIL_DX_M, FLAIL_DY_M)) {
        s->oiv_x_ms = known(fabs(h.vx_ms));
        s->oiv_y_ms = known(fabs(h.vy_ms));
        s->oiv_ms = known(fmax(fabs(h.vx_ms), fabs(h.vy_ms)));
        s->oiv_time_s = known(h.t_s + record_time(r, i0));
        double ox = flail_max_mean(c->a180[0], r->n, h.after, dt, FLAIL_AVG_S, &at);
        if (at >= r->n) {
            s->ora_g = s->ora_x_g = s->ora_y_g = unknown("the record ends within 10 ms of the occupant impact");
        } else {
            double oy = ay ? flail_max_mean(ay, r->n, h.after, dt, FLAIL_AVG_S, &at) : 0.0;
            s->ora_x_g = known(fabs(ox));
            s->ora_y_g = known(fabs(oy));
            s->ora_g = known(fmax(fabs(ox), fabs(oy)));
        }
    } else {
        snprintf(s->note[2], sizeof s->note[2],
                 "the occupant never reached the flail-space limit (0.6 m, 0.3 m) within the record: "
                 "it travelled %.3f m, %.3f m", h.x_m, h.y_m);
        s->oiv_ms = s->oiv_x_ms = s->oiv_y_ms = s->oiv_time_s = unknown(s->note[2]);
        s->ora_g = s->ora_x_g = s->ora_y_g = unknown(s->note[2]);
    }
}

static void kinematics(sev_result_t *s, chans_t *c, const record_t *r, size_t i0)
{
    const double *a = c->a180[0], *a60 = c->ax60, dt = r->dt_s;
    double *dv = c->tmp;
    size_t n = r->n;

    /* peak (CFC 60) and velocity change (CFC 180) from t = 0 */
    size_t ip = i0;
    for (size_t i = i0; i < n; i++)
        if (fabs(a60[i]) > fabs(a60[ip])) ip = i;
    s->peak_g = known(a60[ip]);
    s->t_peak_s = known(record_time(r, ip));
    size_t iq = i0;
    for (size_t i = i0; i < n; i++)
        if (fabs(a[i]) > fabs(a[iq])) iq = i;
    s->peak180_g = known(a[iq]);
    s->t_peak180_s = known(record_time(r, iq));
    dv[i0] = 0.0;
    size_t iv = i0;
    for (size_t i = i0 + 1; i < n; i++) {
        dv[i] = dv[i - 1] + CS_G * dt * 0.5 * (a[i - 1] + a[i]);
        if (fabs(dv[i]) > fabs(dv[iv])) iv = i;
    }
    s->pol = dv[iv] > 0.0 ? +1 : -1;
    s->delta_v_kmh = known(fabs(dv[iv]) * CS_KMH_PER_MS);

    if (!(s->v0_kmh > 0.0)) {
        const char *why = "needs the impact speed (EV5 header or --v0 KMH)";
        s->max_crush_m = s->t_max_crush_s = s->rebound_kmh = s->t_sep_s = s->residual_crush_m = unknown(why);
        return;
    }
    /* closing velocity u = v0 - p dv, crush = integral of u */
    double v0 = s->v0_kmh / CS_KMH_PER_MS, p = s->pol, *cr = c->crush;
    cr[i0] = 0.0;
    for (size_t i = i0 + 1; i < n; i++)
        cr[i] = cr[i - 1] + 0.5 * dt * ((v0 - p * dv[i - 1]) + (v0 - p * dv[i]));
    size_t im = n;
    for (size_t i = i0 + 1; i < n && im == n; i++)
        if (v0 - p * dv[i] <= 0.0) im = i;
    if (im == n) {
        s->max_crush_m = s->t_max_crush_s = s->rebound_kmh = s->t_sep_s = s->residual_crush_m =
            unknown("the closing velocity never reached zero within the record (crush still growing)");
        return;
    }
    /* the zero crossing inside the step: u linear from u1 > 0 to u2 <= 0 */
    double u1 = v0 - p * dv[im - 1], u2 = v0 - p * dv[im], tau = dt * u1 / (u1 - u2);
    s->max_crush_m = known(cr[im - 1] + 0.5 * u1 * tau);
    s->t_max_crush_s = known(record_time(r, im - 1) + tau);

    /* separation: contact deceleration (CFC 60) below SEV_SEP_G for
     * SEV_SEP_HOLD_S; the barrier can only push, so that is no contact */
    size_t hold = (size_t)lround(SEV_SEP_HOLD_S / dt), run = 0, is = n;
    if (hold < 1) hold = 1;
    for (size_t i = im; i < n && is == n; i++) {
        run = p * a60[i] < SEV_SEP_G ? run + 1 : 0;
        if (run == hold) is = i + 1 - hold;
    }
    if (is == n) {
        s->rebound_kmh = s->t_sep_s = s->residual_crush_m =
            unknown("the record ends before separation (contact deceleration not yet 10 ms below 0.5 g)");
        return;
    }
    s->t_sep_s = known(record_time(r, is));
    s->rebound_kmh = known(-(v0 - p * dv[is]) * CS_KMH_PER_MS);   /* speed away */
    s->residual_crush_m = known(cr[is]);
}

/* OLC of the vehicle's speed from t = 0 (kinematics leaves dv in tmp). */
static void olc_figure(sev_result_t *s, const chans_t *c, const record_t *r, size_t i0)
{
    if (!(s->v0_kmh > 0.0)) {
        s->olc_g = s->olc_t1_s = s->olc_t2_s = unknown("needs the impact speed (EV5 header or --v0 KMH)");
        return;
    }
    size_t n = r->n - i0;
    double *v = malloc(n * sizeof *v), olc, t1, t2, v0 = s->v0_kmh / CS_KMH_PER_MS;
    int why = 0;
    if (!v) {
        s->olc_g = s->olc_t1_s = s->olc_t2_s = unknown("out of memory");
        return;
    }
    for (size_t k = 0; k < n; k++) v[k] = v0 - s->pol * c->tmp[i0 + k];
    if (olc_compute(v, n, r->dt_s, &olc, &t1, &t2, &why) == 0) {
        s->olc_g = known(olc / CS_G);
        s->olc_t1_s = known(record_time(r, i0) + t1);
        s->olc_t2_s = known(record_time(r, i0) + t2);
    } else {
        s->olc_g = s->olc_t1_s = s->olc_t2_s =
            unknown(why == 1 ? "the record ends before the virtual occupant has flown 65 mm"
                             : "the record ends before the virtual occupant's 235 mm of restraint");
    }
    free(v);
}

/* HIC15, HIC36 (CFC 1000) and the 3 ms clip (CFC 180) on the resultant of
 * the record's acceleration axes: the dummy's head or chest figures when
 * the record is that channel. 0, or -1 out of memory. */
static int dummy_figures(sev_result_t *s, const chans_t *c, const record_t *r, int axes)
{
    size_t n = r->n;
    double fs = 1.0 / r->dt_s, *res = malloc(3 * n * sizeof *res), *f = res ? res + n : NULL, *in = res ? res + 2 * n : NULL;
    if (!res) return -1;
    /* the 3 ms clip: resultant at CFC 180 */
    for (size_t i = 0; i < n; i++) {
        double q = 0.0;
        for (int k = 0; k < axes; k++) q += c->a180[k][i] * c->a180[k][i];
        res[i] = sqrt(q);
    }
    double cum, cont;
    if (clip_compute(res, n, r->dt_s, 0.003, &cum, &cont) == 0) {
        s->clip3ms_g = known(cum);
        s->clip3ms_cont_g = known(cont);
    } else {
        s->clip3ms_g = s->clip3ms_cont_g = unknown("the record is shorter than 3 ms");
    }
    /* HIC: resultant at CFC 1000 */
    if (fs < 10.0 * 1000.0) {
        snprintf(s->note[0], sizeof s->note[0], "needs CFC 1000, which needs at least 10000 Hz (10 x CFC); "
                 "this record: %.6g Hz", fs);
        s->hic15 = s->hic15_t1_s = s->hic15_t2_s = s->hic36 = s->hic36_t1_s = s->hic36_t2_s = unknown(s->note[0]);
        free(res);
        return 0;
    }
    static const int ch[3] = {REC_AX, REC_AY, REC_AZ};
    for (size_t i = 0; i < n; i++) res[i] = 0.0;
    for (int k = 0; k < axes; k++) {
        for (size_t i = 0; i < n; i++) in[i] = r->ch[ch[k]][i] - s->offset[ch[k]];
        if (j211_filter(f, in, n, fs, 1000, J211_SAE) != 0) { free(res); return -1; }
        for (size_t i = 0; i < n; i++) res[i] += f[i] * f[i];
    }
    for (size_t i = 0; i < n; i++) res[i] = sqrt(res[i]);
    const struct { double tmax; sev_fig_t *h, *t1, *t2; } w[2] = {
        {0.015, &s->hic15, &s->hic15_t1_s, &s->hic15_t2_s}, {0.036, &s->hic36, &s->hic36_t1_s, &s->hic36_t2_s}};
    for (int k = 0; k < 2; k++) {
        double h, t1, t2;
        if (hic_compute(res, n, r->dt_s, w[k].tmax, &h, &t1, &t2) != 0) { free(res); return -1; }
        *w[k].h = known(h);
        *w[k].t1 = known(r->t0_s + t1);
        *w[k].t2 = known(r->t0_s + t2);
    }
    free(res);
    return 0;
}

int sev_compute(sev_result_t *s, const record_t *r, const sev_opts_t *o, char *err, size_t errlen)
{
    return sev_compute_curves(s, NULL, r, o, err, errlen);
}

void sev_curves_free(sev_curves_t *cv)
{
    free(cv->block);
    memset(cv, 0, sizeof *cv);
}

/* The curves from the filtered channels, after the figures. */
static void curves_fill(sev_curves_t *cv, const chans_t *c, const sev_result_t *s, const record_t *r, size_t i0)
{
    double v0 = s->v0_kmh / CS_KMH_PER_MS;
    cv->v_known = v0 > 0.0;
    for (size_t i = 0; i < r->n; i++) {
        cv->raw_g[i] = r->ch[REC_AX][i] - s->offset[REC_AX];
        cv->a180_g[i] = c->a180[0][i];
        cv->a60_g[i] = c->ax60[i];
        double dv = i < i0 ? 0.0 : c->tmp[i];   /* kinematics leaves dv in tmp */
        cv->v_kmh[i] = (cv->v_known ? v0 - s->pol * dv : dv) * CS_KMH_PER_MS;
        cv->crush_m[i] = i < i0 || !cv->v_known ? NAN : c->crush[i];
    }
}

int sev_compute_curves(sev_result_t *s, sev_curves_t *cv, const record_t *r, const sev_opts_t *o, char *err,
                       size_t errlen)
{
    if (cv) memset(cv, 0, sizeof *cv);
    sev_fig_t *figs[] = {&s->asi, &s->asi_time_s, &s->asi_end_s, &s->thiv_kmh, &s->thiv_time_s, &s->phd_g,
                         &s->oiv_ms, &s->oiv_x_ms, &s->oiv_y_ms, &s->oiv_time_s, &s->ora_g, &s->ora_x_g,
                         &s->ora_y_g, &s->delta_v_kmh, &s->max_crush_m, &s->t_max_crush_s, &s->rebound_kmh,
                         &s->t_sep_s, &s->residual_crush_m, &s->peak_g, &s->t_peak_s, &s->peak180_g,
                         &s->t_peak180_s, &s->olc_g, &s->olc_t1_s, &s->olc_t2_s, &s->hic15, &s->hic15_t1_s,
                         &s->hic15_t2_s, &s->hic36, &s->hic36_t1_s, &s->hic36_t2_s, &s->clip3ms_g,
                         &s->clip3ms_cont_g};
    const size_t nfigs = sizeof figs / sizeof figs[0];
    memset(s, 0, sizeof *s);
    for (size_t i = 0; i < nfigs; i++) *figs[i] = unknown_fig;
    s->asi_method = o->asi_method;
    s->cfc_asi = s->cfc_flail = s->cfc_kin = 180;
    s->cfc_peak = 60;
    s->cfc_hic = 1000;
    s->v0_kmh = o->v0_kmh > 0.0 ? o->v0_kmh : (r->v0_kmh > 0.0 ? r->v0_kmh : 0.0);

    double fs = 1.0 / r->dt_s;
    if (!(r->dt_s > 0.0) || fs < 10.0 * 180.0) {
        snprintf(err, errlen, "%s: sampling rate %.6g Hz is too low: the standard figures need CFC 180, "
                 "which needs at least 1800 Hz (10 x CFC)", r->name, fs);
        return -1;
    }
    if (o->asi_method != 1998 && o->asi_method != 2010) {
        snprintf(err, errlen, "ASI method %d: must be 1998 or 2010", o->asi_method);
        return -1;
    }
    size_t i0 = record_index(r, 0.0);
    if (i0 + 1 >= r->n) {
        snprintf(err, errlen, "%s: no samples after t = 0 (first contact)", r->name);
        return -1;
    }
    int axes = r->axes >= 3 && r->ch[REC_AY] && r->ch[REC_AZ] ? 3 : 1;

    chans_t c;
    if (chans_alloc(&c, r->n, axes, r->ch[REC_YAW] != NULL) != 0) goto oom;
    if (cv) {
        double *p = cv->block = malloc(6 * r->n * sizeof(double));
        if (!p) goto oom;
        cv->n = r->n;
        cv->raw_g = p, cv->a180_g = p + r->n, cv->a60_g = p + 2 * r->n;
        cv->v_kmh = p + 3 * r->n, cv->crush_m = p + 4 * r->n, cv->asi = p + 5 * r->n;
        for (size_t i = 0; i < 6 * r->n; i++) p[i] = NAN;
    }

    /* zero level, then the filters */
    int chans[4] = {REC_AX, REC_AY, REC_AZ, REC_YAW};
    double *dest[4] = {c.a180[0], c.a180[1], c.a180[2], c.yaw180};
    for (int k = 0; k < 4; k++) {
        int ch = chans[k];
        if (!dest[k] || !r->ch[ch]) continue;
        double off = 0.0;
        if (!o->no_zero && (double)i0 * r->dt_s >= SEV_ZERO_MIN_S - 1e-12) {
            for (size_t i = 0; i < i0; i++) off += r->ch[ch][i];
            off /= (double)i0;
        }
        s->offset[ch] = off;
        for (size_t i = 0; i < r->n; i++) c.tmp[i] = r->ch[ch][i] - off;
        if (ch == REC_AX && j211_filter(c.ax60, c.tmp, r->n, fs, 60, J211_SAE) != 0) goto oom;
        if (j211_filter(dest[k], c.tmp, r->n, fs, 180, J211_SAE) != 0) goto oom;
    }

    /* a filtered channel that overflowed gives no figure at all */
    for (int k = 0; k < 4; k++)
        for (size_t i = 0; dest[k] && r->ch[chans[k]] && i < r->n; i++)
            if (!isfinite(dest[k][i]) || (k == 0 && !isfinite(c.ax60[i]))) {
                snprintf(s->note[2], sizeof s->note[2], "the filtered %s channel is not finite from t = %.6g s: "
                         "the record holds samples beyond the range of the computation",
                         k == 3 ? "yaw-rate" : k == 0 ? "x" : k == 1 ? "y" : "z", record_time(r, i));
                for (size_t j = 0; j < nfigs; j++) *figs[j] = unknown(s->note[2]);
                chans_free(&c);
                return 0;
            }

    if (o->asi_method == 2010) {
        if (asi_2010(s, &c, r, axes, cv ? cv->asi : NULL) != 0) goto oom;
    } else {
        asi_1998(s, &c, r, axes, cv ? cv->asi : NULL);
    }
    flail_figures(s, &c, r, i0, axes);
    kinematics(s, &c, r, i0);
    olc_figure(s, &c, r, i0);
    if (dummy_figures(s, &c, r, axes) != 0) goto oom;
    for (size_t j = 0; j < nfigs; j++)   /* no figure is ever inf or nan without its reason */
        if (!figs[j]->why && !isfinite(figs[j]->v)) *figs[j] = unknown("not a finite number");
    s->asi_class = isnan(s->asi.v) ? NULL : asi_class((cs_real)s->asi.v);
    if (cv) curves_fill(cv, &c, s, r, i0);
    chans_free(&c);
    return 0;
oom:
    chans_free(&c);
    if (cv) sev_curves_free(cv);
    snprintf(err, errlen, "%s: out of memory", r->name);
    return -1;
}

int sev_rows(const sev_result_t *s, sev_row_t *out)
{
    const sev_row_t r[] = {
        {"asi", &s->asi, "", s->cfc_asi},
        {"asi_time_s", &s->asi_time_s, "s", s->cfc_asi},
        {"asi_end_s", &s->asi_end_s, "s", s->cfc_asi},
        {"thiv_kmh", &s->thiv_kmh, "km/h", s->cfc_flail},
        {"thiv_time_s", &s->thiv_time_s, "s", s->cfc_flail},
        {"phd_g", &s->phd_g, "g", s->cfc_flail},
        {"oiv_ms", &s->oiv_ms, "m/s", s->cfc_flail},
        {"oiv_x_ms", &s->oiv_x_ms, "m/s", s->cfc_flail},
        {"oiv_y_ms", &s->oiv_y_ms, "m/s", s->cfc_flail},
        {"oiv_time_s", &s->oiv_time_s, "s", s->cfc_flail},
        {"ora_g", &s->ora_g, "g", s->cfc_flail},
        {"ora_x_g", &s->ora_x_g, "g", s->cfc_flail},
        {"ora_y_g", &s->ora_y_g, "g", s->cfc_flail},
        {"delta_v_kmh", &s->delta_v_kmh, "km/h", s->cfc_kin},
        {"max_crush_m", &s->max_crush_m, "m", s->cfc_kin},
        {"t_max_crush_s", &s->t_max_crush_s, "s", s->cfc_kin},
        {"rebound_kmh", &s->rebound_kmh, "km/h", s->cfc_kin},
        {"t_sep_s", &s->t_sep_s, "s", s->cfc_peak},
        {"residual_crush_m", &s->residual_crush_m, "m", s->cfc_kin},
        {"peak_g", &s->peak_g, "g", s->cfc_peak},
        {"t_peak_s", &s->t_peak_s, "s", s->cfc_peak},
        {"peak_cfc180_g", &s->peak180_g, "g", s->cfc_kin},
        {"t_peak_cfc180_s", &s->t_peak180_s, "s", s->cfc_kin},
        {"olc_g", &s->olc_g, "g", s->cfc_kin},
        {"olc_t1_s", &s->olc_t1_s, "s", s->cfc_kin},
        {"olc_t2_s", &s->olc_t2_s, "s", s->cfc_kin},
        {"hic15", &s->hic15, "", s->cfc_hic},
        {"hic15_t1_s", &s->hic15_t1_s, "s", s->cfc_hic},
        {"hic15_t2_s", &s->hic15_t2_s, "s", s->cfc_hic},
        {"hic36", &s->hic36, "", s->cfc_hic},
        {"hic36_t1_s", &s->hic36_t1_s, "s", s->cfc_hic},
        {"hic36_t2_s", &s->hic36_t2_s, "s", s->cfc_hic},
        {"clip3ms_g", &s->clip3ms_g, "g", s->cfc_kin},
        {"clip3ms_continuous_g", &s->clip3ms_cont_g, "g", s->cfc_kin},
    };
    int n = (int)(sizeof r / sizeof r[0]);
    memcpy(out, r, sizeof r);
    return n;
}
