/* criteria.c - OLC, HIC and the 3 ms clip (criteria.h). */
#include <math.h>
#include <stdlib.h>
#include "standards/criteria.h"

int olc_compute(const double *v, size_t n, double dt, double *olc, double *t1_s, double *t2_s, int *why)
{
    const double v0 = n ? v[0] : 0.0, goal = OLC_RESTRAINED_M;
    *why = 1;
    if (n < 2) return -1;
    /* free flight: relative travel s(t) = integral (v0 - v) reaches 65 mm at t1 */
    double s = 0.0, x = 0.0;   /* relative travel and vehicle travel at sample i */
    size_t i = 1;
    for (; i < n; i++) {
        double ds = dt * (v0 - 0.5 * (v[i - 1] + v[i])), dx = dt * 0.5 * (v[i - 1] + v[i]);
        if (s + ds >= OLC_FREE_M) break;
        s += ds, x += dx;
    }
    if (i == n) return -1;
    double f = (OLC_FREE_M - s) / (dt * (v0 - 0.5 * (v[i - 1] + v[i]))), t1;
    /* within the step, s is quadratic; its linear interpolation is O(dt^2) off */
    t1 = ((double)(i - 1) + f) * dt;
    double v1 = v[i - 1] + f * (v[i] - v[i - 1]);
    double x1 = x + 0.5 * (v[i - 1] + v1) * f * dt;   /* vehicle travel at t1 */
    /* restrained: the ramp from (t1, v0) to (t2, v(t2)) travels D(t2) =
       (v0 + v(t2)) / 2 (t2 - t1) more than the vehicle's x(t2) - x(t1);
       t2 is where D reaches 235 mm */
    *why = 2;
    double tp = t1, vp = v1, dp = 0.0, xv = x;   /* previous point: time, speed, D; vehicle travel at sample i-1 */
    for (size_t j = i; j < n; j++) {
        xv += 0.5 * dt * (v[j - 1] + v[j]);
        double tj = (double)j * dt, d = 0.5 * (v0 + v[j]) * (tj - t1) - (xv - x1);
        if (d >= goal) {
            double g = (goal - dp) / (d - dp);
            double t2 = tp + g * (tj - tp), v2 = vp + g * (v[j] - vp);
            *olc = (v0 - v2) / (t2 - t1);
            *t1_s = t1;
            *t2_s = t2;
            *why = 0;
            return 0;
        }
        tp = tj, vp = v[j], dp = d;
    }
    return -1;
}

int hic_compute(const double *a, size_t n, double dt, double tmax, double *hic, double *t1_s, double *t2_s)
{
    if (n < 2) return -1;
    double *A = malloc(n * sizeof *A);   /* integral of a from t = 0 */
    if (!A) return -1;
    A[0] = 0.0;
    for (size_t i = 1; i < n; i++) A[i] = A[i - 1] + 0.5 * dt * (a[i - 1] + a[i]);
    size_t w = (size_t)floor(tmax / dt + 1e-9), bi = 0, bj = 1;
    double best = 0.0;
    for (size_t i = 0; i + 1 < n; i++)
        for (size_t j = i + 1; j < n && j - i <= w; j++) {
            double da = A[j] - A[i], T = (double)(j - i) * dt;
            if (!(da > 0.0)) continue;
            double h = da * da * sqrt(da) / (T * sqrt(T));   /* T (da / T)^2.5 */
            if (h > best) best = h, bi = i, bj = j;
        }
    free(A);
    *hic = best;
    *t1_s = (double)bi * dt;
    *t2_s = (double)bj * dt;
    return 0;
}

/* Time a (linear between samples) spends above level L: in all, and in its
 * longest unbroken stretch. */
static void time_above(const double *a, size_t n, double dt, double L, double *total, double *longest)
{
    double run = 0.0;
    *total = *longest = 0.0;
    for (size_t i = 1; i < n; i++) {
        double p = a[i - 1], q = a[i], in;
        if (p > L && q > L) in = dt;
        else if (p <= L && q <= L) in = 0.0;
        else in = dt * (fmax(p, q) - L) / fabs(q - p);
        *total += in;
        if (p > L) run += in;          /* the stretch goes on into this step */
        else run = in;                 /* a new stretch starts inside it */
        if (run > *longest) *longest = run;
        if (q <= L) run = 0.0;
    }
}

int clip_compute(const double *a, size_t n, double dt, double dur, double *cum, double *cont)
{
    if (n < 2 || (double)(n - 1) * dt < dur) return -1;
    double hi = a[0], lo = a[0];
    for (size_t i = 1; i < n; i++) hi = fmax(hi, a[i]), lo = fmin(lo, a[i]);
    for (int k = 0; k < 2; k++) {   /* the largest L whose time above is still >= dur */
        double l = lo - 1.0, h = hi;
        for (int it = 0; it < 100 && h - l > 1e-12 * fmax(1.0, fabs(hi)); it++) {
            double m = 0.5 * (l + h), total, longest;
            time_above(a, n, dt, m, &total, &longest);
            if ((k == 0 ? total : longest) >= dur) l = m; else h = m;
        }
        *(k == 0 ? cum : cont) = l;
    }
    return 0;
}
