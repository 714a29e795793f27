/* model_pwlpm.c - the piecewise LPM, one vehicle into a rigid barrier
 * (thesis F.1-F.6): m x'' = -k(x) x - c(x') x', k through (0,k1) (x1,k2)
 * (x2,k3) (cm,k4), c through (0,c1) (v1,c2) (v2,c3) (vcal,c4).
 * Contact is compressive-only: the vehicle separates when the element would
 * pull, then flies free. `extrapolate` picks F.5 (hold the end values: the
 * calibration range) or F.6 (continue the end segments, clamped at zero:
 * prediction); -1 (the default) = F.6 exactly when v0 != vcal. */
#include "models/model.h"


static const model_param_t params[] = {MODEL_PWLPM_PARAMS};

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    lpm_elem_t *e = &sys->lpm.elem[0];
    if (model_need_positive(p, params, 2, err, errlen)) return -1;
    int ex = model_extrapolate_checked(p[16], p[1], p[15], err, errlen);
    if (ex < 0) return -1;
    sys->lpm.n_mass = 1;
    sys->lpm.n_elem = 1;
    sys->lpm.mass_kg[0] = (cs_real)p[0];
    model_kelvin_elem(e, 0, LPM_GROUND, 0, 0, LPM_COMPRESSIVE | (unsigned)ex);
    if (model_pwl_elem(e, p + 2, model_kmh_to_ms(p[15]), "", "vcal_kmh", err, errlen)) return -1;
    sys->v0_ms[0] = model_kmh_to_ms(p[1]);
    sys->mass_name[0] = "vehicle";
    sys->sensor = 0;
    return 0;
}

const model_kind_t model_pwlpm = {
    "pwlpm", "piecewise LPM, vehicle into a rigid barrier (F.1-F.6)",
    (int)(sizeof params / sizeof params[0]), params, build};
