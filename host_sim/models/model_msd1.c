/* model_msd1.c - single mass-spring-damper into a rigid barrier (eq 2.24),
 * and Huang's route from frequency and damping (model_msd1.h). */
#include <math.h>
#include "models/model.h"
#include "models/model_msd1.h"


static const model_param_t params[] = {
    {"mass_kg", 1, 1e5, MP_INPUT},
    {"k", 1e2, 1e8, MP_LOG},        /* N/m */
    {"c", 1e-1, 1e6, MP_LOG},       /* Ns/m */
    {"v0_kmh", 0.1, 300, MP_INPUT},
};

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    if (model_need_positive(p, params, 1, err, errlen)) return -1;
    sys->lpm.n_mass = 1;
    sys->lpm.n_elem = 1;
    sys->lpm.mass_kg[0] = (cs_real)p[0];
    model_kelvin_elem(&sys->lpm.elem[0], 0, LPM_GROUND, p[1], p[2], LPM_COMPRESSIVE);
    sys->v0_ms[0] = model_kmh_to_ms(p[3]);
    sys->mass_name[0] = "vehicle";
    sys->sensor = 0;
    return 0;
}

const model_kind_t model_msd1 = {
    "msd1", "single Kelvin mass-spring-damper into a rigid barrier (eq 2.24)",
    (int)(sizeof params / sizeof params[0]), params, build};

void msd1_from_modal(double mass_kg, double fn_hz, double zeta, double *k, double *c)
{
    double wn = 2 * M_PI * fn_hz;
    *k = mass_kg * wn * wn;
    *c = 2 * zeta * mass_kg * wn;
}

void msd1_crush_closed_form(double wn, double zeta, double v0_ms, double *cm_m, double *tm_s)
{
    /* x = v0/wd e^(-zeta wn t) sin(wd t); x' = 0 where tan(wd t) = wd/(zeta wn) */
    double wd = wn * sqrt(1 - zeta * zeta);
    double t = atan2(wd, zeta * wn) / wd;
    *tm_s = t;
    *cm_m = v0_ms / wd * exp(-zeta * wn * t) * sin(wd * t);
}

int msd1_modal_from_crush(double v0_ms, double cm_m, double tm_s, double *fn_hz, double *zeta)
{
    /* tm*v0/cm depends on zeta only: g(zeta), rising from pi/2 (undamped)
     * to e (critical damping) - damping lowers the crush more than its time.
     * Solve g(zeta) = target by bisection, then wn from tm. */
    double target = tm_s * v0_ms / cm_m, lo = 0, hi = 0.999999;
    if (!(target >= M_PI / 2 - 1e-12 && target < exp(1.0))) return -1;
    for (int it = 0; it < 200; it++) {
        double z = 0.5 * (lo + hi), cm, tm;
        msd1_crush_closed_form(1, z, 1, &cm, &tm);
        if (tm / cm < target) lo = z; else hi = z;
    }
    double cm, tm, z = 0.5 * (lo + hi);
    msd1_crush_closed_form(1, z, 1, &cm, &tm);
    *zeta = z;
    *fn_hz = tm / tm_s / (2 * M_PI);
    return 0;
}
