/* ext.c - the catalogue table and the extensions' derived figures. */
#include <string.h>
#include "diagnose/ext.h"

extern const ext_t ext_unloading_hysteresis, ext_secondary_mass_impact, ext_sensor_offset,
    ext_barrier_compliance, ext_compartment_compliance, ext_braking_friction, ext_restraint_slack, ext_front_load_path;

static const ext_t *const catalogue[] = {
    &ext_unloading_hysteresis, &ext_secondary_mass_impact, &ext_sensor_offset,
    &ext_barrier_compliance,   &ext_compartment_compliance, &ext_braking_friction,
    &ext_restraint_slack, /* only with an occupant channel (ext_restraint_slack.h) */
    &ext_front_load_path, /* fitted with an engine channel (crashsim fit --engine) */
};

const ext_t *ext_at(int i)
{
    return i >= 0 && i < (int)(sizeof catalogue / sizeof catalogue[0]) ? catalogue[i] : NULL;
}

const ext_t *ext_of(const model_kind_t *k)
{
    for (int i = 0; ext_at(i); i++)
        if (ext_at(i)->kind == k) return ext_at(i);
    return NULL;
}

int ext_grid_start(int i, const double *share, int n_share, const double *f, int nf, double mass_kg, double *ext)
{
    if (i < n_share * nf) { ext[0] = share[i / nf] * mass_kg; ext[1] = f[i % nf]; }
    return n_share * nf;
}

int ext_derived(const ext_t *e, const double *p, double dmax_m, const char **name, double *val, int max)
{
    if (e == &ext_unloading_hysteresis && max > 0) {
        /* the unloading line through (dmax, F) reaches zero at dmax (1 - 1/ratio) */
        name[0] = "permanent_crush_m";
        val[0] = dmax_m * (1 - 1 / p[EXT_N_BASE]);
        return 1;
    }
    return 0;
}
