/* prove - the proof of `crashsim diagnose` on concealed synthetic data.
 *
 *   prove [-j N] [--config NAME] [--sets B,B,...] [--only EFFECT|controls]
 *         [--occupant] [--oracle] [--reuse] [--stability N] CRASHSIM WORKDIR [CASE ...]
 *
 * Default: every generator configuration (synth.h: pwlpm, rebound,
 * measured), each on the fixed set (seed base 0, regression) and the three
 * held-out sets PROVE_HELD_OUT (the headline), the vehicle-channel block of
 * each set (controls and every effect); the occupant block (restraint_slack
 * and occupant controls) on the fixed set of pwlpm (--occupant: on every
 * set); then the stability sample. Two diagnoses at a time (-j). --sets
 * replaces the seed bases (development sets: any others, e.g. 901-909, never
 * the reported ones); --config one configuration; CASE ... a subset;
 * --stability 0 skips the stability checks. Every diagnosis's JSON is kept
 * beside its recording (FILE.json, the oracle's FILE.oracle.json); --reuse
 * reads a kept one instead of running crashsim again, so a proof can be run
 * in parts (a set, then another, then the stability sample) or re-scored.
 *
 * For each case: write the recording (tests/proof, independent of the code
 * under test), run `CRASHSIM diagnose FILE --mass M --v0 V --json`, read the
 * finding, the window where its improvement is concentrated
 * (finding_window) and the fit before and after, and score against the
 * truth: confusion matrix; attribution; false alarms (a named effect on a
 * control; `unexplained` is counted apart); a correct finding's window on
 * target when it overlaps the region where the true contribution exceeds
 * 10% of its own peak (syn_case_t.t_active); every correct finding must
 * lower the RMSE of acceleration, velocity and crush; parameter errors of
 * correct findings on the pwl law (the measured law has no exact
 * catalogue value). --oracle adds, for each effect case on the pwl law, a
 * second diagnosis with the generator's truth as one more start (--start
 * FILE.model), whose true-structure delta BIC (dBICtrue) judges
 * detectability in principle.
 *
 * Stability (item 6 of the design): a sample of the first held-out set's
 * cases per configuration, each recorded again cut 10 ms shorter and 10 ms
 * longer, with 10 and with 20 ms before impact, and at the other of 10 and
 * 20 kHz (syn_case_vary); a finding that differs from the case's own is a
 * move.
 *
 * The summary gives every figure in words per configuration and seed set,
 * then the held-out sets pooled per configuration and over all of them.
 *
 * Exit 0 when every goal is met on the held-out sets: attribution >= 90% on
 * every configuration, false alarms <= 5% of the controls, windows on target
 * >= 90%, every correct finding improving a, v and x, no finding moved.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "synth.h"

#define NF (SYN_EFFECTS + 1)   /* findings: the effects (none = 0) and "unexplained" */
#define MAX_RUNS 4096
#define MAX_SETS 16
static const unsigned long PROVE_HELD_OUT[] = {101, 102, 103};
#define N_HELD_OUT 3
#define N_CHANGES 5
#define DETECTABLE (-6.0) /* the oracle's true-structure delta BIC below this: detectable in principle */

static char *slurp(FILE *f)
{
    size_t cap = 1 << 16, n = 0;
    char *b = malloc(cap);
    for (size_t k; b && (k = fread(b + n, 1, cap - n - 1, f)) > 0;) {
        n += k;
        if (n + 1 >= cap) b = realloc(b, cap *= 2);
    }
    if (b) b[n] = 0;
    return b;
}

/* The value after "key": from p on (string into out, or a number). */
static const char *key_at(const char *p, const char *key)
{
    char k[96];
    snprintf(k, sizeof k, "\"%s\":", key);
    const char *q = p ? strstr(p, k) : NULL;
    return q ? q + strlen(k) : NULL;
}
static double num_after(const char *p, const char *key)
{
    const char *q = key_at(p, key);
    return q ? strtod(q, NULL) : NAN;
}
static void str_after(const char *p, const char *key, char *out, size_t len)
{
    const char *q = key_at(p, key);
    out[0] = 0;
    if (!q || !(q = strchr(q, '"'))) return;
    size_t i = 0;
    for (q++; *q && *q != '"' && i + 1 < len; q++) out[i++] = *q;
    out[i] = 0;
}

static int finding_index(const char *f)
{
    for (int e = 0; e < SYN_EFFECTS; e++)
        if (!strcmp(f, syn_effect_id(e))) return e;
    return SYN_EFFECTS; /* unexplained (or anything else) */
}

/* One diagnosis to run: a case of a set, as drawn or changed (stability). */
typedef struct {
    int config, set, change;   /* set: index into the seed bases; change: -1 none, else syn_case_vary's */
    syn_case_t c;
    FILE *f, *g;               /* the diagnosis, and the oracle's */
    /* results */
    int ok, fi, complete, win_ok, has_win;
    int nameable;              /* the oracle's true-structure refit passes every check a finding must */
    double dtrue, wa, wb, rb[3], ra[3];
    char perr[256];
} run_t;

static run_t runs[MAX_RUNS];
static int n_runs;
static unsigned long bases[MAX_SETS];
static int n_bases;
static int oracle, reuse;

static const char *const change_names[N_CHANGES] = {"cut 10 ms shorter", "cut 10 ms longer", "10 ms before impact",
                                                    "20 ms before impact", "at the other rate"};

/* Start one diagnosis, `cmd`, whose JSON is kept as `out`: with --reuse a
 * kept output is read back instead (a re-scoring, or a proof run in parts:
 * the outputs are only as current as the crashsim that wrote them). */
static FILE *run_kept(const char *cmd, const char *out)
{
    char sh[8192];
    FILE *k = reuse ? fopen(out, "r") : NULL;
    if (k) {
        fclose(k);
        snprintf(sh, sizeof sh, "cat '%s'", out);
    } else {
        snprintf(sh, sizeof sh, "%s >'%s.part' && mv '%s.part' '%s' && cat '%s'", cmd, out, out, out, out);
    }
    return popen(sh, "r");
}

static int launch(const char *crashsim, const char *dir, run_t *r)
{
    char out[1100];
    char path[1024], cmd[2400];
    syn_case_t *c = &r->c;
    if (r->change >= 0)
        snprintf(path, sizeof path, "%s/%s-%lu-case_%02d-v%d.csv", dir, syn_config_name(r->config), bases[r->set],
                 c->index, r->change);
    else
        snprintf(path, sizeof path, "%s/%s-%lu-case_%02d.csv", dir, syn_config_name(r->config), bases[r->set],
                 c->index);
    if (syn_case_write(c, path)) { fprintf(stderr, "prove: cannot write %s\n", path); return -1; }
    int o = snprintf(cmd, sizeof cmd, "%s diagnose %s --mass %.3f --v0 %.4f --json", crashsim, path,
                     c->truth.mass_kg, c->truth.v0_ms * 3.6);
    if (c->truth.occupant) /* restraint_slack cases and occupant controls: both channels */
        snprintf(cmd + o, sizeof cmd - (size_t)o, " --occupant %s.occ.csv --occupant-kg %.3f", path, c->truth.occ_kg);
    snprintf(out, sizeof out, "%s.json", path);
    r->f = run_kept(cmd, out);
    r->g = NULL;
    if (r->f && oracle && r->change < 0 && c->truth.effect != SYN_NONE && c->truth.effect != SYN_SLACK &&
        c->truth.law == SYN_LAW_PWL) {
        snprintf(cmd + o, sizeof cmd - (size_t)o, " --start %s.model", path);
        snprintf(out, sizeof out, "%s.oracle.json", path);
        r->g = run_kept(cmd, out);
        if (!r->g) return -1;
    }
    return r->f ? 0 : -1;
}

/* Read run r's output and score it. */
static int collect(run_t *r)
{
    char *js = slurp(r->f), *jo = r->g ? slurp(r->g) : NULL;
    int rc = pclose(r->f), rco = r->g ? pclose(r->g) : 0;
    const syn_case_t *c = &r->c;
    if (!js || rc != 0) {
        fprintf(stderr, "prove: %s case %d: diagnose failed (%d)\n", syn_config_name(r->config), c->index, rc);
        free(js); free(jo);
        return -1;
    }
    if (jo && rco != 0) { /* the truth is no start the catalogue takes (a parameter beyond its range): not detectable */
        fprintf(stderr, "prove: %s case %d: the oracle's diagnosis failed (%d); dBICtrue unknown\n",
                syn_config_name(r->config), c->index, rco);
        free(jo);
        jo = NULL;
    }
    char fnd[64];
    str_after(js, "finding", fnd, sizeof fnd);
    int te = c->truth.effect;
    r->fi = finding_index(fnd);
    const char *cpl = key_at(js, "complete");
    r->complete = cpl && !strncmp(cpl, " true", 5);
    r->dtrue = NAN;
    if (jo) {
        char pat[96];
        snprintf(pat, sizeof pat, "\"effect\": \"%s\"", syn_effect_id(te));
        const char *tc = strstr(jo, pat);
        if (tc) r->dtrue = num_after(tc, "delta_ic");
        const char *tv = tc ? key_at(tc, "valid") : NULL;
        r->nameable = tv && !strncmp(tv, " true", 5);
    }
    /* the finding's window: where its improvement is concentrated */
    const char *w = key_at(js, "finding_window");
    r->has_win = w && strncmp(w, " null", 5);
    r->wa = r->has_win ? num_after(w, "t_start_s") : NAN;
    r->wb = r->has_win ? num_after(w, "t_end_s") : NAN;
    r->win_ok = r->has_win && r->wb >= c->t_active[0] && r->wa <= c->t_active[1];
    static const char *const rk[3] = {"rmse_accel_g", "rmse_vel_kmh", "rmse_disp_cm"};
    for (int k = 0; k < 3; k++) {
        r->rb[k] = num_after(key_at(js, "fit_before"), rk[k]);
        r->ra[k] = num_after(key_at(js, "fit_after"), rk[k]);
    }
    if (te == SYN_SLACK) { /* a slack shows in the occupant channel: its RMSE */
        r->rb[0] = num_after(key_at(js, "fit_occupant"), "rmse_before_g");
        r->ra[0] = num_after(key_at(js, "fit_occupant"), "rmse_after_g");
        r->rb[1] = r->rb[2] = 1;
        r->ra[1] = r->ra[2] = 0;
    }
    r->perr[0] = 0;
    if (te != SYN_NONE && r->fi == te && c->truth.law == SYN_LAW_PWL) {
        /* the finding's params: the last "params" object in the output */
        const char *last = NULL, *q = js;
        while ((q = key_at(q, "params"))) last = q;
        size_t o = 0;
        for (int k = 0; k < syn_n_params(te); k++)
            o += (size_t)snprintf(r->perr + o, sizeof r->perr - o, "%s %.3g/%.3g ", syn_param_name(te, k),
                                  num_after(last, syn_param_name(te, k)), c->truth.p[k]);
    }
    r->ok = 1;
    free(js);
    free(jo);
    return 0;
}

static void print_run(const run_t *r)
{
    const syn_case_t *c = &r->c;
    char win[32] = "-", rms[48];
    if (r->has_win) snprintf(win, sizeof win, "%3.0f-%-3.0f %s", 1e3 * r->wa, 1e3 * r->wb, r->win_ok ? "on" : "off");
    snprintf(rms, sizeof rms, "%.3f->%.3f", r->rb[0], r->ra[0]);
    printf("%-3d %-23s %-8s %5.1f  %-23s %-4s %7.1f  %-12s %-13s %s\n", c->index, syn_effect_id(c->truth.effect),
           c->tier, 100 * c->strength, r->fi < SYN_EFFECTS ? syn_effect_id(r->fi) : "unexplained",
           r->complete ? "yes" : "no", r->dtrue, win, rms, r->perr);
}

/* Tallies over a group of runs. */
typedef struct {
    int conf[SYN_EFFECTS][NF];
    int eff, correct, controls, alarms, unexpl, wins, win_on, improved;
    int det, det_correct, named, named_correct; /* the oracle's: detectable in principle, and nameable */
    double perr_sum[SYN_EFFECTS][SYN_MAX_P];
    int perr_n[SYN_EFFECTS];
} tally_t;

static void add(tally_t *t, const run_t *r)
{
    int te = r->c.truth.effect;
    t->conf[te][r->fi]++;
    if (te == SYN_NONE) {
        t->controls++;
        t->alarms += r->fi != SYN_NONE && r->fi != SYN_EFFECTS;
        t->unexpl += r->fi == SYN_EFFECTS;
        return;
    }
    t->eff++;
    int det = isfinite(r->dtrue) && r->dtrue < DETECTABLE;
    t->det += det;
    t->named += det && r->nameable;
    if (r->fi != te) return;
    t->det_correct += det;
    t->named_correct += det && r->nameable;
    t->correct++;
    t->wins++;
    t->win_on += r->win_ok;
    t->improved += r->ra[0] < r->rb[0] && r->ra[1] < r->rb[1] && r->ra[2] < r->rb[2];
    if (r->c.truth.law == SYN_LAW_PWL && te != SYN_SLACK) {
        const char *p = r->perr;
        for (int k = 0; k < syn_n_params(te); k++) {
            double got, want;
            const char *q = strstr(p, syn_param_name(te, k));
            if (!q || sscanf(q + strlen(syn_param_name(te, k)), " %lf/%lf", &got, &want) != 2) continue;
            t->perr_sum[te][k] += fabs(got - want) / fmax(fabs(want), 1e-9);
        }
        t->perr_n[te]++;
    }
}

static double share(int a, int b) { return b ? 100.0 * a / b : 100.0; }

static void print_tally(const char *what, const tally_t *t)
{
    printf("%-34s attribution %3d/%-3d %5.1f%%  false alarms %2d/%-3d %4.1f%%  unexplained %2d  windows %3d/%-3d "
           "%5.1f%%  improving a,v,x %3d/%d\n",
           what, t->correct, t->eff, share(t->correct, t->eff), t->alarms, t->controls,
           t->controls ? 100.0 * t->alarms / t->controls : 0.0, t->unexpl, t->win_on, t->wins,
           share(t->win_on, t->wins), t->improved, t->correct);
}

/* The summary's block for one configuration and seed set (or the pooled
 * held-out sets): every figure the goals name, in words. */
static void print_figures(const char *what, const tally_t *t)
{
    printf("%s\n", what);
    printf("  correct attribution: %d/%d = %.1f%% (goal >= 90%%)\n", t->correct, t->eff, share(t->correct, t->eff));
    if (oracle)
        printf("    on cases detectable in principle (true structure's delta BIC < %g): %d/%d\n"
               "    and on those whose true structure's refit passes every check a finding must (band below the "
               "ringing, no parameter on a search bound, ...): %d/%d\n",
               DETECTABLE, t->det_correct, t->det, t->named_correct, t->named);
    printf("  false alarms on controls: %d/%d = %.1f%% (goal <= 5%%); controls called unexplained: %d\n", t->alarms,
           t->controls, t->controls ? 100.0 * t->alarms / t->controls : 0.0, t->unexpl);
    printf("  mismatch windows on target: %d/%d = %.1f%% (goal >= 90%%)\n", t->win_on, t->wins, share(t->win_on, t->wins));
    printf("  correct findings improving the RMSE of acceleration, velocity and crush: %d/%d (goal: all)\n",
           t->improved, t->correct);
}

static void print_confusion(const tally_t *t)
{
    printf("confusion matrix (rows truth, columns finding)\n%-23s", "");
    for (int j = 0; j < NF; j++) printf(" %5.5s", j < SYN_EFFECTS ? syn_effect_id(j) : "unexp");
    printf("\n");
    for (int e = 0; e < SYN_EFFECTS; e++) {
        int any = 0;
        for (int j = 0; j < NF; j++) any |= t->conf[e][j];
        if (!any) continue;
        printf("%-23s", syn_effect_id(e));
        for (int j = 0; j < NF; j++) printf(" %5d", t->conf[e][j]);
        printf("\n");
    }
    printf("parameter recovery (mean relative error, correct findings on the pwl law)\n");
    for (int e = 1; e < SYN_EFFECTS; e++) {
        if (!t->perr_n[e]) continue;
        printf("  %-23s", syn_effect_id(e));
        for (int k = 0; k < syn_n_params(e); k++) printf(" %s %.1f%%", syn_param_name(e, k), 100 * t->perr_sum[e][k] / t->perr_n[e]);
        printf("\n");
    }
}

static void add_run(int config, int set, int index, int change)
{
    if (n_runs == MAX_RUNS) return;
    run_t *r = &runs[n_runs++];
    memset(r, 0, sizeof *r);
    r->config = config;
    r->set = set;
    r->change = change;
    syn_case_make(&r->c, config, index, bases[set]);
    if (change >= 0) syn_case_vary(&r->c, change);
}

int main(int argc, char **argv)
{
    int jobs = 2, ai = 1, only_config = -1, occupant_all = 0, stab_n = 3;
    const char *only = NULL;
    for (size_t i = 0; i < N_HELD_OUT; i++) bases[1 + i] = PROVE_HELD_OUT[i];
    n_bases = 1 + N_HELD_OUT;
    for (; ai < argc && argv[ai][0] == '-'; ai++) {
        const char *a = argv[ai], *v = ai + 1 < argc ? argv[ai + 1] : NULL;
        if (!strcmp(a, "--occupant")) { occupant_all = 1; continue; }
        if (!strcmp(a, "--oracle")) { oracle = 1; continue; }
        if (!strcmp(a, "--reuse")) { reuse = 1; continue; }
        if (!v) break;
        if (!strcmp(a, "-j")) jobs = atoi(v);
        else if (!strcmp(a, "--only")) only = v;
        else if (!strcmp(a, "--stability")) stab_n = atoi(v);
        else if (!strcmp(a, "--config")) {
            if ((only_config = syn_config_index(v)) < 0) { fprintf(stderr, "prove: unknown configuration %s\n", v); return 2; }
        } else if (!strcmp(a, "--sets")) {
            n_bases = 0;
            for (const char *p = v; *p && n_bases < MAX_SETS; p += strspn(p, ","))
                bases[n_bases++] = strtoul(p, (char **)&p, 10);
        } else break;
        ai++;
    }
    if (argc - ai < 2 || jobs < 1 || jobs > 8 || n_bases < 1) {
        fprintf(stderr, "usage: prove [-j N] [--config NAME] [--sets B,B,...] [--only EFFECT|controls] [--occupant] "
                        "[--oracle] [--reuse] [--stability N] CRASHSIM WORKDIR [CASE ...]\n");
        return 2;
    }
    const char *crashsim = argv[ai], *dir = argv[ai + 1];
    int list[256], nlist = 0;
    for (int i = ai + 2; i < argc && nlist < 256; i++) list[nlist++] = atoi(argv[i]);
    time_t t0 = time(NULL);

    /* the runs: each configuration's sets, then the stability sample */
    for (int cf = 0; cf < SYN_CONFIGS; cf++) {
        if (only_config >= 0 && cf != only_config) continue;
        for (int s = 0; s < n_bases; s++) {
            int n = nlist ? nlist : syn_case_count();
            for (int k = 0; k < n; k++) {
                int idx = nlist ? list[k] : k;
                if (idx < 0 || idx >= syn_case_count()) continue;
                if (!nlist && idx >= syn_occupant_first() && !occupant_all && !(cf == SYN_CONFIG_PWLPM && bases[s] == 0))
                    continue;
                if (only) {
                    syn_case_t t;
                    syn_case_make(&t, cf, idx, bases[s]);
                    const char *id = t.truth.effect == SYN_NONE ? "controls" : syn_effect_id(t.truth.effect);
                    if (strcmp(id, only)) continue;
                }
                add_run(cf, s, idx, -1);
            }
        }
    }
    int n_main = n_runs, stab_set = n_bases > 1 ? 1 : 0;
    /* the stability sample: a control and effects spread over the catalogue,
     * different ones per configuration */
    for (int cf = 0; cf < SYN_CONFIGS && stab_n > 0 && !nlist; cf++) {
        if (only_config >= 0 && cf != only_config) continue;
        for (int k = 0; k < stab_n; k++) {
            int idx = k == 0 ? cf : 6 + ((cf * 7 + k * 11) % 24);
            for (int ch = 0; ch < N_CHANGES; ch++) add_run(cf, stab_set, idx, ch);
        }
    }

    /* `jobs` diagnoses at a time, read and printed in order: per
     * configuration and set the cases, then the set's tally */
    static tally_t per_set[SYN_CONFIGS][MAX_SETS], held[SYN_CONFIGS], all_held, all_run;
    int any_held = 0, launched = 0;
    for (; launched < n_runs && launched < jobs; launched++)
        if (launch(crashsim, dir, &runs[launched])) return 2;
    for (int i = 0; i < n_runs; i++) {
        if (collect(&runs[i])) return 2;
        if (launched < n_runs && launch(crashsim, dir, &runs[launched++])) return 2;
        const run_t *r = &runs[i];
        if (i >= n_main) continue;
        int cf = r->config, s = r->set;
        if (i == 0 || runs[i - 1].config != cf || runs[i - 1].set != s) {
            printf("\n== configuration %s, %s (seed base %lu)\n", syn_config_name(cf),
                   bases[s] ? "held-out set" : "fixed set", bases[s]);
            printf("%-3s %-23s %-8s %5s  %-23s %-4s %7s  %-12s %-13s %s\n", "#", "truth", "tier", "str%",
                   "finding", "cmpl", "dBICtru", "window ms", "rmse a (g)", "parameters found/true");
        }
        print_run(r);
        add(&per_set[cf][s], r);
        add(&all_run, r);
        if (bases[s]) { add(&held[cf], r); add(&all_held, r); any_held = 1; }
        if (i + 1 == n_main || runs[i + 1].config != cf || runs[i + 1].set != s) print_tally("set", &per_set[cf][s]);
        fflush(stdout);
    }

    /* per configuration: each set, then the held-out sets pooled */
    printf("\n== summary (held-out sets are the headline; the fixed set is for regression)\n");
    for (int cf = 0; cf < SYN_CONFIGS; cf++) {
        char what[160];
        int n_held = 0, o = 0;
        for (int s = 0; s < n_bases; s++) {
            if (!(per_set[cf][s].eff + per_set[cf][s].controls)) continue;
            snprintf(what, sizeof what, "%s, %s (seed base %lu)", syn_config_name(cf),
                     bases[s] ? "held-out set" : "fixed set", bases[s]);
            print_figures(what, &per_set[cf][s]);
            n_held += bases[s] != 0;
        }
        if (n_held < 2) continue;
        o = snprintf(what, sizeof what, "%s, the held-out sets pooled (seed bases", syn_config_name(cf));
        for (int s = 0; s < n_bases; s++)
            if (bases[s] && o < (int)sizeof what) o += snprintf(what + o, sizeof what - (size_t)o, " %lu", bases[s]);
        if (o < (int)sizeof what) snprintf(what + o, sizeof what - (size_t)o, ")");
        print_figures(what, &held[cf]);
    }
    if (any_held) print_figures("all configurations, the held-out sets pooled", &all_held);
    printf("%s: ", any_held ? "the held-out sets pooled" : "every set run");
    print_confusion(any_held ? &all_held : &all_run);

    /* stability: a finding that differs from the same case's own */
    int moved = 0, checked = 0;
    if (n_runs > n_main) {
        printf("\n== stability (held-out seed base %lu): the same case recorded differently\n", bases[stab_set]);
        int per[N_CHANGES] = {0}, per_n[N_CHANGES] = {0};
        for (int i = n_main; i < n_runs; i++) {
            const run_t *r = &runs[i];
            int own = -1;
            for (int j = 0; j < n_main; j++)
                if (runs[j].config == r->config && runs[j].set == r->set && runs[j].c.index == r->c.index) own = runs[j].fi;
            if (own < 0) { /* the case was not in the main runs: its own finding is unknown */
                printf("%s case %d %s: no unchanged run to compare\n", syn_config_name(r->config), r->c.index,
                       change_names[r->change]);
                continue;
            }
            int mv = r->fi != own;
            checked++;
            moved += mv;
            per[r->change] += mv;
            per_n[r->change]++;
            if (mv)
                printf("moved: %s case %d (%s) %s: %s -> %s\n", syn_config_name(r->config), r->c.index,
                       syn_effect_id(r->c.truth.effect), change_names[r->change],
                       own < SYN_EFFECTS ? syn_effect_id(own) : "unexplained",
                       r->fi < SYN_EFFECTS ? syn_effect_id(r->fi) : "unexplained");
        }
        for (int ch = 0; ch < N_CHANGES; ch++)
            printf("  %-22s %d of %d findings moved\n", change_names[ch], per[ch], per_n[ch]);
        printf("findings moved: %d of %d\n", moved, checked);
    }

    int ok = any_held;
    for (int cf = 0; cf < SYN_CONFIGS; cf++)
        if (held[cf].eff && share(held[cf].correct, held[cf].eff) < 90) ok = 0;
    if (all_held.controls && 100.0 * all_held.alarms / all_held.controls > 5) ok = 0;
    if (share(all_held.win_on, all_held.wins) < 90 || all_held.improved != all_held.correct || moved) ok = 0;
    printf("\nheld-out goals: attribution >= 90%% on every configuration, false alarms <= 5%%, windows on target "
           ">= 90%%, every correct finding improving a, v and x, no finding moved: %s\n", ok ? "met" : "NOT met");
    printf("prove: %d diagnoses in %.0f s\n", n_runs, difftime(time(NULL), t0));
    return ok ? 0 : 1;
}
