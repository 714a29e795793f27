/* ext_sensor_offset.c - an accelerometer zero shift from impact onward
 * (model_sys_t.offset_g): the record reads offset_g more than the body's
 * acceleration, which integrates into a velocity drift. */
#include "diagnose/ext.h"

static const model_param_t params[] = {PWLPM_PARAM_ROWS {"offset_g", -20, 20, 0}};

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    if (model_pwlpm.build(p, sys, err, errlen)) return -1;
    sys->offset_g = p[EXT_N_BASE];
    return 0;
}

const model_kind_t model_sensor_offset = {
    "sensor_offset", "pwlpm whose sensor reads offset_g (g) more from impact on",
    (int)(sizeof params / sizeof params[0]), params, build};

static int start(int i, double mass_kg, double dmax_m, double *ext)
{
    static const double o[] = {-1, 1};
    (void)mass_kg; (void)dmax_m;
    if (i < 2) ext[0] = o[i];
    return 2;
}

const ext_t ext_sensor_offset = {&model_sensor_offset, EXT_AFTER_SEP, start, NULL, 0, NULL, NULL, 0};
