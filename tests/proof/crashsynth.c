/* crashsynth - write the proof's synthetic recordings (tests/proof/synth.h).
 *   crashsynth --list              one line per case: index, effect, strength
 *   crashsynth CASE OUT.csv        case CASE as OUT.csv plus OUT.csv.truth
 *   crashsynth --all DIR           every case as DIR/case_NN.csv (+ .truth)
 *   crashsynth --clean CASE OUT    case CASE without bias, noise and ringing
 *                                  (quantisation kept): the core's fit
 *                                  against the independent truth
 *   crashsynth --no-ring CASE OUT  case CASE without the ringing only
 *   crashsynth --ring-only CASE OUT  case CASE with the ringing but without
 *                                  bias and noise (what the ringing alone
 *                                  does to a fit)
 * Leading options: --config NAME (pwlpm, rebound, measured; default pwlpm)
 * and --seed-base N (0, the default, is the fixed set; prove --seed-base N
 * draws the same sets).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "synth.h"

static void line(const syn_case_t *c)
{
    printf("%2d %-24s %-8s strength %6.3f%%  m %4.0f kg  v0 %4.1f km/h  %2.0f kHz  peak %5.1f g  active %.3f-%.3f s",
           c->index, syn_effect_id(c->truth.effect), c->tier, 100 * c->strength, c->truth.mass_kg,
           c->truth.v0_ms * 3.6, c->noise.fs_hz / 1000, c->peak_g, c->t_active[0], c->t_active[1]);
    for (int i = 0; i < syn_n_params(c->truth.effect); i++)
        printf("  %s %.4g", syn_param_name(c->truth.effect, i), c->truth.p[i]);
    printf("\n");
}

static int usage(void)
{
    fprintf(stderr, "usage: crashsynth [--config NAME] [--seed-base N] --list | "
                    "[--clean|--no-ring|--ring-only] CASE OUT.csv | --all DIR\n");
    return 2;
}

int main(int argc, char **argv)
{
    syn_case_t c;
    unsigned long base = 0;
    int config = SYN_CONFIG_PWLPM;
    while (argc > 2 && (!strcmp(argv[1], "--seed-base") || !strcmp(argv[1], "--config"))) {
        if (!strcmp(argv[1], "--config") && (config = syn_config_index(argv[2])) < 0) {
            fprintf(stderr, "crashsynth: unknown configuration %s\n", argv[2]);
            return 2;
        }
        if (!strcmp(argv[1], "--seed-base")) base = strtoul(argv[2], NULL, 10);
        argv += 2;
        argc -= 2;
    }
    if (argc == 2 && !strcmp(argv[1], "--list")) {
        for (int i = 0; i < syn_case_count(); i++) { syn_case_make(&c, config, i, base); line(&c); }
        return 0;
    }
    if (argc == 3 && !strcmp(argv[1], "--all")) {
        char p[1024];
        for (int i = 0; i < syn_case_count(); i++) {
            syn_case_make(&c, config, i, base);
            snprintf(p, sizeof p, "%s/case_%02d.csv", argv[2], i);
            if (syn_case_write(&c, p)) { fprintf(stderr, "crashsynth: cannot write %s\n", p); return 1; }
        }
        return 0;
    }
    int clean = argc == 4 && !strcmp(argv[1], "--clean");
    int no_ring = argc == 4 && !strcmp(argv[1], "--no-ring");
    int ring_only = argc == 4 && !strcmp(argv[1], "--ring-only");
    if (clean || no_ring || ring_only) { argv++; argc--; }
    if (argc != 3) return usage();
    char *end;
    long i = strtol(argv[1], &end, 10);
    if (*end || i < 0 || i >= syn_case_count()) {
        fprintf(stderr, "crashsynth: case must be 0..%d\n", syn_case_count() - 1);
        return 2;
    }
    syn_case_make(&c, config, (int)i, base);
    syn_noise_t *z = &c.noise;
    if (clean || ring_only) z->bias_g = z->white_g = z->mount_g = 0;
    if (clean || no_ring) z->ring_share = 0, z->n_burst = 0;
    if (syn_case_write(&c, argv[2])) { fprintf(stderr, "crashsynth: cannot write %s\n", argv[2]); return 1; }
    line(&c);
    return 0;
}
