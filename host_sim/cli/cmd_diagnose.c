/* cmd_diagnose.c - `crashsim diagnose FILE [--mass KG] [--v0 KMH] [--json]
 * [--report DIR] [--out DIR] [--occupant FILE [--occupant-kg KG]]
 * [--start MODEL]`: fit the
 * base model, locate the mismatch, test the catalogue, say what physics is
 * missing (diagnose.h). With an occupant channel (same rate and time base),
 * restraint_slack is tested too (ext_restraint_slack.h); without one it is
 * not offered. --start adds a model file (pwlpm or a vehicle-channel
 * extension) as one more start for its kind's fit.
 * Exit 0 whether or not something is found; 1 on bad input, 2 on usage. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "cli/channels.h"
#include "cli/cli.h"
#include "cli/cmd.h"
#include "cli/run.h"
#include "io/out.h"
#include "diagnose/diagnose.h"
#include "diagnose/ext.h"
#include "diagnose/ext/ext_restraint_slack.h"
#include "fit/world.h"
#include "models/model_file.h"
#include "report/report.h"
#include "standards/severity.h"
#include "models/pwlpm.h"

static void json_str(const char *s)
{
    putchar('"');
    for (; *s; s++) {
        if (*s == '"' || *s == '\\') printf("\\%c", *s);
        else if ((unsigned char)*s < 0x20) printf("\\u%04x", *s);
        else putchar(*s);
    }
    putchar('"');
}

static void json_num(double v)
{
    if (isfinite(v)) printf("%.6g", v); else printf("null");
}

static void json_fit(const char *key, const metrics_t *m)
{
    printf("  \"%s\": {\"rmse_accel_g\": ", key);
    json_num(m->rmse_accel_g);
    printf(", \"rmse_vel_kmh\": "); json_num(m->rmse_vel_kmh);
    printf(", \"rmse_disp_cm\": "); json_num(m->rmse_disp_cm);
    printf(", \"sg_m\": "); json_num(m->sg_m);
    printf(", \"sg_p\": "); json_num(m->sg_p);
    printf(", \"sg_c\": "); json_num(m->sg_c);
    printf(", \"anova_mean\": "); json_num(m->anova_mean);
    printf(", \"anova_std\": "); json_num(m->anova_std);
    printf("}");
}

static void json_params(const diag_cand_t *c)
{
    printf("{");
    for (int j = 0; c && j < c->n_p; j++) {
        printf("%s\"%s\": ", j ? ", " : "", c->p_name[j]);
        json_num(c->p_val[j]);
    }
    printf("}");
}

static void print_json(const diag_result_t *r, const cli_val_t *v, const val_fig_t *vf, const val_fig_t *vb,
                       const char *outside)
{
    printf("{\n  \"finding\": ");
    json_str(r->finding);
    printf(",\n  \"complete\": %s,\n  \"explanation\": ", r->complete ? "true" : "false");
    json_str(r->explanation);
    printf(",\n  \"mismatch\": [");
    for (int i = 0; i < r->n_win; i++)
        printf("%s\n    {\"t_start_s\": %.5f, \"t_end_s\": %.5f, \"phase\": \"%s\", \"quantity\": \"%s\"}",
               i ? "," : "", r->win[i].t_start_s, r->win[i].t_end_s, diag_phase_name(r->win[i].phase),
               diag_quantity_name(r->win[i].quantity));
    printf("%s],\n  \"candidates\": [", r->n_win ? "\n  " : "");
    for (int i = 0; i < r->n_cand; i++) {
        const diag_cand_t *c = &r->cand[i];
        printf("%s\n    {\"effect\": \"%s\", \"delta_ic\": ", i ? "," : "", c->effect);
        json_num(c->delta_ic);
        printf(", \"delta_ic_compared\": ");
        json_num(c->delta_ic_compared);
        printf(", \"delta_ic_band\": ");
        json_num(c->delta_ic_band);
        printf(", \"valid\": %s, \"gain_in_region\": ", c->valid ? "true" : "false");
        json_num(c->gain_in_region);
        printf(", \"rmse_accel_g\": ");
        json_num(c->rmse_g);
        printf(", \"params\": ");
        json_params(c);
        if (!c->valid) { printf(", \"rejected\": "); json_str(c->why_not); }
        printf("}");
    }
    printf("%s],\n  \"finding_window\": ", r->n_cand ? "\n  " : "");
    if (r->has_win) printf("{\"t_start_s\": %.5f, \"t_end_s\": %.5f}", r->win_t0_s, r->win_t1_s);
    else printf("null");
    printf(",\n  \"params\": ");
    json_params(r->best >= 0 ? &r->cand[r->best] : NULL);
    printf(",\n  \"noise\": {\"sigma_g\": ");
    json_num(r->sigma_g);
    printf(", \"sigma_pre_impact_g\": "); json_num(r->sigma_pre_g);
    printf(", \"sigma_above_%.0f_hz_g\": ", DIAG_SPLIT_HZ); json_num(r->sigma_hf_g);
    printf(", \"n_eff\": "); json_num(r->n_eff);
    printf(", \"residual_low_band_g\": "); json_num(r->rms_low_g);
    printf(", \"noise_low_band_g\": "); json_num(r->noise_low_g);
    printf(", \"residual_mid_band_g\": "); json_num(r->rms_mid_g);
    printf(", \"noise_low_band_after_g\": "); json_num(r->noise_low_after_g);
    printf(", \"n_eff_low_band\": "); json_num(r->n_eff_low);
    printf(", \"low_band_factor\": "); json_num(r->low_factor);
    printf(", \"sensor_mount_c_s2\": "); json_num(r->sim_base.mount_c);
    printf("},\n  \"occupant_channel\": %s", r->occ ? "true" : "false");
    if (r->occ) {
        printf(",\n  \"fit_occupant\": {\"rmse_before_g\": "); json_num(r->occ->rmse_before_g);
        printf(", \"rmse_after_g\": "); json_num(r->occ->rmse_after_g);
        printf(", \"slack_taken_up_s\": "); json_num(r->occ->t_taken_s);
        printf(", \"share_of_ic_drop\": "); json_num(r->occ->share_occupant);
        printf(", \"vehicle_models_carry_load_kg\": "); json_num(r->occ_load_kg);
        printf("},\n  \"mismatch_occupant\": [");
        for (int i = 0; i < r->occ->n_win; i++)
            printf("%s{\"t_start_s\": %.5f, \"t_end_s\": %.5f, \"phase\": \"%s\"}", i ? ", " : "",
                   r->occ->win[i].t_start_s, r->occ->win[i].t_end_s, diag_phase_name(r->occ->win[i].phase));
        printf("]");
    }
    printf(",\n  \"excess_explained\": "); json_num(r->excess_explained);
    printf(",\n  \"rebound_kmh\": {\"before\": "); json_num(r->rebound_before_kmh);
    printf(", \"after\": "); json_num(r->rebound_after_kmh);
    printf("},\n");
    json_fit("fit_before", &r->before);
    printf(",\n");
    json_fit("fit_after", &r->after);
    printf(",\n  \"outside\": ");
    if (*outside) json_str(outside);
    else printf("null");
    if (v->n) cli_val_print_json(v, vf, vb);
    printf("\n}\n");
}

static void print_text(const diag_result_t *r)
{
    printf("finding: %s%s\n%s\n", r->finding, r->best >= 0 && !r->complete ? " (incomplete)" : "", r->explanation);
    printf("noise %.3f g (pre-impact %.3f g, residual above %.0f Hz %.3f g), N_eff %.0f\n", r->sigma_g,
           r->sigma_pre_g, DIAG_SPLIT_HZ, r->sigma_hf_g, r->n_eff);
    double c = r->sim_base.mount_c;
    if (c > 0) /* a unit mount of this quasi-static response resonates at 1 / (2 pi sqrt c) */
        printf("sensor mount: a - c a'' with c = %.3g s^2 (a unit mount at %.0f Hz)\n", c, 1 / (2 * M_PI * sqrt(c)));
    if (r->occ_load_kg > 0)
        printf("occupant: %s (%.1f kg on the body)\n", DIAG_LOAD_NOTE, r->occ_load_kg);
    if (r->has_win)
        printf("the finding's improvement: %.0f%% of it at %.1f-%.1f ms\n", 100 * DIAG_WIN_SHARE, 1e3 * r->win_t0_s,
               1e3 * r->win_t1_s);
    for (int i = 0; i < r->n_win; i++)
        printf("mismatch %.1f-%.1f ms  %-22s %s\n", 1e3 * r->win[i].t_start_s, 1e3 * r->win[i].t_end_s,
               diag_phase_name(r->win[i].phase), diag_quantity_name(r->win[i].quantity));
    printf("%-24s %9s  %s\n", "candidate", "delta_BIC", "rmse_g");
    for (int i = 0; i < r->n_cand; i++) {
        char note[160];
        diag_cand_note(&r->cand[i], note, sizeof note);
        printf("%-24s %9.2f  %.3f%s%s\n", r->cand[i].effect, r->cand[i].delta_ic, r->cand[i].rmse_g, *note ? "  " : "",
               note);
    }
    printf("%-8s %8s %8s %8s %7s %7s %7s\n", "", "a_g", "v_kmh", "x_cm", "SG_M%", "SG_P%", "SG_C%");
    const metrics_t *m[2] = {&r->before, &r->after};
    for (int i = 0; i < 2; i++)
        printf("%-8s %8.3f %8.3f %8.3f %7.2f %7.2f %7.2f\n", i ? "after" : "before", m[i]->rmse_accel_g,
               m[i]->rmse_vel_kmh, m[i]->rmse_disp_cm, m[i]->sg_m, m[i]->sg_p, m[i]->sg_c);
}

static int write_models(const char *dir, const diag_result_t *r, char *err, size_t errlen)
{
    char path[1024], note[1200];
    if (out_dir_make(dir, err, errlen)) return -1;
    snprintf(path, sizeof path, "%s/base.model", dir);
    /* a two-channel extension's model holds the occupant itself; every
     * other one was fitted with its load, which a model file does not carry */
    const char *load = r->occ_load_kg > 0 ? "\n" DIAG_LOAD_NOTE " (not in this file)" : "";
    const ext_t *e = ext_of(r->augmented.kind);
    snprintf(note, sizeof note, "crashsim diagnose: base model (pwlpm) fitted to the record%s", load);
    if (model_file_write(path, &r->base, note, err, errlen)) return -1;
    snprintf(path, sizeof path, "%s/augmented.model", dir);
    snprintf(note, sizeof note, "crashsim diagnose: finding %s\n%s%s", r->finding, r->explanation,
             e && e->needs_occupant ? "" : load);
    return model_file_write(path, &r->augmented, note, err, errlen);
}

int cmd_diagnose(int argc, char **argv)
{
    const char *file = NULL, *report = NULL, *out = NULL, *occupant = NULL, *start = NULL, *validate = NULL;
    double occ_kg = OCC_DEFAULT_KG;
    int json = 0;
    rec_opts_t ro = {0};
    static const rec_opts_t occupant_channel = {.force = 1};   /* an occupant's channel is not the vehicle's */
    const cli_opt_t opts[] = {
        CLI_FLAG("--json", &json, "the diagnosis as one JSON object instead of text"),
        CLI_REPORT(&report),
        CLI_PATH("--out", NULL, "DIR", &out, "none", "write base.model and augmented.model into DIR"),
        CLI_PATH("--occupant", NULL, "FILE", &occupant, "none",
                 "the occupant's channel (same rate and time base): restraint_slack is tested too"),
        CLI_CALL("--occupant-kg", "KG", &occ_kg, cli_parse_mass, "kg", CLI_STRINGIFY(OCC_DEFAULT_KG),
                 "the occupant's mass"),
        CLI_PATH("--start", NULL, "MODEL", &start, "none", "one more start for its kind's fit (a model file)"),
        CLI_STR("--validate", NULL, "SEL,...", &validate, "none",
                "channels of the same record the fit does not see, predicted by the augmented model and the base"),
        CLI_END};
    const cli_opt_t rec_opts[] = {CLI_RECORD_OPTS(&ro), CLI_END};
    const cli_cmd_t cmd = {"diagnose", "FILE [options]",
                           "Fit the base model, locate the mismatch, test the catalogue, name the physics missing.",
                           opts, 1, 1, &file, "Exit 0 whether or not something is found. " CLI_RECORD_MORE, rec_opts};
    int rc = cli_parse(&cmd, argc, argv);
    if (rc != CLI_RUN) return rc;

    char err[1024];
    if ((out && out_dir_ready(out, err, sizeof err)) || (report && out_dir_ready(report, err, sizeof err)))
        return cli_fail("diagnose", CS_EXIT_OUTPUT, err);
    model_t sm;
    if (start && (model_file_read(&sm, start, err, sizeof err) || diag_start_check(&sm, err, sizeof err))) {
        fprintf(stderr, "crashsim diagnose: %s\n", err);
        return CS_EXIT_INPUT;
    }
    record_t rec;
    if (cli_read_vehicle("diagnose", &rec, file, &ro)) return CS_EXIT_INPUT;
    double mass = rec.mass_kg, v0 = rec.v0_kmh;
    char vtv[320], outside[320] = "";
    int is_vtv = diag_vtv_record(&rec, &mass, &v0, vtv, sizeof vtv);
    if (is_vtv && validate) {
        record_free(&rec);
        return cli_fail("diagnose", CS_EXIT_USAGE, "--validate: a vehicle-to-vehicle record is diagnosed on the "
                                                   "approach of the two, not a channel of either");
    }
    diag_pulse_t p;
    rc = diag_pulse_make(&p, &rec, mass, v0, err, sizeof err);
    p.rigid_barrier = !rc && rec.setup.test != REC_TEST_VEHICLE &&
                      (rec.setup.barrier == REC_BARRIER_RIGID || rec.setup.barrier == REC_BARRIER_LOADCELL);
    sev_result_t sev;    /* the report reads the figures beside the diagnosis */
    sev_opts_t so;
    sev_opts_default(&so);
    int have_sev = report && !rc && sev_compute(&sev, &rec, &so, err, sizeof err) == 0;
    if (!report) record_free(&rec);
    if (rc) { record_free(&rec); fprintf(stderr, "crashsim diagnose: %s\n", err); return CS_EXIT_INPUT; }
    pulse_t win = {.n = p.n, .dt_s = p.dt_s, .a_g = p.a_g, .v_ms = p.v_ms, .x_m = p.x_m, .v0_ms = p.v0_ms,
                   .t_end_s = (double)(p.n - 1) * p.dt_s};
    fit_world(&win, &rec.setup, outside, sizeof outside);
    cli_val_t val = {0};
    val_fig_t vf[CLI_MAX_VALIDATE], vb[CLI_MAX_VALIDATE];
    double *pred[CLI_MAX_VALIDATE] = {0}, *meas[CLI_MAX_VALIDATE] = {0}, *model[CLI_MAX_VALIDATE] = {0};
    rpt_channel_t rch[CLI_MAX_VALIDATE];
    if (cli_val_read("diagnose", &val, file, validate, &win)) {
        diag_pulse_free(&p);
        record_free(&rec);
        return CS_EXIT_INPUT;
    }
    if (occupant) {
        record_t occ;
        if (cli_read("diagnose", &occ, occupant, &occupant_channel)) {
            diag_pulse_free(&p);
            record_free(&rec);
            return CS_EXIT_INPUT;
        }
        rc = diag_occ_add(&p, &occ, occ_kg, err, sizeof err);
        record_free(&occ);
        if (rc) {
            fprintf(stderr, "crashsim diagnose: %s\n", err);
            diag_pulse_free(&p);
            record_free(&rec);
            return CS_EXIT_INPUT;
        }
    }
    if (start) {
        sm.p[PWLPM_MASS_KG] = p.mass_kg; /* the record's mass and speed */
        sm.p[PWLPM_V0_KMH] = p.v0_ms * CS_KMH_PER_MS;
        p.start = &sm;
    }
    diag_result_t r;
    if (diagnose(&p, &r)) {
        fprintf(stderr, "crashsim diagnose: %s: the base model could not be fitted\n", file);
        diag_pulse_free(&p);
        record_free(&rec);
        cli_val_free(&val);
        return CS_EXIT_INPUT;
    }
    rc = CS_EXIT_OK;
    if (*outside) diag_world(&r, &p, outside);
    if (is_vtv) diag_explain_first(&r, vtv);
    if (cli_val_run(&val, &r.augmented, &r.base, 1, vf, vb, pred)) {
        snprintf(err, sizeof err, "the validation's prediction failed");
        rc = CS_EXIT_INPUT;
    }
    for (int k = 0; !rc && k < val.n; k++) diag_note_validation(&r, val.ch[k].name, vf[k].sg_c, vb[k].sg_c);
    /* the report draws each validation channel in its reported unit */
    for (int k = 0; !rc && k < val.n; k++) {
        meas[k] = malloc(sizeof(double) * p.n), model[k] = malloc(sizeof(double) * p.n);
        if (!meas[k] || !model[k]) { snprintf(err, sizeof err, "out of memory"); rc = CS_EXIT_INPUT; break; }
        const val_chan_t *c = &val.ch[k];
        for (size_t i = 0; i < p.n; i++) {
            meas[k][i] = i < c->n ? c->scale * c->meas[i] : NAN;
            model[k][i] = i < c->n ? c->scale * pred[k][i] : NAN;
        }
        rch[k] = (rpt_channel_t){c->name, c->unit, meas[k], model[k]};
    }
    if (!rc && out && write_models(out, &r, err, sizeof err)) rc = CS_EXIT_OUTPUT;
    rpt_id_t id = {file, &rec};
    if (!rc && report && report_diagnose(report, &id, have_sev ? &sev : NULL, &p, &r, rch, val.n, err, sizeof err))
        rc = CS_EXIT_OUTPUT;
    if (rc) fprintf(stderr, "crashsim diagnose: %s\n", err);
    else if (json) print_json(&r, &val, vf, vb, outside);
    else {
        print_text(&r);
        cli_val_print_text(&val, vf, vb, "augmented");
    }
    for (int k = 0; k < CLI_MAX_VALIDATE; k++) free(pred[k]), free(meas[k]), free(model[k]);
    diag_result_free(&r);
    diag_pulse_free(&p);
    record_free(&rec);
    cli_val_free(&val);
    return rc;
}
