/* diagnose_window.c - where the residual exceeds the noise, in which crash
 * phase, and in which quantity it shows most. */
#include <math.h>
#include <stdlib.h>
#include "diagnose/diagnose.h"

#define SMOOTH_S 0.005
#define MIN_LEN_S 0.003
#define MERGE_S 0.003
#define THRESH 2.5

const char *diag_phase_name(int ph)
{
    static const char *const n[] = {"loading", "around maximum crush", "unloading", "after separation"};
    return ph >= 0 && ph <= PH_SEPARATED ? n[ph] : "?";
}

const char *diag_quantity_name(int q)
{
    static const char *const n[] = {"acceleration", "velocity", "displacement"};
    return q >= 0 && q <= Q_DISP ? n[q] : "?";
}

int diag_phase_at(double t, double t_mc, double t_sep)
{
    /* "around" maximum crush: within 15% of its time, where the crush is
     * within about 1% of its maximum for a half-sine pulse */
    double half = 0.15 * t_mc;
    if (t >= t_sep) return PH_SEPARATED;
    if (t < t_mc - half) return PH_LOADING;
    if (t <= t_mc + half) return PH_MAX_CRUSH;
    return PH_UNLOADING;
}

/* The phase holding most of [a, b]: sampled on 64 points. */
static int phase_of(double a, double b, double t_mc, double t_sep)
{
    int cnt[4] = {0};
    for (int i = 0; i < 64; i++) cnt[diag_phase_at(a + (b - a) * (i + 0.5) / 64, t_mc, t_sep)]++;
    int best = 0;
    for (int i = 1; i < 4; i++)
        if (cnt[i] > cnt[best]) best = i;
    return best;
}

int diag_gain_window(const double *rb, const double *ra, size_t n, double dt_s, size_t w, double share,
                     double *t0, double *t1)
{
    double *g = malloc(2 * n * sizeof *g), total = 0;
    if (!g || n == 0) { free(g); return -1; }
    double *s = g + n;
    diag_smooth(rb, n, w, g);
    diag_smooth(ra, n, w, s);
    for (size_t i = 0; i < n; i++) {
        g[i] = fmax(g[i] * g[i] - s[i] * s[i], 0); /* the improvement at sample i */
        total += g[i];
    }
    if (!(total > 0)) { free(g); return -1; }
    /* the shortest run of samples holding `share` of it (two pointers; of
     * equal runs the one holding most) */
    size_t a = 0, best_a = 0, best_b = n - 1;
    double in = 0, need = share * total, best_in = -1;
    for (size_t b = 0; b < n; b++) {
        in += g[b];
        while (a < b && in - g[a] >= need) in -= g[a++];
        if (in >= need && (b - a < best_b - best_a || (b - a == best_b - best_a && in > best_in))) {
            best_a = a;
            best_b = b;
            best_in = in;
        }
    }
    *t0 = (double)best_a * dt_s;
    *t1 = (double)best_b * dt_s;
    free(g);
    return 0;
}

int diag_windows(const double *ra, const double *rv, const double *rx, size_t n, double dt_s,
                 double sigma_g, double t_mc, double t_sep, const double scale[3],
                 diag_window_t *w, int max)
{
    double *s = malloc(n * sizeof *s);
    if (!s) return 0;
    diag_smooth(ra, n, (size_t)lround(SMOOTH_S / dt_s) | 1, s);
    int nw = 0;
    size_t i = 0;
    while (i < n) {
        if (fabs(s[i]) <= THRESH * sigma_g) { i++; continue; }
        size_t a = i, b = i;
        /* extend over gaps shorter than MERGE_S */
        for (size_t j = i; j < n; j++) {
            if (fabs(s[j]) > THRESH * sigma_g) b = j;
            else if ((double)(j - b) * dt_s > MERGE_S) break;
        }
        i = b + 1;
        if ((double)(b - a + 1) * dt_s < MIN_LEN_S || nw >= max) continue;
        double m[3] = {0, 0, 0};
        for (size_t j = a; j <= b; j++) {
            m[Q_ACCEL] = fmax(m[Q_ACCEL], fabs(ra[j]) / scale[Q_ACCEL]);
            if (rv) m[Q_VEL] = fmax(m[Q_VEL], fabs(rv[j]) / scale[Q_VEL]);
            if (rx) m[Q_DISP] = fmax(m[Q_DISP], fabs(rx[j]) / scale[Q_DISP]);
        }
        int q = 0;
        for (int k = 1; k < 3; k++)
            if (m[k] > m[q]) q = k;
        w[nw].t_start_s = (double)a * dt_s;
        w[nw].t_end_s = (double)b * dt_s;
        w[nw].phase = phase_of(w[nw].t_start_s, w[nw].t_end_s, t_mc, t_sep);
        w[nw].quantity = q;
        nw++;
    }
    free(s);
    return nw;
}
