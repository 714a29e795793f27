/* metrics.c - curve comparison metrics (metrics.h). */
#include <math.h>
#include "cs_real.h"
#include "fit/metrics.h"

double metrics_rmse(const double *meas, const double *comp, size_t n)
{
    double s = 0;
    if (!n) return NAN;
    for (size_t i = 0; i < n; i++) s += (comp[i] - meas[i]) * (comp[i] - meas[i]);
    return sqrt(s / (double)n);
}

double metrics_mae(const double *meas, const double *comp, size_t n)
{
    double s = 0;
    if (!n) return NAN;
    for (size_t i = 0; i < n; i++) s += fabs(comp[i] - meas[i]);
    return s / (double)n;
}

void metrics_sprague_geers(const double *meas, const double *comp, size_t n,
                           double *m, double *p, double *c)
{
    double mm = 0, cc = 0, mc = 0, r;
    for (size_t i = 0; i < n; i++) {
        mm += meas[i] * meas[i];
        cc += comp[i] * comp[i];
        mc += meas[i] * comp[i];
    }
    *m = mm > 0 ? sqrt(cc / mm) - 1 : (cc > 0 ? INFINITY : 0);
    if (mm > 0 && cc > 0) {
        r = mc / sqrt(mm * cc);
        r = r > 1 ? 1 : (r < -1 ? -1 : r);   /* rounding must not leave acos's domain */
        *p = acos(r) / M_PI;
    } else {
        *p = (mm > 0 || cc > 0) ? 0.5 : 0;
    }
    *c = sqrt(*m * *m + *p * *p);
}

void metrics_anova(const double *meas, const double *comp, size_t n, double *mean, double *std)
{
    double peak = 0, s = 0, ss = 0;
    for (size_t i = 0; i < n; i++)
        if (fabs(meas[i]) > peak) peak = fabs(meas[i]);
    if (!n || peak == 0) {
        *mean = *std = NAN;
        return;
    }
    for (size_t i = 0; i < n; i++) s += (comp[i] - meas[i]) / peak;
    s /= (double)n;
    for (size_t i = 0; i < n; i++) {
        double e = (comp[i] - meas[i]) / peak - s;
        ss += e * e;
    }
    *mean = s;
    *std = sqrt(ss / (double)n);
}

void metrics_compare(metrics_t *out, const double *a_meas_g, const double *a_comp_g,
                     const double *v_meas_ms, const double *v_comp_ms,
                     const double *x_meas_m, const double *x_comp_m, size_t n)
{
    double m, p, c, mean, std;
    out->rmse_accel_g = metrics_rmse(a_meas_g, a_comp_g, n);
    out->mae_accel_g = metrics_mae(a_meas_g, a_comp_g, n);
    out->rmse_vel_kmh = v_meas_ms && v_comp_ms ? CS_KMH_PER_MS * metrics_rmse(v_meas_ms, v_comp_ms, n) : NAN;
    out->rmse_disp_cm = x_meas_m && x_comp_m ? 100 * metrics_rmse(x_meas_m, x_comp_m, n) : NAN;
    metrics_sprague_geers(a_meas_g, a_comp_g, n, &m, &p, &c);
    out->sg_m = 100 * m;
    out->sg_p = 100 * p;
    out->sg_c = 100 * c;
    metrics_anova(a_meas_g, a_comp_g, n, &mean, &std);
    out->anova_mean = 100 * mean;
    out->anova_std = 100 * std;
}

static void num(FILE *f, const char *key, double v, const char *sep)
{
    if (isfinite(v)) fprintf(f, "\"%s\": %.6g%s", key, v, sep);
    else fprintf(f, "\"%s\": null%s", key, sep);
}

void metrics_print_json(FILE *f, const metrics_t *m)
{
    num(f, "rmse_accel_g", m->rmse_accel_g, ", ");
    num(f, "rmse_vel_kmh", m->rmse_vel_kmh, ", ");
    num(f, "rmse_disp_cm", m->rmse_disp_cm, ", ");
    num(f, "mae_accel_g", m->mae_accel_g, ", ");
    num(f, "sg_m", m->sg_m, ", ");
    num(f, "sg_p", m->sg_p, ", ");
    num(f, "sg_c", m->sg_c, ", ");
    num(f, "anova_mean", m->anova_mean, ", ");
    num(f, "anova_std", m->anova_std, "");
}
