/* ext_unloading_hysteresis.c - elastic-plastic unloading after maximum crush:
 * below the deepest crush the spring force falls along unloading_ratio times
 * the secant loading stiffness (firmware/lpm.h unload_ratio), so the vehicle
 * keeps a permanent crush and rebounds less. */
#include <stdio.h>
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

/* The unloading line through (dmax, F) reaches zero at dmax (1 - 1/ratio). */
static int derived(const double *p, double dmax_m, const char **name, double *val, int max)
{
    if (max < 1) return 0;
    name[0] = "permanent_crush_m";
    val[0] = dmax_m * (1 - 1 / p[EXT_N_BASE]);
    return 1;
}

static void describe(const diag_cand_t *c, const diag_result_t *r, char *buf, size_t len)
{
    (void)r;
    snprintf(buf, len, "elastic-plastic unloading with an unloading stiffness %.1f times the loading one "
             "(permanent crush %.1f cm)", c->p_val[0], 100 * c->p_val[1]);
}

const ext_t ext_unloading_hysteresis = {
    .kind = &model_unloading_hysteresis, .region = EXT_AFTER_MC, .start = start, .describe = describe,
    .derived = derived};
