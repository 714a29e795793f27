/* cmd_batch.c - `crashsim batch DIR|FILE... [-j N] [--fit] [--diagnose]
 * [-o summary.csv]`: a test series, one summary row per record (its
 * identity, the severity figures, the fit's RMSE, the finding).
 *
 * A DIR is searched down its tree for records: *.EV5, *.csv and *.mme files;
 * a folder holding a .mme file is one ISO-MME test (not searched further).
 * With --channel SEL every channel SEL names is a row of its own (a glob
 * may name many); without, the test's vehicle x channel. Each record is
 * worked in a process of its own (fork; at most N at once): a record that
 * fails, even one that crashes its process, fails in its row alone, and the
 * rows come out in the order of the input whatever N is. The worker writes
 * its rows (fixed-size structs) into an unlinked temporary file the parent
 * made for it, and the parent reads them once the worker has exited. On a
 * terminal a progress line goes to stderr. Exit 0, or 1 when a record
 * failed (the summary is complete all the same, the failure in its row's
 * status).
 */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "cli/cli.h"
#include "cli/cmd.h"
#include "cli/run.h"
#include "diagnose/diagnose.h"
#include "fit/fit.h"
#include "io/out.h"
#include "report/report.h"
#include "standards/severity.h"

#define BATCH_MAX_FILES 100000

/* ---- the inputs ---------------------------------------------------------- */

typedef struct {
    char **path;
    int n, cap;
} list_t;

static int push(list_t *l, const char *p)
{
    if (l->n == BATCH_MAX_FILES) return -1;
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 64;
        char **q = realloc(l->path, (size_t)cap * sizeof *q);
        if (!q) return -1;
        l->path = q, l->cap = cap;
    }
    if (!(l->path[l->n] = strdup(p))) return -1;
    l->n++;
    return 0;
}

static int ends_with(const char *s, const char *ext)
{
    size_t a = strlen(s), b = strlen(ext);
    if (a < b) return 0;
    for (size_t i = 0; i < b; i++)
        if ((s[a - b + i] | 0x20) != (ext[i] | 0x20)) return 0;
    return 1;
}

static int by_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

/* The records under dir, sorted; 0, or -1 with err. */
static int scan(list_t *l, const char *dir, int depth, char *err, size_t errlen)
{
    DIR *d = opendir(dir);
    if (!d) { snprintf(err, errlen, "%s: %s", dir, strerror(errno)); return -1; }
    list_t here = {0};
    struct dirent *e;
    int mme = 0, rc = 0;
    while ((e = readdir(d)) && rc == 0) {
        if (e->d_name[0] == '.') continue;
        char p[4096];
        snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
        struct stat st;
        if (stat(p, &st) != 0) continue;
        if (S_ISDIR(st.st_mode) || ends_with(p, ".ev5") || ends_with(p, ".csv") || ends_with(p, ".mme"))
            rc = push(&here, p);
        mme |= S_ISREG(st.st_mode) && ends_with(p, ".mme");
    }
    closedir(d);
    if (rc) snprintf(err, errlen, "%s: more than %d records, or out of memory", dir, BATCH_MAX_FILES);
    qsort(here.path, (size_t)here.n, sizeof *here.path, by_name);
    if (mme && depth > 0) rc = rc ? rc : push(l, dir);   /* an ISO-MME test folder */
    for (int i = 0; i < here.n && rc == 0; i++) {
        struct stat st;
        if (mme && depth > 0) break;
        if (stat(here.path[i], &st) == 0 && S_ISDIR(st.st_mode)) {
            if (depth < 32) rc = scan(l, here.path[i], depth + 1, err, errlen);
        } else if (push(l, here.path[i])) {
            snprintf(err, errlen, "%s: more than %d records, or out of memory", dir, BATCH_MAX_FILES);
            rc = -1;
        }
    }
    for (int i = 0; i < here.n; i++) free(here.path[i]);
    free(here.path);
    return rc;
}

/* ---- one record's row ---------------------------------------------------- */

enum { F_MASS, F_V0, F_RATE, F_SAMPLES, F_ASI, F_THIV, F_PHD, F_OIV, F_ORA, F_DV, F_CRUSH, F_TCRUSH, F_REBOUND,
       F_PEAK, F_OLC, F_HIC15, F_HIC36, F_CLIP, F_RMSE_G, F_RMSE_KMH, F_N };
static const char *const field_name[F_N] = {
    "mass_kg", "v0_kmh", "rate_hz", "samples", "asi", "thiv_kmh", "phd_g", "oiv_ms", "ora_g", "delta_v_kmh",
    "max_crush_m", "t_max_crush_s", "rebound_kmh", "peak_g", "olc_g", "hic15", "hic36", "clip3ms_g",
    "fit_rmse_g", "fit_rmse_kmh"};

typedef struct {
    int ok;                  /* 1 done; 0 failed (why in status) */
    double f[F_N];           /* NaN: unknown */
    char test[128], setup[160], channel[40], asi_class[8], finding[40];
    char status[1100];
} row_t;

typedef struct {
    int fit, diagnose;
    rec_opts_t ro;
} batch_opts_t;

static void row_clear(row_t *w)
{
    memset(w, 0, sizeof *w);
    for (int k = 0; k < F_N; k++) w->f[k] = NAN;
}

/* The row of one channel, r. */
static void row_work(row_t *w, const record_t *r, const batch_opts_t *o)
{
    char err[1024];
    row_clear(w);
    snprintf(w->test, sizeof w->test, "%s", r->name);
    record_setup_text(r, w->setup, sizeof w->setup);
    if (r->chan.number > 0) snprintf(w->channel, sizeof w->channel, "%d %s", r->chan.number, r->chan.code);
    else snprintf(w->channel, sizeof w->channel, "%s", *r->chan.code ? r->chan.code : "x");
    w->f[F_MASS] = r->mass_kg > 0 ? r->mass_kg : NAN;
    w->f[F_V0] = r->v0_kmh > 0 ? r->v0_kmh : NAN;
    w->f[F_RATE] = 1.0 / r->dt_s;
    w->f[F_SAMPLES] = (double)r->n;
    sev_opts_t so;
    sev_opts_default(&so);
    sev_result_t s;
    if (r->chan.quantity != REC_Q_ACCEL) {
        w->ok = 1;
        snprintf(w->status, sizeof w->status, "skipped: not an acceleration (%s in %s): no figures", r->chan.code,
                 r->chan.unit);
        return;
    }
    if (sev_compute(&s, r, &so, err, sizeof err) != 0) {
        snprintf(w->status, sizeof w->status, "failed: %s", err);
        return;
    }
    const sev_fig_t *fig[] = {&s.asi, &s.thiv_kmh, &s.phd_g, &s.oiv_ms, &s.ora_g, &s.delta_v_kmh, &s.max_crush_m,
                              &s.t_max_crush_s, &s.rebound_kmh, &s.peak_g, &s.olc_g, &s.hic15, &s.hic36, &s.clip3ms_g};
    for (int k = 0; k < (int)(sizeof fig / sizeof fig[0]); k++) w->f[F_ASI + k] = fig[k]->why ? NAN : fig[k]->v;
    snprintf(w->asi_class, sizeof w->asi_class, "%s", s.asi_class ? s.asi_class : "");
    w->ok = 1;
    snprintf(w->status, sizeof w->status, "ok");
    if (o->fit) {   /* pwlpm, the default fit (cmd_fit's defaults) */
        pulse_t p;
        pulse_opts_t po = {REC_AX, 60, 0, 0, 0, 0};
        fit_opts_t fo;
        fit_result_t res;
        memset(&fo, 0, sizeof fo);
        if (pulse_prepare(&p, r, &po, err, sizeof err) == 0) {
            fit_model_start(&fo.model, model_kind("pwlpm"), &p);
            fo.ch[0] = &p;
            fo.seed = 1;
            if ((fo.free_mask = fit_free_mask(&fo.model, 0, err, sizeof err)) && fit_run(&fo, &res, err, sizeof err) == 0) {
                w->f[F_RMSE_G] = res.metrics[0].rmse_accel_g;
                w->f[F_RMSE_KMH] = res.metrics[0].rmse_vel_kmh;
            } else {
                w->ok = 0;
            }
            pulse_free(&p);
        } else {
            w->ok = 0;
        }
        if (!w->ok) snprintf(w->status, sizeof w->status, "failed: fit: %s", err);
    }
    if (o->diagnose && w->ok) {
        diag_pulse_t dp;
        diag_result_t dr;
        if (diag_pulse_make(&dp, r, r->mass_kg, r->v0_kmh, err, sizeof err) != 0) {
            w->ok = 0;
            snprintf(w->status, sizeof w->status, "failed: diagnose: %s", err);
        } else {
            if (diagnose(&dp, &dr) == 0) {
                snprintf(w->finding, sizeof w->finding, "%s", dr.finding);
                diag_result_free(&dr);
            } else {
                w->ok = 0;
                snprintf(w->status, sizeof w->status, "failed: diagnose: the base model could not be fitted");
            }
            diag_pulse_free(&dp);
        }
    }
}

/* The worker: every row of the record at path into f. */
static void work_record(FILE *f, const char *path, const batch_opts_t *o)
{
    char err[1024];
    row_t w;
    if (o->ro.channel) {
        rec_set_t set;
        if (record_read_set(&set, path, &o->ro.channel, 1, &o->ro, err, sizeof err) != 0) {
            row_clear(&w);
            snprintf(w.status, sizeof w.status, "failed: %s", err);
            fwrite(&w, sizeof w, 1, f);
            return;
        }
        for (int k = 0; k < set.n; k++) {
            row_work(&w, &set.rec[k], o);
            fwrite(&w, sizeof w, 1, f);
        }
        rec_set_free(&set);
        return;
    }
    record_t rec;
    if (record_read_opts(&rec, path, &o->ro, err, sizeof err) != 0) {
        row_clear(&w);
        snprintf(w.status, sizeof w.status, "failed: %s", err);
    } else {
        row_work(&w, &rec, o);
        record_free(&rec);
    }
    fwrite(&w, sizeof w, 1, f);
}

/* ---- the workers --------------------------------------------------------- */

typedef struct {
    row_t *row;   /* the rows of one input */
    int n;
} rows_t;

typedef struct {
    pid_t pid;
    FILE *out;    /* the worker's rows, an unlinked temporary file */
    int index;
} worker_t;

/* One failed row saying why (the worker could not give its rows). */
static void failed_row(rows_t *r, const char *fmt, int v, const char *what)
{
    free(r->row);
    r->row = malloc(sizeof *r->row);
    r->n = r->row ? 1 : 0;
    if (!r->row) return;
    row_clear(r->row);
    snprintf(r->row->status, sizeof r->row->status, fmt, v, what);
}

static void collect(worker_t *w, int status, rows_t *r)
{
    r->n = 0;
    r->row = NULL;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        rewind(w->out);
        row_t one;
        while (fread(&one, sizeof one, 1, w->out) == 1) {
            row_t *p = realloc(r->row, (size_t)(r->n + 1) * sizeof *p);
            if (!p) break;
            r->row = p;
            r->row[r->n++] = one;
        }
    }
    if (WIFSIGNALED(status))
        failed_row(r, "failed: the worker was killed by signal %d (%s)", WTERMSIG(status), strsignal(WTERMSIG(status)));
    else if (r->n == 0)
        failed_row(r, "failed: the worker exited %d without a row%s", WIFEXITED(status) ? WEXITSTATUS(status) : -1, "");
    fclose(w->out);
    w->pid = 0;
}

static double seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Work every record with up to j processes; rows[i] for list[i]. 0, or -1
 * (fork or a temporary file failed: err). */
static int run_all(const list_t *l, const batch_opts_t *o, int j, rows_t *rows, int *failed, char *err, size_t errlen)
{
    worker_t *w = calloc((size_t)j, sizeof *w);
    if (!w) { snprintf(err, errlen, "out of memory"); return -1; }
    int next = 0, running = 0, done = 0, tty = isatty(2), rc = 0;
    double t0 = seconds();
    *failed = 0;
    fflush(NULL);   /* nothing buffered is written twice by a child */
    while (done < l->n) {
        while (running < j && next < l->n && rc == 0) {
            int k = 0;
            while (w[k].pid) k++;
            FILE *t = tmpfile();
            if (!t) { snprintf(err, errlen, "temporary file: %s", strerror(errno)); rc = -1; break; }
            pid_t pid = fork();
            if (pid < 0) {
                snprintf(err, errlen, "fork: %s", strerror(errno));
                fclose(t);
                rc = -1;
                break;
            }
            if (pid == 0) {   /* the worker: one record, its rows, gone */
                work_record(t, l->path[next], o);
                _exit(fflush(t) == 0 && !ferror(t) ? 0 : 1);
            }
            w[k] = (worker_t){pid, t, next++};
            running++;
        }
        if (running == 0) break;
        int status;
        pid_t pid = wait(&status);
        if (pid < 0) { if (errno == EINTR) continue; snprintf(err, errlen, "wait: %s", strerror(errno)); rc = -1; break; }
        for (int k = 0; k < j; k++)
            if (w[k].pid == pid) {
                rows_t *r = &rows[w[k].index];
                collect(&w[k], status, r);
                for (int q = 0; q < r->n; q++) *failed += !r->row[q].ok;
                running--, done++;
                if (tty) fprintf(stderr, "\rbatch: %d of %d done, %d failed, %.1f s%s", done, l->n, *failed,
                                 seconds() - t0, done == l->n ? "\n" : "");
            }
    }
    free(w);
    return rc;
}

/* ---- the summary --------------------------------------------------------- */

static void csv_field(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n\r")) { fputs(s, f); return; }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"') fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

static void write_summary(FILE *f, const list_t *l, const rows_t *rows)
{
    fprintf(f, "file,test,setup,channel");
    for (int k = 0; k < F_N; k++) fprintf(f, ",%s%s", field_name[k], k == F_ASI ? ",asi_class" : "");
    fprintf(f, ",finding,status\n");
    for (int i = 0; i < l->n; i++)
        for (int q = 0; q < rows[i].n; q++) {
        const row_t *r = &rows[i].row[q];
        csv_field(f, l->path[i]);
        fputc(',', f);
        csv_field(f, r->test);
        fputc(',', f);
        csv_field(f, r->setup);
        fputc(',', f);
        csv_field(f, r->channel);
        for (int k = 0; k < F_N; k++) {
            if (isfinite(r->f[k])) fprintf(f, ",%.6g", r->f[k]); else fputc(',', f);
            if (k == F_ASI) fprintf(f, ",%s", r->asi_class);
        }
        fputc(',', f);
        csv_field(f, r->finding);
        fputc(',', f);
        csv_field(f, r->status);
        fputc('\n', f);
    }
}

/* The series' report: the rows and their figures. */
static int batch_report(const char *dir, const list_t *l, const rows_t *rows, char *err, size_t errlen)
{
    int n = 0, k = 0;
    for (int i = 0; i < l->n; i++) n += rows[i].n;
    rpt_row_t *rr = calloc((size_t)(n ? n : 1), sizeof *rr);
    if (!rr) { snprintf(err, errlen, "%s: out of memory", dir); return -1; }
    for (int i = 0; i < l->n; i++)
        for (int q = 0; q < rows[i].n; q++, k++) {
            const row_t *r = &rows[i].row[q];
            rr[k] = (rpt_row_t){l->path[i], r->channel, r->status, r->f[F_V0], r->f[F_ASI], r->f[F_DV], r->f[F_CRUSH],
                                r->f[F_OLC]};
        }
    int rc = report_batch(dir, rr, n, err, errlen);
    free(rr);
    return rc;
}

int cmd_batch(int argc, char **argv)
{
    static const char *operand[BATCH_MAX_FILES];
    const char *out = "-", *report = NULL;
    int jobs = 1;
    batch_opts_t o = {0};
    const cli_opt_t opts[] = {
        {"--jobs", "-j", "N", CLI_INT_T, &jobs, 1, 256, NULL, "processes", NULL,
         "records worked at once, each in its own process", NULL},
        CLI_FLAG("--fit", &o.fit, "fit pwlpm to each record (fit's defaults): the fit's RMSE in the row"),
        CLI_FLAG("--diagnose", &o.diagnose, "diagnose each record: the finding in the row"),
        CLI_PATH("--output", "-o", "OUT", &out, "-: standard output", "the summary (CSV, one row per record)"),
        CLI_REPORT(&report),
        CLI_END};
    const cli_opt_t rec_opts[] = {CLI_RECORD_OPTS(&o.ro), CLI_END};   /* --channel SEL: a row per channel */
    const cli_cmd_t cmd = {"batch", "DIR|FILE... [options]",
                           "A test series: one summary row per record (identity, severity, fit RMSE, finding).", opts, 1,
                           BATCH_MAX_FILES, operand,
                           "A DIR is searched down its tree for *.EV5, *.csv and *.mme records (a folder with a .mme\n"
                           "is one ISO-MME test). Rows come in the input's order whatever -j is; a record that fails\n"
                           "fails in its row (status) and the rest go on; exit 1 then. A progress line goes to\n"
                           "stderr on a terminal only. Across machines: give each one part of the files (xargs,\n"
                           "GNU parallel) and join the summaries (README).\n",
                           rec_opts};
    int rc = cli_parse(&cmd, argc, argv);
    if (rc != CLI_RUN) return rc;
    char err[1024];
    if (out_path_ready(out, err, sizeof err) || (report && out_dir_ready(report, err, sizeof err)))
        return cli_fail("batch", CS_EXIT_OUTPUT, err);
    list_t l = {0};
    for (int i = 0; i < BATCH_MAX_FILES && operand[i]; i++) {
        struct stat st;
        if (stat(operand[i], &st) == 0 && S_ISDIR(st.st_mode)) {
            int before = l.n;
            if (scan(&l, operand[i], 0, err, sizeof err) != 0) return cli_fail("batch", CS_EXIT_INPUT, err);
            if (l.n == before) {
                fprintf(stderr, "crashsim batch: %s: no records (*.EV5, *.csv, *.mme) in it\n", operand[i]);
                return CS_EXIT_INPUT;
            }
        } else if (push(&l, operand[i])) {
            return cli_fail("batch", CS_EXIT_INPUT, "out of memory");
        }
    }
    rows_t *rows = calloc((size_t)l.n, sizeof *rows);
    int failed = 0;
    if (!rows || run_all(&l, &o, jobs, rows, &failed, err, sizeof err) != 0) {
        free(rows);
        return cli_fail("batch", CS_EXIT_INPUT, rows ? err : "out of memory");
    }
    out_t f;
    rc = report ? batch_report(report, &l, rows, err, sizeof err) : 0;
    if (rc == 0) rc = out_open(&f, out, err, sizeof err);
    if (rc == 0) {
        write_summary(f.f, &l, rows);
        rc = out_close(&f, err, sizeof err);
    }
    for (int i = 0; i < l.n; i++) free(l.path[i]), free(rows[i].row);
    free(l.path);
    free(rows);
    if (rc) return cli_fail("batch", CS_EXIT_OUTPUT, err);
    return failed ? CS_EXIT_INPUT : CS_EXIT_OK;
}
