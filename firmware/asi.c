/* asi.c - rolling 50 ms ASI window on exact integer sums (see asi.h; the
 * per-sample step is inline there). */
#include "asi.h"

_Static_assert(CS_AXES == 3, "asi_step handles x, y, z");

#define Q_CAP (32767L << ASI_Q_BITS)   /* +-32767 g, the saturation at low rates */

int asi_init(asi_t *w, double fs_hz)
{
    static const double limit[CS_AXES] = {ASI_LIMIT_X_G, ASI_LIMIT_Y_G, ASI_LIMIT_Z_G};
    if (!(fs_hz > 0.0) || !(fs_hz < 1e9))
        return -1;
    double nf = ASI_WINDOW_S * fs_hz + 0.5;
    if (nf < 1.0 || nf >= (double)ASI_CAP + 1.0)
        return -1;
    w->n = (uint32_t)nf;
    /* n counts of at most qmax each sum to < 2^31; qmax kept to 24
     * significant bits so that the float comparison with it is exact. */
    uint32_t qmax = 0x7FFFFFFFu / w->n, shift = 0;
    if (qmax > (uint32_t)Q_CAP)
        qmax = (uint32_t)Q_CAP;
    while (qmax >> shift >= (1u << 24))
        shift++;
    w->qmax = (cs_real)(qmax >> shift << shift);
    for (int i = 0; i < CS_AXES; i++) {
        for (uint32_t j = 0; j < w->n; j++)
            w->q[j][i] = 0;
        w->sum[i] = 0;
        /* n * limit < 2^24 and 2^10 is a power of two: exact in float. */
        w->den[i] = (cs_real)((double)w->n * limit[i] * (double)(1L << ASI_Q_BITS));
        w->inv[i] = (cs_real)(1.0 / ((double)w->n * limit[i] * (double)(1L << ASI_Q_BITS)));
    }
    w->bounded = 0;
    w->pos = 0;
    w->lap = 0;
    w->clamped = w->faults = 0;
    w->fs_hz = fs_hz;
    asi_reset_max(w);
    return 0;
}

void asi_bound(asi_t *w, double max_g)
{
    w->bounded = max_g * (double)ASI_Q_ONE <= (double)w->qmax;
}

/* A sample beyond qmax saturates; a non-finite one repeats the previous
 * sample of its axis. */
static int32_t odd_count(asi_t *w, int axis, uint32_t p, cs_real v)
{
    if (cs_fabs(v) <= w->qmax)
        return asi_round(v);
    if (v - v == (cs_real)0) {
        w->clamped++;
        return asi_round(v > 0 ? w->qmax : -w->qmax);
    }
    w->faults++;
    return w->q[(p == 0 ? w->n : p) - 1][axis];
}

void asi_push_odd(asi_t *w, uint32_t p, cs_real vx, cs_real vy, cs_real vz)
{
    int32_t qx = odd_count(w, 0, p, vx), qy = odd_count(w, 1, p, vy);
    asi_put(w, p, qx, qy, odd_count(w, 2, p, vz));
}

static cs_real asi_of(const asi_t *w, const int32_t *sum)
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
    return (cs_real)w->sum[axis] / ((cs_real)w->n * ASI_Q_ONE);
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
    w->max_index = asi_count(w);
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
