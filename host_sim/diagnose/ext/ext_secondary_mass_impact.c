/* ext_secondary_mass_impact.c - the engine and the structure around it as a
 * second mass on mounts (stiffness engine_mass_kg*(2 pi
 * mount_frequency_hz)^2, 10% damping). It rides with the body until the
 * body's crush closes gap_m; then it strikes the barrier (contact stiffness
 * EXT_ENGINE_K, 20% damping) and pulls the body through the mounts, and once
 * the body has moved EXT_MOUNT_TRAVEL_M into it, pushes the body directly
 * through the firewall (EXT_FIREWALL_K). The body (mass_kg - engine mass)
 * carries the crush law and the sensor. The mounts stay above 5 Hz: under
 * 1 g of braking a mount of frequency f deflects g / (2 pi f)^2, 1 cm at
 * 5 Hz, a quarter of the travel to the firewall; softer mounts would let the
 * engine strike the firewall whenever the car brakes hard. */
#include <math.h>
#include <stdio.h>
#include "diagnose/ext.h"

#define EXT_ENGINE_K 1.5e6      /* N/m, engine block against the barrier */
#define EXT_FIREWALL_K 3e6      /* N/m, engine against the firewall */
#define EXT_MOUNT_TRAVEL_M 0.04 /* m, mount travel before the firewall */

static const model_param_t params[] = {PWLPM_PARAM_ROWS {"gap_m", 0.02, 2, 0},
                                       {"engine_mass_kg", 10, 600, MP_LOG},
                                       {"mount_frequency_hz", 5, 80, MP_LOG}};

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    if (model_pwlpm.build(p, sys, err, errlen)) return -1;
    double m = p[PWLPM_MASS_KG], gap = p[EXT_N_BASE], me = p[EXT_N_BASE + 1], w = 2 * M_PI * p[EXT_N_BASE + 2];
    if (!(me < 0.5 * m)) {
        snprintf(err, errlen, "engine_mass_kg: must be below half of mass_kg");
        return -1;
    }
    lpm_model_t *l = &sys->lpm;
    l->n_mass = 2;
    l->mass_kg[0] = (cs_real)(m - me);
    l->mass_kg[1] = (cs_real)me;
    sys->v0_ms[1] = sys->v0_ms[0];
    sys->mass_name[0] = "body";
    sys->mass_name[1] = "engine";
    model_kelvin_elem(&l->elem[1], 0, 1, me * w * w, 2 * 0.1 * me * w, 0);
    model_kelvin_elem(&l->elem[2], 0, 1, EXT_FIREWALL_K, 0, LPM_COMPRESSIVE);
    l->elem[2].gap = (cs_real)EXT_MOUNT_TRAVEL_M;
    model_kelvin_elem(&l->elem[3], 1, LPM_GROUND, EXT_ENGINE_K, 2 * 0.2 * sqrt(EXT_ENGINE_K * me), LPM_COMPRESSIVE);
    l->elem[3].gap = (cs_real)gap;
    l->n_elem = 4;
    return 0;
}

const model_kind_t model_secondary_mass_impact = {
    "secondary_mass_impact", "pwlpm body with an engine on mounts that strikes the barrier after gap_m",
    (int)(sizeof params / sizeof params[0]), params, build};

static int start(int i, double mass_kg, double dmax_m, double *ext)
{
    /* a grid over where the engine strikes, up to the body's own maximum
     * crush: on soft mounts the engine runs on after the body has stopped
     * and strikes during the rebound; the late strikes also from soft mounts */
    static const double g[] = {0.35, 0.55, 0.75, 0.9, 1.0, 0.75, 1.0}, f[] = {15, 15, 15, 15, 15, 8, 8};
    if (i < 7) { ext[0] = g[i] * dmax_m; ext[1] = 0.1 * mass_kg; ext[2] = f[i]; }
    return 7;
}

/* The engine has reached the barrier. */
static int event(const model_sys_t *sys, const double *x)
{
    return x[1] > sys->lpm.elem[3].gap;
}

/* The engine and what rides with it is at most 30% of the car. */
static void bounds(int j, const double *p, double *lo, double *hi)
{
    (void)lo;
    if (j == 1) *hi = fmin(*hi, 0.3 * p[PWLPM_MASS_KG]);
}

static void describe(const diag_cand_t *c, const diag_result_t *r, char *buf, size_t len)
{
    const double *v = c->p_val;
    (void)r;
    if (isnan(c->t_event))
        snprintf(buf, len, "an engine mass of %.0f kg on %.1f Hz mounts that never reaches the barrier (gap over "
                 "%.1f cm)", v[1], v[2], 100 * v[0]);
    else
        snprintf(buf, len, "an engine mass of %.0f kg on %.1f Hz mounts striking the barrier after a %.1f cm gap",
                 v[1], v[2], 100 * v[0]);
}

const ext_t ext_secondary_mass_impact = {
    .kind = &model_secondary_mass_impact, .region = EXT_AFTER_EVENT, .start = start, .describe = describe,
    .bounds = bounds, .event = event};
