/* test_asi_f32.c - the ASI window in the target's float over one hour at
 * 10 kHz (36 M samples of noise on offsets, 3 axes): no drift. References:
 * a brute-force integer sum of the quantised window (exact), an emptied
 * window summing to exactly 0, and a 20 g, 100 ms pulse giving exactly 20/12
 * afterwards, as it does in a fresh window. A float running sum, shown for
 * comparison, is what drift would look like. */
#include <stdint.h>
#include "check.h"
#include "asi.h"

#define FS 10000.0

static uint32_t rng = 12345u;
static float noise(void)   /* uniform in [-1, 1) */
{
    rng = rng * 1664525u + 1013904223u;
    return (float)(int32_t)rng * (1.0f / 2147483648.0f);
}

enum { N = 500 };
static asi_t w;                /* one window through every case, in order */
static const long total = 36000000L;   /* one hour at 10 kHz */

/* At 10 kHz the 50 ms window holds 500 samples. */
static void window_is_500_samples_at_10khz(void)
{
    CHECK(asi_init(&w, FS) == 0 && w.n == N, "window of 500 samples");
}

/* One hour of noise on offsets: the window's sums equal the brute-force
 * integer sums of the quantised window at every millionth sample (exact). */
static void an_hour_of_noise_leaves_the_sums_exact(void)
{
    static float hist[3][N];   /* the last window, for the brute-force sum */
    const float off[3] = {0.37f, -0.21f, 1.0f};   /* sensor offsets; z sees gravity */
    const float amp[3] = {2.0f, 1.5f, 0.8f};
    float naive = 0;                              /* float running sum of x, for show */
    long mismatches = 0;
    for (long i = 0; i < total; i++) {
        cs_real a[3];
        for (int k = 0; k < 3; k++)
            a[k] = off[k] + amp[k] * noise();
        float old = hist[0][i % N];
        naive += a[0] - old;
        for (int k = 0; k < 3; k++)
            hist[k][i % N] = a[k];
        asi_step(&w, a);
        if (i % 1000003 == 0 || i == total - 1) {
            for (int k = 0; k < 3; k++) {
                int64_t s = 0;
                for (int j = 0; j < N; j++)
                    s += (int64_t)lrintf(hist[k][j] * 1024.0f);   /* counts of 2^-10 g */
                mismatches += s != w.sum[k];
            }
        }
    }
    CHECK(mismatches == 0, "window sums = brute-force quantised sums throughout (%ld off)", mismatches);
    CHECK(asi_count(&w) == (uint64_t)total, "36 M samples seen");
    double want = 0;
    for (int j = 0; j < N; j++)
        want += hist[0][j];
    printf("after 1 h: float running sum off by %.3g g*samples, integer window exact\n",
           fabs((double)naive - want));
}

/* After the hour, a window of zeros sums to exactly 0. */
static void emptied_window_sums_to_exactly_zero(void)
{
    cs_real z[3] = {0, 0, 0};
    for (int i = 0; i < N; i++)
        asi_step(&w, z);
    CHECK(w.sum[0] == 0 && w.sum[1] == 0 && w.sum[2] == 0 && asi_now(&w) == 0,
          "window of zeros sums to exactly 0 after an hour");
}

/* After the hour, 20 g for 100 ms gives exactly 20/12, as in a fresh
 * window, at the first full window. */
static void pulse_after_an_hour_gives_exactly_20_over_12(void)
{
    asi_reset_max(&w);
    for (int i = 0; i < 1000; i++) {
        cs_real a[3] = {20, 0, 0};
        asi_step(&w, a);
    }
    CHECK(asi_max(&w) == 20.0f / 12.0f, "20 g for 100 ms after an hour: exactly 20/12 (got %.9g)",
          (double)asi_max(&w));
    CHECK(w.max_index == (uint64_t)total + N + N - 1, "max at the first full window");
}

int main(void)
{
    window_is_500_samples_at_10khz();
    an_hour_of_noise_leaves_the_sums_exact();
    emptied_window_sums_to_exactly_zero();
    pulse_after_an_hour_gives_exactly_20_over_12();
    return check_done("test_asi_f32");
}
