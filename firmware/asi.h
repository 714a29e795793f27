/* asi.h - EN 1317-1 Acceleration Severity Index over a rolling 50 ms window.
 *
 *   ASI(t) = sqrt((ax/12)^2 + (ay/9)^2 + (az/10)^2)      (accelerations in g)
 * with each component the mean over a moving 50 ms window (EN 1317-1:1998,
 * thesis F.8-F.9); the index of a test is the maximum of ASI(t). The input is
 * the caller's CFC-180-filtered acceleration in g (EN 1317 prescribes CFC 180).
 *
 * Window: n = round(0.050 * fs) samples per axis, so the mean is exact at
 * sample resolution. The window of sample k holds samples k-n+1 .. k and
 * stands for the interval [(k-n+0.5)/fs, (k+0.5)/fs]; it starts full of zeros
 * (the vehicle at rest before the recording).
 *
 * No drift: each sample is quantised once to an int32 count of 2^-16 g
 * (round to nearest, ties to even; far below any accelerometer's resolution), and the window sum is
 * an exact int64 sum of counts: adding the new count and subtracting the
 * oldest leaves no rounding behind, however long the logger runs. The mean is
 * therefore exactly the mean of the quantised window at every sample; only
 * the final conversion to cs_real rounds, afresh each time. Counts saturate at
 * +-32767 g (counted in asi_t.clamped); a non-finite sample repeats the
 * previous one (counted in asi_t.faults).
 *
 * Work per sample is O(1) (one slot in, one slot out per axis; no loop over
 * the window anywhere except asi_init's clearing). Memory: CS_AXES x
 * ASI_CAP int32 slots, ASI_CAP = CS_MAX_RATE_HZ / 20 (6 KB at 10 kHz).
 * The maximum is found on ASI^2 computed with 1/den (no square root or
 * division per sample); the window sums at the maximum are kept, and
 * asi_max() divides them by the exact n * 2^16 * limit, so each ratio is the
 * correctly rounded mean of the quantised window whenever the sum is
 * representable (|sum| < 2^24 in float), e.g. exactly 20/12 for 20 g.
 */
#ifndef ASI_H
#define ASI_H

#include <stdint.h>
#include "cs_real.h"
#include "cs_config.h"

#define ASI_WINDOW_S 0.050
#define ASI_CAP (CS_MAX_RATE_HZ / 20)   /* window slots per axis at the top rate */
#define ASI_Q_BITS 16                   /* quantisation step 2^-16 g */
#define ASI_LIMIT_X_G 12.0
#define ASI_LIMIT_Y_G 9.0
#define ASI_LIMIT_Z_G 10.0

typedef struct {
    int32_t q[CS_AXES][ASI_CAP];  /* the window, quantised counts */
    int64_t sum[CS_AXES];         /* exact sum of the window's counts */
    cs_real den[CS_AXES];         /* n * 2^16 * limit, exact: sum / den = mean / limit */
    cs_real inv[CS_AXES];         /* 1 / den, for the per-sample comparison */
    uint32_t n;                   /* window length, samples */
    uint32_t pos;                 /* slot of the oldest sample (next to go) */
    uint64_t count;               /* samples seen since asi_init */
    cs_real max2;                 /* largest ASI^2 since init / asi_reset_max */
    uint64_t max_index;           /* sample (0-based, since init) closing that window */
    int64_t max_sum[CS_AXES];     /* the window sums there */
    uint32_t clamped, faults;     /* samples saturated / non-finite */
    double fs_hz;
} asi_t;

/* Set up for fs_hz with an all-zero window. Returns 0, or -1 when the window
 * round(0.05 fs) is 0 or longer than ASI_CAP (fs_hz above CS_MAX_RATE_HZ). */
int asi_init(asi_t *w, double fs_hz);

/* Push one sample per axis (x, y, z in g; pass 0 for an absent axis). */
void asi_step(asi_t *w, const cs_real a_g[CS_AXES]);

/* ASI(t) of the current window. */
cs_real asi_now(const asi_t *w);

/* Current window mean of one axis, in g. */
cs_real asi_mean_g(const asi_t *w, int axis);

/* Largest ASI(t) since init (or asi_reset_max), and where it was: the times
 * of the last and the first sample of that window, in s since sample 0
 * (max_index / fs and (max_index - n + 1) / fs; EN 1317 names ASI(t) by the
 * window's start t). */
cs_real asi_max(const asi_t *w);
double asi_max_end_s(const asi_t *w);
double asi_max_start_s(const asi_t *w);

/* Forget the maximum (the window keeps its samples), e.g. at a new event. */
void asi_reset_max(asi_t *w);

/* EN 1317-2 impact severity class: "A" (ASI <= 1.0), "B" (<= 1.4),
 * "C" (<= 1.9), else "above C". */
const char *asi_class(cs_real asi);

#endif
