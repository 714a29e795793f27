/* test_metrics - curve metrics against hand-computed values. */
#include <math.h>
#include "check.h"
#include "fit/metrics.h"

#define N 1000

static double m[N], c[N];

/* A crash-like pulse with a ripple in m[]. */
static void pulse(void)
{
    for (int i = 0; i < N; i++) m[i] = -20 * sin(M_PI * i / (N - 1)) + 0.3 * cos(17.0 * i);
}

/* A sine over five whole periods in m[]. */
static void sine(void)
{
    for (int i = 0; i < N; i++) m[i] = sin(2 * M_PI * 5 * i / N);
}

/* Four points worked by hand: residuals c - m = {1, 0, -2, 0}, peak 4. */
static void four_points_give_the_hand_worked_metrics(void)
{
    double sm, sp, sc, mean, std;
    const double a[4] = {1, 2, 3, 4}, b[4] = {2, 2, 1, 4};
    CHECK_NEAR(metrics_rmse(a, b, 4), sqrt(5.0 / 4), 1e-15, "RMSE of 4 points");
    CHECK_NEAR(metrics_mae(a, b, 4), 0.75, 1e-15, "MAE of 4 points");
    metrics_anova(a, b, 4, &mean, &std);
    CHECK_NEAR(mean, -0.0625, 1e-15, "ANOVA mean of {.25, 0, -.5, 0}");
    CHECK_NEAR(std, sqrt(0.296875 / 4), 1e-15, "ANOVA std of {.25, 0, -.5, 0}");
    /* sum m^2 = 30, sum c^2 = 25, sum m c = 2 + 4 + 3 + 16 = 25 */
    metrics_sprague_geers(a, b, 4, &sm, &sp, &sc);
    CHECK_NEAR(sm, sqrt(25.0 / 30) - 1, 1e-15, "S-G M of 4 points");
    CHECK_NEAR(sp, acos(25 / sqrt(750.0)) / M_PI, 1e-15, "S-G P of 4 points");
    CHECK_NEAR(sc, hypot(sm, sp), 1e-15, "S-G C = hypot(M, P)");
}

/* Identical curves: every error zero (P to sqrt(eps): acos near 1). */
static void identical_curves_score_zero(void)
{
    double sm, sp, sc;
    pulse();
    for (int i = 0; i < N; i++) c[i] = m[i];
    metrics_sprague_geers(m, c, N, &sm, &sp, &sc);
    CHECK_NEAR(sm, 0, 1e-14, "S-G M of identical curves");
    CHECK_NEAR(sp, 0, 1e-6, "S-G P of identical curves");   /* acos near 1: sqrt(eps) */
    CHECK_NEAR(metrics_rmse(m, c, N), 0, 0, "RMSE of identical curves");
}

/* A curve scaled by s: magnitude error only, M = s - 1, P = 0. */
static void scaled_curve_has_magnitude_error_only(void)
{
    double sm, sp, sc;
    pulse();
    for (int i = 0; i < N; i++) c[i] = 1.25 * m[i];
    metrics_sprague_geers(m, c, N, &sm, &sp, &sc);
    CHECK_NEAR(sm, 0.25, 1e-14, "S-G M of a curve scaled by 1.25");
    CHECK_NEAR(sp, 0, 1e-6, "S-G P of a scaled curve");
    CHECK_NEAR(sc, 0.25, 1e-6, "S-G C of a scaled curve");
}

/* A sine shifted by phi over whole periods: sum m c / norms = cos(phi), so
 * P = phi / pi = 1/3 for pi/3 and M = 0. */
static void shifted_sine_has_phase_error_only(void)
{
    double sm, sp, sc;
    sine();
    for (int i = 0; i < N; i++) c[i] = sin(2 * M_PI * 5 * i / N - M_PI / 3);
    metrics_sprague_geers(m, c, N, &sm, &sp, &sc);
    CHECK_NEAR(sp, 1.0 / 3, 1e-12, "S-G P of a sine shifted by pi/3");
    CHECK_NEAR(sm, 0, 1e-12, "S-G M of a shifted sine");
}

/* A curve of the opposite sign: P = 1 (cos(phi) = -1). */
static void inverted_curve_has_phase_error_one(void)
{
    double sm, sp, sc;
    sine();
    for (int i = 0; i < N; i++) c[i] = -m[i];
    metrics_sprague_geers(m, c, N, &sm, &sp, &sc);
    CHECK_NEAR(sp, 1, 1e-12, "S-G P of an inverted curve");
}

/* metrics_compare on the four hand-worked points and speeds 1 m/s, travels
 * 2 cm off: in km/h, cm, g and percent (ANOVA's signs flipped). */
static const double am[4] = {-1, -2, -3, -4}, ac[4] = {-2, -2, -1, -4};

static void compare_reports_units_and_percentages(void)
{
    const double vm[4] = {10, 9, 8, 7}, vc[4] = {11, 10, 9, 8};  /* 1 m/s off */
    const double xm[4] = {0, .1, .2, .3}, xc[4] = {.02, .12, .22, .32}; /* 2 cm off */
    metrics_t r;
    metrics_compare(&r, am, ac, vm, vc, xm, xc, 4);
    CHECK_NEAR(r.rmse_vel_kmh, 3.6, 1e-12, "RMSE velocity in km/h");
    CHECK_NEAR(r.rmse_disp_cm, 2, 1e-12, "RMSE displacement in cm");
    CHECK_NEAR(r.rmse_accel_g, sqrt(5.0 / 4), 1e-15, "RMSE accel in g");
    CHECK_NEAR(r.anova_mean, 6.25, 1e-12, "ANOVA mean in % (signs flipped)");
    CHECK_NEAR(r.sg_m, 100 * (sqrt(25.0 / 30) - 1), 1e-12, "S-G M in %");
}

/* Without speed and travel curves their RMSE is NAN, not zero. */
static void compare_without_speed_or_travel_gives_nan(void)
{
    metrics_t r;
    metrics_compare(&r, am, ac, NULL, NULL, NULL, NULL, 4);
    CHECK(isnan(r.rmse_vel_kmh) && isnan(r.rmse_disp_cm), "absent v, x give NAN");
}

int main(void)
{
    four_points_give_the_hand_worked_metrics();
    identical_curves_score_zero();
    scaled_curve_has_magnitude_error_only();
    shifted_sine_has_phase_error_only();
    inverted_curve_has_phase_error_one();
    compare_reports_units_and_percentages();
    compare_without_speed_or_travel_gives_nan();
    return check_done("test_metrics");
}
