/* ext_front_load_path.c - the front load path: the engine and the front
 * structure as one mass group, stopped by the barrier through its own crush
 * element and pushing the compartment through the crush zone behind it.
 *
 * The layout is SISAME's two-mass vehicle (NHTSA's structural model
 * extraction program, Mentzer, DOT HS 809 ... 2006; its 1-D modelling
 * standards name the masses OccComp and Engine and the links Occ-Bar,
 * Radiator and Firewall: www-nrd.nhtsa.dot.gov/software/sisame/modeling1D.html):
 *
 *   mass 0  the compartment, (1 - front_share) * mass_kg: the sensor
 *           (rear seat crossmembers)
 *   mass 1  the front group, front_share * mass_kg: engine, gearbox, front
 *           suspension and wheels, cooling pack (an engine channel is its
 *           acceleration)
 *   elem 0  compartment -> barrier: the pwlpm's crush law (Occ-Bar: the
 *           rails and the body beside the engine), from t = 0
 *   elem 1  front group -> barrier, once the group has travelled
 *           front_gap_m: the cooling pack and bumper ahead of the engine,
 *           stiffness front_k (Radiator, first stage)
 *   elem 2  front group -> barrier after block_gap_m more: the engine block
 *           itself, block_k and block_c (Radiator, second stage); both
 *           stages unload elastic-plastically with slope front_unload times
 *           their secant stiffness (lpm.h)
 *   elem 3  compartment <-> front group: the mounts, mount_k and mount_c,
 *           both ways (the group rides with the body until it strikes)
 *   elem 4  compartment -> front group once the compartment has closed
 *           firewall_gap_m on it: the crush zone behind the engine
 *           (Firewall), firewall_k, compressive
 *
 * The barrier's force is the sum of elements 0, 1 and 2: -(m_c a_c + m_f
 * a_f) at every instant, the momentum of both masses. front_share is an
 * input: the accelerations of the compartment and of the engine do not
 * determine how much of the car moves with the engine (a fit to them is
 * flat in it: scaling the group's stiffnesses with its mass gives the same
 * motions while the mounts carry little); EXT_FRONT_SHARE is the prior. */
#include <math.h>
#include <stdio.h>
#include "diagnose/ext.h"

/* The prior share of the front group: in a front-engined car the
 * powertrain is about 15% of the mass, the front suspension, wheels and
 * brakes about 6%, the cooling pack, bumper and front body about 4%. */
#define EXT_FRONT_SHARE 0.25

static const model_param_t params[] = {
    PWLPM_PARAM_ROWS
    {"front_share", 0.02, 0.6, MP_INPUT},
    {"front_gap_m", 0, 1.5, MP_LIMIT_LO},
    {"front_k", 1e4, 1e8, MP_LOG},
    {"block_gap_m", 0, 1, MP_LIMIT_LO},
    {"block_k", 1e4, 1e8, MP_LOG},
    {"block_c", 10, 1e6, MP_LOG},
    {"front_unload", 1.01, 50, MP_LOG},
    {"mount_k", 1e3, 1e8, MP_LOG},
    {"mount_c", 10, 1e6, MP_LOG},
    {"firewall_gap_m", 0, 1.5, MP_LIMIT_LO},
    {"firewall_k", 1e4, 1e8, MP_LOG},
};
enum { SHARE, FRONT_GAP, FRONT_K, BLOCK_GAP, BLOCK_K, BLOCK_C, UNLOAD, MOUNT_K, MOUNT_C, FW_GAP, FW_K, N_OWN };
extern const model_kind_t model_pwlpm;

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    if (model_pwlpm.build(p, sys, err, errlen)) return -1;
    const double *q = p + EXT_N_BASE;
    double m = p[PWLPM_MASS_KG], mf = q[SHARE] * m;
    if (!(q[SHARE] > 0 && q[SHARE] < 1)) {
        snprintf(err, errlen, "front_share: must be between 0 and 1");
        return -1;
    }
    lpm_model_t *l = &sys->lpm;
    l->n_mass = 2;
    l->mass_kg[0] = (cs_real)(m - mf);
    l->mass_kg[1] = (cs_real)mf;
    sys->v0_ms[1] = sys->v0_ms[0];
    sys->mass_name[0] = "compartment";
    sys->mass_name[1] = "engine";
    lpm_elem_t *e = &l->elem[1];
    model_kelvin_elem(&e[0], 1, LPM_GROUND, q[FRONT_K], 0, LPM_COMPRESSIVE);
    e[0].gap = (cs_real)q[FRONT_GAP];
    e[0].unload_ratio = (cs_real)q[UNLOAD];
    model_kelvin_elem(&e[1], 1, LPM_GROUND, q[BLOCK_K], q[BLOCK_C], LPM_COMPRESSIVE);
    e[1].gap = (cs_real)(q[FRONT_GAP] + q[BLOCK_GAP]);
    e[1].unload_ratio = (cs_real)q[UNLOAD];
    model_kelvin_elem(&e[2], 0, 1, q[MOUNT_K], q[MOUNT_C], 0);
    model_kelvin_elem(&e[3], 0, 1, q[FW_K], 0, LPM_COMPRESSIVE);
    e[3].gap = (cs_real)q[FW_GAP];
    l->n_elem = 5;
    return 0;
}

const model_kind_t model_front_load_path = {
    "front_load_path", "compartment and front group (engine, front structure): each its own crush element into the barrier, mounts and firewall between",
    (int)(sizeof params / sizeof params[0]), params, build};

/* Starts: where the group meets the barrier, as shares of the base fit's
 * maximum crush (the cooling pack early, the block a fifth further), on soft
 * mounts and a firewall a fifth of the crush behind. */
static int start(int i, double mass_kg, double dmax_m, double *ext)
{
    static const double at[] = {0.15, 0.3, 0.45};
    (void)mass_kg;
    if (i < 3) {
        ext[SHARE] = EXT_FRONT_SHARE;
        ext[FRONT_GAP] = at[i] * dmax_m;
        ext[FRONT_K] = 3e5;
        ext[BLOCK_GAP] = 0.2 * dmax_m;
        ext[BLOCK_K] = 5e6;
        ext[BLOCK_C] = 3e3;
        ext[UNLOAD] = 5;
        ext[MOUNT_K] = 1e6;
        ext[MOUNT_C] = 1e3;
        ext[FW_GAP] = 0.2 * dmax_m;
        ext[FW_K] = 3e6;
    }
    return 3;
}

/* The base fit's crush law carried the whole car: the compartment carries
 * (1 - front_share) of it. */
static void adapt(double *p)
{
    double s = 1 - p[EXT_N_BASE + SHARE];
    for (int j = 0; j < 4; j++) {
        p[PWLPM_K1 + j] *= s;
        p[PWLPM_C1 + j] *= s;
    }
}

/* The engine block bears on the barrier. */
static int event(const model_sys_t *sys, const double *x)
{
    return x[1] > sys->lpm.elem[2].gap;
}

static void describe(const diag_cand_t *c, const diag_result_t *r, char *buf, size_t len)
{
    (void)r;
    snprintf(buf, len, "an engine and front structure of %.0f%% of the mass stopped by the barrier through their own "
             "crush element, pushing the compartment through the crush zone behind them", 100 * c->p_val[0]);
}

const ext_t ext_front_load_path = {
    .kind = &model_front_load_path, .region = EXT_ALL, .start = start, .describe = describe, .event = event,
    .adapt = adapt, .needs_engine = 1};
