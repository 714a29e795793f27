/* hal_fault.c - the host port's fault injection (see hal_fault.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "hal.h"
#include "hal_fault.h"

/* Name, default VALUE, its bounds (NaN default: the kind takes none), whether
 * VALUE is a whole count. */
static const struct {
    const char *name;
    double def, lo, hi;
    int whole;
} kinds[HAL_FAULT_KINDS] = {
    [HAL_FAULT_DROPOUT] = {"dropout", 100, 1, 1e9, 1},
    [HAL_FAULT_MISSING] = {"missing", 100, 1, 1e9, 1},
    [HAL_FAULT_REPEAT] = {"repeat", 1, 1, 1000, 1},
    [HAL_FAULT_STUCK] = {"stuck", INFINITY, 1, INFINITY, 1},
    [HAL_FAULT_CLIP] = {"clip", 40, 1e-3, 1e5, 0},
    [HAL_FAULT_OFFSET] = {"offset", 5, -1e5, 1e5, 0},
    [HAL_FAULT_SPIKE] = {"spike", -1999, -1e5, 1e5, 0},
    [HAL_FAULT_BITFLIP] = {"bitflip", 0.001, 0, 1, 0},
    [HAL_FAULT_JITTER] = {"jitter", 10, 0, 1e6, 0},
    [HAL_FAULT_POWER_CUT] = {"power-cut", NAN, 0, 0, 0},
};

const char *hal_host_fault_name(int kind) { return kind >= 0 && kind < HAL_FAULT_KINDS ? kinds[kind].name : "?"; }

double hal_host_fault_default(int kind) { return kind >= 0 && kind < HAL_FAULT_KINDS ? kinds[kind].def : NAN; }

/* s[0..n) as a finite number: 0, or -1. */
static int number(const char *s, size_t n, double *v)
{
    char buf[64], *end;
    if (n == 0 || n >= sizeof buf) return -1;
    memcpy(buf, s, n);
    buf[n] = 0;
    *v = strtod(buf, &end);
    return *end || !isfinite(*v) ? -1 : 0;
}

int hal_host_fault_parse(const char *spec, hal_host_fault_t *f, char *err, size_t errlen)
{
    size_t name_n = strcspn(spec, "=@");
    int k = 0;
    while (k < HAL_FAULT_KINDS && (strlen(kinds[k].name) != name_n || strncmp(kinds[k].name, spec, name_n))) k++;
    if (k == HAL_FAULT_KINDS) {
        snprintf(err, errlen, "unknown fault '%.*s' (dropout, missing, repeat, stuck, clip, offset, spike, bitflip, "
                 "jitter, power-cut)", (int)name_n, spec);
        return -1;
    }
    f->kind = k;
    f->value = f->at_s = NAN;
    const char *p = spec + name_n;
    if (*p == '=') {
        size_t n = strcspn(++p, "@");
        if (isnan(kinds[k].def)) {
            snprintf(err, errlen, "fault '%s' takes no value ('%s')", kinds[k].name, spec);
            return -1;
        }
        double v;
        if (number(p, n, &v) || v < kinds[k].lo || v > kinds[k].hi || (kinds[k].whole && v != floor(v))) {
            snprintf(err, errlen, "fault '%s': value '%.*s' is not %s in [%g, %g]", kinds[k].name, (int)n, p,
                     kinds[k].whole ? "a whole number" : "a number", kinds[k].lo, kinds[k].hi);
            return -1;
        }
        f->value = v;
        p += n;
    }
    if (*p == '@') {
        double t;
        p++;
        if (number(p, strlen(p), &t)) {
            snprintf(err, errlen, "fault '%s': time '%s' is not a number of seconds", kinds[k].name, p);
            return -1;
        }
        f->at_s = t;
    } else if (*p) {
        snprintf(err, errlen, "fault '%s': expected KIND[=VALUE][@T]", spec);
        return -1;
    }
    return 0;
}

/* ---- inside the port ------------------------------------------------------ */

static uint32_t next_rand(hal_faults_t *st)
{
    st->rng = st->rng * 6364136223846793005ull + 1442695040888963407ull;   /* LCG (Knuth's MMIX constants) */
    return (uint32_t)(st->rng >> 33);
}

void hal_faults_setup(hal_faults_t *st, const hal_host_fault_t *list, int n, double t0_s, double rate_hz,
                      double range_g)
{
    memset(st, 0, sizeof *st);
    st->n = n < 0 ? 0 : n > HAL_HOST_FAULTS ? HAL_HOST_FAULTS : n;
    st->range_g = range_g;
    st->rate_hz = rate_hz;
    st->rng = 1;
    for (int j = 0; j < st->n; j++) {
        hal_host_fault_t *f = &st->f[j];
        *f = list[j];
        if (isnan(f->value)) f->value = kinds[f->kind].def;
        /* the first sample at or after T (to a millionth of a sample) */
        double c = isnan(f->at_s) ? 0 : ceil((f->at_s - t0_s) * rate_hz - 1e-6);
        st->at[j] = c <= 0 ? 0 : c < 9e15 ? (size_t)c : SIZE_MAX;
        switch (f->kind) {
        case HAL_FAULT_DROPOUT: case HAL_FAULT_MISSING: case HAL_FAULT_STUCK:
            st->count[j] = isinf(f->value) ? SIZE_MAX : (size_t)f->value;
            break;
        case HAL_FAULT_SPIKE: case HAL_FAULT_REPEAT:
            st->count[j] = 1;
            break;
        default:
            st->count[j] = SIZE_MAX;
        }
        if (f->kind == HAL_FAULT_CLIP) st->range_g = f->value;
    }
}

static int active(const hal_faults_t *st, int j, size_t i)
{
    return i >= st->at[j] && i - st->at[j] < st->count[j];
}

/* x through a 16-bit converter of full scale r, one bit flipped with
 * probability p. */
static double bitflip(hal_faults_t *st, double x, double r, double p)
{
    double lsb = r / 32768.0, c = nearbyint(x / lsb);
    int32_t code = c > 32767 ? 32767 : c < -32768 ? -32768 : (int32_t)c;
    if ((double)next_rand(st) < p * 4294967296.0 / 2.0) {   /* next_rand is 31 bits */
        uint16_t u = (uint16_t)code;
        u ^= (uint16_t)(1u << (next_rand(st) % 16u));
        code = (int16_t)u;
    }
    return code * lsb;
}

void hal_faults_apply(hal_faults_t *st, size_t i, double a[3], const double *next, uint32_t *flags)
{
    for (int j = 0; j < st->n; j++) {
        const hal_host_fault_t *f = &st->f[j];
        if (i < st->at[j]) continue;
        switch (f->kind) {
        case HAL_FAULT_JITTER:
            if (next) {
                /* taken u samples early (u < 0) or late: the signal near
                 * sample i, linear in its slope to the next sample */
                double u = ((double)next_rand(st) / 1073741824.0 - 1.0) * f->value * 1e-6 * st->rate_hz;
                for (int k = 0; k < 3; k++) a[k] += u * (next[k] - a[k]);
            }
            break;
        case HAL_FAULT_OFFSET:
            a[0] += f->value;
            break;
        case HAL_FAULT_STUCK:
            if (i == st->at[j]) st->held[j] = a[0];
            if (active(st, j, i)) a[0] = st->held[j];
            break;
        default:
            break;
        }
    }
    for (int j = 0; j < st->n; j++) {
        const hal_host_fault_t *f = &st->f[j];
        if (!active(st, j, i)) continue;
        switch (f->kind) {
        case HAL_FAULT_CLIP:
            for (int k = 0; k < 3; k++) a[k] = a[k] > f->value ? f->value : a[k] < -f->value ? -f->value : a[k];
            break;
        case HAL_FAULT_SPIKE:
            a[0] = f->value;
            break;
        case HAL_FAULT_BITFLIP:
            a[0] = bitflip(st, a[0], st->range_g, f->value);
            break;
        case HAL_FAULT_MISSING:
            a[0] = a[1] = a[2] = 0;
            *flags |= HAL_SAMPLE_MISSING;
            break;
        default:
            break;
        }
    }
}

int hal_faults_copies(const hal_faults_t *st, size_t i)
{
    int copies = 1;
    for (int j = 0; j < st->n; j++) {
        if (!active(st, j, i)) continue;
        if (st->f[j].kind == HAL_FAULT_DROPOUT) return 0;
        if (st->f[j].kind == HAL_FAULT_REPEAT) copies += (int)st->f[j].value;
    }
    return copies;
}

size_t hal_faults_cut(const hal_faults_t *st)
{
    size_t cut = SIZE_MAX;
    for (int j = 0; j < st->n; j++)
        if (st->f[j].kind == HAL_FAULT_POWER_CUT && st->at[j] < cut) cut = st->at[j];
    return cut;
}

int hal_faults_lookahead(const hal_faults_t *st)
{
    for (int j = 0; j < st->n; j++)
        if (st->f[j].kind == HAL_FAULT_JITTER) return 1;
    return 0;
}
