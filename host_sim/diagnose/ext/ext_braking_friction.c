/* ext_braking_friction.c - a retarding friction force mu*m*g opposing the
 * vehicle's motion (wheels braked or locked) from impact onward: a second
 * element from the vehicle to the ground with only Coulomb friction. */
#include <string.h>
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

const ext_t ext_braking_friction = {&model_braking_friction, EXT_ALL, start, NULL, 0, NULL, NULL, 0};
