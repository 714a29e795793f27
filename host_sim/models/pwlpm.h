/* pwlpm.h - the pwlpm's parameters by name.
 *
 * The piecewise LPM (model_pwlpm.c, thesis F.1-F.6): one vehicle into a
 * rigid barrier, m x'' = -k(x) x - c(x') x', k through (0,k1) (x1,k2)
 * (x2,k3) (cm,k4), c through (0,c1) (v1,c2) (v2,c3) (vcal,c4). One list
 * gives the kind's parameter table and the enum its callers address the
 * vector by (m.p[PWLPM_CM_M]), so the two cannot drift. The same parameters,
 * in the same order, head every catalogue extension's (diagnose/ext.h): the
 * enum indexes those too. k1 .. v2_ms are one piecewise block in
 * model_pwl_elem's order (MODEL_PWL_BLOCK, model.h).
 */
#ifndef PWLPM_H
#define PWLPM_H

#include "models/model.h"

/* X(ID, key, lo, hi, flags): model-file key, physical range (mass, speed,
 * stiffness and damping from the one limits table, io/limits.h), MP_* flags. */
#define PWLPM_PARAMS(X) \
    X(MASS_KG, "mass_kg", LIM_MASS_LO, LIM_MASS_HI, MP_INPUT) \
    X(V0_KMH, "v0_kmh", LIM_SPEED_LO, LIM_SPEED_HI, MP_INPUT) \
    X(K1, "k1", LIM_STIFF_LO, LIM_STIFF_HI, MP_LOG) X(K2, "k2", LIM_STIFF_LO, LIM_STIFF_HI, MP_LOG) \
    X(K3, "k3", LIM_STIFF_LO, LIM_STIFF_HI, MP_LOG) X(K4, "k4", LIM_STIFF_LO, LIM_STIFF_HI, MP_LOG) \
    X(X1_M, "x1_m", 0.001, 3, 0) X(X2_M, "x2_m", 0.001, 3, 0) \
    X(CM_M, "cm_m", 0.01, 3, MP_INPUT) \
    X(C1, "c1", LIM_DAMP_LO, LIM_DAMP_HI, MP_LOG) X(C2, "c2", LIM_DAMP_LO, LIM_DAMP_HI, MP_LOG) \
    X(C3, "c3", LIM_DAMP_LO, LIM_DAMP_HI, MP_LOG) X(C4, "c4", LIM_DAMP_LO, LIM_DAMP_HI, MP_LOG) \
    X(V1_MS, "v1_ms", 0.01, 100, 0) X(V2_MS, "v2_ms", 0.01, 100, 0) \
    X(VCAL_KMH, "vcal_kmh", LIM_SPEED_LO, LIM_SPEED_HI, MP_INPUT) \
    X(EXTRAPOLATE, "extrapolate", -1, 1, MP_INPUT | MP_OPTIONAL)

#define PWLPM_ID(id, key, lo, hi, flags) PWLPM_##id,
enum pwlpm_param { PWLPM_PARAMS(PWLPM_ID) PWLPM_N };

/* The table's rows, each ending in a comma: {PWLPM_PARAM_ROWS} is the
 * pwlpm's table, {PWLPM_PARAM_ROWS {"mu", 0, 1.5, 0}} an extension's (C
 * cannot join static arrays). */
#define PWLPM_ROW(id, key, lo, hi, flags) {key, lo, hi, flags},
#define PWLPM_PARAM_ROWS PWLPM_PARAMS(PWLPM_ROW)

extern const model_kind_t model_pwlpm;

#endif
