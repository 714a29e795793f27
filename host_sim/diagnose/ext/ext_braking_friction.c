/* ext_braking_friction.c - a retarding friction force mu*m*g opposing the
 * vehicle's motion (wheels braked or locked) from impact onward: a second
 * element from the vehicle to the ground with only Coulomb friction. */
#include <stdio.h>
#include "diagnose/ext.h"

static const model_param_t params[] = {PWLPM_PARAM_ROWS {"mu", 0, 1.5, 0}};

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    if (model_pwlpm.build(p, sys, err, errlen)) return -1;
    lpm_elem_t *e = &sys->lpm.elem[sys->lpm.n_elem++];
    model_kelvin_elem(e, 0, LPM_GROUND, 0, 0, 0);
    e->friction_n = (cs_real)(p[EXT_N_BASE] * p[PWLPM_MASS_KG] * CS_G);
    return 0;
}

const model_kind_t model_braking_friction = {
    "braking_friction", "pwlpm with a friction force mu*m*g opposing the motion",
    (int)(sizeof params / sizeof params[0]), params, build};

static int start(int i, double mass_kg, double dmax_m, double *ext)
{
    (void)mass_kg; (void)dmax_m;
    if (i < 1) ext[0] = 0.4;
    return 1;
}

static void describe(const diag_cand_t *c, const diag_result_t *r, char *buf, size_t len)
{
    (void)r;
    snprintf(buf, len, "a friction force mu*m*g with mu = %.2f", c->p_val[0]);
}

/* After separation the car moves back, and a friction then reads as a
 * constant of the same sign as a zero shift (ext_sensor_offset.c); during
 * contact the crush law absorbs most of either. */
const ext_t ext_braking_friction = {
    .kind = &model_braking_friction, .region = EXT_ALL, .start = start, .describe = describe,
    .alike = EXT_ALIKE_CONSTANT, .alike_note = "a friction explains it nearly as well"};
