/* model_occupant.c - vehicle and occupant into a rigid barrier (thesis
 * E.4-E.7, 2.26-2.27):
 *   F_str  = k1(x1) x1 + c1(x1') x1'                        structure, elem 0
 *   F_rest = k2(d) d + c2(d') d',  d = (x2 - x1) - slack     restraint, elem 1
 *            only while d > 0 and the belt pulls (compressive-only)
 *   m_v x1'' = F_rest - F_str,   m_o x2'' = -F_rest
 * The thesis prints the engagement as x1 - x2 >= delta; the occupant moves
 * forward relative to the vehicle, so it is x2 - x1 >= slack. Both curves
 * are piecewise (F.5 / E.25-E.26); the structure's top rate knot is the
 * calibration speed vcal_kmh, the restraint's rvmax_ms (relative speed).
 * Masses: 0 vehicle (the sensor), 1 occupant. */
#include "models/model.h"


static const model_param_t params[] = {
    {"mass_kg", 1, 1e5, MP_INPUT},        /* vehicle */
    {"occupant_kg", 1, 1e3, MP_INPUT},
    {"v0_kmh", 0.1, 300, MP_INPUT},
    {"k1", 10, 1e8, MP_LOG}, {"k2", 10, 1e8, MP_LOG},
    {"k3", 10, 1e8, MP_LOG}, {"k4", 10, 1e8, MP_LOG},
    {"x1_m", 0.001, 3, 0}, {"x2_m", 0.001, 3, 0}, {"cm_m", 0.01, 3, MP_INPUT},
    {"c1", 1, 1e6, MP_LOG}, {"c2", 1, 1e6, MP_LOG},
    {"c3", 1, 1e6, MP_LOG}, {"c4", 1, 1e6, MP_LOG},
    {"v1_ms", 0.01, 100, 0}, {"v2_ms", 0.01, 100, 0},
    {"vcal_kmh", 0.1, 300, MP_INPUT},
    {"slack_m", 0, 0.3, 0},
    {"rk1", 10, 1e7, MP_LOG}, {"rk2", 10, 1e7, MP_LOG},
    {"rk3", 10, 1e7, MP_LOG}, {"rk4", 10, 1e7, MP_LOG},
    {"rx1_m", 0.001, 1, 0}, {"rx2_m", 0.001, 1, 0}, {"rcm_m", 0.005, 1, 0},
    {"rc1", 1, 1e5, MP_LOG}, {"rc2", 1, 1e5, MP_LOG},
    {"rc3", 1, 1e5, MP_LOG}, {"rc4", 1, 1e5, MP_LOG},
    {"rv1_ms", 0.01, 50, 0}, {"rv2_ms", 0.01, 50, 0}, {"rvmax_ms", 0.02, 50, 0},
    {"extrapolate", -1, 1, MP_INPUT | MP_OPTIONAL},
};

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    lpm_elem_t *str = &sys->lpm.elem[0], *rest = &sys->lpm.elem[1];
    if (model_need_positive(p, params, 3, err, errlen)) return -1;
    int ex = model_extrapolate_checked(p[32], p[2], p[16], err, errlen);
    if (ex < 0) return -1;
    sys->lpm.n_mass = 2;
    sys->lpm.n_elem = 2;
    sys->lpm.mass_kg[0] = (cs_real)p[0];
    sys->lpm.mass_kg[1] = (cs_real)p[1];
    model_kelvin_elem(str, 0, LPM_GROUND, 0, 0, LPM_COMPRESSIVE | (unsigned)ex);
    if (model_pwl_elem(str, p + 3, model_kmh_to_ms(p[16]), "", "vcal_kmh", err, errlen)) return -1;
    model_kelvin_elem(rest, 1, 0, 0, 0, LPM_COMPRESSIVE | (unsigned)ex);
    rest->gap = (cs_real)p[17];
    if (model_pwl_elem(rest, p + 18, p[31], "r", "rvmax_ms", err, errlen)) return -1;
    sys->v0_ms[0] = sys->v0_ms[1] = model_kmh_to_ms(p[2]);
    sys->mass_name[0] = "vehicle";
    sys->mass_name[1] = "occupant";
    sys->sensor = 0;
    return 0;
}

const model_kind_t model_occupant = {
    "occupant", "vehicle and occupant with restraint slack into a rigid barrier (E.4-E.7)",
    (int)(sizeof params / sizeof params[0]), params, build};
