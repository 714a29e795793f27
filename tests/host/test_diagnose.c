/* test_diagnose - the diagnosis's statistics and windows against
 * hand-derived values and closed forms (host_sim/diagnose.h). */
#include <math.h>
#include <string.h>
#include "check.h"
#include "diagnose/diagnose.h"
#include "diagnose/ext.h"
#include "models/pwlpm.h"
#include "standards/j211.h"

/* A 1500 kg car at 15 m/s on n samples of 0.1 ms, record arrays a, v, x. */
static diag_pulse_t car_pulse(double *a, double *v, double *x, size_t n)
{
    diag_pulse_t p;
    memset(&p, 0, sizeof p);
    p.n = n;
    p.dt_s = 1e-4;
    p.a_g = a; p.v_ms = v; p.x_m = x;
    p.mass_kg = 1500;
    p.v0_ms = 15;
    return p;
}

/* Model kind `kind` for that car at 54 km/h (extension values 0): a crush
 * law of constant k (N/m) and c (Ns/m), knots at 0.2 and 0.5 m of a 1 m
 * upper knot, rate knots at 3 and 8 m/s. */
static model_t car_model(const char *kind, double k, double c)
{
    model_t m;
    memset(&m, 0, sizeof m);
    m.kind = model_kind(kind);
    m.p[PWLPM_MASS_KG] = 1500;
    m.p[PWLPM_V0_KMH] = m.p[PWLPM_VCAL_KMH] = 54;
    for (int j = 0; j < 4; j++) {
        m.p[PWLPM_K1 + j] = k;
        m.p[PWLPM_C1 + j] = c;
    }
    m.p[PWLPM_X1_M] = 0.2;
    m.p[PWLPM_X2_M] = 0.5;
    m.p[PWLPM_CM_M] = 1;
    m.p[PWLPM_V1_MS] = 3;
    m.p[PWLPM_V2_MS] = 8;
    return m;
}

/* The N_eff of a w-point moving average is sum h^2 / (sum h)^2 = 1/w. */
static void n_eff_of_a_w_point_average_is_1_over_w(void)
{
    double box[5] = {0.2, 0.2, 0.2, 0.2, 0.2};
    CHECK_NEAR(diag_neff_ratio(box, 5), 0.2, 1e-12, "N_eff ratio of a 5-point boxcar");
}

/* Phaseless CFC 60 = |H|^2 of a 2-pole Butterworth with f0 = 2.0775*60 Hz:
 * noise bandwidth f0 * int_0^inf du / (1 + u^4)^2 = f0 * 3 pi / (8 sqrt 2),
 * so N_eff / N = 2 * f0 * 0.83304 / fs (bilinear warping negligible), 1 %. */
static void n_eff_of_cfc60_is_its_noise_bandwidth(void)
{
    double f0 = 2.0775 * 60, enbw = f0 * 3 * M_PI / (8 * sqrt(2.0));
    CHECK_REL(diag_neff_ratio_cfc(10000, 60), 2 * enbw / 10000, 0.01, "N_eff ratio, CFC 60 at 10 kHz");
    CHECK_REL(diag_neff_ratio_cfc(20000, 60), 2 * enbw / 20000, 0.01, "N_eff ratio, CFC 60 at 20 kHz");
}

/* BIC on N_eff, by hand: 10 ln(2/100) + 3 ln 10; extra parameters cost at
 * equal SSR. */
static void bic_on_n_eff_charges_each_parameter(void)
{
    CHECK_NEAR(diag_ic(2, 100, 10, 3), 10 * log(0.02) + 3 * log(10.0), 1e-12, "BIC on N_eff");
    CHECK(diag_ic(1, 100, 30, 14) - diag_ic(1, 100, 30, 12) > 0, "extra parameters cost at equal SSR");
}

/* The misfit test's band: CFC 60 then three w-point moving averages; for
 * w >> the CFC's memory the chain is the quadratic B-spline, whose integral
 * of squares is 11/20, so N_eff / N = 0.55 / w (w = 251 at 10 kHz, 501 at
 * 20 kHz), 3 %. */
static void n_eff_below_40hz_is_the_quadratic_b_spline_s(void)
{
    CHECK_REL(diag_neff_ratio_low(10000, 60, 40), 0.55 / 251, 0.03, "N_eff ratio below 40 Hz at 10 kHz");
    CHECK_REL(diag_neff_ratio_low(20000, 60, 40), 0.55 / 501, 0.03, "N_eff ratio below 40 Hz at 20 kHz");
}

/* One moving average over 1/150 s after CFC 60: no closed form, but it lies
 * between the CFC's own ratio and the boxcar's 1/w (both filters). */
static void n_eff_below_150hz_lies_below_the_cfc_s_and_the_boxcar_s(void)
{
    double rb = diag_neff_ratio_band(10000, 60, 150);
    CHECK(rb < diag_neff_ratio_cfc(10000, 60) && rb < 1.0 / 67 && rb > 0.5 / 67, "N_eff ratio below 150 Hz %g", rb);
}

/* Quantiles against published tables (Abramowitz-Stegun 26.7, 26.9): chi2
 * 0.99 with 4 and 10 dof 13.277, 23.209; t 0.99 with 5, 10, 30 dof 3.365,
 * 2.764, 2.457. */
static void quantiles_match_the_published_tables(void)
{
    CHECK_REL(diag_chi2_quantile(4, 2.326348), 13.277, 0.01, "chi2 0.99 quantile, 4 dof");
    CHECK_REL(diag_chi2_quantile(10, 2.326348), 23.209, 0.005, "chi2 0.99 quantile, 10 dof");
    CHECK_REL(diag_t_quantile(5, 2.326348), 3.365, 0.03, "t 0.99 quantile, 5 dof");
    CHECK_REL(diag_t_quantile(10, 2.326348), 2.764, 0.01, "t 0.99 quantile, 10 dof");
    CHECK_REL(diag_t_quantile(30, 2.326348), 2.457, 0.002, "t 0.99 quantile, 30 dof");
}

/* Batch means by hand: blocks of 2 of {1,3, 2,4, 6,8} have means 2, 3, 7,
 * std sqrt(7), so se = sqrt(7/3); one block is too few. */
static void batch_means_give_the_standard_error_by_hand(void)
{
    double y[6] = {1, 3, 2, 4, 6, 8};
    int nb;
    CHECK_NEAR(diag_mean_se(y, 6, 2, &nb), sqrt(7.0 / 3), 1e-12, "batch-means standard error");
    CHECK(nb == 3, "three blocks, got %d", nb);
    CHECK(isnan(diag_mean_se(y, 6, 6, &nb)), "one block: no standard error");
}

enum { N = 4000 };   /* 0.4 s at 10 kHz */

/* The rms above 40 Hz of 3 + 0.5 sin(2 pi 500 t) is the sine's, 0.5/sqrt 2 (3 %). */
static void rms_above_40hz_of_a_500hz_sine_is_the_sine_s(void)
{
    static double x[N];
    for (int i = 0; i < N; i++) x[i] = 3 + 0.5 * sin(2 * M_PI * 500 * i / 10000.0);
    CHECK_REL(diag_rms_above(x, N, 10000, 40), 0.5 / sqrt(2.0), 0.03, "rms above 40 Hz of a 500 Hz sine");
}

/* The standard deviation of a constant is 0. */
static void std_of_a_constant_is_zero(void)
{
    double box[5] = {0.2, 0.2, 0.2, 0.2, 0.2};
    CHECK_NEAR(diag_std(box, 5), 0, 1e-15, "std of a constant");
}

/* The band 40-100 Hz at 10 kHz: a moving average over 101 samples less three
 * over 251. A w-point average passes a sine of f with the Dirichlet kernel
 * D = sin(pi f w / fs) / (w sin(pi f / fs)), so 70 Hz passes with
 * D(101) - D(251)^3 = 0.360 (0.2 %); a constant is gone. */
static void midpass_passes_70hz_by_the_dirichlet_kernels(void)
{
    static double s70[N], band[N];
    for (int i = 0; i < N; i++) s70[i] = 2 + sin(2 * M_PI * 70 * i / 10000.0);
    CHECK(diag_midpass(s70, N, 251, 101, band) == 0, "midpass runs");
    double ph = M_PI * 70 / 10000, amp = 0;
    double g = sin(ph * 101) / (101 * sin(ph)) - pow(sin(ph * 251) / (251 * sin(ph)), 3);
    for (int i = 1000; i < 3000; i++) amp = fmax(amp, fabs(band[i]));
    CHECK_REL(amp, g, 0.002, "70 Hz sine through the 40-100 Hz band");
}

/* The noise reading below 40 Hz from the band above rests on white noise
 * carrying the two bands' ratio: Monte Carlo through the same chain (a second
 * algorithm: sample statistics, not the impulse response), 15 % and 5 %. */
static void white_noise_carries_the_bands_ratios(void)
{
    enum { NM = 40000 };
    static double wn[NM], lo[NM], mid[NM];
    unsigned long long st = 12345;
    for (int i = 0; i < NM; i++) { /* sum of 12 uniforms - 6: unit variance */
        double s = -6;
        for (int k = 0; k < 12; k++) {
            st = st * 6364136223846793005ull + 1442695040888963407ull;
            s += (double)(st >> 11) / 9007199254740992.0;
        }
        wn[i] = s;
    }
    CHECK(j211_filter(wn, wn, NM, 10000, 60, J211_SAE) == 0, "CFC 60 on white noise");
    double ref = 0, sl = 0, sm = 0;
    diag_lowpass(wn, NM, 251, lo);
    diag_midpass(wn, NM, 251, 101, mid);
    for (int i = 2000; i < NM - 2000; i++) { ref += wn[i] * wn[i]; sl += lo[i] * lo[i]; sm += mid[i] * mid[i]; }
    CHECK_REL(sqrt(sl / ref), diag_low_ratio_cfc(10000, 60, 40), 0.15, "white noise below 40 Hz, share");
    CHECK_REL(sqrt(sm / ref), diag_mid_ratio_cfc(10000, 60, 40, 100), 0.05, "white noise 40-100 Hz, share");
}

/* Phases with t_mc = 70 ms (+-10.5 ms "around") and separation at 120 ms:
 * loading, around maximum crush, unloading, separated. */
static void phases_change_at_max_crush_and_separation(void)
{
    CHECK(diag_phase_at(0.030, 0.07, 0.12) == PH_LOADING, "30 ms is loading");
    CHECK(diag_phase_at(0.065, 0.07, 0.12) == PH_MAX_CRUSH, "65 ms is around maximum crush");
    CHECK(diag_phase_at(0.100, 0.07, 0.12) == PH_UNLOADING, "100 ms is unloading");
    CHECK(diag_phase_at(0.130, 0.07, 0.12) == PH_SEPARATED, "130 ms is after separation");
}

/* A 0.5 g step residual over 80-100 ms in acceleration (velocity and crush
 * residuals zero), with the window scales 20, 15, 0.6. */
static double step_ra[N], zero[N];
static const double scale[3] = {20, 15, 0.6};
static const double *step_residual(void)
{
    for (int i = 0; i < N; i++) step_ra[i] = (i >= 800 && i < 1000) ? 0.5 : 0;
    return step_ra;
}

/* The step against 0.1 g noise gives one window, 80-100 ms within the 2.5 ms
 * half-width of the smoothing, unloading, in acceleration. */
static void a_step_residual_gives_one_window_in_its_place(void)
{
    diag_window_t w[4];
    int nw = diag_windows(step_residual(), zero, zero, N, 1e-4, 0.1, 0.07, 0.12, scale, w, 4);
    CHECK(nw == 1, "one window, got %d", nw);
    if (nw >= 1) {
        CHECK_NEAR(w[0].t_start_s, 0.080, 0.003, "window start");
        CHECK_NEAR(w[0].t_end_s, 0.100, 0.003, "window end");
        CHECK(w[0].phase == PH_UNLOADING, "window phase %d", w[0].phase);
        CHECK(w[0].quantity == Q_ACCEL, "window quantity %d", w[0].quantity);
    }
}

/* The same residual below the threshold (0.5 g < 2.5 * 0.25 g): no window. */
static void no_window_under_the_noise(void)
{
    diag_window_t w[4];
    CHECK(diag_windows(step_residual(), zero, zero, N, 1e-4, 0.25, 0.07, 0.12, scale, w, 4) == 0,
          "no window under the noise");
}

/* (The catalogue's contract, every extension heading its parameters with
 * the pwlpm's, ...: test_catalogue.) */

/* The barrier's bent-back starts (ext.h adapt): the face's support kb in
 * series with the crush k gives back the rigid-barrier fit's secant
 * stiffness, 1 / (1/k + 1/kb) = k_eff, and the knots move to the crush
 * d = x k_eff / k; a support too soft for the fit (k_eff >= 0.75 kb) caps k
 * at 4 k_eff. */
static void barrier_starts_keep_the_rigid_fit_s_secant_stiffness(void)
{
    const ext_t *e = ext_of(model_kind("barrier_compliance"));
    CHECK(e && e->adapt, "barrier_compliance has bent-back starts");
    if (!e || !e->adapt) return;
    double q[EXT_N_BASE + 2] = {0}, ke[4] = {2e5, 4e5, 3e5, 9e5};
    q[EXT_N_BASE] = 800;
    q[EXT_N_BASE + 1] = 20;
    double kb = 800 * pow(2 * M_PI * 20, 2); /* 1.26e7 N/m */
    ke[3] = 0.8 * kb;
    for (int j = 0; j < 4; j++) q[PWLPM_K1 + j] = ke[j];
    q[PWLPM_X1_M] = 0.2;
    q[PWLPM_X2_M] = 0.45;
    e->adapt(q);
    for (int j = 0; j < 3; j++)
        CHECK_REL(1 / (1 / q[PWLPM_K1 + j] + 1 / kb), ke[j], 1e-12, "series pair gives k_eff back");
    CHECK_REL(q[PWLPM_K4], 4 * ke[3], 1e-12, "too soft a support: k capped at 4 k_eff");
    CHECK_REL(q[PWLPM_X1_M], 0.2 * ke[1] / q[PWLPM_K2], 1e-12, "x1 moves to the crush");
    CHECK_REL(q[PWLPM_X2_M], 0.45 * ke[2] / q[PWLPM_K3], 1e-12, "x2 moves to the crush");
}

/* The barrier's moving support (ext.h support): a face of 600 kg on a 20 Hz
 * support (10% damping) under a force step F0 from t = 0 moves as
 * y = F0/kb (1 - e^(-zeta w t) (cos wd t + zeta/sqrt(1 - zeta^2) sin wd t)),
 * within 1 % of F0/kb, and the hook takes that from the car's travel x (here 0). */
static void barrier_face_under_a_step_moves_as_a_damped_oscillator(void)
{
    const ext_t *e = ext_of(model_kind("barrier_compliance"));
    CHECK(e && e->support, "barrier_compliance has a moving support");
    enum { NF = 2000 };
    static double fs[NF], xs[NF], vs[NF];
    const double ext[2] = {600, 20}, wn = 2 * M_PI * 20, z = 0.1, kb = 600 * wn * wn, fstep = 2e5;
    for (int i = 0; i < NF; i++) { fs[i] = fstep; xs[i] = vs[i] = 0; }
    if (e && e->support) e->support(ext, fs, NF, 1e-4, xs, vs);
    double wd = wn * sqrt(1 - z * z), err = 0;
    for (int i = 0; i < NF; i++) {
        double t = i * 1e-4, y = fstep / kb * (1 - exp(-z * wn * t) * (cos(wd * t) + z / sqrt(1 - z * z) * sin(wd * t)));
        err = fmax(err, fabs(-xs[i] - y));
    }
    CHECK(err < 0.01 * fstep / kb, "face under a step = damped oscillator: %.2g of F0/kb", err / (fstep / kb));
}

/* The finding's refinement (diag_refine_ext) on a record made by the core
 * itself: a 1500 kg car at 54 km/h, linear crush 1.5 MN/m, into a 600 kg
 * face on a 25 Hz support; the fit in the wrong basin (a 3000 kg face on
 * 8 Hz, the crush softened to 0.7 MN/m) and LM from there. Made once. */
enum { NR = 2000 };
static struct {
    double a[NR], v[NR], x[NR];
    diag_pulse_t p;
    model_t truth, wrong, lm;
    diag_sim_t s;
    double ssr_wrong, ssr_lm;
} face;

static void face_record(void)
{
    static int made;
    if (made) return;
    made = 1;
    face.p = car_pulse(face.a, face.v, face.x, NR);
    model_t m = car_model("barrier_compliance", 1.5e6, 2e4);
    m.p[EXT_N_BASE] = 600;
    m.p[EXT_N_BASE + 1] = 25;
    face.truth = m;
    CHECK(diag_sim_alloc(&face.s, NR) == 0 && diag_simulate(&m, &face.p, &face.s) == 0,
          "simulate the car into the face");
    memcpy(face.a, face.s.a_g, sizeof face.a);
    memcpy(face.v, face.s.v_ms, sizeof face.v);
    memcpy(face.x, face.s.x_m, sizeof face.x);
    model_t wr = m;
    wr.p[EXT_N_BASE] = 3000;
    wr.p[EXT_N_BASE + 1] = 8;
    for (int j = 0; j < 4; j++) wr.p[PWLPM_K1 + j] = 0.7e6;
    face.ssr_wrong = diag_ssr(&wr, &face.p, &face.s);
    face.wrong = face.lm = wr;
    face.ssr_lm = diag_polish(&face.lm, &face.p);
}

/* From the wrong basin LM alone stays there (its face over twice the true mass). */
static void lm_alone_stays_in_the_wrong_basin(void)
{
    face_record();
    CHECK(face.ssr_lm < face.ssr_wrong && face.lm.p[EXT_N_BASE] > 2 * 600,
          "LM alone stays in the wrong basin (%.0f kg, %.3g g^2)", face.lm.p[EXT_N_BASE], face.ssr_lm);
}

/* The refinement's starts, each with the crush law found on the support's
 * motion, reach the true face: SSR below 1e-6 of LM's, the face mass within
 * 5 %, the support's frequency 3 %. */
static void refinement_reaches_the_true_face(void)
{
    face_record();
    model_t wr = face.wrong;
    CHECK(diag_refine_ext(&wr, &face.p) == 1, "the refinement finds a better fit");
    double ssr_ref = diag_ssr(&wr, &face.p, &face.s);
    CHECK(ssr_ref < 1e-6 * face.ssr_lm, "refined SSR %.3g against LM's %.3g g^2", ssr_ref, face.ssr_lm);
    CHECK_REL(wr.p[EXT_N_BASE], 600, 0.05, "face mass recovered");
    CHECK_REL(wr.p[EXT_N_BASE + 1], 25, 0.03, "support frequency recovered");
}

/* An extension without a moving support is left as it is by the refinement. */
static void an_extension_without_a_support_is_left_as_it_is(void)
{
    face_record();
    model_t r = face.truth;
    r.kind = model_kind("braking_friction");
    CHECK(diag_refine_ext(&r, &face.p) == 0, "an extension without a support is left as it is");
}

/* Extensions against closed forms, through the diagnosis's own simulation
 * (firmware integrator + CFC 60): a vehicle whose crush law is negligible
 * (k, c at their floors) on a 0.2 s grid at 10 kHz. One simulation through
 * every case below, in order. */
enum { NS = 2000 };
static struct {
    double a[NS], v[NS], x[NS];
    double clean[NS];   /* the spring car's acceleration, unmounted */
    diag_pulse_t p;
    diag_sim_t s;
    int ready;          /* braking_friction registered and the simulation allocated */
} fl;

/* mu = 0.5: a = -0.5 g while moving, v(t) = v0 - 0.5 g t (at 0.1 s). */
static void braking_friction_decelerates_at_mu_g(void)
{
    fl.p = car_pulse(fl.a, fl.v, fl.x, NS);
    model_t m = car_model("braking_friction", 10, 1);
    CHECK(m.kind != NULL, "braking_friction is a registered kind");
    if (!m.kind) return;
    fl.ready = 1;
    m.p[EXT_N_BASE] = 0.5;
    CHECK(diag_sim_alloc(&fl.s, NS) == 0 && diag_simulate(&m, &fl.p, &fl.s) == 0, "simulate braking_friction");
    CHECK_NEAR(fl.s.a_g[1000], -0.5, 0.003, "friction deceleration at 0.1 s (g)");
    CHECK_NEAR(fl.s.v_ms[1000], 15 - 0.5 * CS_G * 0.1, 0.01, "friction velocity at 0.1 s (m/s)");
}

/* A sensor offset of 1.25 g is read as it is: the crush force of the floor
 * values is ~1e-3 g. */
static void sensor_offset_is_read_as_it_is(void)
{
    if (!fl.ready) return;
    model_t m = car_model("sensor_offset", 10, 1);
    m.p[EXT_N_BASE] = 1.25;
    CHECK(diag_simulate(&m, &fl.p, &fl.s) == 0, "simulate sensor_offset");
    CHECK_NEAR(fl.s.a_g[1000], 1.25, 0.003, "offset read at 0.1 s (g)");
}

/* The spring car: a linear spring (k 1e6 N/m, a 4.1 Hz half sine of 1500 kg). */
static model_t spring_car(void)
{
    return car_model("pwlpm", 1e6, 1);
}

/* The sensor mount, read as a - c a'' on the spring car. A record built
 * with a known c (by the second difference, independently of
 * diagnose_fit.c) gives c back; beyond a unit mount at 150 Hz,
 * 1/(2 pi 150)^2 = 1.126e-6 s^2, it stops there; of the wrong sign (a mount
 * reads -a''/w^2, never +) it is 0. */
static void mount_coefficient_comes_back_from_a_mounted_record(void)
{
    if (!fl.ready) return;
    model_t m = spring_car();
    CHECK(diag_simulate(&m, &fl.p, &fl.s) == 0, "simulate a linear spring");
    fl.p.mount = 1; /* from here the models carry the mount's term */
    memcpy(fl.clean, fl.s.a_g, sizeof fl.clean);
    const double cs[3] = {4e-7, 3e-6, -4e-7}, want[3] = {4e-7, 1 / (4 * M_PI * M_PI * 150 * 150), 0};
    for (int k = 0; k < 3; k++) {
        for (int i = 1; i + 1 < NS; i++)
            fl.a[i] = fl.clean[i] -
                      cs[k] * (fl.clean[i + 1] - 2 * fl.clean[i] + fl.clean[i - 1]) / (fl.p.dt_s * fl.p.dt_s);
        CHECK(diag_simulate(&m, &fl.p, &fl.s) == 0, "simulate against the mounted record");
        CHECK_NEAR(fl.s.mount_c, want[k], 1e-3 * 4e-7, "mount coefficient (s^2)");
    }
    fl.p.mount = 0;
}

/* The occupant's load: the spring car with an 80 kg occupant on a 10 Hz
 * belt, integrated as two masses by the core (the belt's force every
 * sub-step), against the one-mass model carrying the occupant's
 * acceleration as a measured load sample by sample (diag_simulate,
 * p.occ_load): within 0.005 g, where the unloaded car is 0.1 g off. */
static void loaded_one_mass_car_is_the_two_mass_car(void)
{
    if (!fl.ready) return;
    model_t m = spring_car();
    model_sys_t sys;
    char err[64];
    CHECK(model_build(&m, &sys, err, sizeof err) == 0, "build the spring car");
    double mo = 80, kb = mo * pow(2 * M_PI * 10, 2);
    sys.lpm.n_mass = 2;
    sys.lpm.mass_kg[0] = (cs_real)(1500 - mo);
    sys.lpm.mass_kg[1] = (cs_real)mo;
    model_kelvin_elem(&sys.lpm.elem[1], 1, 0, kb, 2 * 0.2 * sqrt(kb * mo), LPM_COMPRESSIVE);
    sys.lpm.n_elem = 2;
    static double occ[NS], veh[NS];
    lpm_state_t st;
    cs_real vv[LPM_MAX_MASS] = {15, 15};
    lpm_init(&st, &sys.lpm, vv);
    for (int i = 0; i < NS; i++) {
        veh[i] = st.acc[0] / CS_G;
        occ[i] = st.acc[1] / CS_G;
        lpm_step(&st, &sys.lpm, (cs_real)fl.p.dt_s, 4);
    }
    CHECK(j211_filter(veh, veh, NS, 1 / fl.p.dt_s, DIAG_CFC, J211_SAE) == 0, "filter the two-mass car");
    fl.p.occ_low_g = occ;
    fl.p.occ_kg = mo;
    fl.p.occ_load = 1;
    CHECK(diag_simulate(&m, &fl.p, &fl.s) == 0, "simulate the loaded car");
    double e = 0, e0 = 0;
    for (int i = 100; i < 1500; i++) { /* past the filters' different starts */
        e = fmax(e, fabs(fl.s.a_g[i] - veh[i]));
        e0 = fmax(e0, fabs(fl.clean[i] - veh[i]));
    }
    CHECK(e < 0.005 && e0 > 0.1, "loaded one-mass car = two-mass car: %.4f g (unloaded %.3f g)", e, e0);
    fl.p.occ_load = 0;
    fl.p.occ_low_g = NULL;
    memset(fl.a, 0, sizeof fl.a);
}

int main(void)
{
    n_eff_of_a_w_point_average_is_1_over_w();
    n_eff_of_cfc60_is_its_noise_bandwidth();
    bic_on_n_eff_charges_each_parameter();
    n_eff_below_40hz_is_the_quadratic_b_spline_s();
    n_eff_below_150hz_lies_below_the_cfc_s_and_the_boxcar_s();
    quantiles_match_the_published_tables();
    batch_means_give_the_standard_error_by_hand();
    rms_above_40hz_of_a_500hz_sine_is_the_sine_s();
    std_of_a_constant_is_zero();
    midpass_passes_70hz_by_the_dirichlet_kernels();
    white_noise_carries_the_bands_ratios();
    phases_change_at_max_crush_and_separation();
    a_step_residual_gives_one_window_in_its_place();
    no_window_under_the_noise();
    barrier_starts_keep_the_rigid_fit_s_secant_stiffness();
    barrier_face_under_a_step_moves_as_a_damped_oscillator();
    lm_alone_stays_in_the_wrong_basin();
    refinement_reaches_the_true_face();
    an_extension_without_a_support_is_left_as_it_is();
    braking_friction_decelerates_at_mu_g();
    sensor_offset_is_read_as_it_is();
    mount_coefficient_comes_back_from_a_mounted_record();
    loaded_one_mass_car_is_the_two_mass_car();
    diag_sim_free(&face.s);
    if (fl.ready) diag_sim_free(&fl.s);
    return check_done("test_diagnose");
}
