/* cmd_fit.c - `crashsim fit --model NAME FILE [...]`: calibrate a model kind
 * to a recording (host_sim/fit.h) and write the model file.
 *
 * Inputs the record does not hold come from options (--mass, --v0) or from
 * --set NAME=VALUE, which also fixes a fitted parameter. Two-channel kinds
 * take the second recording with --occupant FILE (occupant) or --target FILE
 * (vtv, head-on: the target's channel is in its own frame). Progress goes to
 * stderr only when it is a terminal. Nothing is written on error.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "cli/channels.h"
#include "cli/cli.h"
#include "cli/cmd.h"
#include "diagnose/ext.h"
#include "fit/fit.h"
#include "fit/world.h"
#include "io/json_out.h"
#include "models/model_file.h"

static int usage(void)
{
    fprintf(stderr,
            "usage: crashsim fit --model NAME FILE [-o MODEL] [--json]\n"
            "         [--seed N] [--optimizer default|ga|de|cmaes|nm|lm] [--evals N]\n"
            "         [--t-end S] [--cfc N] [--objective l2|l1] [--weights A,V,X]\n"
            "         [--substeps N] [--nnls-seeds] [--set NAME=VALUE]...\n"
            "         [--occupant FILE] [--target FILE [--target-mass KG] [--target-v0 KMH]]\n"
            "         [--engine SEL] [--validate SEL,...]   (--channel A,B,...: their mean)\n" CLI_RECORD_USAGE);
    return 2;
}

typedef struct {
    int tty;
    double last;
} progress_t;

static void progress(void *pctx, const char *stage, long evals, double best)
{
    progress_t *p = pctx;
    if (!p->tty || evals - p->last < 500) return;
    p->last = (double)evals;
    fprintf(stderr, "\rfit: %-5s %7ld evaluations, objective %-12.6g", stage, evals, best);
}

#define MAX_SET 32

static const rec_opts_t occupant_channel = {.force = 1};   /* an occupant's channel is not the vehicle's */

static const char *const mnames[] = {"default", "ga", "de", "cmaes", "nm", "lm"};

int cmd_fit(int argc, char **argv)
{
    const char *kind_name = NULL, *file = NULL, *out = NULL, *occ = NULL, *tgt = NULL, *engine = NULL, *validate = NULL;
    const char *set[MAX_SET];
    int n_set = 0, json = 0;
    double seed = 1, evals = 0, t_end = 0, cfc = 60, substeps = 1;
    double t_mass = 0, t_v0 = -1;
    double w[3] = {1, 0, 0};
    int method = FIT_DEFAULT, objective = FIT_AUTO, eq_seeds = 0;
    rec_opts_t ro = {0};   /* the main FILE's; --occupant and --target files are read as they are */
    for (int i = 0; i < argc; i++) {
        int took = cli_record_opt("fit", argc, argv, &i, &ro);
        if (took < 0) return 2;
        if (took) continue;
        const char *a = argv[i];
        const char *val = i + 1 < argc ? argv[i + 1] : NULL;
        int takes = 1;
        if (!strcmp(a, "--json")) { json = 1; takes = 0; }
        else if (!strcmp(a, "--nnls-seeds")) { eq_seeds = 1; takes = 0; }
        else if (a[0] != '-' || !a[1]) {
            if (file) { fprintf(stderr, "crashsim fit: more than one FILE ('%s')\n", a); return usage(); }
            file = a;
            takes = 0;
        }
        else if (!val) { fprintf(stderr, "crashsim fit: %s needs a value\n", a); return usage(); }
        else if (!strcmp(a, "--model")) kind_name = val;
        else if (!strcmp(a, "-o")) out = val;
        else if (!strcmp(a, "--occupant")) occ = val;
        else if (!strcmp(a, "--target")) tgt = val;
        else if (!strcmp(a, "--engine")) engine = val;
        else if (!strcmp(a, "--validate")) validate = val;
        else if (!strcmp(a, "--target-mass")) { if (cli_limit("fit", a, val, LIM_MASS, &t_mass)) return 2; }
        else if (!strcmp(a, "--target-v0")) { if (cli_number("fit", a, val, 0, LIM_SPEED_HI, &t_v0)) return 2; }
        else if (!strcmp(a, "--seed")) { if (cli_number("fit", a, val, 0, 4294967295.0, &seed) || seed != floor(seed)) return 2; }
        else if (!strcmp(a, "--evals")) { if (cli_number("fit", a, val, 10, 1e9, &evals)) return 2; }
        else if (!strcmp(a, "--t-end")) { if (cli_number("fit", a, val, 1e-3, 100, &t_end)) return 2; }
        else if (!strcmp(a, "--substeps")) { if (cli_number("fit", a, val, 1, 1000, &substeps) || substeps != floor(substeps)) return 2; }
        else if (!strcmp(a, "--cfc")) {
            if (cli_number("fit", a, val, 60, 1000, &cfc) || (cfc != 60 && cfc != 180 && cfc != 600 && cfc != 1000)) {
                fprintf(stderr, "crashsim fit: --cfc: '%s' is not a class (60, 180, 600, 1000)\n", val);
                return 2;
            }
        }
        else if (!strcmp(a, "--optimizer")) {
            method = fit_method(val);
            if (method < 0) { fprintf(stderr, "crashsim fit: --optimizer: unknown method '%s'\n", val); return usage(); }
        }
        else if (!strcmp(a, "--objective")) {
            if (!strcmp(val, "l2")) objective = FIT_L2;
            else if (!strcmp(val, "l1")) objective = FIT_L1;
            else { fprintf(stderr, "crashsim fit: --objective: '%s' is not l2 or l1\n", val); return usage(); }
        }
        else if (!strcmp(a, "--weights")) {
            char *end;
            const char *s = val;
            for (int k = 0; k < 3; k++) {
                errno = 0;
                w[k] = strtod(s, &end);
                if (end == s || errno || !isfinite(w[k]) || w[k] < 0 || (k < 2 && *end != ',') || (k == 2 && *end)) {
                    fprintf(stderr, "crashsim fit: --weights: '%s' is not A,V,X (three numbers >= 0)\n", val);
                    return 2;
                }
                s = end + 1;
            }
            if (w[0] + w[1] + w[2] == 0) { fprintf(stderr, "crashsim fit: --weights: all zero\n"); return 2; }
        }
        else if (!strcmp(a, "--set")) {
            if (n_set == MAX_SET) { fprintf(stderr, "crashsim fit: more than %d --set\n", MAX_SET); return 2; }
            set[n_set++] = val;
        }
        else { fprintf(stderr, "crashsim fit: unknown option '%s'\n", a); return usage(); }
        i += takes;
    }
    if (!kind_name || !file) { fprintf(stderr, "crashsim fit: need --model NAME and FILE\n"); return usage(); }
    const model_kind_t *kind = model_kind(kind_name);
    if (!kind) {
        fprintf(stderr, "crashsim fit: --model: unknown kind '%s' (known:", kind_name);
        for (int i = 0; model_kind_at(i); i++) fprintf(stderr, " %s", model_kind_at(i)->name);
        fprintf(stderr, ")\n");
        return 2;
    }
    if (method == FIT_LM && objective == FIT_L1) {
        fprintf(stderr, "crashsim fit: --optimizer lm needs the l2 objective\n");
        return 2;
    }
    int is_occ = model_param_index(kind, "occupant_kg") >= 0, is_vtv = model_param_index(kind, "target_kmh") >= 0;
    const ext_t *ext = ext_of(kind);
    if (engine && !(ext && ext->needs_engine)) {
        fprintf(stderr, "crashsim fit: %s has no engine mass to take --engine (front_load_path has)\n", kind->name);
        return 2;
    }
    if ((occ && !is_occ) || (tgt && !is_vtv)) {
        fprintf(stderr, "crashsim fit: %s takes no %s channel\n", kind->name, occ ? "--occupant" : "--target");
        return 2;
    }
    if ((is_occ && !occ) || (is_vtv && !tgt)) {
        fprintf(stderr, "crashsim fit: %s is fitted to two channels: give %s FILE\n", kind->name, is_occ ? "--occupant" : "--target");
        return 2;
    }

    char err[512];
    record_t rec[2];
    pulse_t pul[2];
    memset(rec, 0, sizeof rec);
    memset(pul, 0, sizeof pul);
    int rc = 1, n_ch = occ || tgt || engine ? 2 : 1;
    cli_val_t val = {0};
    val_fig_t vf[CLI_MAX_VALIDATE], vb[CLI_MAX_VALIDATE];
    model_t base = {0};
    fit_opts_t o;
    fit_result_t res;
    memset(&o, 0, sizeof o);
    const char *files[2] = {file, occ ? occ : tgt ? tgt : file};
    rec_opts_t eng = {.channel = engine};
    if (cli_read_vehicle("fit", &rec[0], file, &ro)) goto done;
    if (n_ch == 2 && cli_read("fit", &rec[1], files[1], occ ? &occupant_channel : engine ? &eng : NULL)) goto done;
    pulse_opts_t po = {REC_AX, (int)cfc, t_end, 0, 0, 0};
    if (pulse_prepare(&pul[0], &rec[0], &po, err, sizeof err)) {
        fprintf(stderr, "crashsim fit: %s: %s\n", file, err);
        goto done;
    }
    if (!(pul[0].mass_kg > 0) && model_param_index(kind, "mass_kg") >= 0) {
        int given = 0;
        for (int s = 0; s < n_set; s++) given |= !strncmp(set[s], "mass_kg=", 8);
        if (!given) {
            fprintf(stderr, "crashsim fit: %s: vehicle mass unknown (give --mass KG)\n", file);
            goto done;
        }
    }
    o.model.kind = kind;
    for (int i = 0; i < kind->n_params; i++)
        o.model.p[i] = kind->params[i].flags & MP_OPTIONAL ? kind->params[i].lo : NAN;
    fit_inputs_from_pulse(&o.model, &pul[0]);
    if (ext) ext_inputs(ext, &o.model);
    if (n_ch == 2) {
        /* Second channel: the occupant rides at the vehicle's speed; the
         * head-on target moves towards the bullet at its own speed. */
        pulse_opts_t p2 = {REC_AX, (int)cfc, pul[0].t_end_s, 0, 1, 0};
        double tv = 0;
        if (tgt) {
            tv = t_v0 >= 0 ? t_v0 : rec[1].v0_kmh;
            p2.v0_kmh = tv;
            double tm = t_mass > 0 ? t_mass : rec[1].mass_kg;
            if (tm > 0) o.model.p[model_param_index(kind, "target_kg")] = tm;
            o.model.p[model_param_index(kind, "target_kmh")] = -tv;
            int ib = model_param_index(kind, "bullet_kg");
            if (ib >= 0 && pul[0].mass_kg > 0) o.model.p[ib] = pul[0].mass_kg;
            int ivc = model_param_index(kind, "vcal_kmh");
            if (ivc >= 0) o.model.p[ivc] = pul[0].v0_ms * 3.6 + tv;
            o.ch_sign[1] = -1;
        } else {
            p2.v0_kmh = pul[0].v0_ms * 3.6;
        }
        if (pulse_prepare(&pul[1], &rec[1], &p2, err, sizeof err)) {
            fprintf(stderr, "crashsim fit: %s: %s\n", files[1], err);
            goto done;
        }
        if (is_vtv) { /* the crush of the pair is the approach, not one car's travel */
            int icm = model_param_index(kind, "cm_m");
            double cmax = 0;
            size_t n = pul[0].n < pul[1].n ? pul[0].n : pul[1].n;
            for (size_t i = 0; i < n; i++) cmax = fmax(cmax, pul[0].x_m[i] + pul[1].x_m[i]);
            if (icm >= 0) o.model.p[icm] = cmax;
        }
    }
    for (int s = 0; s < n_set; s++) {
        const char *eq = strchr(set[s], '=');
        char name[64];
        size_t len = eq ? (size_t)(eq - set[s]) : 0;
        if (!eq || len == 0 || len >= sizeof name) {
            fprintf(stderr, "crashsim fit: --set: '%s' is not NAME=VALUE\n", set[s]);
            rc = 2;
            goto done;
        }
        memcpy(name, set[s], len);
        name[len] = 0;
        int ix = model_param_index(kind, name);
        if (ix < 0) {
            fprintf(stderr, "crashsim fit: --set: %s has no parameter '%s'\n", kind->name, name);
            rc = 2;
            goto done;
        }
        double v;
        if (cli_number("fit", "--set", eq + 1, -1e300, 1e300, &v)) { rc = 2; goto done; }
        o.model.p[ix] = v;
        set[s] = kind->params[ix].name; /* remember which one */
    }
    for (int i = 0; i < kind->n_params; i++) {
        int fixed = kind->params[i].flags & MP_INPUT;
        for (int s = 0; s < n_set; s++) fixed |= set[s] == kind->params[i].name;
        if (!fixed) o.free_mask |= 1ull << i;
        else if (isnan(o.model.p[i])) {
            fprintf(stderr, "crashsim fit: %s: input %s unknown (give --set %s=VALUE)\n", kind->name,
                    kind->params[i].name, kind->params[i].name);
            rc = 2;
            goto done;
        }
    }
    for (int i = 0; i < kind->n_params; i++)
        if (isnan(o.model.p[i])) o.model.p[i] = kind->params[i].lo; /* free: the search sets it */
    if (o.free_mask == 0) {
        fprintf(stderr, "crashsim fit: every parameter of %s is fixed\n", kind->name);
        rc = 2;
        goto done;
    }
    o.ch[0] = &pul[0];
    o.ch[1] = n_ch == 2 ? &pul[1] : NULL;
    /* the engine's residuals relative to its own peak: its larger swings do
     * not outweigh the vehicle's channel */
    if (engine && pul[1].peak_g > 0) o.ch_weight[1] = pul[0].peak_g / pul[1].peak_g;
    o.method = method;
    o.objective = objective;
    o.w_accel = w[0], o.w_vel = w[1], o.w_disp = w[2];
    o.seed = (uint64_t)seed;
    o.max_evals = (long)evals;
    o.substeps = (int)substeps;
    o.eq_seeds = eq_seeds;
    progress_t pr = {isatty(2), -1e9};
    o.progress = progress;
    o.pctx = &pr;
    if (cli_val_read("fit", &val, file, validate, &pul[0])) goto done;
    int staged = ext && !ext->needs_occupant && method == FIT_DEFAULT;
    int frc = staged ? ext_fit(ext, &o, &res, err, sizeof err) : fit_run(&o, &res, err, sizeof err);
    if (!frc && val.n && kind != model_kind("pwlpm") && val_base_fit(&o, &base, err, sizeof err)) frc = -1;
    if (!frc && val.n && cli_val_run(&val, &res.model, base.kind ? &base : NULL, o.substeps, vf, vb, NULL)) {
        snprintf(err, sizeof err, "the validation's prediction failed");
        frc = -1;
    }
    if (pr.tty) fprintf(stderr, "\r%60s\r", "");
    if (frc) {
        fprintf(stderr, "crashsim fit: %s: %s\n", file, err);
        goto done;
    }
    char outside[320], bounds[512];
    int is_out = fit_world(&pul[0], &rec[0].setup, outside, sizeof outside);
    int n_bound = fit_on_bounds_text(&o, &res.model, bounds, sizeof bounds);
    if (out) {
        char comment[1024];
        snprintf(comment, sizeof comment,
                 "fitted by crashsim fit to %s (%s)\nwindow 0..%.4g s, CFC %d, optimizer %s, seed %llu: RMSE %.4g g, %ld evaluations",
                 file, pul[0].name, pul[0].t_end_s, (int)cfc, mnames[method],
                 (unsigned long long)o.seed, res.metrics[0].rmse_accel_g, res.evals);
        if (model_file_write(out, &res.model, comment, err, sizeof err)) {
            fprintf(stderr, "crashsim fit: %s\n", err);
            goto done;
        }
    }
    if (json) {
        printf("{\"model\": \"%s\", \"optimizer\": \"%s\", \"seed\": %llu, \"params\": {", kind->name,
               mnames[method], (unsigned long long)o.seed);
        for (int i = 0; i < kind->n_params; i++) printf("%s\"%s\": %.10g", i ? ", " : "", kind->params[i].name, res.model.p[i]);
        printf("}, \"free\": %d, \"seconds\": %.4g, \"evaluations\": %ld, \"objective\": %.10g, ",
               res.n_free, res.seconds, res.evals, res.cost);
        printf("\"window_s\": %.6g, \"samples\": %zu, \"n_eff\": %.4g, \"metrics\": {", pul[0].t_end_s, pul[0].n, pul[0].n_eff);
        metrics_print_json(stdout, &res.metrics[0]);
        printf("}");
        if (n_ch == 2) {
            printf(", \"metrics_%s\": {", occ ? "occupant" : tgt ? "target" : "engine");
            metrics_print_json(stdout, &res.metrics[1]);
            printf("}");
        }
        if (val.n) cli_val_print_json(&val, vf, base.kind ? vb : NULL);
        printf(", \"outside\": ");
        if (is_out) json_put_str(stdout, outside);
        else printf("null");
        printf(", \"on_bounds\": [");
        for (int j = 0, idx[64], nb = fit_on_bounds(&o, &res.model, idx, 64); j < nb; j++)
            printf("%s\"%s\"", j ? ", " : "", kind->params[idx[j]].name);
        printf("]}\n");
    } else {
        char setup[400];
        printf("%s fitted to %s (%s), %s, %ld evaluations in %.3f s\nset-up: %s\n", kind->name, file, pul[0].name,
               mnames[method], res.evals, res.seconds, record_setup_text(&rec[0], setup, sizeof setup));
        for (int i = 0; i < kind->n_params; i++)
            printf("  %-12s %.6g%s\n", kind->params[i].name, res.model.p[i], o.free_mask >> i & 1 ? "" : "  (input)");
        for (int c = 0; c < n_ch; c++) {
            const metrics_t *m = &res.metrics[c];
            printf("%s: RMSE %.4g g, %.4g km/h, %.4g cm; MAE %.4g g; Sprague-Geers M %.3g%% P %.3g%% C %.3g%%; ANOVA mean %.3g%% std %.3g%%\n",
                   c == 0 ? "fit" : occ ? "occupant" : tgt ? "target" : "engine", m->rmse_accel_g, m->rmse_vel_kmh,
                   m->rmse_disp_cm, m->mae_accel_g, m->sg_m, m->sg_p, m->sg_c, m->anova_mean, m->anova_std);
        }
        cli_val_print_text(&val, vf, base.kind ? vb : NULL, kind->name);
        if (is_out) printf("outside the model's world: %s\n", outside);
        if (n_bound) printf("on a bound: %s: the model does not describe the record\n", bounds);
        if (out) printf("wrote %s\n", out);
    }
    rc = 0;
done:
    cli_val_free(&val);
    for (int c = 0; c < 2; c++) {
        pulse_free(&pul[c]);
        record_free(&rec[c]);
    }
    return rc;
}
