/* limits.c - the one table of plausibility limits (limits.h). */
#include <math.h>
#include <stdio.h>
#include "io/limits.h"

static const lim_t table[LIM_KINDS] = {
    [LIM_MASS] = {"mass", "kg", LIM_MASS_LO, LIM_MASS_HI},
    [LIM_SPEED] = {"speed", "km/h", LIM_SPEED_LO, LIM_SPEED_HI},
    [LIM_STIFFNESS] = {"stiffness", "N/m", LIM_STIFF_LO, LIM_STIFF_HI},
    [LIM_DAMPING] = {"damping", "N s/m", LIM_DAMP_LO, LIM_DAMP_HI},
    [LIM_RATE] = {"sampling rate", "Hz", LIM_RATE_LO, LIM_RATE_HI},
};

const lim_t *lim_row(lim_kind_t k)
{
    return &table[k];
}

const lim_t *lim_match(double lo, double hi)
{
    for (int k = 0; k < LIM_KINDS; k++)
        if (table[k].lo == lo && table[k].hi == hi) return &table[k];
    return NULL;
}

int lim_check(lim_kind_t k, double v, const char *field, char *why, size_t n)
{
    const lim_t *t = &table[k];
    if (isfinite(v) && v >= t->lo && v <= t->hi) return 0;
    if (why && n) snprintf(why, n, "%s = %g %s is outside the plausible %s %g..%g %s", field, v, t->unit,
                           t->quantity, t->lo, t->hi, t->unit);
    return -1;
}
