/* bench_hal.h - what the bench image's main() needs beyond hal.h: opening
 * the tape, and the per-tick work measurement of the Cortex-M HAL. */
#ifndef BENCH_HAL_H
#define BENCH_HAL_H

#include <stdint.h>
#include "lpm.h"

typedef struct {
    double t0_s;              /* time of sample 0 in the recording */
    double mass_kg;           /* 0 = unknown */
    char source[128];         /* the recording's name */
    int has_model;            /* a prediction model is on the tape */
    lpm_model_t model;
} bench_config_t;

typedef struct {
    uint64_t sum;             /* timer-0 counts over all closed ticks */
    uint32_t ticks;           /* ticks measured */
    uint32_t worst;           /* the largest single tick, counts */
    uint32_t worst_index;     /* its sample index (0-based) */
    uint32_t last;            /* the latest closed tick, counts */
    uint32_t overruns;        /* paced: a tick took longer than the period */
    int truncated;            /* the tape held fewer samples than its header */
} bench_stats_t;

/* Open the tape at path (host file); paced = wait for the sampling-rate
 * timer before each sample. Returns 0, or < 0 (no file, bad header). */
int bench_open(const char *path, int paced, bench_config_t *cfg);

/* Leave the bench's own bookkeeping between two logger ticks out of the
 * measured tick. */
void bench_pause(void);
void bench_resume(void);

/* End the measurement of the tick in progress (call after the last one). */
void bench_tick_close(void);

const bench_stats_t *bench_stats(void);

#endif
