/* model_vtv.c - vehicle to vehicle, bullet (mass 0) into target (mass 1),
 * joined by one piecewise crush element and no ground.
 *
 * This is exactly the effective-mass model (thesis E.8-E.24 and D.1-D.19
 * with the signs of firmware/REFERENCE.md §6): with the approach
 * alpha = x_bullet - x_target (the element's deflection), the element force
 * f gives x_b'' = -f/M1, x_t'' = +f/M2, hence
 *   alpha'' = -f (1/M1 + 1/M2) = -f / Me,   Me = M1 M2 / (M1 + M2),
 *   Me alpha'' = -k(alpha) alpha - c(alpha') alpha',
 * and each vehicle decelerates along its own direction of travel by
 * gamma1 = M2/(M1+M2) (bullet) and gamma2 = M1/(M1+M2) (target) of alpha''.
 * Momentum M1 v1 + M2 v2 is conserved by construction.
 *
 * Axis: the bullet's direction of travel. v0_kmh is the bullet's speed,
 * target_kmh the target's velocity on that axis (head-on: negative; parked:
 * 0; rear-end: positive, below v0). The rate knots of c run over the
 * closing speed up to vcal_kmh (the closing speed of calibration). The
 * sensor is the bullet's. Contact is compressive-only. */
#include <stdio.h>
#include "models/model.h"


static const model_param_t params[] = {
    {"bullet_kg", 1, 1e5, MP_INPUT},
    {"target_kg", 1, 1e5, MP_INPUT},
    {"v0_kmh", 0.1, 300, MP_INPUT},
    {"target_kmh", -300, 300, MP_INPUT},
    {"k1", 10, 1e8, MP_LOG}, {"k2", 10, 1e8, MP_LOG},
    {"k3", 10, 1e8, MP_LOG}, {"k4", 10, 1e8, MP_LOG},
    {"x1_m", 0.001, 3, 0}, {"x2_m", 0.001, 3, 0}, {"cm_m", 0.01, 3, MP_INPUT},
    {"c1", 1, 1e6, MP_LOG}, {"c2", 1, 1e6, MP_LOG},
    {"c3", 1, 1e6, MP_LOG}, {"c4", 1, 1e6, MP_LOG},
    {"v1_ms", 0.01, 100, 0}, {"v2_ms", 0.01, 100, 0},
    {"vcal_kmh", 0.1, 600, MP_INPUT},
    {"extrapolate", -1, 1, MP_INPUT | MP_OPTIONAL},
};

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    lpm_elem_t *e = &sys->lpm.elem[0];
    double closing = p[2] - p[3];
    if (model_need_positive(p, params, 3, err, errlen)) return -1;
    if (!(closing > 0)) {
        snprintf(err, errlen, "target_kmh: the vehicles do not approach (need target_kmh < v0_kmh)");
        return -1;
    }
    int ex = model_extrapolate_checked(p[18], closing, p[17], err, errlen);
    if (ex < 0) return -1;
    sys->lpm.n_mass = 2;
    sys->lpm.n_elem = 1;
    sys->lpm.mass_kg[0] = (cs_real)p[0];
    sys->lpm.mass_kg[1] = (cs_real)p[1];
    model_kelvin_elem(e, 0, 1, 0, 0, LPM_COMPRESSIVE | (unsigned)ex);
    if (model_pwl_elem(e, p + 4, model_kmh_to_ms(p[17]), "", "vcal_kmh", err, errlen)) return -1;
    sys->v0_ms[0] = model_kmh_to_ms(p[2]);
    sys->v0_ms[1] = model_kmh_to_ms(p[3]);
    sys->mass_name[0] = "bullet";
    sys->mass_name[1] = "target";
    sys->sensor = 0;
    return 0;
}

const model_kind_t model_vtv = {
    "vtv", "vehicle to vehicle by the effective mass: bullet and target, one crush element",
    (int)(sizeof params / sizeof params[0]), params, build};
