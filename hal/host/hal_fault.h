/* hal_fault.h - faults the host port injects into the samples it hands out.
 *
 * A test logger's channel fails in known ways; the host port (hal_host.h)
 * reproduces them on any recording, so that the core's fault handling
 * (firmware/logger.h) can be tried on real data. A fault is KIND[=VALUE][@T]
 * (`crashsim replay --inject`, README "Faults"): T is the time on the
 * record's axis (s; t = 0 is first contact) of the first sample it touches,
 * the record's first sample when omitted. Kinds, VALUE and its default:
 *
 *   dropout=N    N samples (100) are lost: not handed out, the tick counter
 *                jumps over them (the stream after them comes N ticks early
 *                to a core that only counts samples)
 *   missing=N    N samples (100) arrive without a value: HAL_SAMPLE_MISSING,
 *                accel 0, the tick kept
 *   repeat=N     one sample is handed out N more times (1), same tick
 *   stuck=N      the x axis keeps its value of T for N samples (to the end)
 *   clip=G       the channel's full scale is G g (40): every axis is clipped
 *                at +-G, and the source says range_g = G
 *   offset=G     G g (5) added to x from T on
 *   spike=G      one sample of x reads G g (-1999)
 *   bitflip=P    from T on, x passes a 16-bit converter of the stated full
 *                scale (code = round(x / range * 32767)), and each sample's
 *                code has one random bit flipped with probability P (0.001;
 *                a fixed seed: the same flips on every run)
 *   jitter=US    every sample from T on is taken up to US microseconds (10)
 *                early or late (uniform; linear between the record's samples)
 *   power-cut    the power fails before the sample of T (hal_host_power_cut)
 *
 * Order inside the port: the sensor (jitter, offset, stuck, clip), the
 * converter (spike, bitflip), then the transfer (missing, dropout, repeat).
 */
#ifndef HAL_FAULT_H
#define HAL_FAULT_H

#include <stddef.h>
#include <stdint.h>

enum {
    HAL_FAULT_DROPOUT = 0,
    HAL_FAULT_MISSING,
    HAL_FAULT_REPEAT,
    HAL_FAULT_STUCK,
    HAL_FAULT_CLIP,
    HAL_FAULT_OFFSET,
    HAL_FAULT_SPIKE,
    HAL_FAULT_BITFLIP,
    HAL_FAULT_JITTER,
    HAL_FAULT_POWER_CUT,
    HAL_FAULT_KINDS
};

#define HAL_HOST_FAULTS 16   /* faults one run can take */

typedef struct {
    int kind;          /* HAL_FAULT_* */
    double value;      /* VALUE; NaN: the kind's default */
    double at_s;       /* T; NaN: the record's first sample */
} hal_host_fault_t;

/* Read "KIND[=VALUE][@T]" into *f. Returns 0, or -1 with a message in err
 * (unknown kind, a value that is not a number or out of its range, a kind
 * that takes no value). */
int hal_host_fault_parse(const char *spec, hal_host_fault_t *f, char *err, size_t errlen);

/* The kind's name ("dropout", ...) and its VALUE's default. */
const char *hal_host_fault_name(int kind);
double hal_host_fault_default(int kind);

/* ---- inside the port (hal_host.c) ---------------------------------------- */

typedef struct {
    hal_host_fault_t f[HAL_HOST_FAULTS];
    size_t at[HAL_HOST_FAULTS];    /* first sample (feed index) of each */
    size_t count[HAL_HOST_FAULTS]; /* samples it lasts (SIZE_MAX: to the end) */
    int n;
    double range_g;                /* the full scale the source states */
    double rate_hz;
    double held[HAL_HOST_FAULTS];  /* stuck: the value kept */
    uint64_t rng;
} hal_faults_t;

/* Set up for a feed: first sample at t0_s, rate_hz, stated full scale
 * range_g (clip replaces it: hal_faults_t.range_g). */
void hal_faults_setup(hal_faults_t *st, const hal_host_fault_t *list, int n, double t0_s, double rate_hz,
                      double range_g);

/* Sample i of the feed as the faulty channel reads it: a[] and *flags in
 * place; next[] is sample i + 1 of the feed (for jitter; NULL at the end). */
void hal_faults_apply(hal_faults_t *st, size_t i, double a[3], const double *next, uint32_t *flags);

/* How often sample i is handed out: 0 (lost), 1, or more (repeated). */
int hal_faults_copies(const hal_faults_t *st, size_t i);

/* The feed index before which the power fails (SIZE_MAX: never). */
size_t hal_faults_cut(const hal_faults_t *st);

/* 1 when some fault needs the feed's next sample (jitter). */
int hal_faults_lookahead(const hal_faults_t *st);

#endif
