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
#include "cli/run.h"
#include "diagnose/ext.h"
#include "io/json_out.h"
#include "io/out.h"
#include "report/report.h"
#include "fit/fit.h"
#include "fit/world.h"
#include "models/model_file.h"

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

static const rec_opts_t occupant_channel = {.force = 1};   /* an occupant's channel is not the vehicle's */

static const char *const mnames[] = {"default", "ga", "de", "cmaes", "nm", "lm"};

/* --weights A,V,X: three numbers >= 0, not all zero (cli_opt_t parse). */
static int parse_weights(const char *cmd, const char *opt, const char *val, void *dst)
{
    double *w = dst;
    char *end;
    const char *s = val;
    for (int k = 0; k < 3; k++) {
        errno = 0;
        w[k] = strtod(s, &end);
        if (end == s || errno || !isfinite(w[k]) || w[k] < 0 || (k < 2 && *end != ',') || (k == 2 && *end)) {
            fprintf(stderr, "crashsim %s: %s: '%s' is not A,V,X (three numbers >= 0)\n", cmd, opt, val);
            return -1;
        }
        s = end + 1;
    }
    if (w[0] + w[1] + w[2] == 0) {
        fprintf(stderr, "crashsim %s: %s: all zero\n", cmd, opt);
        return -1;
    }
    return 0;
}

int cmd_fit(int argc, char **argv)
{
    static const int classes[] = {60, 180, 600, 1000};
    const char *kind_name = NULL, *file = NULL, *out = NULL, *occ = NULL, *tgt = NULL, *report = NULL, *engine = NULL,
               *validate = NULL;
    cli_list_t sets = {0};
    const char **set = sets.v;
    int json = 0, method = FIT_DEFAULT, obj = 0, eq_seeds = 0, k_cfc = 0, substeps = 1;
    double seed = 1, evals = 0, t_end = 0, t_mass = 0, t_v0 = -1;
    double w[3] = {1, 0, 0};
    rec_opts_t ro = {0};   /* the main FILE's; --occupant and --target files are read as they are */
    const cli_opt_t opts[] = {
        CLI_STR("--model", NULL, "NAME", &kind_name, "none: required", "the model kind to fit (pwlpm, msd1, ...)"),
        CLI_PATH("--output", "-o", "MODEL", &out, "none", "write the fitted model file (- = standard output, then no summary)"),
        CLI_FLAG("--json", &json, "the result as one JSON object instead of text"),
        CLI_NUM("--seed", "N", &seed, 0, 4294967295.0, "-", NULL, "seed of the search (whole number)"),
        CLI_WORD("--optimizer", "default|ga|de|cmaes|nm|lm", &method, "-",
                 "default: equation-error seeds, differential evolution, Levenberg-Marquardt polish"),
        CLI_NUM("--evals", "N", &evals, 10, 1e9, "evaluations", "1000 per free parameter", "budget of the search"),
        CLI_NUM("--t-end", "S", &t_end, 1e-3, 100, "s", "shortly after the pulse", "end of the fitted window"),
        CLI_WORD("--cfc", "60|180|600|1000", &k_cfc, "Hz", "filter class of the fitted channel"),
        CLI_WORD("--objective", "auto|l2|l1", &obj, "-", "auto: l1 for ga, else l2 (squared residuals)"),
        CLI_CALL("--weights", "A,V,X", w, parse_weights, "-", "1,0,0",
                 "weights of acceleration, velocity and displacement residuals"),
        CLI_INT("--substeps", "N", &substeps, 1, 1000, "-", NULL, "integration sub-steps per sample"),
        CLI_FLAG("--nnls-seeds", &eq_seeds, "equation-error NNLS seeds for every start"),
        CLI_LIST("--set", "NAME=VALUE", &sets, "fix a parameter or supply an input (repeatable)"),
        CLI_PATH("--occupant", NULL, "FILE", &occ, "none", "the occupant's channel (kind occupant)"),
        CLI_PATH("--target", NULL, "FILE", &tgt, "none", "the target vehicle's channel (kind vtv, head-on)"),
        CLI_NUM("--target-mass", "KG", &t_mass, 1, 1e5, "kg", "the target record's", "the target's mass"),
        CLI_NUM("--target-v0", "KMH", &t_v0, 0, 300, "km/h", "the target record's", "the target's speed"),
        CLI_STR("--engine", NULL, "SEL", &engine, "none",
                "the engine's channel of the same record (kind front_load_path: the engine's mass)"),
        CLI_STR("--validate", NULL, "SEL,...", &validate, "none",
                "channels of the same record the fit does not see, predicted (barrier: the load cells' sum)"),
        CLI_REPORT(&report),
        CLI_END};
    const cli_opt_t rec_opts[] = {CLI_RECORD_OPTS(&ro), CLI_END};
    const cli_cmd_t cmd = {"fit", "--model NAME FILE [options]",
                           "Calibrate a model kind to a recording and write the model file.", opts, 1, 1, &file,
                           "CFC 60 (--cfc), pre-impact mean removed; deterministic per --seed. Progress goes to\n"
                           "standard error when it is a terminal. " CLI_RECORD_MORE, rec_opts};
    int rc = cli_parse(&cmd, argc, argv);
    if (rc != CLI_RUN) return rc;
    int n_set = sets.n, objective = obj == 0 ? FIT_AUTO : obj == 1 ? FIT_L2 : FIT_L1;
    double cfc = classes[k_cfc];
    if (seed != floor(seed)) {
        fprintf(stderr, "crashsim fit: --seed: '%.17g' is not a whole number\n", seed);
        return CS_EXIT_USAGE;
    }
    if (!kind_name) { fprintf(stderr, "crashsim fit: need --model NAME\n"); return cli_usage(&cmd); }
    if (out && !strcmp(out, "-") && json) {
        fprintf(stderr, "crashsim fit: -o - and --json both want standard output\n");
        return cli_usage(&cmd);
    }
    const model_kind_t *kind = model_kind(kind_name);
    if (!kind) {
        fprintf(stderr, "crashsim fit: --model: unknown kind '%s' (known:", kind_name);
        for (int i = 0; model_kind_at(i); i++) fprintf(stderr, " %s", model_kind_at(i)->name);
        fprintf(stderr, ")\n");
        return CS_EXIT_USAGE;
    }
    if (method == FIT_LM && objective == FIT_L1) {
        fprintf(stderr, "crashsim fit: --optimizer lm needs the l2 objective\n");
        return CS_EXIT_USAGE;
    }
    int is_occ = model_param_index(kind, "occupant_kg") >= 0, is_vtv = model_param_index(kind, "target_kmh") >= 0;
    const ext_t *ext = ext_of(kind);
    if (engine && !(ext && ext->needs_engine)) {
        fprintf(stderr, "crashsim fit: %s has no engine mass to take --engine (front_load_path has)\n", kind->name);
        return CS_EXIT_USAGE;
    }
    if ((occ && !is_occ) || (tgt && !is_vtv)) {
        fprintf(stderr, "crashsim fit: %s takes no %s channel\n", kind->name, occ ? "--occupant" : "--target");
        return CS_EXIT_USAGE;
    }
    if ((is_occ && !occ) || (is_vtv && !tgt)) {
        fprintf(stderr, "crashsim fit: %s is fitted to two channels: give %s FILE\n", kind->name, is_occ ? "--occupant" : "--target");
        return CS_EXIT_USAGE;
    }

    char err[1024];
    if ((out && out_path_ready(out, err, sizeof err)) || (report && out_dir_ready(report, err, sizeof err)))
        return cli_fail("fit", CS_EXIT_OUTPUT, err);
    record_t rec[2];
    pulse_t pul[2];
    memset(rec, 0, sizeof rec);
    memset(pul, 0, sizeof pul);
    rc = CS_EXIT_INPUT;
    int n_ch = occ || tgt || engine ? 2 : 1;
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
    fit_model_start(&o.model, kind, &pul[0]);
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
            if (ivc >= 0) o.model.p[ivc] = pul[0].v0_ms * CS_KMH_PER_MS + tv;
            o.ch_sign[1] = -1;
        } else {
            p2.v0_kmh = pul[0].v0_ms * CS_KMH_PER_MS;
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
    uint64_t fixed = 0;
    for (int s = 0; s < n_set; s++) {
        const char *eq = strchr(set[s], '=');
        char name[64];
        size_t len = eq ? (size_t)(eq - set[s]) : 0;
        if (!eq || len == 0 || len >= sizeof name) {
            fprintf(stderr, "crashsim fit: --set: '%s' is not NAME=VALUE\n", set[s]);
            rc = CS_EXIT_USAGE;
            goto done;
        }
        memcpy(name, set[s], len);
        name[len] = 0;
        int ix = model_param_index(kind, name);
        if (ix < 0) {
            fprintf(stderr, "crashsim fit: --set: %s has no parameter '%s'\n", kind->name, name);
            rc = CS_EXIT_USAGE;
            goto done;
        }
        double v;
        if (cli_number("fit", "--set", eq + 1, -1e300, 1e300, &v)) { rc = CS_EXIT_USAGE; goto done; }
        o.model.p[ix] = v;
        fixed |= 1ull << ix;
    }
    if (!(o.free_mask = fit_free_mask(&o.model, fixed, err, sizeof err))) {
        fprintf(stderr, "crashsim fit: %s: %s\n", kind->name, err);
        rc = CS_EXIT_USAGE;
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
            rc = cli_fail("fit", CS_EXIT_OUTPUT, err);
            goto done;
        }
    }
    rpt_id_t id = {file, &rec[0]};
    if (report && report_fit(report, &id, &pul[0], &res, o.free_mask, err, sizeof err)) {
        rc = cli_fail("fit", CS_EXIT_OUTPUT, err);
        goto done;
    }
    if (out && !strcmp(out, "-")) {
        /* the model is the output */
    } else if (json) {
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
                   c == 0 ? "fit" : occ ? "occupant" : tgt ? "target" : "engine", m->rmse_accel_g, m->rmse_vel_kmh, m->rmse_disp_cm,
                   m->mae_accel_g, m->sg_m, m->sg_p, m->sg_c, m->anova_mean, m->anova_std);
        }
        cli_val_print_text(&val, vf, base.kind ? vb : NULL, kind->name);
        if (is_out) printf("outside the model's world: %s\n", outside);
        if (n_bound) printf("on a bound: %s: the model does not describe the record\n", bounds);
        if (out) printf("wrote %s\n", out);
    }
    rc = CS_EXIT_OK;
done:
    cli_val_free(&val);
    for (int c = 0; c < 2; c++) {
        pulse_free(&pul[c]);
        record_free(&rec[c]);
    }
    return rc;
}
