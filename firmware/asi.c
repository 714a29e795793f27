/* asi.c - rolling 50 ms ASI window on exact integer sums (see asi.h). */
#include "asi.h"
#include "cs_math.h"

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
    }
    w->pos = 0;
    w->count = 0;
    w->clamped = w->faults = 0;
    w->fs_hz = fs_hz;
    asi_reset_max(w);
    return 0;
}

/* Round a g value to counts, saturating; a non-finite one repeats `prev`. */
static inline int32_t quantise(asi_t *w, cs_real a, int32_t prev)
{
    if (!cs_finite(a)) {
        w->faults++;
        return prev;
    }
    cs_real v = a * Q_ONE;   /* scaling by a power of two: exact */
    if (v > Q_MAX || v < -Q_MAX) {
        w->clamped++;
        v = v > 0 ? Q_MAX : -Q_MAX;
    }
    return (int32_t)(v >= 0 ? v + (cs_real)0.5 : v - (cs_real)0.5);
}

void asi_step(asi_t *w, const cs_real a_g[CS_AXES])
{
    uint32_t p = w->pos;
    uint32_t last = (p == 0 ? w->n : p) - 1;
    cs_real r2 = 0;
    for (int i = 0; i < CS_AXES; i++) {
        int32_t q = quantise(w, a_g[i], w->q[i][last]);
        w->sum[i] += (int64_t)q - w->q[i][p];
        w->q[i][p] = q;
        cs_real r = (cs_real)w->sum[i] / w->den[i];
        r2 += r * r;
    }
    w->pos = (p + 1 == w->n) ? 0 : p + 1;
    if (r2 > w->max2) {
        w->max2 = r2;
        w->max_index = w->count;
    }
    w->count++;
}

cs_real asi_mean_g(const asi_t *w, int axis)
{
    return (cs_real)w->sum[axis] / ((cs_real)w->n * Q_ONE);
}

cs_real asi_now(const asi_t *w)
{
    cs_real r2 = 0;
    for (int i = 0; i < CS_AXES; i++) {
        cs_real r = (cs_real)w->sum[i] / w->den[i];
        r2 += r * r;
    }
    return cs_sqrt(r2);
}

cs_real asi_max(const asi_t *w)
{
    return cs_sqrt(w->max2);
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
