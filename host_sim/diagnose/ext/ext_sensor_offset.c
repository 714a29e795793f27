/* ext_sensor_offset.c - an accelerometer zero shift from impact onward
 * (model_sys_t.offset_g): the record reads offset_g more than the body's
 * acceleration, which integrates into a velocity drift. */
#include <stdio.h>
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

static void describe(const diag_cand_t *c, const diag_result_t *r, char *buf, size_t len)
{
    (void)r;
    snprintf(buf, len, "an accelerometer zero shift of %+.2f g from impact on", c->p_val[0]);
}

/* After separation a zero shift reads as a constant, like a friction while
 * the car moves back (ext_braking_friction.c). */
const ext_t ext_sensor_offset = {
    .kind = &model_sensor_offset, .region = EXT_AFTER_SEP, .start = start, .describe = describe,
    .alike = EXT_ALIKE_CONSTANT, .alike_note = "a zero shift explains it nearly as well"};
