/* asi.c - rolling 50 ms ASI window on exact integer sums (see asi.h). */
#include "asi.h"
#include "cs_math.h"

_Static_assert(CS_AXES == 3, "asi_step handles x, y, z");

#define Q_ONE ((cs_real)(1L << ASI_Q_BITS))           /* counts per g */
#define Q_MAX ((cs_real)(32767L << ASI_Q_BITS))       /* +-32767 g, exact in float */

int asi_init(asi_t *w, double fs_hz)
{
    static const double limit[CS_AXES] = {ASI_LIMIT_X_G, ASI_LIMIT_Y_G, ASI_LIMIT_Z_G};
    if (!(fs_hz > 0.0) || !(fs_hz < 1e9))
        return -1;
    double nf = ASI_WINDOW_S * fs_hz + 0.5;
    if (nf < 1.0 || nf >= (double)ASI_CAP + 1.0)
        return -1;
    w->n = (uint32_t)nf;
    for (int i = 0; i < CS_AXES; i++) {
        for (uint32_t j = 0; j < w->n; j++)
            w->q[i][j] = 0;
        w->sum[i] = 0;
        /* n * limit < 2^24 and 2^16 is a power of two: exact in float. */
        w->den[i] = (cs_real)((double)w->n * limit[i] * (double)(1L << ASI_Q_BITS));
        w->inv[i] = (cs_real)(1.0 / ((double)w->n * limit[i] * (double)(1L << ASI_Q_BITS)));
    }
    w->pos = 0;
    w->count = 0;
    w->clamped = w->faults = 0;
    w->fs_hz = fs_hz;
    asi_reset_max(w);
    return 0;
}

/* Round to the nearest count (ties to even, as the FPU's default mode: one
 * instruction, the same on the M4F as on the host). */
static inline int32_t round_count(cs_real v)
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

/* The rare sample outside +-32767 g or not finite: saturate, or repeat the
 * previous sample of this axis. */
static int32_t odd_sample(asi_t *w, int axis, cs_real v)
{
    if (v - v == (cs_real)0) {
        w->clamped++;
        return round_count(v > 0 ? Q_MAX : -Q_MAX);
    }
    w->faults++;
    return w->q[axis][(w->pos == 0 ? w->n : w->pos) - 1];
}

/* A window sum as cs_real. The M4F has no 64-bit conversion instruction
 * (libgcc's __aeabi_l2f costs some 30 instructions); a sum that fits in 32
 * bits (|mean| < 65 g at 10 kHz) takes the one-instruction path, with the
 * same result: both round the same integer to nearest. */
static inline cs_real sum_real(int64_t s)
{
#if defined(__ARM_FP) && !defined(CS_REAL_DOUBLE)
    int32_t lo = (int32_t)s;
    if (lo == s)
        return (cs_real)lo;
#endif
    return (cs_real)s;
}

/* One axis: the new count in, the oldest out; returns its ratio to the limit. */
static inline cs_real push(asi_t *w, int i, uint32_t p, cs_real a)
{
    cs_real v = a * Q_ONE;   /* scaling by a power of two: exact */
    /* one test catches both |v| too large and NaN */
    int32_t q = cs_fabs(v) <= Q_MAX ? round_count(v) : odd_sample(w, i, v);
    int64_t s = w->sum[i] + ((int64_t)q - w->q[i][p]);
    w->sum[i] = s;
    w->q[i][p] = q;
    return sum_real(s) * w->inv[i];
}

void asi_step(asi_t *w, const cs_real a_g[CS_AXES])
{
    uint32_t p = w->pos;
    cs_real rx = push(w, 0, p, a_g[0]);
    cs_real ry = push(w, 1, p, a_g[1]);
    cs_real rz = push(w, 2, p, a_g[2]);
    cs_real r2 = rx * rx + ry * ry + rz * rz;
    w->pos = (p + 1 == w->n) ? 0 : p + 1;
    /* Compare on a product with 1/den (fast); the reported maximum is the
     * exact division of the sums kept here. */
    if (r2 > w->max2) {
        w->max2 = r2;
        w->max_index = w->count;
        for (int i = 0; i < CS_AXES; i++)
            w->max_sum[i] = w->sum[i];
    }
    w->count++;
}

static cs_real asi_of(const asi_t *w, const int64_t *sum)
{
    cs_real r2 = 0;
    for (int i = 0; i < CS_AXES; i++) {
        cs_real r = (cs_real)sum[i] / w->den[i];
        r2 += r * r;
    }
    return cs_sqrt(r2);
}

cs_real asi_mean_g(const asi_t *w, int axis)
{
    return (cs_real)w->sum[axis] / ((cs_real)w->n * Q_ONE);
}

cs_real asi_now(const asi_t *w)
{
    return asi_of(w, w->sum);
}

cs_real asi_max(const asi_t *w)
{
    return asi_of(w, w->max_sum);
}

double asi_max_end_s(const asi_t *w)
{
    return (double)w->max_index / w->fs_hz;
}

double asi_max_start_s(const asi_t *w)
{
    return ((double)w->max_index - (double)(w->n - 1)) / w->fs_hz;
}

void asi_reset_max(asi_t *w)
{
    w->max2 = 0;
    w->max_index = w->count;
    for (int i = 0; i < CS_AXES; i++)
        w->max_sum[i] = 0;
}

const char *asi_class(cs_real asi)
{
    if (asi <= (cs_real)1.0)
        return "A";
    if (asi <= (cs_real)1.4)
        return "B";
    if (asi <= (cs_real)1.9)
        return "C";
    return "above C";
}
