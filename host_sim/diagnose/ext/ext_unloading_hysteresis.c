/* ext_unloading_hysteresis.c - elastic-plastic unloading after maximum crush:
 * below the deepest crush the spring force falls along unloading_ratio times
 * the secant loading stiffness (firmware/lpm.h unload_ratio), so the vehicle
 * keeps a permanent crush and rebounds less. */
#include "diagnose/ext.h"

static const model_param_t params[] = {PWLPM_PARAM_ROWS {"unloading_ratio", 1, 30, MP_LIMIT_LO}};

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    if (model_pwlpm.build(p, sys, err, errlen)) return -1;
    sys->lpm.elem[0].unload_ratio = (cs_real)p[EXT_N_BASE];
    return 0;
}

const model_kind_t model_unloading_hysteresis = {
    "unloading_hysteresis", "pwlpm with elastic-plastic unloading (unloading_ratio)",
    (int)(sizeof params / sizeof params[0]), params, build};

static int start(int i, double mass_kg, double dmax_m, double *ext)
{
    static const double r[] = {1.5, 3, 8};
    (void)mass_kg; (void)dmax_m;
    if (i < 3) ext[0] = r[i];
    return 3;
}

const ext_t ext_unloading_hysteresis = {&model_unloading_hysteresis, EXT_AFTER_MC, start, NULL, 0, NULL, NULL, 0};
