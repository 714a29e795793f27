/* ext.c - the catalogue's table, built from its one list (ext/catalogue.h),
 * and the model kinds it lends the registry (models/model.h). */
#include "diagnose/ext.h"
#include "diagnose/ext/catalogue.h"

#define DECLARE(name) extern const ext_t ext_##name;
#define ENTRY(name) &ext_##name,
EXT_CATALOGUE(DECLARE)
static const ext_t *const catalogue[] = {EXT_CATALOGUE(ENTRY)};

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

const model_kind_t *model_catalogue_kind(int i)
{
    const ext_t *e = ext_at(i);
    return e ? e->kind : NULL;
}

int ext_grid_start(int i, const double *share, int n_share, const double *f, int nf, double mass_kg, double *ext)
{
    if (i < n_share * nf) { ext[0] = share[i / nf] * mass_kg; ext[1] = f[i % nf]; }
    return n_share * nf;
}
