/* core_bench.c - drives the per-sample core step (3-axis causal CFC 180,
 * ASI window, kinematics with onset detection) over a synthetic 10 kHz
 * 3-axis crash record, for callgrind (tests/bench/core.sh):
 *   core_bench MODE N [RATE_HZ [PROBE]]  run N samples; sample PROBE (if
 *                                    given) goes through core_probe() instead
 *     MODE mix:   a crash every second, re-armed 0.5 s after each trigger
 *     MODE armed: noise only, never triggers (the logger's usual state)
 *     MODE event: one crash, then N samples in the event
 *     MODE ramp:  like event, but 80 ms at -1.5 g (above the onset level and
 *                 the zero-level band, below the trigger) before a -10 g step
 *   core_bench --trigger MODE [RATE_HZ]  print the first trigger tick and its onset
 *   core_bench --sizes               static RAM of the core state
 * core_step() is the only thing callgrind counts (--toggle-collect). */
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include "cfc.h"
#include "asi.h"
#include "kin.h"

typedef struct {
    cfc_t f[CS_AXES];
    asi_t asi;
    kin_t kin;
} core_t;

__attribute__((noinline)) int core_step(core_t *c, const cs_real a_g[CS_AXES])
{
    cs_real y[CS_AXES];
#pragma GCC unroll 3
    for (int i = 0; i < CS_AXES; i++)
        y[i] = cfc_step(&c->f[i], a_g[i]);
    asi_step(&c->asi, y);
    return kin_step(&c->kin, y[0]);
}

__attribute__((noinline)) int core_probe(core_t *c, const cs_real a_g[CS_AXES])
{
    return core_step(c, a_g);
}

static uint32_t rng = 1u;
static double noise(void)
{
    rng = rng * 1664525u + 1013904223u;
    return 0.1 * (double)(int32_t)rng / 2147483648.0;
}

/* A crash every second: 50 ms quiet, then x -36 g half-sine 80 ms, y and z
 * smaller; the logger's re-arm after 0.5 s is outside the step. */
static int mode;   /* 0 mix, 1 armed, 2 event, 3 ramp */

static void sample(long i, double fs, cs_real a[CS_AXES])
{
    double t = mode == 1 ? -1 : mode >= 2 ? (double)i / fs - 0.05 : fmod((double)i / fs, 1.0) - 0.05;
    if (mode == 3) {
        a[0] = (cs_real)((t < 0 ? 0 : t < 0.08 ? -1.5 : -10) + noise());
        a[1] = a[2] = (cs_real)noise();
        return;
    }
    double s = (t > 0 && t < 0.08) ? sin(M_PI * t / 0.08) : 0;
    a[0] = (cs_real)(-36 * s + noise());   /* dv 18 m/s: rebounds */
    a[1] = (cs_real)(4 * s + noise());
    a[2] = (cs_real)(-2 * s + noise());
}

static int setup(core_t *c, double fs)
{
    cfc_coef_t k;
    kin_config_t kc;
    if (cfc_design(&k, 180, fs, CFC_SAE) || asi_init(&c->asi, fs))
        return -1;
    for (int i = 0; i < CS_AXES; i++)
        cfc_init(&c->f[i], &k, 0);
    kin_config_default(&kc, fs, (cs_real)15.86);
    return kin_init(&c->kin, &kc, fs);
}

int main(int argc, char **argv)
{
    static core_t c;
    if (argc > 1 && argv[1][0] == '-' && argv[1][1] == '-' && argv[1][2] == 's') {
        printf("cfc_t x%d %u B, asi_t %u B (window %d samples/axis), kin_t %u B, total %u B"
               " (CS_MAX_RATE_HZ %d, cs_real %s)\n", CS_AXES,
               (unsigned)(CS_AXES * sizeof(cfc_t)), (unsigned)sizeof(asi_t), ASI_CAP,
               (unsigned)sizeof(kin_t), (unsigned)sizeof(core_t), CS_MAX_RATE_HZ, CS_REAL_NAME);
        return 0;
    }
    int trig = argc > 1 && argv[1][0] == '-';
    argv += trig;
    argc -= trig;
    if (argc > 1)
        mode = argv[1][0] == 'a' ? 1 : argv[1][0] == 'e' ? 2 : argv[1][0] == 'r' ? 3 : 0;
    argv++;
    argc--;
    long n = trig ? 2000000L : (argc > 1 ? atol(argv[1]) : 100000L);
    double fs = argc > 2 ? atof(argv[2]) : 10000.0;
    long probe = argc > 3 ? atol(argv[3]) : -1;
    if (setup(&c, fs)) {
        fprintf(stderr, "core_bench: cannot set up at %g Hz\n", fs);
        return 1;
    }
    long events = 0;
    for (long i = 0; i < n; i++) {
        cs_real a[CS_AXES];
        sample(i, fs, a);
        int armed = c.kin.state == KIN_ARMED;
        int st = i == probe ? core_probe(&c, a) : core_step(&c, a);
        if (armed && st == KIN_EVENT) {
            events++;
            if (trig) {
                printf("%ld %u\n", i, (unsigned)c.kin.r.onset_index);
                return 0;
            }
        }
        if (mode == 0 && st == KIN_EVENT && (double)(i - (long)c.kin.r.trigger_index) > 0.5 * fs)
            kin_rearm(&c.kin);
    }
    printf("samples %ld, events %ld, max asi %.4f\n", n, events, (double)asi_max(&c.asi));
    return 0;
}
