/* test_kin.c - onset, delta-V, displacement, crush, rebound (double build).
 * References: closed forms of analytic pulses (half-sine: dv = -2 A g T/pi,
 * dx = -(A g T/pi)(t - (T/pi) sin(pi t/T))); the free response of a linear
 * spring-mass on a rigid barrier (crush v0/w at pi/(2w), separation at pi/w,
 * elastic rebound at -v0); the sample at which a noise-free pulse leaves the
 * quiet band, computed from the pulse itself. */
#include <stdint.h>
#include "check.h"
#include "kin.h"

#define FS 10000.0
#define DT (1.0 / FS)
#define G 9.80665

static uint32_t rng = 777u;
static double noise(double amp)   /* uniform in [-amp, amp) */
{
    rng = rng * 1664525u + 1013904223u;
    return amp * (double)(int32_t)rng / 2147483648.0;
}

static double halfsine(double t, double A, double T)
{
    return (t >= 0 && t <= T) ? -A * sin(M_PI * t / T) : 0;
}

/* Steep half-sine (40 g, 30 ms): leaves the 0.2 g band at its first sample. */
static void halfsine_closed_form(void)
{
    const double A = 40, T = 0.030, v0 = 15.0;
    const long k0 = 3000;
    kin_config_t c;
    kin_config_default(&c, FS, (cs_real)v0);
    kin_t k;
    CHECK(kin_init(&k, &c, FS) == 0, "init");
    double worst_v = 0, worst_x = 0;
    long trig = -1;
    for (long i = 0; i < k0 + 600; i++) {
        double t = (i - k0) * DT;
        int st = kin_step(&k, (cs_real)halfsine(t, A, T));
        if (st == KIN_EVENT && trig < 0)
            trig = i;
        if (st == KIN_EVENT && t <= T) {
            const kin_result_t *r = kin_result(&k);
            double vref = -(A * G * T / M_PI) * (1 - cos(M_PI * t / T));
            double xref = -(A * G * T / M_PI) * (t - T / M_PI * sin(M_PI * t / T));
            worst_v = fmax(worst_v, fabs(r->dv_ms - vref));
            worst_x = fmax(worst_x, fabs(r->dx_m - xref));
        }
    }
    const kin_result_t *r = kin_result(&k);
    CHECK(r->triggered && r->pol == -1, "triggered on a negative (frontal) pulse");
    CHECK(r->onset_index == (uint32_t)k0, "onset at the contact sample %ld (got %u)", k0,
          (unsigned)r->onset_index);
    CHECK(trig > k0 + 2 && r->trigger_index == (uint32_t)trig, "trigger fires later (%ld)", trig - k0);
    /* trapezoid rule on a sine: relative error (pi dt / T)^2 / 12 = 9.1e-6 */
    double dv = -2 * A * G * T / M_PI, trap = pow(M_PI * DT / T, 2) / 12;
    CHECK(worst_v < 1.1 * trap * fabs(dv), "dv(t) vs closed form: worst %.3g m/s", worst_v);
    CHECK(worst_x < 1.1 * trap * fabs(dv) * T, "dx(t) vs closed form: worst %.3g m", worst_x);
    CHECK_NEAR(r->dv_ms, dv, 1.1 * trap * fabs(dv), "delta-V of the half-sine = -2 A g T / pi");
    CHECK_NEAR(r->peak_g, -A, 1e-9, "peak = -A");
    CHECK_NEAR(r->t_peak_s, T / 2, 1e-9, "at T/2");
    /* crush = v0 t + dx while closing */
    double tend = 599 * DT;
    double xend = -(A * G * T / M_PI) * (tend - T / M_PI * 0) + 0;   /* after the pulse: */
    xend = -(A * G * T / M_PI) * T - (-2 * A * G * T / M_PI) * 0;   /* dx(T) */
    xend = xend + dv * (tend - T);                                  /* then coasting */
    double tol_x = 1.1 * trap * fabs(dv) * tend;
    CHECK_NEAR(r->dx_m, xend, tol_x, "displacement after the pulse");
    CHECK(r->crush_known && !r->crush_done, "v0 = 15 m/s > |dv|: still closing");
    CHECK_NEAR(r->crush_m, v0 * tend + xend, tol_x, "crush = v0 t + dx");
    CHECK_NEAR(r->rebound_kmh, (v0 + dv) * 3.6, 1.1 * trap * fabs(dv) * 3.6, "closing velocity now, km/h");
    CHECK_NEAR(r->delta_v_kmh, -dv * 3.6, 1.1 * trap * fabs(dv) * 3.6, "delta_v_kmh = |dv| in km/h");
}

/* Onset of a noisy pulse, and of a soft one (where the rise through onset_g
 * takes samples: the expected index comes from the pulse). */
static void onset_cases(void)
{
    kin_config_t c;
    kin_config_default(&c, FS, 0);
    kin_t k;
    for (int trial = 0; trial < 20; trial++) {
        long k0 = 2000 + 37 * trial;
        kin_init(&k, &c, FS);
        for (long i = 0; i < k0 + 400; i++)
            kin_step(&k, (cs_real)(halfsine((i - k0) * DT, 40, 0.030) + noise(0.05)));
        const kin_result_t *r = kin_result(&k);
        long d = (long)r->onset_index - k0;
        CHECK(r->triggered && d >= -1 && d <= 2, "noisy pulse: onset within -1..+2 samples (%ld)", d);
        CHECK(r->trigger_index - r->onset_index > 2, "found back before the trigger sample");
        CHECK(!r->crush_known && r->crush_m == 0, "v0 unknown: crush unknown");
    }
    /* soft pulse: 20 g, 100 ms; last quiet = last k with A sin(pi k dt/T) < 0.2 */
    const double A = 20, T = 0.1;
    long k0 = 1500, want = k0;
    while (A * sin(M_PI * (want + 1 - k0) * DT / T) < 0.2)
        want++;
    kin_init(&k, &c, FS);
    for (long i = 0; i < k0 + 1200; i++)
        kin_step(&k, (cs_real)halfsine((i - k0) * DT, A, T));
    const kin_result_t *r = kin_result(&k);
    CHECK(r->onset_index == (uint32_t)want, "soft pulse: onset where it leaves 0.2 g (%ld, got %u)",
          want, (unsigned)r->onset_index);
    /* what the integrals miss is what lay below the band before the onset */
    double tq = (want - k0) * DT;
    double missed = -(A * G * T / M_PI) * (1 - cos(M_PI * tq / T));
    double dvs = -2 * A * G * T / M_PI - missed;
    CHECK_NEAR(r->dv_ms, dvs, 1.1 * pow(M_PI * DT / T, 2) / 12 * fabs(dvs), "soft pulse dv from the onset");
    CHECK(fabs(missed) < 0.2 * G * tq, "missed part below onset_g * lateness");
}

/* No trigger on braking, vibration, single spikes; positive pulses work. */
static void no_false_triggers(void)
{
    kin_config_t c;
    kin_config_default(&c, FS, 10);
    kin_t k;
    kin_init(&k, &c, FS);
    int ev = 0;
    for (long i = 0; i < 200000; i++) {
        double a = -1.0 + noise(0.3);             /* 1 g braking, 20 s */
        if (i % 5000 == 0) a = -12;               /* a one-sample spike */
        if (i % 7000 == 0) a = 2.9 + noise(0.05); /* bumps below the trigger */
        ev |= kin_step(&k, (cs_real)a) == KIN_EVENT;
    }
    CHECK(!ev, "20 s of braking with spikes: no trigger");
    /* the pre-trigger integrals ran over a non-quiet record (braking beyond
     * onset_g): restarts bound them to max_pre_n samples */
    CHECK(k.n - 1 - k.tr[0].quiet <= c.max_pre_n, "pre-trigger run bounded by max_pre_n");
    CHECK(fabs(k.tr[0].sv * k.kv) < 1.0 * G * c.max_pre_n * DT * 1.5, "pre-trigger dv bounded");
    kin_rearm(&k);
    /* the braking ends: 10 s (10 base_s) for the learnt zero level to follow */
    uint32_t base = k.n + 100000;
    for (long i = 0; i < 102000; i++)
        kin_step(&k, (cs_real)(-halfsine((i - 101000) * DT, 30, 0.02)));
    const kin_result_t *r = kin_result(&k);
    CHECK(r->triggered && r->pol == 1 && r->onset_index == base + 1000 && fabs(r->base_g) < 1e-4,
          "positive pulse after re-arming: p = +1, onset at its contact");
    CHECK_NEAR(r->dv_ms, 2 * 30 * G * 0.02 / M_PI, 1e-4, "positive delta-V");
    CHECK_NEAR(r->peak_g, 30, 1e-4, "positive peak");
    kin_step(&k, NAN);
    CHECK(k.faults == 1 && r->dv_ms == r->dv_ms, "NaN counted, results stay finite");
}

/* Linear spring-mass on a rigid barrier: x = (v0/w) sin(w t) while in
 * contact, a = -v0 w sin(w t); separation at pi/w with velocity -v0. The
 * thesis's Table 3.3 car (k = 321540 N/m, m = 873 kg, 35 km/h), undamped. */
static void spring_mass(void)
{
    const double kk = 321540, m = 873, v0 = 35 / 3.6, w = sqrt(kk / m);
    const long k0 = 500;
    kin_config_t c;
    kin_config_default(&c, FS, (cs_real)v0);
    c.onset_g = 0.0;   /* noise-free: quiet means exactly at rest */
    kin_t k;
    kin_init(&k, &c, FS);
    for (long i = 0; i < k0 + 4000; i++) {
        double t = (i - k0) * DT;
        double a = (t > 0 && t < M_PI / w) ? -v0 * w * sin(w * t) / G : 0;
        kin_step(&k, (cs_real)a);
    }
    const kin_result_t *r = kin_result(&k);
    CHECK(r->onset_index == (uint32_t)k0, "onset at contact (got %u)", (unsigned)r->onset_index);
    CHECK_NEAR(r->max_crush_m, v0 / w, 1e-5, "max crush = v0 / w");
    CHECK_NEAR(r->t_max_crush_s, M_PI / (2 * w), 2e-6, "at pi / (2 w) (closing velocity zero)");
    CHECK(r->crush_done && r->separated, "max crush passed, separated");
    CHECK_NEAR(r->t_sep_s, M_PI / w, DT, "separation at pi / w");
    CHECK_NEAR(r->rebound_kmh, -35.0, 1e-3, "elastic rebound at -v0");
    CHECK_NEAR(r->delta_v_kmh, 70.0, 1e-3, "delta-V = 2 v0");
    CHECK_NEAR(r->peak_g, -v0 * w / G, 1e-4, "peak = -v0 w / g");
    CHECK_NEAR(r->t_peak_s, M_PI / (2 * w), DT, "peak at pi / (2 w)");
    /* with the default 0.2 g onset the onset is late by about 0.2 g / slope */
    kin_config_default(&c, FS, (cs_real)v0);
    kin_init(&k, &c, FS);
    for (long i = 0; i < k0 + 4000; i++) {
        double t = (i - k0) * DT;
        kin_step(&k, (cs_real)((t > 0 && t < M_PI / w) ? -v0 * w * sin(w * t) / G : 0));
    }
    double late = asin(0.2 * G / (v0 * w)) / w;   /* time to rise through 0.2 g */
    CHECK_NEAR((r->onset_index - k0) * DT, late, DT, "default levels: onset late by asin(0.2 g / a') / w");
    CHECK_NEAR(r->max_crush_m, v0 / w - v0 * ((r->onset_index - k0) * DT), 1e-4,
               "crush then misses v0 x lateness");
}

/* A zero offset above onset_g (-0.35 g: a 20 degree mounting tilt): learnt
 * before the pulse and removed; without learning no sample is quiet and the
 * onset falls on a max_pre_n restart instead. */
static void offset(void)
{
    const double A = 40, T = 0.030, off = -0.35;   /* in the pulse direction */
    const long k0 = 20000;
    kin_config_t c;
    kin_t k;
    for (int learn = 1; learn >= 0; learn--) {
        kin_config_default(&c, FS, 15);
        if (!learn)
            c.learn_g = 0;
        kin_init(&k, &c, FS);
        for (long i = 0; i < k0 + 600; i++)
            kin_step(&k, (cs_real)(off + halfsine((i - k0) * DT, A, T) + noise(0.05)));
        const kin_result_t *r = kin_result(&k);
        long d = (long)r->onset_index - k0;
        double dv = -2 * A * G * T / M_PI;
        if (learn) {
            CHECK_NEAR(r->base_g, off, 0.005, "zero level learnt");
            CHECK(d >= -1 && d <= 2, "offset 0.35 g: onset within 2 samples (%ld)", d);
            CHECK_NEAR(r->dv_ms, dv, 0.01, "offset removed from delta-V");
            CHECK_NEAR(r->peak_g, -A, 0.06, "offset removed from the peak");
        } else {
            CHECK(d < -100, "without learning the onset is far early (%ld)", d);
        }
    }
}

/* The thesis's Table 3.3 Kelvin model (k = 321540 N/m, c = 33.5 Ns/m,
 * m = 873 kg, 35 km/h), as published: C_m = 50.5 cm at 0.081 s. The pulse
 * is the closed-form damped free response a = -(k x + c v)/m. */
static void table_3_3(void)
{
    const double kk = 321540, cc = 33.5, m = 873, v0 = 35 / 3.6;
    const double wn = sqrt(kk / m), z = cc / (2 * sqrt(kk * m)), wd = wn * sqrt(1 - z * z);
    const long k0 = 300;
    kin_config_t c;
    kin_config_default(&c, FS, (cs_real)v0);
    c.onset_g = 0;
    kin_t k;
    kin_init(&k, &c, FS);
    for (long i = 0; i < k0 + 3000; i++) {
        double t = (i - k0) * DT, a = 0;
        if (t > 0) {
            double e = exp(-z * wn * t);
            double x = v0 / wd * e * sin(wd * t);
            double v = v0 * e * (cos(wd * t) - z * wn / wd * sin(wd * t));
            double f = kk * x + cc * v;
            if (wd * t < M_PI && f > 0)
                a = -f / m / G;
        }
        kin_step(&k, (cs_real)a);
    }
    const kin_result_t *r = kin_result(&k);
    double tm = atan(wd / (z * wn)) / wd;   /* v = 0 */
    double cm = v0 / wd * exp(-z * wn * tm) * sin(wd * tm);
    /* the thesis truncates: 50.58 cm is printed 50.5, 0.0818 s is 0.081 */
    CHECK(r->max_crush_m >= 0.505 && r->max_crush_m < 0.506,
          "Table 3.3: C_m %.5f m reads 50.5 cm as printed", (double)r->max_crush_m);
    CHECK(r->t_max_crush_s >= 0.081 && r->t_max_crush_s < 0.082,
          "Table 3.3: t_m %.5f s reads 0.081 s as printed", (double)r->t_max_crush_s);
    CHECK_NEAR(r->max_crush_m, cm, 2e-5, "C_m vs the closed-form maximum");
    CHECK_NEAR(r->t_max_crush_s, tm, 2e-6, "t_m vs the closed form");
}

/* Soft half-sine (10 g, 100 ms) starting between samples, at sample k0 plus
 * a fraction f; at sample call (-1: never) the switch names sample `at` and
 * the lag. Returns the crush from contact. */
static double contact_run(double v0, long k0, double f, long call, long at, double lag, kin_result_t *out)
{
    kin_config_t c;
    kin_config_default(&c, FS, (cs_real)v0);
    kin_t k;
    kin_init(&k, &c, FS);
    for (long i = 0; i < k0 + 2000; i++) {
        if (i == call) kin_contact(&k, (uint32_t)at, (cs_real)lag);
        kin_step(&k, (cs_real)halfsine((i - k0 - f) * DT, 10.0, 0.100));
    }
    *out = *kin_result(&k);
    return kin_crush_from_contact(out, (cs_real)v0);
}

/* Crush from contact against the closed form (time from the pulse's start);
 * the detected onset comes ms late and misses the free travel v0 * t_onset;
 * a switch not this impact's is not used. */
static void contact_cases(void)
{
    const double A = 10, T = 0.100, v0 = 5.0, f = 0.4;
    const long k0 = 3000;
    double tm = T / M_PI * acos(1 - v0 * M_PI / (A * G * T)), kk = A * G * T / M_PI;
    double xm = v0 * tm - kk * (tm - T / M_PI * sin(M_PI * tm / T));
    kin_result_t r, none, early, late;
    double xc = contact_run(v0, k0, f, k0 - 30, k0, f * DT, &r);
    CHECK(r.origin == KIN_ORIGIN_CONTACT && r.onset_index == (uint32_t)k0 && fabs(r.origin_lag_s - f * DT) < 1e-12,
          "contact: origin sample %u, lag %.3g s", (unsigned)r.onset_index, (double)r.origin_lag_s);
    CHECK_REL(xc, xm, 2e-5, "max crush from contact = closed form");
    CHECK_NEAR(r.max_crush_m - xc, v0 * f * DT, 1e-12, "the lag's free travel (v0 f dt, 1e-4 of the crush) is taken off");
    double xo = contact_run(v0, k0, f, -1, 0, 0, &none);
    double t_on = ((double)none.onset_index - k0 - f) * DT;
    CHECK(none.origin == KIN_ORIGIN_ONSET && t_on > 0.0005, "without the switch: onset %.2f ms after contact",
          1e3 * t_on);
    CHECK_NEAR(xc - xo, v0 * t_on, 0.02 * v0 * t_on, "the onset's crush misses v0 * t_onset");
    contact_run(v0, k0, f, k0 - 1500, k0 - 1500, 0, &early);
    CHECK(early.origin == KIN_ORIGIN_ONSET && early.max_crush_m == none.max_crush_m &&
              early.onset_index == none.onset_index,
          "a switch 150 ms before the trigger (beyond max_pre_n): not used, the figures bit for bit without it");
    contact_run(v0, k0, f, k0, k0 + 400, 0, &late);
    CHECK(late.origin == KIN_ORIGIN_ONSET && late.max_crush_m == none.max_crush_m,
          "a contact whose origin the stream reaches after the trigger: not used");
}

static void config_checks(void)
{
    kin_config_t c;
    kin_t k;
    kin_config_default(&c, FS, 0);
    CHECK(c.trigger_n == 5 && c.sep_n == 50 && c.max_pre_n == 1000, "defaults: 0.5 ms, 5 ms, 100 ms");
    c.trigger_g = 0.1;
    CHECK(kin_init(&k, &c, FS) == -1, "trigger below onset refused");
    kin_config_default(&c, FS, -1);
    CHECK(kin_init(&k, &c, FS) == -1, "negative v0 refused");
    kin_config_default(&c, FS, 0);
    CHECK(kin_init(&k, &c, 0) == -1, "no rate refused");
    /* no sample buffer: the state is a few scalars, whatever the pre-trigger
     * (the 100 ms the tracks integrate would take 4000 bytes at 10 kHz) */
    CHECK(sizeof(kin_t) < 1024, "kin_t is %u bytes: no buffer", (unsigned)sizeof(kin_t));
}

int main(void)
{
    halfsine_closed_form();
    onset_cases();
    no_false_triggers();
    spring_mass();
    offset();
    table_3_3();
    contact_cases();
    config_checks();
    return check_done("test_kin");
}
