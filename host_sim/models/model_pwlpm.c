/* model_pwlpm.c - the piecewise LPM, one vehicle into a rigid barrier
 * (its parameters: models/pwlpm.h). Contact is compressive-only: the
 * vehicle separates when the element would pull, then flies free. `extrapolate` picks F.5 (hold the end values: the
 * calibration range) or F.6 (continue the end segments, clamped at zero:
 * prediction); -1 (the default) = F.6 exactly when v0 != vcal. */
#include "models/pwlpm.h"

static const model_param_t params[] = {PWLPM_PARAM_ROWS};

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    lpm_elem_t *e = &sys->lpm.elem[0];
    if (model_need_positive(p, params, PWLPM_V0_KMH + 1, err, errlen)) return -1;
    int ex = model_extrapolate_checked(p[PWLPM_EXTRAPOLATE], p[PWLPM_V0_KMH], p[PWLPM_VCAL_KMH], err, errlen);
    if (ex < 0) return -1;
    sys->lpm.n_mass = 1;
    sys->lpm.n_elem = 1;
    sys->lpm.mass_kg[0] = (cs_real)p[PWLPM_MASS_KG];
    model_kelvin_elem(e, 0, LPM_GROUND, 0, 0, LPM_COMPRESSIVE | (unsigned)ex);
    if (model_pwl_elem(e, p + PWLPM_K1, model_kmh_to_ms(p[PWLPM_VCAL_KMH]), "", "vcal_kmh", err, errlen)) return -1;
    sys->v0_ms[0] = model_kmh_to_ms(p[PWLPM_V0_KMH]);
    sys->mass_name[0] = "vehicle";
    sys->sensor = 0;
    return 0;
}

const model_kind_t model_pwlpm = {
    "pwlpm", "piecewise LPM, vehicle into a rigid barrier (F.1-F.6)",
    (int)(sizeof params / sizeof params[0]), params, build};
