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
 * No drift: each sample is quantised once to an int32 count of 2^-10 g
 * (round to nearest, ties to even; about 1 mg, below the resolution of a
 * crash accelerometer's 16-bit range), and the window sum is an exact int32
 * sum of counts: adding the new count and subtracting the oldest leaves no
 * rounding behind, however long the logger runs. The mean is therefore
 * exactly the mean of the quantised window at every sample; only the final
 * conversion to cs_real rounds, afresh each time. Range: a count saturates
 * at qmax = min(32767 g, (2^31 - 1) / n counts) (counted in asi_t.clamped),
 * so that |sum| <= n * qmax < 2^31 always: |mean| up to 2^31 / (n * 2^10) g,
 * 4194 g at 10 kHz (n = 500), 838 g at 50 kHz, far beyond any vehicle's 50 ms
 * mean. A non-finite sample repeats the previous one (asi_t.faults).
 *
 * Work per sample is O(1) (one slot in, one slot out per axis; no loop over
 * the window anywhere except asi_init's clearing), in 32-bit integers and
 * float only (no 64-bit arithmetic, no library call on the M4F). Memory:
 * CS_AXES x ASI_CAP int32 slots, ASI_CAP = CS_MAX_RATE_HZ / 20 (6 KB at
 * 10 kHz). The maximum is found on ASI^2 computed with 1/den (one int-to-float
 * conversion per axis; no square root or division per sample); the window
 * sums at the maximum are kept, and asi_max() divides them by the exact
 * n * 2^10 * limit, so each ratio is the correctly rounded mean of the
 * quantised window whenever the sum is representable (|sum| < 2^24 in
 * float), e.g. exactly 20/12 for 20 g.
 *
 * asi_step and asi_push are inline (the logger's hot path); asi_push moves
 * the window without the running maximum, for a caller that calls
 * asi_reset_max before it next reads the maximum (the logger while armed).
 */
#ifndef ASI_H
#define ASI_H

#include <stdint.h>
#include "cs_real.h"
#include "cs_config.h"
#include "cs_math.h"

#define ASI_WINDOW_S 0.050
#define ASI_CAP (CS_MAX_RATE_HZ / 20)   /* window slots per axis at the top rate */
#define ASI_Q_BITS 10                   /* quantisation step 2^-10 g */
#define ASI_Q_ONE ((cs_real)(1L << ASI_Q_BITS))   /* counts per g (exact) */
#define ASI_LIMIT_X_G 12.0
#define ASI_LIMIT_Y_G 9.0
#define ASI_LIMIT_Z_G 10.0

/* The fields used every sample come first (short offsets on the M4F). */
typedef struct {
    int32_t sum[CS_AXES];         /* exact sum of the window's counts */
    cs_real inv[CS_AXES];         /* 1 / den, for the per-sample comparison */
    cs_real qmax;                 /* saturation, counts (an integer, exact) */
    int bounded;                  /* no sample can reach qmax (asi_bound): no test per sample */
    uint32_t n;                   /* window length, samples */
    uint32_t pos;                 /* slot of the oldest sample (next to go) */
    cs_real max2;                 /* largest ASI^2 since init / asi_reset_max */
    uint64_t lap;                 /* samples before slot 0's current lap: pos + lap = samples seen */
    uint64_t max_index;           /* sample (0-based, since init) closing that window */
    int32_t max_sum[CS_AXES];     /* the window sums there */
    cs_real den[CS_AXES];         /* n * 2^10 * limit, exact: sum / den = mean / limit */
    uint32_t clamped, faults;     /* samples saturated / non-finite */
    double fs_hz;
    int32_t q[ASI_CAP][CS_AXES];  /* the window, quantised counts, a slot per sample */
} asi_t;

/* Set up for fs_hz with an all-zero window. Returns 0, or -1 when the window
 * round(0.05 fs) is 0 or longer than ASI_CAP (fs_hz above CS_MAX_RATE_HZ). */
int asi_init(asi_t *w, double fs_hz);

/* Push one sample per axis (x, y, z in g; pass 0 for an absent axis). */
static inline void asi_step(asi_t *w, const cs_real a_g[CS_AXES]);

/* The same without the running maximum (see above). */
static inline void asi_push(asi_t *w, const cs_real a_g[CS_AXES]);

/* The same for a one-axis source: x only (y and z stay 0), the same
 * results as asi_step / asi_push with y = z = 0. */
static inline void asi_step1(asi_t *w, cs_real ax_g);
static inline void asi_push1(asi_t *w, cs_real ax_g);

/* The caller vouches that no axis will exceed max_g (its samples are
 * filtered from a bounded input): when that is within qmax the per-sample
 * range test goes (the results are the same: no sample saturates). */
void asi_bound(asi_t *w, double max_g);

/* Samples pushed since asi_init. */
static inline uint64_t asi_count(const asi_t *w) { return w->lap + w->pos; }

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

/* Take q counts off every sample of the window on one axis, from now on
 * (a zero level removed: the sum drops by n q at once, and every sample
 * that enters or leaves carries it). |q| <= 2^31 / (4 n). */
static inline void asi_shift(asi_t *w, int axis, int32_t q) { w->sum[axis] -= (int32_t)w->n * q; }

/* m samples that will never come (a gap the logger could not fill): the
 * sample count and the window's indices move on, its contents stay. */
static inline void asi_skip(asi_t *w, uint32_t m) { w->lap += m; }

/* Forget the maximum (the window keeps its samples), e.g. at a new event. */
void asi_reset_max(asi_t *w);

/* EN 1317-2 impact severity class: "A" (ASI <= 1.0), "B" (<= 1.4),
 * "C" (<= 1.9), else "above C". */
const char *asi_class(cs_real asi);

/* ---- inline implementation ----------------------------------------------- */

/* The window step when a scaled sample is beyond qmax or not finite (asi.c). */
void asi_push_odd(asi_t *w, uint32_t p, cs_real vx, cs_real vy, cs_real vz);

/* Round to the nearest count (ties to even, as the FPU's default mode: one
 * instruction, the same on the M4F as on the host). */
static inline int32_t asi_round(cs_real v)
{
#if defined(__ARM_FP) && !defined(CS_REAL_DOUBLE)
    float r;
    __asm__("vcvtr.s32.f32 %0, %1" : "=t"(r) : "t"(v));
    int32_t q;
    __builtin_memcpy(&q, &r, sizeof q);
    return q;
#elif defined(CS_REAL_DOUBLE)
    return (int32_t)__builtin_lrint(v);
#else
    return (int32_t)__builtin_lrintf(v);
#endif
}

/* Counts q0..q2 in at slot p, the oldest out (all loads first: adjacent
 * words pair up in LDRD/STRD). */
static inline void asi_put(asi_t *w, uint32_t p, int32_t q0, int32_t q1, int32_t q2)
{
    int32_t *slot = w->q[p];
    int32_t o0 = slot[0], o1 = slot[1], o2 = slot[2];
    int32_t s0 = w->sum[0], s1 = w->sum[1], s2 = w->sum[2];
    w->sum[0] = s0 + (q0 - o0);   /* |each| <= n qmax < 2^31 */
    w->sum[1] = s1 + (q1 - o1);
    w->sum[2] = s2 + (q2 - o2);
    slot[0] = q0;
    slot[1] = q1;
    slot[2] = q2;
}

/* The usual sample, scaled to counts (vx, vy, vz), into slot p; the new
 * sums to sum[]. */
static inline void asi_put_scaled(asi_t *w, uint32_t p, cs_real vx, cs_real vy, cs_real vz, int32_t sum[CS_AXES])
{
#if defined(__ARM_FP) && !defined(CS_REAL_DOUBLE) && CS_AXES == 3
    /* The same as asi_put(asi_round(..)), with the slot and the sums moved
     * by one LDM/STM (VSTM) each: the compiler loads and stores the six
     * words one by one. */
    register float c0 __asm__("s0") = vx, c1 __asm__("s1") = vy, c2 __asm__("s2") = vz;
    register int32_t s0 __asm__("r0"), s1 __asm__("r1"), s2 __asm__("r2");
    register int32_t o0 __asm__("r3"), o1 __asm__("r4"), o2 __asm__("r5");
    int32_t *slot = w->q[p];
    __asm__("vcvtr.s32.f32 %[c0], %[c0]\n\t"
            "vcvtr.s32.f32 %[c1], %[c1]\n\t"
            "vcvtr.s32.f32 %[c2], %[c2]\n\t"
            "ldmia %[sum], {%[s0], %[s1], %[s2]}\n\t"
            "ldmia %[slot], {%[o0], %[o1], %[o2]}\n\t"
            "vstmia %[slot], {%[c0], %[c1], %[c2]}\n\t"
            "sub %[s0], %[s0], %[o0]\n\t"
            "sub %[s1], %[s1], %[o1]\n\t"
            "sub %[s2], %[s2], %[o2]\n\t"
            "vmov %[o0], %[o1], %[c0], %[c1]\n\t"
            "vmov %[o2], %[c2]\n\t"
            "add %[s0], %[s0], %[o0]\n\t"
            "add %[s1], %[s1], %[o1]\n\t"
            "add %[s2], %[s2], %[o2]\n\t"
            "stmia %[sum], {%[s0], %[s1], %[s2]}"
            : [s0] "=&r"(s0), [s1] "=&r"(s1), [s2] "=&r"(s2),
              [o0] "=&r"(o0), [o1] "=&r"(o1), [o2] "=&r"(o2),
              [c0] "+t"(c0), [c1] "+t"(c1), [c2] "+t"(c2),
              "+m"(w->sum[0]), "+m"(w->sum[1]), "+m"(w->sum[2]),
              "+m"(slot[0]), "+m"(slot[1]), "+m"(slot[2])
            : [sum] "r"(w->sum), [slot] "r"(slot));
    sum[0] = s0;
    sum[1] = s1;
    sum[2] = s2;
#else
    asi_put(w, p, asi_round(vx), asi_round(vy), asi_round(vz));
    for (int i = 0; i < CS_AXES; i++)
        sum[i] = w->sum[i];
#endif
}

/* All axes into slot p; the new sums to sum[]. One test for the usual
 * sample: the rounded sum of the magnitudes is at least the largest, and
 * fails for inf and NaN too. */
static inline void asi_window(asi_t *w, uint32_t p, const cs_real a_g[CS_AXES], int32_t sum[CS_AXES])
{
    cs_real vx = a_g[0] * ASI_Q_ONE, vy = a_g[1] * ASI_Q_ONE, vz = a_g[2] * ASI_Q_ONE;   /* exact */
    if (w->bounded || cs_fabs(vx) + cs_fabs(vy) + cs_fabs(vz) <= w->qmax) {
        asi_put_scaled(w, p, vx, vy, vz, sum);
    } else {
        asi_push_odd(w, p, vx, vy, vz);
        for (int i = 0; i < CS_AXES; i++)
            sum[i] = w->sum[i];
    }
}

static inline void asi_advance(asi_t *w, uint32_t p)
{
    if (++p == w->n) {
        p = 0;
        w->lap += w->n;
    }
    w->pos = p;
}

static inline void asi_push(asi_t *w, const cs_real a_g[CS_AXES])
{
    uint32_t p = w->pos;
    int32_t sum[CS_AXES];
    asi_window(w, p, a_g, sum);
    asi_advance(w, p);
}

/* x alone into slot p (y and z stay 0); the new sum of x. */
static inline int32_t asi_window1(asi_t *w, uint32_t p, cs_real ax_g)
{
    cs_real vx = ax_g * ASI_Q_ONE;
    if (w->bounded || cs_fabs(vx) <= w->qmax) {
        int32_t q = asi_round(vx), *slot = w->q[p];
        int32_t s = w->sum[0] + (q - slot[0]);
        slot[0] = q;
        w->sum[0] = s;
        return s;
    }
    asi_push_odd(w, p, vx, 0, 0);
    return w->sum[0];
}

static inline void asi_push1(asi_t *w, cs_real ax_g)
{
    uint32_t p = w->pos;
    asi_window1(w, p, ax_g);
    asi_advance(w, p);
}

static inline void asi_step1(asi_t *w, cs_real ax_g)
{
    uint32_t p = w->pos;
    int32_t sx = asi_window1(w, p, ax_g);
    cs_real rx = (cs_real)sx * w->inv[0], r2 = rx * rx;
    if (r2 > w->max2) {
        w->max2 = r2;
        w->max_index = w->lap + p;
        w->max_sum[0] = sx;
    }
    asi_advance(w, p);
}

static inline void asi_step(asi_t *w, const cs_real a_g[CS_AXES])
{
    uint32_t p = w->pos;
    int32_t sum[CS_AXES];
    asi_window(w, p, a_g, sum);
    int32_t sx = sum[0], sy = sum[1], sz = sum[2];
    cs_real rx = (cs_real)sx * w->inv[0], ry = (cs_real)sy * w->inv[1], rz = (cs_real)sz * w->inv[2];
    cs_real r2 = rx * rx + ry * ry + rz * rz;
    /* Compare on a product with 1/den (fast); the reported maximum is the
     * exact division of the sums kept here. */
    if (r2 > w->max2) {
        w->max2 = r2;
        w->max_index = w->lap + p;
        w->max_sum[0] = sx;
        w->max_sum[1] = sy;
        w->max_sum[2] = sz;
    }
    asi_advance(w, p);
}

#endif
