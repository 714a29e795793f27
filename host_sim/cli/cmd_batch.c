/* cmd_batch.c - `crashsim batch DIR|FILE... [-j N] [--fit] [--diagnose]
 * [-o summary.csv]`: a test series, one summary row per record (its
 * identity, the severity figures, the fit's RMSE, the finding).
 *
 * A DIR is searched down its tree for records: *.EV5, *.csv and *.mme files;
 * a folder holding a .mme file is one ISO-MME test (not searched further).
 * Each record is worked in a process of its own (fork; at most N at once):
 * a record that fails, even one that crashes its process, fails in its row
 * alone, and the rows come out in the order of the input whatever N is.
 * The worker sends its row to the parent through a pipe as one write of a
 * fixed-size struct (atomic: at most PIPE_BUF bytes). On a terminal a
 * progress line goes to stderr. Exit 0, or 1 when a record failed (the
 * summary is complete all the same, the failure in its row's status).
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
#include "cli/cmd.h"
#include "cli/run.h"
#include "diagnose/diagnose.h"
#include "fit/fit.h"
#include "io/out.h"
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
    char test[128], channel[24], asi_class[8], finding[40];
    char status[1100];
} row_t;

typedef struct {
    int fit, diagnose;
    cli_rec_t ro;
} batch_opts_t;

static void row_work(row_t *w, const char *path, const batch_opts_t *o)
{
    char err[1024];
    record_t rec;
    memset(w, 0, sizeof *w);
    for (int k = 0; k < F_N; k++) w->f[k] = NAN;
    if (record_read(&rec, path, err, sizeof err) != 0) {
        snprintf(w->status, sizeof w->status, "failed: %s", err);
        return;
    }
    if (o->ro.mass_kg > 0) rec.mass_kg = o->ro.mass_kg;
    if (o->ro.v0_kmh > 0) rec.v0_kmh = o->ro.v0_kmh;
    snprintf(w->test, sizeof w->test, "%s", rec.name);
    snprintf(w->channel, sizeof w->channel, "x");
    w->f[F_MASS] = rec.mass_kg > 0 ? rec.mass_kg : NAN;
    w->f[F_V0] = rec.v0_kmh > 0 ? rec.v0_kmh : NAN;
    w->f[F_RATE] = 1.0 / rec.dt_s;
    w->f[F_SAMPLES] = (double)rec.n;
    sev_opts_t so;
    sev_opts_default(&so);
    sev_result_t s;
    if (sev_compute(&s, &rec, &so, err, sizeof err) != 0) {
        snprintf(w->status, sizeof w->status, "failed: %s", err);
        record_free(&rec);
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
        if (pulse_prepare(&p, &rec, &po, err, sizeof err) == 0) {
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
        if (diag_pulse_make(&dp, &rec, rec.mass_kg, rec.v0_kmh, err, sizeof err) != 0) {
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
    record_free(&rec);
}

/* ---- the workers --------------------------------------------------------- */

typedef struct {
    pid_t pid;
    int fd, index;
} worker_t;

static void collect(worker_t *w, int status, row_t *row)
{
    ssize_t got = read(w->fd, row, sizeof *row);
    close(w->fd);
    w->pid = 0;
    if (got == (ssize_t)sizeof *row && WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
    memset(row, 0, sizeof *row);
    for (int k = 0; k < F_N; k++) row->f[k] = NAN;
    if (WIFSIGNALED(status))
        snprintf(row->status, sizeof row->status, "failed: the worker was killed by signal %d (%s)", WTERMSIG(status),
                 strsignal(WTERMSIG(status)));
    else
        snprintf(row->status, sizeof row->status, "failed: the worker exited %d without a row",
                 WIFEXITED(status) ? WEXITSTATUS(status) : -1);
}

static void progress(int tty, int done, int n, int failed, double t0)
{
    if (!tty) return;
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    fprintf(stderr, "\rbatch: %d of %d done, %d failed, %.1f s", done, n, failed,
            (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec - t0);
    if (done == n) fprintf(stderr, "\n");
}

/* Work every record with up to j processes; rows[i] for list[i]. 0, or -1
 * (fork or pipe failed: err). */
static int run_all(const list_t *l, const batch_opts_t *o, int j, row_t *rows, int *failed, char *err, size_t errlen)
{
    worker_t *w = calloc((size_t)j, sizeof *w);
    if (!w) { snprintf(err, errlen, "out of memory"); return -1; }
    int next = 0, running = 0, done = 0, tty = isatty(2), rc = 0;
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    double t0 = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
    *failed = 0;
    fflush(NULL);   /* nothing buffered is written twice by a child */
    while (done < l->n) {
        while (running < j && next < l->n && rc == 0) {
            int fd[2], k = 0;
            while (w[k].pid) k++;
            if (pipe(fd) != 0) { snprintf(err, errlen, "pipe: %s", strerror(errno)); rc = -1; break; }
            pid_t pid = fork();
            if (pid < 0) {
                snprintf(err, errlen, "fork: %s", strerror(errno));
                close(fd[0]), close(fd[1]);
                rc = -1;
                break;
            }
            if (pid == 0) {   /* the worker: one record, one write, gone */
                close(fd[0]);
                row_t r;
                row_work(&r, l->path[next], o);
                ssize_t put = write(fd[1], &r, sizeof r);
                _exit(put == (ssize_t)sizeof r ? 0 : 1);
            }
            close(fd[1]);
            w[k] = (worker_t){pid, fd[0], next++};
            running++;
        }
        if (running == 0) break;
        int status;
        pid_t pid = wait(&status);
        if (pid < 0) { if (errno == EINTR) continue; snprintf(err, errlen, "wait: %s", strerror(errno)); rc = -1; break; }
        for (int k = 0; k < j; k++)
            if (w[k].pid == pid) {
                collect(&w[k], status, &rows[w[k].index]);
                *failed += !rows[w[k].index].ok;
                running--, done++;
                progress(tty, done, l->n, *failed, t0);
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

static void write_summary(FILE *f, const list_t *l, const row_t *rows)
{
    fprintf(f, "file,test,channel");
    for (int k = 0; k < F_N; k++) fprintf(f, ",%s%s", field_name[k], k == F_ASI ? ",asi_class" : "");
    fprintf(f, ",finding,status\n");
    for (int i = 0; i < l->n; i++) {
        const row_t *r = &rows[i];
        csv_field(f, l->path[i]);
        fputc(',', f);
        csv_field(f, r->test);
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

int cmd_batch(int argc, char **argv)
{
    static const char *operand[BATCH_MAX_FILES];
    const char *out = "-";
    int jobs = 1;
    batch_opts_t o = {0};
    const cli_opt_t opts[] = {
        {"--jobs", "-j", "N", CLI_INT_T, &jobs, 1, 256, NULL, "processes", NULL,
         "records worked at once, each in its own process", NULL},
        CLI_FLAG("--fit", &o.fit, "fit pwlpm to each record (fit's defaults): the fit's RMSE in the row"),
        CLI_FLAG("--diagnose", &o.diagnose, "diagnose each record: the finding in the row"),
        CLI_PATH("--output", "-o", "OUT", &out, "-: standard output", "the summary (CSV, one row per record)"),
        CLI_END};
    const cli_opt_t rec_opts[] = {CLI_RECORD_OPTS(&o.ro), CLI_END};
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
    if (out_path_ready(out, err, sizeof err)) return cli_fail("batch", CS_EXIT_OUTPUT, err);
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
    row_t *rows = calloc((size_t)l.n, sizeof *rows);
    int failed = 0;
    if (!rows || run_all(&l, &o, jobs, rows, &failed, err, sizeof err) != 0) {
        free(rows);
        return cli_fail("batch", CS_EXIT_INPUT, rows ? err : "out of memory");
    }
    out_t f;
    rc = out_open(&f, out, err, sizeof err);
    if (rc == 0) {
        write_summary(f.f, &l, rows);
        rc = out_close(&f, err, sizeof err);
    }
    for (int i = 0; i < l.n; i++) free(l.path[i]);
    free(l.path);
    free(rows);
    if (rc) return cli_fail("batch", CS_EXIT_OUTPUT, err);
    return failed ? CS_EXIT_INPUT : CS_EXIT_OK;
}
