/* limits.h - the plausibility limits of every input, in one table.
 *
 * A mass, speed, stiffness, damping or sampling rate is checked against the
 * same row wherever it comes from: a record's header (io/record_*.c), a model
 * file (models/model_file.c checks every value against its kind's parameter
 * range; the pwlpm block that every diagnosis extension shares takes its
 * mass, speed, stiffness and damping bounds from here) or the command line
 * (cli/). A value outside is refused, never clamped or taken as unknown:
 *
 *   quantity    unit    lo      hi      (why)
 *   mass        kg      1       1e5     a sled part up to a 100 t truck
 *   speed       km/h    0.1     300     impact speed; 300 km/h is beyond any test
 *   stiffness   N/m     10      1e8     a crush element's k
 *   damping     N s/m   1       1e6     a crush element's c
 *   rate        Hz      100     1e6     sampling: 1 us to 10 ms per sample
 */
#ifndef LIMITS_H
#define LIMITS_H

#include <stddef.h>

#define LIM_MASS_LO 1.0
#define LIM_MASS_HI 1e5
#define LIM_SPEED_LO 0.1
#define LIM_SPEED_HI 300.0
#define LIM_STIFF_LO 10.0
#define LIM_STIFF_HI 1e8
#define LIM_DAMP_LO 1.0
#define LIM_DAMP_HI 1e6
#define LIM_RATE_LO 100.0
#define LIM_RATE_HI 1e6

typedef enum { LIM_MASS, LIM_SPEED, LIM_STIFFNESS, LIM_DAMPING, LIM_RATE, LIM_KINDS } lim_kind_t;

typedef struct {
    const char *quantity;   /* "mass" */
    const char *unit;       /* "kg" */
    double lo, hi;
} lim_t;

/* The row of kind k. */
const lim_t *lim_row(lim_kind_t k);

/* The row whose bounds are exactly [lo, hi], or NULL: names a parameter
 * range's quantity and unit in messages. */
const lim_t *lim_match(double lo, double hi);

/* 0 when v (in the row's unit) lies in [lo, hi]; otherwise -1 with
 * "FIELD = V UNIT is outside the plausible QUANTITY LO..HI UNIT" in why. */
int lim_check(lim_kind_t k, double v, const char *field, char *why, size_t n);

#endif
