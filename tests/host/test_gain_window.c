/* test_gain_window - the finding's window (diagnose.h: diag_gain_window),
 * the shortest run holding a share of the augmented model's improvement,
 * against the closed form of a Gaussian. */
#include <math.h>
#include "check.h"
#include "diagnose/diagnose.h"

enum { N = 2000 };   /* 0.2 s at 10 kHz */
static double rg[N], rz[N];

/* A Gaussian bump of the base residual (sigma 5 ms at 80 ms) that the
 * augmented model removes: the improvement rb^2 is a Gaussian of sigma
 * 5/sqrt 2 ms, half of it within +-0.6745 of that: 80 -+ 2.385 ms (the
 * 1-sample smoothing leaves it as is). */
static void half_of_a_gaussian_improvement_is_its_quartiles(void)
{
    for (int i = 0; i < N; i++) {
        double t = i * 1e-4;
        rg[i] = exp(-0.5 * pow((t - 0.08) / 0.005, 2));
        rz[i] = 0;
    }
    double t0 = 0, t1 = 0, half = 0.6745 * 0.005 / sqrt(2.0);
    CHECK(diag_gain_window(rg, rz, N, 1e-4, 1, 0.5, &t0, &t1) == 0, "gain window found");
    CHECK_NEAR(t0, 0.08 - half, 2e-4, "gain window start (s)");
    CHECK_NEAR(t1, 0.08 + half, 2e-4, "gain window end (s)");
}

/* A second improvement, a tenth as large, at 30 ms does not move it. */
static void a_smaller_second_improvement_leaves_it(void)
{
    double t0 = 0, t1 = 0;
    for (int i = 0; i < N; i++) rg[i] += sqrt(0.1) * exp(-0.5 * pow((i * 1e-4 - 0.03) / 0.005, 2));
    CHECK(diag_gain_window(rg, rz, N, 1e-4, 1, 0.5, &t0, &t1) == 0 && t0 > 0.07 && t1 < 0.09,
          "gain window stays on the larger improvement: %g-%g s", t0, t1);
}

/* Nothing improves: no window. */
static void no_improvement_no_window(void)
{
    double t0 = 0, t1 = 0;
    CHECK(diag_gain_window(rz, rz, N, 1e-4, 1, 0.5, &t0, &t1) == -1, "no improvement, no window");
    CHECK(diag_gain_window(rg, rg, N, 1e-4, 1, 0.5, &t0, &t1) == -1, "the same residual: no window");
}

int main(void)
{
    half_of_a_gaussian_improvement_is_its_quartiles();
    a_smaller_second_improvement_leaves_it();
    no_improvement_no_window();
    return check_done("test_gain_window");
}
