/* vs_standard.c - logger versus standard figures (see vs_standard.h). */
#include <math.h>
#include <string.h>
#include "cs_real.h"
#include "cfc.h"
#include "io/json_out.h"
#include "replay/vs_standard.h"

int vs_standard_run(const record_t *r, vs_result_t *v, char *err, size_t errlen)
{
    memset(v, 0, sizeof *v);
    if (replay_run(r, NULL, &v->fw, err, errlen) != 0) return -1;
    sev_opts_t o;
    sev_opts_default(&o);
    if (sev_compute(&v->std, r, &o, err, errlen) != 0) return -1;
    cfc_coef_t c;
    if (cfc_design(&c, 180, 1.0 / r->dt_s, CFC_SAE) == 0) v->delay_s = cfc_delay_s(&c, 1.0 / r->dt_s);
    double a = v->std.asi.v;
    v->asi_rel = v->fw.report.triggered && a > 0.0 ? ((double)v->fw.report.asi - a) / a : NAN;
    v->asi_ok = fabs(v->asi_rel) <= VS_ASI_TOL;
    return 0;
}

typedef struct {
    const char *key, *unit;
    double fw, std;      /* NaN = unknown */
} vs_row_t;

static int build_rows(const vs_result_t *v, vs_row_t *row)
{
    const logger_report_t *f = &v->fw.report;
    const sev_result_t *s = &v->std;
    int ev = f->triggered, ck = ev && f->crush_known;
    double nan = NAN;
    vs_row_t r[] = {
        {"asi", "", ev ? f->asi : nan, s->asi.v},
        {"asi_time_s", "s", ev ? f->asi_time_s : nan, s->asi_time_s.v},
        {"first_contact_s", "s", ev ? f->trigger_time_s : nan, 0.0},
        {"delta_v_kmh", "km/h", ev ? f->delta_v_kmh : nan, s->delta_v_kmh.v},
        {"max_crush_m", "m", ck ? f->max_crush_m : nan, s->max_crush_m.v},
        {"t_max_crush_s", "s", ck ? f->t_max_crush_s : nan, s->t_max_crush_s.v},
        {"rebound_kmh", "km/h", ck && f->separated ? f->rebound_kmh : nan, s->rebound_kmh.v},
        {"peak_cfc180_g", "g", ev ? f->peak_g : nan, s->peak180_g.v},
        {"t_peak_cfc180_s", "s", ev ? f->t_peak_s : nan, s->t_peak180_s.v},
    };
    memcpy(row, r, sizeof r);
    return (int)(sizeof r / sizeof r[0]);
}

/* A table cell: the number, or "-" when unknown. */
static void cell(FILE *f, double x, const char *fmt)
{
    if (isnan(x)) fprintf(f, "%13s", "-");
    else fprintf(f, fmt, x);
}

void vs_standard_print(FILE *out, const vs_result_t *v, const record_t *r, int json)
{
    vs_row_t row[16];
    int n = build_rows(v, row);
    const logger_report_t *f = &v->fw.report;
    double onset_crush = f->triggered && r->v0_kmh > 0.0 ? r->v0_kmh / CS_KMH_PER_MS * (double)f->trigger_time_s : NAN;
    if (json) {
        fprintf(out, "{\"source\": ");
        json_put_str(out, r->name);
        fprintf(out, ", \"filter_delay_s\": %.6g, \"asi_rel\": ", v->delay_s);
        json_put_num(out, v->asi_rel);
        fprintf(out, ", \"asi_tol\": %g, \"asi_ok\": %s, \"onset_crush_m\": ", VS_ASI_TOL,
                v->asi_ok ? "true" : "false");
        json_put_num(out, onset_crush);
        for (int i = 0; i < n; i++) {
            fprintf(out, ", \"%s\": {\"firmware\": ", row[i].key);
            json_put_num(out, row[i].fw);
            fprintf(out, ", \"standard\": ");
            json_put_num(out, row[i].std);
            fprintf(out, ", \"diff\": ");
            json_put_num(out, row[i].fw - row[i].std);
            fprintf(out, "}");
        }
        fprintf(out, "}\n");
        return;
    }
    fprintf(out, "Real-time logger versus the offline standard: %s\n", r->name);
    fprintf(out, "  firmware: causal CFC 180 cascade (delay %.3f ms taken off its times), streaming 50 ms ASI,\n"
                 "            integrals from its detected onset\n", v->delay_s * 1e3);
    fprintf(out, "  standard: phaseless CFC 180 (peak, separation CFC 60), EN 1317-1:1998 ASI,\n"
                 "            integrals from the recording's t = 0, pre-impact zero removed\n\n");
    fprintf(out, "  %-17s %13s %13s %13s\n", "figure", "firmware", "standard", "fw - std");
    for (int i = 0; i < n; i++) {
        fprintf(out, "  %-17s ", row[i].key);
        cell(out, row[i].fw, "%13.5g");
        fputc(' ', out);
        cell(out, row[i].std, "%13.5g");
        fputc(' ', out);
        cell(out, row[i].fw - row[i].std, "%+13.4g");
        fprintf(out, " %s\n", row[i].unit);
    }
    fprintf(out, "\n  ASI: firmware %+.3f %% from the standard (limit %.0f %%): %s\n", 100.0 * v->asi_rel,
            100.0 * VS_ASI_TOL, v->asi_ok ? "within" : "OUTSIDE");
    if (!isnan(onset_crush))
        fprintf(out, "  crush: the logger's onset at %+.4f s accounts for about %.3f m (v0 x onset)\n",
                (double)f->trigger_time_s, onset_crush);
    fprintf(out, "  filter lag: cfc_delay_s = %.6f s (causal CFC 180 at %.0f Hz)\n", v->delay_s, 1.0 / r->dt_s);
}

int vs_standard_cmd(const record_t *r, int json)
{
    static vs_result_t v;
    char err[512];
    if (vs_standard_run(r, &v, err, sizeof err) != 0) {
        fprintf(stderr, "crashsim replay: %s\n", err);
        return 1;
    }
    vs_standard_print(stdout, &v, r, json);
    return 0;
}
