/* test_report - the reports' logic on made-up results (report/report.h):
 * the diagnosis page warns exactly when the finding makes the velocity or
 * the crush fit worse, draws one more plot per validation channel, and
 * flags a parameter on a bound; rpt_on_bound against hand-placed values
 * (linear and log10 ranges); a report into a missing directory fails and
 * writes nothing. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "check.h"
#include "report/report.h"
#include "report/report_util.h"

static char page[1 << 20];


static const char *page_of(const char *dir)
{
    char path[512];
    snprintf(path, sizeof path, "%s/index.html", dir);
    return check_read_file(path, page, sizeof page);
}

static int count(const char *s, const char *what)
{
    int n = 0;
    for (const char *p = s; (p = strstr(p, what)); p++) n++;
    return n;
}

enum { N = 200 };
static double a[6][N];

/* A diagnosis result on N samples with the given RMSE of velocity and crush
 * before and after. */
static void result(diag_result_t *r, diag_pulse_t *p, double v0, double v1, double x0, double x1)
{
    memset(r, 0, sizeof *r);
    memset(p, 0, sizeof *p);
    p->n = N;
    p->dt_s = 1e-4;
    p->a_g = a[0], p->v_ms = a[1], p->x_m = a[2];
    r->sim_base.a_g = r->sim_aug.a_g = a[3];
    r->sim_base.v_ms = r->sim_aug.v_ms = a[4];
    r->sim_base.x_m = r->sim_aug.x_m = a[5];
    for (int i = 0; i < N; i++) {
        double t = i * 1e-4;
        a[0][i] = -20 * sin(M_PI * t / 0.02), a[3][i] = a[0][i] * 1.05;
        a[1][i] = a[4][i] = 15 - 100 * t, a[2][i] = a[5][i] = 15 * t;
    }
    r->finding = "sensor_offset";
    r->complete = 1;
    snprintf(r->explanation, sizeof r->explanation, "made up");
    r->best = 0;
    r->before.rmse_vel_kmh = v0, r->after.rmse_vel_kmh = v1;
    r->before.rmse_disp_cm = x0, r->after.rmse_disp_cm = x1;
    r->n_win = 1;
    r->win[0] = (diag_window_t){0.005, 0.01, PH_LOADING, Q_ACCEL};
    const model_kind_t *k = model_kind("msd1");
    r->base.kind = r->augmented.kind = k;
    for (int i = 0; i < k->n_params; i++) r->base.p[i] = r->augmented.p[i] = 0.5 * (k->params[i].lo + k->params[i].hi);
    r->base.p[model_param_index(k, "k")] = k->params[model_param_index(k, "k")].hi;   /* on its upper bound */
}

static char dir[] = "build/tests/host/test_report.XXXXXX";
static const rpt_id_t id = {"made-up.csv", NULL};

/* The temporary directory the reports are written to, made once. */
static const char *report_dir(void)
{
    static int made;
    if (!made) {
        made = 1;
        CHECK(mkdtemp(dir) != NULL, "temporary directory");
    }
    return dir;
}

/* On a bound: within 0.1 % of the range, in log10 when asked (hand-placed values). */
static void on_bound_within_a_thousandth_of_the_range(void)
{
    CHECK(rpt_on_bound(0.0005, 0, 1, 0) == -1 && rpt_on_bound(0.002, 0, 1, 0) == 0, "linear lower bound");
    CHECK(rpt_on_bound(0.9995, 0, 1, 0) == +1 && rpt_on_bound(0.998, 0, 1, 0) == 0, "linear upper bound");
    /* log10 range 1..1e6 (6 decades): 0.1% is 0.006 decades, a factor 1.0139 */
    CHECK(rpt_on_bound(1.013, 1, 1e6, 1) == -1 && rpt_on_bound(1.02, 1, 1e6, 1) == 0, "log lower bound");
    CHECK(rpt_on_bound(1e6 / 1.013, 1, 1e6, 1) == +1 && rpt_on_bound(1e6 / 1.02, 1, 1e6, 1) == 0, "log upper bound");
    CHECK(rpt_on_bound(NAN, 0, 1, 0) == 0 && rpt_on_bound(0.5, NAN, 1, 0) == 0, "unknown: not on a bound");
}

/* The page warns exactly when the finding makes the velocity or the crush
 * fit worse (the four combinations of the made-up RMSEs), draws four plots
 * and flags k on its upper bound. */
static void warns_exactly_when_the_finding_worsens_a_fit(void)
{
    const char *d = report_dir();
    char err[512];
    diag_result_t r;
    diag_pulse_t p;
    struct {
        double v0, v1, x0, x1;
        int vel, crush;
    } cases[] = {{1.0, 0.5, 2.0, 1.0, 0, 0}, {1.0, 1.2, 2.0, 1.0, 1, 0}, {1.0, 0.5, 2.0, 2.5, 0, 1},
                 {1, 2, 1, 2, 1, 1}};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        result(&r, &p, cases[c].v0, cases[c].v1, cases[c].x0, cases[c].x1);
        CHECK(report_diagnose(d, &id, NULL, &p, &r, NULL, 0, err, sizeof err) == 0, "report %zu: %s", c, err);
        const char *s = page_of(d);
        CHECK((strstr(s, "makes the velocity fit worse") != NULL) == cases[c].vel, "case %zu: velocity warning %s", c,
              cases[c].vel ? "shown" : "absent");
        CHECK((strstr(s, "makes the crush fit worse") != NULL) == cases[c].crush, "case %zu: crush warning %s", c,
              cases[c].crush ? "shown" : "absent");
        CHECK(count(s, "<div class=\"plot\"") == 4, "case %zu: four plots", c);
        CHECK(strstr(s, "ON UPPER BOUND") && strstr(s, "on a bound of its range: k (upper)"),
              "case %zu: k on its bound", c);
    }
}

/* No finding: no warning, whatever the numbers. */
static void no_finding_no_warning(void)
{
    const char *d = report_dir();
    char err[512];
    diag_result_t r;
    diag_pulse_t p;
    result(&r, &p, 1, 2, 1, 2);
    r.best = -1;
    r.finding = "none";
    CHECK(report_diagnose(d, &id, NULL, &p, &r, NULL, 0, err, sizeof err) == 0, "report, no finding");
    CHECK(!strstr(page_of(d), "fit worse"), "no finding: no warning");
}

/* The validation channels' hook: one more plot each, named after its channel. */
static void each_validation_channel_adds_a_named_plot(void)
{
    const char *d = report_dir();
    char err[512];
    diag_result_t r;
    diag_pulse_t p;
    result(&r, &p, 1, 0.5, 1, 0.5);
    rpt_channel_t val[2] = {{"occupant chest x", "g", a[0], a[3]}, {"barrier force", "kN", a[3], a[0]}};
    CHECK(report_diagnose(d, &id, NULL, &p, &r, val, 2, err, sizeof err) == 0, "report with validation channels");
    const char *s = page_of(d);
    CHECK(count(s, "<div class=\"plot\"") == 6, "two validation plots (%d plots)", count(s, "<div class=\"plot\""));
    CHECK(strstr(s, "Validation: occupant chest x") && strstr(s, "Validation: barrier force"),
          "validation plots named");
}

/* A directory whose parent is missing: an error naming it, nothing written
 * (the temporary directory holds only the index.html of the cases above). */
static void missing_parent_fails_and_writes_nothing(void)
{
    const char *d = report_dir();
    char err[512];
    diag_result_t r;
    diag_pulse_t p;
    result(&r, &p, 1, 0.5, 1, 0.5);
    char bad[600];
    snprintf(bad, sizeof bad, "%s/no/such", d);
    CHECK(report_diagnose(bad, &id, NULL, &p, &r, NULL, 0, err, sizeof err) != 0 && strstr(err, "no/such"),
          "missing parent: %s", err);
    char path[700];
    snprintf(path, sizeof path, "%s/index.html", d);
    remove(path);
    CHECK(rmdir(d) == 0, "nothing left behind but index.html");
}

int main(void)
{
    on_bound_within_a_thousandth_of_the_range();
    warns_exactly_when_the_finding_worsens_a_fit();
    no_finding_no_warning();
    each_validation_channel_adds_a_named_plot();
    missing_parent_fails_and_writes_nothing();
    return check_done("test_report");
}
