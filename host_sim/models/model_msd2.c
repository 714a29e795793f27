/* model_msd2.c - two masses, chassis and compartment, into a rigid barrier
 * (thesis 2.12-2.13 / A.1):
 *   m1 x1'' = -(c1 + c2) x1' - (k1 + k2) x1 + c2 x2' + k2 x2     chassis
 *   m2 x2'' =  c2 (x1' - x2') + k2 (x1 - x2)                     compartment
 * k1, c1 join the chassis to the barrier (compressive-only contact, elem 0);
 * k2, c2 join the compartment to the chassis (the structure: it pulls too).
 * Both masses start at v0. The sensor is on the compartment, m2 (the thesis's
 * accelerometer sits in the passenger compartment). */
#include "models/model.h"


static const model_param_t params[] = {
    {"m1_kg", 1, 1e5, MP_INPUT},
    {"m2_kg", 1, 1e5, MP_INPUT},
    {"k1", 1e2, 1e8, MP_LOG},
    {"c1", 1e-1, 1e6, MP_LOG},
    {"k2", 1e2, 1e8, MP_LOG},
    {"c2", 1e-1, 1e6, MP_LOG},
    {"v0_kmh", 0.1, 300, MP_INPUT},
};

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    if (model_need_positive(p, params, 2, err, errlen)) return -1;
    sys->lpm.n_mass = 2;
    sys->lpm.n_elem = 2;
    sys->lpm.mass_kg[0] = (cs_real)p[0];
    sys->lpm.mass_kg[1] = (cs_real)p[1];
    model_kelvin_elem(&sys->lpm.elem[0], 0, LPM_GROUND, p[2], p[3], LPM_COMPRESSIVE);
    /* the compartment (behind) moves into the chassis (in front) */
    model_kelvin_elem(&sys->lpm.elem[1], 1, 0, p[4], p[5], 0);
    sys->v0_ms[0] = sys->v0_ms[1] = model_kmh_to_ms(p[6]);
    sys->mass_name[0] = "chassis";
    sys->mass_name[1] = "compartment";
    sys->sensor = 1;
    return 0;
}

const model_kind_t model_msd2 = {
    "msd2", "two masses, chassis and compartment, into a rigid barrier (A.1)",
    (int)(sizeof params / sizeof params[0]), params, build};
