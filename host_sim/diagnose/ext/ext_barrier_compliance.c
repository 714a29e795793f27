/* ext_barrier_compliance.c - the barrier face has its own mass on a support
 * stiffness barrier_mass_kg*(2 pi barrier_frequency_hz)^2 (10% damping);
 * the vehicle's crush law acts between vehicle and barrier face. The range
 * stops at 80 Hz: above it a barrier resonance looks like the structural
 * ringing every CFC 60 record carries, and fitting it would fit noise. */
#include <math.h>
#include <stdio.h>
#include "diagnose/ext.h"

#define ZETA 0.1
static const model_param_t params[] = {PWLPM_PARAM_ROWS {"barrier_mass_kg", 50, 5000, MP_LOG},
                                       {"barrier_frequency_hz", 5, 80, MP_LOG}};

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    if (model_pwlpm.build(p, sys, err, errlen)) return -1;
    double mb = p[EXT_N_BASE], w = 2 * M_PI * p[EXT_N_BASE + 1], k = mb * w * w;
    sys->lpm.n_mass = 2;
    sys->lpm.mass_kg[1] = (cs_real)mb;
    sys->v0_ms[1] = 0;
    sys->mass_name[1] = "barrier";
    sys->lpm.elem[0].b = 1;
    model_kelvin_elem(&sys->lpm.elem[sys->lpm.n_elem++], 1, LPM_GROUND, k, 2 * ZETA * mb * w, 0);
    return 0;
}

const model_kind_t model_barrier_compliance = {
    "barrier_compliance", "pwlpm into a barrier face of its own mass on a support spring",
    (int)(sizeof params / sizeof params[0]), params, build};

static int start(int i, double mass_kg, double dmax_m, double *ext)
{
    /* a grid over the face's mass and the support's frequency, like the
     * compartment's: they trade against each other, and a heavy face on a
     * soft support (a barrier nearly as heavy as the car at 12-18 Hz) is a
     * basin the former three starts (half the car at 15, 30, 60 Hz) missed */
    static const double share[] = {0.3, 0.6, 1.2}, f[] = {10, 22, 50};
    (void)dmax_m;
    return ext_grid_start(i, share, 3, f, 3, mass_kg, ext);
}

/* The face's support in series with the crush: the rigid-barrier fit holds
 * the pair's secant stiffness k_eff = k kb / (k + kb) over the car's travel,
 * so the crush's own is k = k_eff kb / (kb - k_eff), reached at the crush
 * d = x k_eff / k of the car's travel x (quasi-static: the face's mass is
 * felt only near its support's frequency). A support too soft for the fit's
 * stiffness (k_eff near kb) caps k at 4 k_eff. */
static void adapt(double *p)
{
    double kb = p[EXT_N_BASE] * pow(2 * M_PI * p[EXT_N_BASE + 1], 2), s[4];
    for (int j = 0; j < 4; j++) {
        double ke = p[PWLPM_K1 + j], k = ke < 0.75 * kb ? ke * kb / (kb - ke) : 4 * ke;
        s[j] = ke / k;
        p[PWLPM_K1 + j] = k;
    }
    double x1 = p[PWLPM_X1_M] * s[1], x2 = p[PWLPM_X2_M] * s[2];
    if (x1 < x2) { p[PWLPM_X1_M] = x1; p[PWLPM_X2_M] = x2; }
}

/* The face driven by the crush force: mb y'' + cb y' + kb y = F, stepped
 * semi-implicitly (the step is far below the support's period). */
static void support(const double *ext, const double *force_n, size_t n, double dt_s, double *x, double *v)
{
    double mb = ext[0], w = 2 * M_PI * ext[1], y = 0, u = 0;
    for (size_t i = 0; i < n; i++) {
        x[i] -= y;
        v[i] -= u;
        u += dt_s * (force_n[i] / mb - w * w * y - 2 * ZETA * w * u);
        y += dt_s * u;
    }
}

static void describe(const diag_cand_t *c, const diag_result_t *r, char *buf, size_t len)
{
    (void)r;
    snprintf(buf, len, "a barrier face of %.0f kg on a %.1f Hz support", c->p_val[0], c->p_val[1]);
}

const ext_t ext_barrier_compliance = {
    .kind = &model_barrier_compliance, .region = EXT_CONTACT, .start = start, .describe = describe,
    .adapt = adapt, .support = support, .barrier = 1};
