/* synth_case.c - the proof's sets: cases drawn from seeds per
 * configuration (synth.h), effect strength set by bisection to a target
 * share of the pulse peak, logger noise, files.
 *
 * A set: N_CONTROL controls, then PER_EFFECT cases per vehicle-channel
 * effect with the strength targets edge (1-4% of the peak), moderate,
 * moderate (4-10%) and clear (10-19%); braking friction is set by mu
 * (0.15-0.9). The compartment link's frequency is set by the strength
 * (25-150 Hz: below the structural ringing band, see the redraw in
 * syn_case_make); the front structure is 20-40% of the mass. The strength is
 * max|a_effect - a_base| / max|a_base| with both pulses smoothed to the
 * CFC 60 bandwidth (4.4 ms moving average): an unfiltered measure would
 * count the first-millisecond transients no filtered trace shows. The tier
 * is named from the strength reached (edge < 4% <= moderate < 10%): where
 * the weakest magnitude already exceeds the target (an engine's mounts act
 * even when it never strikes), the strength reached is above it. The
 * effect's active region is where that smoothed difference exceeds 10% of
 * its own peak (first to last such sample).
 * Then the occupant block (synth.h): N_SLACK restraint_slack cases (edge,
 * moderate, moderate, clear targets; slack by bisection over 0-0.15 m,
 * strength on the occupant channel) and N_OCC_CONTROL occupant controls
 * (slack 0); occupant 60-100 kg on a 6-14 Hz belt, damping ratio 0.1-0.4.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "synth.h"

#define G0 9.80665
#define N_CONTROL 6
#define PER_EFFECT 4
#define N_STD (N_CONTROL + PER_EFFECT * (SYN_SLACK - 1))  /* cases without an occupant */
#define N_SLACK 4
#define N_OCC_CONTROL 2
#define ACTIVE_SHARE 0.10      /* the active region: the contribution above this share of its peak */
#define DUR_S 0.16             /* s of record after impact */
#define FS_HI 20000.0          /* Hz; the cases alternate 20 and 10 kHz */
#define COMPARTMENT_MAX_HZ 150.0 /* the ringing band's lower edge */
#define REDRAWS 1000
#define CONCEALED 0.20         /* the bound on an effect's share of the peak: concealed */

static const char *const effect_ids[SYN_EFFECTS] = {
    "none", "unloading_hysteresis", "secondary_mass_impact", "sensor_offset",
    "barrier_compliance", "compartment_compliance", "braking_friction", "restraint_slack",
};
static const int n_params[SYN_EFFECTS] = {0, 2, 3, 1, 2, 2, 1, 1};
static const char *const param_names[SYN_EFFECTS][SYN_MAX_P] = {
    {0}, {"unloading_ratio", "permanent_crush_m"},
    {"gap_m", "engine_mass_kg", "mount_frequency_hz"}, {"offset_g"},
    {"barrier_mass_kg", "barrier_frequency_hz"}, {"compartment_mass_kg", "frequency_hz"}, {"mu"}, {"slack_m"},
};

const char *syn_effect_id(int e) { return effect_ids[e]; }
int syn_n_params(int e) { return n_params[e]; }
const char *syn_param_name(int e, int i) { return param_names[e][i]; }
int syn_case_count(void) { return N_STD + N_SLACK + N_OCC_CONTROL; }
int syn_occupant_first(void) { return N_STD; }

static const char *const config_names[SYN_CONFIGS] = {"pwlpm", "rebound", "measured"};
const char *syn_config_name(int i) { return i >= 0 && i < SYN_CONFIGS ? config_names[i] : NULL; }
int syn_config_index(const char *name)
{
    for (int i = 0; i < SYN_CONFIGS; i++)
        if (!strcmp(name, config_names[i])) return i;
    return -1;
}

/* splitmix64: a tiny, seedable, portable generator (same numbers everywhere). */
typedef struct { unsigned long long s; } rng_t;
static double uni(rng_t *r)
{
    unsigned long long z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return (double)((z ^ (z >> 31)) >> 11) * (1.0 / 9007199254740992.0);
}
static double range(rng_t *r, double lo, double hi) { return lo + (hi - lo) * uni(r); }
static double gauss(rng_t *r)
{
    double u = uni(r), v = uni(r);
    return sqrt(-2 * log(u + 1e-300)) * cos(2 * M_PI * v);
}

static size_t n_after(const syn_case_t *c) { return (size_t)lround(c->noise.dur_s * c->noise.fs_hz); }

/* The effects whose strength is set by a magnitude (bisection); an offset
 * is set from the peak, a friction by its mu. */
static int by_magnitude(int effect)
{
    return effect != SYN_NONE && effect != SYN_OFFSET && effect != SYN_FRICTION;
}

/* Map the magnitude u in [0, 1] onto the effect's strength parameter. */
static void set_magnitude(syn_truth_t *t, double u)
{
    switch (t->effect) {
    case SYN_HYSTERESIS:
        if (t->law == SYN_LAW_MEASURED) t->hyst_w = u; /* the line's ratio drawn (draw_effect) */
        else t->p[0] = 1 + 0.01 * exp(u * log(2000.0));
        break;
    case SYN_SECONDARY: t->p[0] = t->aux_gap_hi * (1 - 0.75 * u); break;
    case SYN_BARRIER: t->p[1] = 300 * exp(-u * log(300 / 12.0)); break;
    case SYN_COMPARTMENT: t->p[1] = COMPARTMENT_MAX_HZ * exp(-u * log(COMPARTMENT_MAX_HZ / 25.0)); break;
    case SYN_SLACK: t->p[0] = 0.15 * u; break;
    default: break;
    }
}

/* Centered moving average over 4.4 ms (-3 dB near 100 Hz, the CFC 60
 * bandwidth the diagnosis looks at); the record before impact is at rest. */
static void smooth(const double *a, size_t n, double fs, double *out)
{
    long w = lround(0.0044 * fs / 2);
    for (size_t i = 0; i < n; i++) {
        double s = 0;
        for (long j = -w; j <= w; j++) {
            long k = (long)i + j;
            if (k >= 0 && k < (long)n) s += a[k];
        }
        out[i] = s / (double)(2 * w + 1);
    }
}

/* Strength: max |smooth(a_eff) - smooth(a_base)| / max |smooth(a_base)|;
 * acc gets the effect's unsmoothed pulse. */
/* The channel an effect's strength is measured on: the occupant's for a
 * slack, else the sensor's. */
static void channel_run(const syn_case_t *c, int effect_off, size_t n, double *acc)
{
    double *veh = c->truth.effect == SYN_SLACK ? malloc(n * sizeof *veh) : NULL;
    if (veh) syn_truth_run2(&c->truth, effect_off, c->noise.fs_hz, n, veh, acc, NULL);
    else syn_truth_run(&c->truth, effect_off, c->noise.fs_hz, n, acc, NULL);
    free(veh);
}

static double strength_of(const syn_case_t *c, const double *base_s, double *acc, double *tmp, size_t n,
                          double peak_s)
{
    channel_run(c, 0, n, acc);
    smooth(acc, n, c->noise.fs_hz, tmp);
    double m = 0;
    for (size_t i = 0; i < n; i++) m = fmax(m, fabs(tmp[i] - base_s[i]));
    return m / peak_s;
}

/* The crush law of the case's configuration (synth.h). tm: time to the
 * nominal maximum crush cm of an equivalent linear spring keq. */
static void draw_law(syn_case_t *c, rng_t *r)
{
    syn_truth_t *t = &c->truth;
    double tm = range(r, 0.055, 0.085), w = M_PI / (2 * tm);
    double keq = t->mass_kg * w * w, cm = t->v0_ms / w;
    double cx[4] = {0, 0.3 * t->v0_ms, 0.65 * t->v0_ms, t->v0_ms};
    for (int i = 0; i < 4; i++) t->cx[i] = cx[i];
    if (c->config == SYN_CONFIG_MEASURED) {
        t->law = SYN_LAW_MEASURED;
        /* the spring alone would stop the car at 92% of shape_d, 85-100% of cm */
        t->shape_d = range(r, 0.85, 1.0) * cm / 0.92;
        t->shape_f = 0.5 * t->mass_kg * t->v0_ms * t->v0_ms / (t->shape_d * syn_shape_integral(0.92));
        t->wig_amp = range(r, 0, 0.05);
        t->wig_cycles = range(r, 0.5, 1.5);
        t->wig_phase = range(r, 0, 2 * M_PI);
        double c0 = 2 * range(r, 0.05, 0.2) * sqrt(keq * t->mass_kg), slope = range(r, -0.5, 0.5);
        for (int i = 0; i < 4; i++) t->cval[i] = c0 * (1 + slope * t->cx[i] / t->v0_ms);
        t->rebound = uni(r) < 0.5 ? SYN_REB_HOLD : SYN_REB_SPEED;
        t->extrapolate = uni(r) < 0.5;
        t->sticky = uni(r) < 0.5;
        return;
    }
    t->law = SYN_LAW_PWL;
    double zeta = range(r, 0.08, 0.3), ceq = 2 * zeta * sqrt(keq * t->mass_kg);
    double kx[4] = {0, range(r, 0.2, 0.35) * cm, range(r, 0.5, 0.7) * cm, 1.1 * cm};
    if (c->config == SYN_CONFIG_REBOUND) { /* the calibrated range ends before the deepest crush */
        kx[1] = range(r, 0.2, 0.3) * cm;
        kx[2] = range(r, 0.45, 0.6) * cm;
        kx[3] = (t->knot_share = range(r, 0.75, 0.9)) * cm;
        t->rebound = SYN_REB_SPEED;
        t->extrapolate = 1;
        t->sticky = 1;
    }
    double kv[4] = {range(r, 0.4, 1.2), range(r, 0.8, 1.4), range(r, 0.7, 1.3), range(r, 0.7, 1.5)};
    for (int i = 0; i < 4; i++) {
        t->kx[i] = kx[i];
        t->kval[i] = keq * kv[i];
        t->cval[i] = ceq * range(r, 0.5, 1.5);
    }
}

/* The logger's noise of the case's configuration (synth.h). */
static void draw_noise(syn_case_t *c, rng_t *r)
{
    syn_noise_t *z = &c->noise;
    z->fs_hz = (c->index % 2) ? FS_HI : FS_HI / 2;
    z->pre_s = range(r, 0.010, 0.020);
    z->dur_s = DUR_S;
    z->bias_g = range(r, -0.3, 0.3);
    z->white_g = range(r, 0.05, 0.4);
    z->model = c->config == SYN_CONFIG_PWLPM ? SYN_NOISE_WHITE
             : c->config == SYN_CONFIG_REBOUND ? SYN_NOISE_COLOURED
             : (c->index / 2) % 2 ? SYN_NOISE_COLOURED : SYN_NOISE_WHITE;
    if (z->model == SYN_NOISE_WHITE) {
        z->ring_share = range(r, 0.03, 0.10);
        z->ring_hz[0] = range(r, 150, 400);
        z->ring_hz[1] = range(r, 400, 900);
        z->ring_zeta[0] = range(r, 0.02, 0.08);
        z->ring_zeta[1] = range(r, 0.02, 0.08);
        return;
    }
    z->lp_hz = range(r, 300, 1500);
    z->mount_hz = range(r, 40, 120);
    z->mount_zeta = range(r, 0.05, 0.2);
    z->mount_g = range(r, 0.01, 0.08);
    z->n_burst = 2 + (int)(3 * uni(r));
    if (z->n_burst > SYN_MAX_BURST) z->n_burst = SYN_MAX_BURST;
    for (int k = 0; k < z->n_burst; k++) {
        z->burst_t[k] = range(r, 0.002, 0.10);
        z->burst_hz[k] = range(r, 150, 900);
        z->burst_zeta[k] = range(r, 0.02, 0.08);
        z->burst_share[k] = range(r, 0.02, 0.08);
    }
}

static void draw_base(syn_case_t *c, rng_t *r)
{
    syn_truth_t *t = &c->truth;
    t->mass_kg = range(r, 800, 2200);
    t->v0_ms = range(r, 30, 64) / 3.6;
    draw_law(c, r);
    draw_noise(c, r);
}

static void draw_effect(syn_case_t *c, rng_t *r, int slot)
{
    syn_truth_t *t = &c->truth;
    static const char *const tiers[3] = {"edge", "moderate", "clear"};
    static const double lo[3] = {0.01, 0.04, 0.10}, hi[3] = {0.04, 0.10, 0.19};
    int tier = slot == 0 ? 0 : slot < 3 ? 1 : 2;
    c->tier = tiers[tier];
    c->target_share = range(r, lo[tier], hi[tier]);
    switch (t->effect) {
    case SYN_SECONDARY:
        t->p[1] = t->mass_kg * range(r, 0.06, 0.14);
        t->p[2] = range(r, 8, 25);
        t->aux = 1.5e6 * range(r, 0.7, 1.4);
        break;
    case SYN_OFFSET: break; /* set from the peak below */
    case SYN_HYSTERESIS: if (t->law == SYN_LAW_MEASURED) t->p[0] = range(r, 1.05, 1.6); break;
    case SYN_BARRIER: t->p[0] = range(r, 300, 1500); break;
    case SYN_COMPARTMENT: t->p[0] = t->mass_kg * range(r, 0.6, 0.8); break;
    case SYN_FRICTION: t->p[0] = range(r, 0.15, 0.9); c->target_share = 0; break;
    default: break;
    }
}

/* The car, its effect and occupant, and the base pulse's peaks; returns the
 * base pulse (smoothed) in base_s and its peak in *peak_s. */
static void draw_case(syn_case_t *c, rng_t *r, int eff, double *base, double *base_s, double *tmp, double *peak_s)
{
    int index = c->index;
    memset(&c->truth, 0, sizeof c->truth);
    c->truth.effect = eff;
    c->tier = "control";
    draw_base(c, r);
    if (eff == SYN_SLACK) draw_effect(c, r, index - N_STD);
    else if (eff != SYN_NONE) draw_effect(c, r, (index - N_CONTROL) % PER_EFFECT);
    if (index >= N_STD) {
        c->truth.occupant = 1;
        c->truth.occ_kg = range(r, 60, 100);
        c->truth.occ_hz = range(r, 6, 14);
        c->truth.occ_zeta = range(r, 0.1, 0.4);
    }
    if (eff == SYN_HYSTERESIS && c->truth.law == SYN_LAW_PWL) /* flatten k near max crush: ratio 1 then nears elastic unloading */
        c->truth.kval[3] = c->truth.kval[2] = 0.5 * (c->truth.kval[2] + c->truth.kval[3]);

    size_t n = n_after(c);
    double dmax, peak = 0, opeak = 0;
    syn_truth_run2(&c->truth, 1, c->noise.fs_hz, n, base, tmp, &dmax);
    /* rebound: the knots' calibrated range ends at 75-90% of the deepest
     * crush the base pulse reaches (the knots scaled until it does) */
    for (int k = 0; c->config == SYN_CONFIG_REBOUND && k < 6 && !(c->truth.kx[3] < 0.92 * dmax); k++) {
        double s = c->truth.knot_share * dmax / c->truth.kx[3];
        for (int i = 1; i < 4; i++) c->truth.kx[i] *= s;
        syn_truth_run2(&c->truth, 1, c->noise.fs_hz, n, base, tmp, &dmax);
    }
    for (size_t i = 0; i < n; i++) { peak = fmax(peak, fabs(base[i])); opeak = fmax(opeak, fabs(tmp[i])); }
    c->peak_g = peak / G0;
    c->occ_peak_g = c->truth.occupant ? opeak / G0 : 0;
    if (eff == SYN_SLACK) memcpy(base, tmp, n * sizeof *base);
    smooth(base, n, c->noise.fs_hz, base_s);
    *peak_s = 0;
    for (size_t i = 0; i < n; i++) *peak_s = fmax(*peak_s, fabs(base_s[i]));
    c->noise.range_g = c->peak_g * 1.6 < 100 ? 100 : 200;
    c->dmax_m = dmax;
    c->truth.aux_gap_hi = 1.05 * dmax;
}

void syn_case_make(syn_case_t *c, int config, int index, unsigned long seed_base)
{
    memset(c, 0, sizeof *c);
    c->index = index;
    c->config = config;
    c->seed = 20261212ul + 7919ul * (unsigned long)index + 104729ul * seed_base + 1299709ul * (unsigned long)config;
    rng_t r = {c->seed};
    int eff = index < N_CONTROL ? SYN_NONE : index < N_STD ? 1 + (index - N_CONTROL) / PER_EFFECT
            : index < N_STD + N_SLACK ? SYN_SLACK : SYN_NONE;
    size_t n = (size_t)lround(DUR_S * FS_HI); /* the longest record drawn */
    double *base = malloc(n * sizeof *base), *acc = malloc(n * sizeof *acc);
    double *base_s = malloc(n * sizeof *base_s), *tmp = malloc(n * sizeof *tmp);
    if (!base || !acc || !base_s || !tmp) { free(base); free(acc); free(base_s); free(tmp); return; }
    double peak_s;
    draw_case(c, &r, eff, base, base_s, tmp, &peak_s);
    n = n_after(c);
    /* Concealed, at the strength designed: when even the weakest magnitude
     * shows 20% of the peak or more, the effect cannot be concealed on this
     * car, and it is drawn again (an engine whose mounts alone show 20%). A
     * compartment link is concealed by its stiffness, but a link in the
     * ringing band (from 150 Hz) is a sensor-mount mode, the noise itself:
     * when even a 150 Hz link shows more than the target share, the car is
     * drawn again too. */
    for (int redraw = 0; by_magnitude(eff) && redraw < REDRAWS; redraw++) {
        set_magnitude(&c->truth, 0);
        double weakest = strength_of(c, base_s, acc, tmp, n, peak_s);
        if (weakest < CONCEALED && (eff != SYN_COMPARTMENT || weakest <= c->target_share)) break;
        draw_case(c, &r, eff, base, base_s, tmp, &peak_s);
        n = n_after(c);
        c->redraws = redraw + 1;
    }

    if (eff == SYN_OFFSET) {
        c->truth.p[0] = (uni(&r) < 0.5 ? -1 : 1) * c->target_share * peak_s / G0;
    } else if (by_magnitude(eff)) {
        double a = 0, b = 1;
        set_magnitude(&c->truth, b);
        if (strength_of(c, base_s, acc, tmp, n, peak_s) > c->target_share) {
            for (int it = 0; it < 18; it++) {
                double u = 0.5 * (a + b);
                set_magnitude(&c->truth, u);
                if (strength_of(c, base_s, acc, tmp, n, peak_s) > c->target_share) b = u; else a = u;
            }
            set_magnitude(&c->truth, a);
        }
    }
    if (eff != SYN_NONE) {
        c->strength = strength_of(c, base_s, acc, tmp, n, peak_s);
        c->tier = c->strength < 0.04 ? "edge" : c->strength < 0.10 ? "moderate" : "clear";
        double m = 0;
        for (size_t i = 0; i < n; i++) m = fmax(m, fabs(tmp[i] - base_s[i]));
        size_t i0 = n, i1 = 0;
        for (size_t i = 0; i < n; i++)
            if (fabs(tmp[i] - base_s[i]) > ACTIVE_SHARE * m) { if (i0 == n) i0 = i; i1 = i; }
        c->t_active[0] = (double)i0 / c->noise.fs_hz;
        c->t_active[1] = (double)i1 / c->noise.fs_hz;
        if (eff == SYN_HYSTERESIS) c->truth.p[1] = c->dmax_m * (1 - 1 / c->truth.p[0]);
    }
    free(base); free(acc); free(base_s); free(tmp);
}

void syn_case_vary(syn_case_t *c, int change)
{
    syn_noise_t *z = &c->noise;
    switch (change) {
    case 0: z->dur_s -= 0.010; break;
    case 1: z->dur_s += 0.010; break;
    case 2: z->pre_s = 0.010; break;
    case 3: z->pre_s = 0.020; break;
    case 4: z->fs_hz = z->fs_hz == FS_HI ? FS_HI / 2 : FS_HI; break;
    default: break;
    }
}

/* Structural ringing: the sensor sits on a lightly damped local mode
 * (mount, floor panel) that the body's acceleration a(t) drives at its
 * base. Relative motion y'' + 2 zeta w y' + w^2 y = -a; the ringing the
 * sensor adds is y''. Its low-frequency part, -a''/w^2 times the scale set
 * below, is small but not negligible: on held-out control 11 (seed base
 * 2000) it reads -0.02 g at 15-40 ms and +0.03..0.06 g at 55-100 ms after
 * CFC 60, 0.1-0.25% of the 24 g peak, yet several times the white noise
 * below 40 Hz; a real mount does the same (crashsim diagnose models it as the
 * sensor mount's term). Semi-implicit Euler at
 * 20 sub-steps per sample (stable well past 900 Hz at 10 kHz). */
static void ring_mode(const double *a, size_t n, double fs, double f_hz, double zeta, double *out)
{
    double w = 2 * M_PI * f_hz, h = 1.0 / (fs * 20), y = 0, yd = 0;
    for (size_t i = 0; i < n; i++) {
        double ydd = 0;
        for (int j = 0; j < 20; j++) {
            ydd = -a[i] - 2 * zeta * w * yd - w * w * y;
            yd += h * ydd;
            y += h * yd;
        }
        out[i] = ydd;
    }
}

/* The white model's ringing: two pulse-driven modes, each scaled to a
 * ring_share of the peak (rms over the pulse), added into ring. */
static void ring_white(const syn_noise_t *z, const double *a, size_t na, double peak, double *mode, double *ring)
{
    for (int k = 0; k < 2; k++) {
        ring_mode(a, na, z->fs_hz, z->ring_hz[k], z->ring_zeta[k], mode);
        double s2 = 0; size_t cnt = 0;
        for (size_t i = 0; i < na; i++)
            if (fabs(a[i]) > 0.05 * peak * G0) { s2 += mode[i] * mode[i]; cnt++; }
        double scale = cnt && s2 > 0 ? z->ring_share * peak * G0 / sqrt(2 * s2 / (double)cnt) : 0;
        for (size_t i = 0; i < na; i++) ring[i] += scale * mode[i];
    }
}

/* The coloured model's ringing bursts: decaying modes starting at random
 * times (their own, not the impact's), added into ring (m/s^2, from impact). */
static void ring_bursts(const syn_noise_t *z, size_t na, double peak, double *ring)
{
    for (int k = 0; k < z->n_burst; k++) {
        double w = 2 * M_PI * z->burst_hz[k], zw = z->burst_zeta[k] * w;
        double wd = w * sqrt(1 - z->burst_zeta[k] * z->burst_zeta[k]), amp = z->burst_share[k] * peak * G0;
        for (size_t i = 0; i < na; i++) {
            double t = (double)i / z->fs_hz - z->burst_t[k];
            if (t >= 0) ring[i] += amp * exp(-zw * t) * sin(wd * t);
        }
    }
}

/* The coloured model's noise over the whole record (n samples, g): white
 * noise through a one-pole low-pass at lp_hz, rescaled to white_g rms, and
 * the slow mount mode shaken by random vibration (rms mount_g), started
 * 0.2 s before the record so it is stationary from its first sample. */
static void noise_coloured(const syn_noise_t *z, rng_t *r, size_t n, double *out)
{
    double al = 1 - exp(-2 * M_PI * z->lp_hz / z->fs_hz), y = 0, s2 = 0;
    size_t warm = (size_t)lround(0.2 * z->fs_hz);
    double *m = malloc((n + warm) * sizeof *m);
    for (size_t i = 0; i < n + warm; i++) {
        y += al * (gauss(r) - y);
        if (i >= warm) { out[i - warm] = y; s2 += y * y; }
    }
    double sc = s2 > 0 ? z->white_g / sqrt(s2 / (double)n) : 0;
    for (size_t i = 0; i < n; i++) out[i] *= sc;
    if (!m) return;
    /* the mount: y'' + 2 zeta w y' + w^2 y = w^2 xi, xi white; 20 sub-steps */
    double w = 2 * M_PI * z->mount_hz, h = 1.0 / (z->fs_hz * 20), q = 0, qd = 0;
    s2 = 0;
    for (size_t i = 0; i < n + warm; i++) {
        double xi = gauss(r) * sqrt(z->fs_hz);
        for (int j = 0; j < 20; j++) {
            qd += h * (w * w * xi - 2 * z->mount_zeta * w * qd - w * w * q);
            q += h * qd;
        }
        m[i] = q;
        if (i >= warm) s2 += q * q;
    }
    sc = s2 > 0 ? z->mount_g / sqrt(s2 / (double)n) : 0;
    for (size_t i = 0; i < n; i++) out[i] += sc * m[i + warm];
    free(m);
}

/* One channel as a logger records it: the noiseless pulse of the occupant
 * (occ) or the sensor, the noise model's ringing scaled to that pulse's
 * peak, bias, noise from the stream `salt`, 16-bit quantisation over the
 * range. */
static int record_channel(const syn_case_t *c, int occ, unsigned long long salt, double **accel_g, size_t *n_out)
{
    const syn_noise_t *z = &c->noise;
    size_t npre = (size_t)lround(z->pre_s * z->fs_hz), na = n_after(c), n = npre + na;
    double *a = calloc(na, sizeof *a), *ring = calloc(na, sizeof *ring), *mode = calloc(na, sizeof *mode);
    double *out = calloc(n, sizeof *out), *noise = calloc(n, sizeof *noise);
    if (!a || !ring || !mode || !out || !noise) {
        free(a); free(ring); free(mode); free(out); free(noise);
        return -1;
    }
    if (occ) syn_truth_run2(&c->truth, 0, z->fs_hz, na, mode, a, NULL);
    else syn_truth_run(&c->truth, 0, z->fs_hz, na, a, NULL);
    double peak = occ ? c->occ_peak_g : c->peak_g;
    rng_t r = {c->seed ^ salt};
    if (z->model == SYN_NOISE_WHITE) {
        ring_white(z, a, na, peak, mode, ring);
        for (size_t i = 0; i < n; i++) noise[i] = z->white_g * gauss(&r);
    } else {
        ring_bursts(z, na, peak, ring);
        noise_coloured(z, &r, n, noise);
    }
    double q = 2 * z->range_g / 65536.0;
    for (size_t i = 0; i < n; i++) {
        double g = i < npre ? 0 : (a[i - npre] + ring[i - npre]) / G0;
        g += z->bias_g + noise[i];
        double code = floor(g / q + 0.5);
        if (code > 32767) code = 32767;
        if (code < -32768) code = -32768;
        out[i] = code * q;
    }
    free(a); free(ring); free(mode); free(noise);
    *accel_g = out;
    *n_out = n;
    return 0;
}

int syn_case_record(const syn_case_t *c, double **accel_g, size_t *n_out)
{
    return record_channel(c, 0, 0xA5A5A5A5ull, accel_g, n_out);
}

int syn_case_record_occupant(const syn_case_t *c, double **accel_g, size_t *n_out)
{
    return c->truth.occupant ? record_channel(c, 1, 0x5A5A0CC0ull, accel_g, n_out) : -1;
}

static int write_csv(const syn_case_t *c, const char *path, int occ)
{
    double *g;
    size_t n;
    if (occ ? syn_case_record_occupant(c, &g, &n) : syn_case_record(c, &g, &n)) return -1;
    FILE *f = fopen(path, "w");
    if (!f) { free(g); return -1; }
    size_t npre = (size_t)lround(c->noise.pre_s * c->noise.fs_hz);
    fprintf(f, "time_s,accel_g\n");
    for (size_t i = 0; i < n; i++)
        fprintf(f, "%.7f,%.6f\n", ((double)i - (double)npre) / c->noise.fs_hz, g[i]);
    free(g);
    return fclose(f) ? -1 : 0;
}

/* PATH.model: the truth as a crashsim model file of the effect's kind (the
 * pwlpm's keys, then the extension's), for `diagnose --start`: the refit of
 * the true structure from the true values, which judges detectability in
 * principle. The text format is the product's (README.md, "Model files"); nothing of its code
 * is used. */
static int write_model(const syn_case_t *c, const char *path)
{
    const syn_truth_t *t = &c->truth;
    char tp[1024];
    snprintf(tp, sizeof tp, "%s.model", path);
    FILE *f = fopen(tp, "w");
    if (!f) return -1;
    fprintf(f, "# the truth of crashsynth case %d (seed %lu)\nmodel = %s\nmass_kg = %.17g\nv0_kmh = %.17g\n",
            c->index, c->seed, syn_effect_id(t->effect), t->mass_kg, t->v0_ms * 3.6);
    for (int i = 0; i < 4; i++) fprintf(f, "k%d = %.17g\n", i + 1, t->kval[i]);
    fprintf(f, "x1_m = %.17g\nx2_m = %.17g\ncm_m = %.17g\n", t->kx[1], t->kx[2], t->kx[3]);
    for (int i = 0; i < 4; i++) fprintf(f, "c%d = %.17g\n", i + 1, t->cval[i]);
    fprintf(f, "v1_ms = %.17g\nv2_ms = %.17g\nvcal_kmh = %.17g\nextrapolate = %d\n", t->cx[1], t->cx[2],
            t->cx[3] * 3.6, t->extrapolate);
    /* the conventions the pwlpm's file format does not yet name (its own:
     * c held at c1 in rebound, contact resumed) written only where the case
     * departs from them: such a truth is no start the catalogue can take */
    if (t->rebound == SYN_REB_SPEED) fprintf(f, "rebound_damping = 1\n");
    if (t->sticky) fprintf(f, "separation = 1\n");
    /* the hysteresis's permanent crush follows from the ratio in the model */
    int np = t->effect == SYN_HYSTERESIS ? 1 : syn_n_params(t->effect);
    for (int i = 0; i < np; i++) fprintf(f, "%s = %.17g\n", syn_param_name(t->effect, i), t->p[i]);
    return fclose(f) ? -1 : 0;
}

int syn_case_write(const syn_case_t *c, const char *path)
{
    char tp[1024];
    if (write_csv(c, path, 0)) return -1;
    snprintf(tp, sizeof tp, "%s.occ.csv", path);
    if (c->truth.occupant && write_csv(c, tp, 1)) return -1;
    FILE *f;
    snprintf(tp, sizeof tp, "%s.truth", path);
    f = fopen(tp, "w");
    if (!f) return -1;
    const syn_truth_t *t = &c->truth;
    fprintf(f, "# synthetic recording, crashsynth case %d of configuration %s (seed %lu)\n", c->index,
            syn_config_name(c->config), c->seed);
    fprintf(f, "config = %s\nlaw = %s\nrebound_damping = %s\nextrapolate = %d\nseparation = %s\n",
            syn_config_name(c->config), t->law == SYN_LAW_PWL ? "pwl" : "measured",
            t->rebound == SYN_REB_SPEED ? "speed" : "hold", t->extrapolate, t->sticky ? "sticky" : "resume");
    fprintf(f, "effect = %s\ntier = %s\nstrength_share = %.5f\n", syn_effect_id(t->effect), c->tier, c->strength);
    fprintf(f, "t_active_start_s = %.5f\nt_active_end_s = %.5f\n", c->t_active[0], c->t_active[1]);
    for (int i = 0; i < syn_n_params(t->effect); i++)
        fprintf(f, "%s = %.6g\n", syn_param_name(t->effect, i), t->p[i]);
    if (c->redraws) fprintf(f, "cars_redrawn = %d\n", c->redraws);
    fprintf(f, "mass_kg = %.3f\nv0_kmh = %.4f\nfs_hz = %.0f\npeak_g = %.4f\n", t->mass_kg, t->v0_ms * 3.6,
            c->noise.fs_hz, c->peak_g);
    const syn_noise_t *z = &c->noise;
    fprintf(f, "noise = %s\nwhite_g = %.4f\nbias_g = %.4f\nrange_g = %.0f\n",
            z->model == SYN_NOISE_WHITE ? "white" : "coloured", z->white_g, z->bias_g, z->range_g);
    if (z->model == SYN_NOISE_WHITE)
        fprintf(f, "ring_share = %.4f\nring_hz = %.1f,%.1f\n", z->ring_share, z->ring_hz[0], z->ring_hz[1]);
    else {
        fprintf(f, "lowpass_hz = %.1f\nmount_hz = %.1f\nmount_zeta = %.3f\nmount_g = %.4f\n", z->lp_hz,
                z->mount_hz, z->mount_zeta, z->mount_g);
        for (int k = 0; k < z->n_burst; k++)
            fprintf(f, "burst = %.4f s, %.1f Hz, zeta %.3f, %.3f of the peak\n", z->burst_t[k], z->burst_hz[k],
                    z->burst_zeta[k], z->burst_share[k]);
    }
    if (t->occupant)
        fprintf(f, "occupant_kg = %.3f\nrestraint_frequency_hz = %.4f\nrestraint_zeta = %.4f\nslack_m = %.6g\n"
                "occ_peak_g = %.4f\n", t->occ_kg, t->occ_hz, t->occ_zeta, t->effect == SYN_SLACK ? t->p[0] : 0.0,
                c->occ_peak_g);
    if (fclose(f)) return -1;
    return t->effect == SYN_NONE || t->effect == SYN_SLACK || t->law != SYN_LAW_PWL ? 0 : write_model(c, path);
}
