/* test_criteria - OLC, HIC and the 3 ms clip (standards/criteria.h)
 * against closed forms and a hand-computed case.
 *
 * OLC, constant deceleration a from v0: the occupant's relative travel in
 * free flight is a t^2 / 2, so t1 = sqrt(2 * 0.065 / a) with relative speed
 * u1 = a t1; restrained at OLC it closes u1 at OLC - a over 235 mm:
 * u1^2 / (2 (OLC - a)) = 0.235, so OLC = a (1 + 0.065 / 0.235) = a 0.3 / 0.235
 * (1.2766 a), t2 = t1 + u1 / (OLC - a), for any constant a (the pulse
 * kept on through zero speed).
 *
 * OLC, hand-computed: 56 km/h (15.5556 m/s), 20 g (196.133 m/s^2) until the
 * car stops at ts = 79.31 ms, then at rest. t1 = sqrt(0.13 / 196.133) =
 * 25.745 ms (before ts). The constant-pulse answer would put t2 at 118.8 ms,
 * after ts, so the car is at rest at t2: the occupant's speed there is 0,
 * t2 = t1 + v0 / OLC, and its travel from t1, v0^2 / (2 OLC), is the car's
 * from t1 to rest, v(t1)^2 / (2 a) = (15.5556 - 5.0494)^2 / 392.266 =
 * 0.28138 m, plus 0.235 m: OLC = 15.5556^2 / (2 x 0.51638) = 234.30 m/s^2 =
 * 23.892 g, t2 = 25.745 + 66.39 = 92.14 ms (after ts: consistent).
 *
 * HIC of a half-sine A sin(pi t / T): a window of width w centred on the
 * peak holds the integral (2 A T / pi) sin(x), x = pi w / (2 T), so
 * HIC(w) = w ((2 A T / (pi w)) sin x)^2.5, largest where tan x = 5 x / 3
 * (x* = 1.0528, w* = 0.6702 T) when w* fits the limit, else at w = the
 * limit. The 3 ms clip of a half-sine, cumulative and continuous alike:
 * A cos(pi 3 ms / (2 T)).
 */
#include <math.h>
#include <stdio.h>
#include "check.h"
#include "cs_real.h"
#include "standards/criteria.h"

/* |got - want| <= tol, the message formatted */
#define NEAR(got, want, tol, ...) CHECK(fabs((got) - (want)) <= (tol), __VA_ARGS__)

/* HIC of the half-sine by its closed form (above); x* by bisection. */
static double hic_half_sine(double A, double T, double tmax)
{
    double lo = 0.5, hi = 1.5;
    for (int i = 0; i < 200; i++) {
        double m = 0.5 * (lo + hi);
        if (tan(m) < 5.0 * m / 3.0) lo = m; else hi = m;
    }
    double w = fmin(2.0 * T * lo / M_PI, tmax), x = M_PI * w / (2.0 * T);
    return w * pow(2.0 * A * T / (M_PI * w) * sin(x), 2.5);
}

#define DT 1e-5
#define N 20001   /* 0.2 s */
static double v[N], a[N];

/* OLC of a constant pulse of 10, 20, 30 g from 64 km/h against its closed
 * form: OLC = 1.2766 a, t1 = sqrt(2 x 0.065 / a), t2 = t1 + u1 / (OLC - a). */
static void olc_of_constant_pulse_is_1_2766_a(void)
{
    const double dt = DT, g = CS_G;
    size_t n = N;
    for (double ag = 10; ag <= 30; ag += 10) {
        double acc = ag * g, v0 = 64 / 3.6, olc, t1, t2;
        int why;
        for (size_t i = 0; i < n; i++) v[i] = v0 - acc * (double)i * dt;   /* constant all through */
        CHECK(olc_compute(v, n, dt, &olc, &t1, &t2, &why) == 0, "OLC of %g g constant", ag);
        double t1c = sqrt(2 * OLC_FREE_M / acc), u1 = acc * t1c, olcc = acc * 0.3 / 0.235;
        double t2c = t1c + u1 / (olcc - acc);
        NEAR(olc / g, olcc / g, 1e-4 * olcc / g, "%g g constant: OLC %.5f g, 1.2766 a = %.5f g", ag, olc / g,
             olcc / g);
        NEAR(t1, t1c, 2e-7, "%g g: t1 %.7f s, want %.7f", ag, t1, t1c);
        NEAR(t2, t2c, 2e-6, "%g g: t2 %.7f s, want %.7f", ag, t2, t2c);
    }
}

/* The hand case's speed: 56 km/h, 20 g until the car stops, then at rest. */
static void hand_case_speed(void)
{
    double v0 = 56 / 3.6, acc = 20 * CS_G;
    for (size_t i = 0; i < N; i++) v[i] = fmax(v0 - acc * (double)i * DT, 0.0);
}

/* OLC when the car stops before the occupant is restrained: the hand-computed
 * 23.892 g, t1 25.745 ms, t2 92.14 ms (above). */
static void olc_of_car_at_rest_is_the_hand_value(void)
{
    double olc, t1, t2;
    int why;
    hand_case_speed();
    CHECK(olc_compute(v, N, DT, &olc, &t1, &t2, &why) == 0, "OLC of the hand case");
    CHECK_NEAR(olc / CS_G, 23.892, 0.002, "hand case: OLC 23.892 g");
    CHECK_NEAR(t1 * 1e3, 25.745, 0.002, "hand case: t1 25.745 ms");
    CHECK_NEAR(t2 * 1e3, 92.14, 0.01, "hand case: t2 92.14 ms");
}

/* Too short a record for OLC: refused with the reason (no free flight of
 * 65 mm by 20 ms, restraint not done by 50 ms, from the hand case's t1, t2). */
static void olc_refuses_a_short_record_with_its_reason(void)
{
    double olc, t1, t2;
    int why;
    hand_case_speed();
    CHECK(olc_compute(v, 2000, DT, &olc, &t1, &t2, &why) != 0 && why == 1, "20 ms: no 65 mm of free flight");
    CHECK(olc_compute(v, 5000, DT, &olc, &t1, &t2, &why) != 0 && why == 2, "50 ms: restraint not done");
}

static const struct {
    double A, T;
} hs[] = {{80, 0.010}, {60, 0.040}, {150, 0.006}};

/* The half-sine hs[k] starting at sample i0 = 2000 of a 0.1 s record in a[]; returns its length. */
static size_t half_sine(size_t k, size_t i0)
{
    double A = hs[k].A, T = hs[k].T;
    size_t m = (size_t)lround(0.1 / DT) + 1;
    for (size_t i = 0; i < m; i++) {
        double t = ((double)i - (double)i0) * DT;
        a[i] = t >= 0 && t <= T ? A * sin(M_PI * t / T) : 0.0;
    }
    return m;
}

/* HIC15 and HIC36 of three half-sines against the closed form (above): the
 * value within 0.2 %, the window 0.6702 T (or the limit) centred on the peak. */
static void hic_of_half_sine_is_the_closed_form(void)
{
    const double dt = DT;
    for (size_t k = 0; k < sizeof hs / sizeof hs[0]; k++) {
        double A = hs[k].A, T = hs[k].T, h, t1, t2;
        size_t i0 = 2000, m = half_sine(k, i0);
        for (int lim = 15; lim <= 36; lim += 21) {
            double want = hic_half_sine(A, T, lim * 1e-3);
            CHECK(hic_compute(a, m, dt, lim * 1e-3, &h, &t1, &t2) == 0, "HIC%d runs", lim);
            NEAR(h, want, 2e-3 * want, "HIC%d of %g g x %g ms: %.2f (closed form %.2f)", lim, A, T * 1e3, h, want);
            double w = fmin(0.6702 * T, lim * 1e-3), mid = (double)i0 * dt + T / 2;
            NEAR(t2 - t1, w, 2 * dt + 1e-4 * T, "HIC%d window %.3f ms, want %.3f", lim, (t2 - t1) * 1e3, w * 1e3);
            NEAR(0.5 * (t1 + t2), mid, 2 * dt, "HIC%d window centred on the peak", lim);
        }
    }
}

/* The 3 ms clip of a half-sine, cumulative and continuous alike, against
 * its closed form A cos(pi 3 ms / (2 T)). */
static void clip_3ms_of_half_sine_is_a_cos(void)
{
    for (size_t k = 0; k < sizeof hs / sizeof hs[0]; k++) {
        double A = hs[k].A, T = hs[k].T;
        size_t m = half_sine(k, 2000);
        double cum, cont, want = A * cos(M_PI * 0.003 / (2 * T));
        CHECK(clip_compute(a, m, DT, 0.003, &cum, &cont) == 0, "3 ms clip runs");
        NEAR(cum, want, 1e-4 * A, "3 ms clip (cumulative) of %g g x %g ms: %.3f (closed form %.3f)", A, T * 1e3,
             cum, want);
        NEAR(cont, want, 1e-4 * A, "3 ms clip (continuous): %.3f", cont);
    }
}

/* Two 2 ms humps of 100 g, 10 ms apart: 4 ms above in all, at most 2 ms
 * unbroken, so the cumulative clip holds 100 g and the continuous one 0 (by hand). */
static void clip_cumulative_counts_broken_humps(void)
{
    size_t m = 3001;
    for (size_t i = 0; i < m; i++) {
        double t = (double)i * DT;
        a[i] = (t >= 0.005 && t <= 0.007) || (t >= 0.017 && t <= 0.019) ? 100.0 : 0.0;
    }
    double cum, cont;
    CHECK(clip_compute(a, m, DT, 0.003, &cum, &cont) == 0, "two humps");
    CHECK(cum > 99 && cont < 1, "two humps: cumulative %.2f g (held 4 ms), continuous %.2f g", cum, cont);
}

/* A record of 1 ms has no 3 ms clip: refused. */
static void clip_refuses_a_record_shorter_than_3ms(void)
{
    double cum, cont;
    for (size_t i = 0; i < 100; i++) a[i] = 0.0;
    CHECK(clip_compute(a, 100, DT, 0.003, &cum, &cont) != 0, "1 ms record: no 3 ms clip");
}

int main(void)
{
    olc_of_constant_pulse_is_1_2766_a();
    olc_of_car_at_rest_is_the_hand_value();
    olc_refuses_a_short_record_with_its_reason();
    hic_of_half_sine_is_the_closed_form();
    clip_3ms_of_half_sine_is_a_cos();
    clip_cumulative_counts_broken_humps();
    clip_refuses_a_record_shorter_than_3ms();
    return check_done("test_criteria");
}
