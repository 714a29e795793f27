/* model_cubic.c - single mass with cubic spring and damper into a rigid
 * barrier (eq 2.25): M x'' = -c x' - c3 x'^3 - k x - k3 x^3, compressive-only
 * contact (lpm LPM_POLY law). */
#include "models/model.h"


static const model_param_t params[] = {
    {"mass_kg", 1, 1e5, MP_INPUT},
    {"k", 1e2, 1e8, MP_LOG},     /* N/m */
    {"k3", 0, 1e10, 0},          /* N/m^3 */
    {"c", 1e-1, 1e6, MP_LOG},    /* Ns/m */
    {"c3", 0, 1e5, 0},           /* Ns^3/m^3 */
    {"v0_kmh", 0.1, 300, MP_INPUT},
};

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    lpm_elem_t *e = &sys->lpm.elem[0];
    if (model_need_positive(p, params, 1, err, errlen)) return -1;
    sys->lpm.n_mass = 1;
    sys->lpm.n_elem = 1;
    sys->lpm.mass_kg[0] = (cs_real)p[0];
    model_kelvin_elem(e, 0, LPM_GROUND, 0, 0, LPM_COMPRESSIVE);
    e->law = LPM_POLY;
    e->k.val[0] = (cs_real)p[1];
    e->k.val[1] = (cs_real)p[2];
    e->c.val[0] = (cs_real)p[3];
    e->c.val[1] = (cs_real)p[4];
    sys->v0_ms[0] = model_kmh_to_ms(p[5]);
    sys->mass_name[0] = "vehicle";
    sys->sensor = 0;
    return 0;
}

const model_kind_t model_cubic = {
    "cubic", "single mass, cubic spring and damper into a rigid barrier (eq 2.25)",
    (int)(sizeof params / sizeof params[0]), params, build};
