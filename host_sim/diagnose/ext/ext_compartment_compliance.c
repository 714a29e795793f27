/* ext_compartment_compliance.c - a two-mass vehicle: the front structure
 * (mass_kg - compartment_mass_kg) carries the crush law, the compartment is
 * joined to it by a spring of natural frequency frequency_hz (on the reduced
 * mass, 10% damping), and the sensor sits on the compartment. The range
 * stops at 150 Hz, where the structural ringing band begins (DIAG_RING_HZ):
 * a link resonating in that band is the same dynamics as a sensor-mount
 * mode (the sensor seeing the pulse through a second-order system), so no
 * record can tell the two apart; a fit pinned at the top is rejected as no
 * identification (diagnose.c). In the proof a 357 Hz link "explained" a
 * held-out control's 331 Hz ringing, and with the range opened to 300 Hz
 * (the compartment at least half the car) 3 of 17 held-out controls were
 * "explained" so, while 4 links at 186-250 Hz were found. */
#include <math.h>
#include <stdio.h>
#include "diagnose/ext.h"

#define ZETA 0.1
static const model_param_t params[] = {PWLPM_PARAM_ROWS {"compartment_mass_kg", 20, 5000, MP_LOG | MP_LIMIT_LO},
                                       {"frequency_hz", 5, 150, MP_LOG}};

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    if (model_pwlpm.build(p, sys, err, errlen)) return -1;
    double m = p[PWLPM_MASS_KG], mc = p[EXT_N_BASE], m1 = m - mc;
    if (!(m1 > 0.02 * m)) {
        snprintf(err, errlen, "compartment_mass_kg: must be below mass_kg");
        return -1;
    }
    double mu = m1 * mc / m, w = 2 * M_PI * p[EXT_N_BASE + 1];
    sys->lpm.n_mass = 2;
    sys->lpm.mass_kg[0] = (cs_real)m1;
    sys->lpm.mass_kg[1] = (cs_real)mc;
    sys->v0_ms[1] = sys->v0_ms[0];
    sys->mass_name[0] = "front";
    sys->mass_name[1] = "compartment";
    sys->sensor = 1;
    model_kelvin_elem(&sys->lpm.elem[sys->lpm.n_elem++], 1, 0, mu * w * w, 2 * ZETA * mu * w, 0);
    return 0;
}

const model_kind_t model_compartment_compliance = {
    "compartment_compliance", "two-mass vehicle (front, compartment), sensor on the compartment",
    (int)(sizeof params / sizeof params[0]), params, build};

static int start(int i, double mass_kg, double dmax_m, double *ext)
{
    /* a grid over the compartment's share and the link's frequency: the two
     * trade against each other (a light compartment on a soft link and a
     * heavy one on a stiff link delay the sensor alike), so a single share
     * lets the fit run to the share's bound */
    static const double share[] = {0.6, 0.75, 0.9}, f[] = {20, 35, 55, 75, 100, 135};
    (void)dmax_m;
    return ext_grid_start(i, share, 3, f, 6, mass_kg, ext);
}

/* The passenger compartment is most of a car (the front structure with
 * the engine is 20-50%): a light "compartment" on a spring is a sensor
 * mount, not this extension. A stiff link leaves the compartment's share
 * poorly determined, and ringing near the link's frequency pulls it light,
 * so the fit may rest on this physical limit (MP_LIMIT_LO). */
static void bounds(int j, const double *p, double *lo, double *hi)
{
    if (j != 0) return;
    *lo = fmax(*lo, 0.5 * p[PWLPM_MASS_KG]);
    *hi = fmin(*hi, 0.95 * p[PWLPM_MASS_KG]);
}

static void describe(const diag_cand_t *c, const diag_result_t *r, char *buf, size_t len)
{
    (void)r;
    snprintf(buf, len, "a compartment of %.0f kg joined to the front structure at %.1f Hz", c->p_val[0],
             c->p_val[1]);
}

const ext_t ext_compartment_compliance = {
    .kind = &model_compartment_compliance, .region = EXT_CONTACT, .start = start, .describe = describe,
    .bounds = bounds};
