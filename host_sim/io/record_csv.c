/* record_csv.c - CSV: a header naming the columns, then one row per sample.
 *
 * Lines starting with '#' before the header are comments; blank lines are
 * skipped. The separator is the header's: a tab, else ';', else ','; with a
 * tab or ';' a decimal comma is read as a point. A column is `NAME (UNIT)`,
 * `NAME [UNIT]` or `NAME_UNIT` (`time_s`, `accel_g`); the time column is
 * --time-col, else the one named time or t, else the first; the acceleration
 * --accel-col, else accel, else the first other. Columns ay and az (both)
 * make three axes, yaw the yaw rate. Units: time in s, ms or us; acceleration
 * in g or m/s^2 (named in the header or given: --time-unit, --accel-unit).
 * Every row has the header's columns; the interval is fixed: each step within
 * 5% of the first (a dropped or doubled sample is a 100% jump), and no sample
 * more than a tenth of an interval off the straight time line t0 + i*dt
 * through the first and last rows.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "io/limits.h"
#include "io/record_io.h"

#define CSV_MAX_COLS 64

enum { COL_T, COL_A, COL_Y, COL_Z, COL_YAW, COL_USED };

typedef struct {
    char text[64];   /* the header's words */
    char name[64];
    char unit[24];
} col_t;

/* Split buf at sep into at most max fields; returns the count (max+1 = too many). */
static int split(char *buf, char sep, char **field, int max)
{
    int n = 0;
    char *p = buf;
    for (;;) {
        if (n == max) return max + 1;
        field[n++] = p;
        char *c = strchr(p, sep);
        if (!c) return n;
        *c = 0;
        p = c + 1;
    }
}

/* "Time (s)", "ACXD [g]", "time_s" -> name and unit ("" when none). */
static void parse_col(col_t *c, const char *text)
{
    char s[64];
    rec_copy(s, sizeof s, text);
    char *p = rec_trim(s);
    size_t n = strlen(p);
    if (n >= 2 && p[0] == '"' && p[n - 1] == '"') { p[n - 1] = 0; p++; }
    rec_copy(c->text, sizeof c->text, p);
    c->unit[0] = 0;
    char *open = strrchr(p, '('), *sq = strrchr(p, '[');
    if (sq && (!open || sq > open)) open = sq;
    n = strlen(p);
    if (open && n && (p[n - 1] == ')' || p[n - 1] == ']')) {
        p[n - 1] = 0;
        rec_copy(c->unit, sizeof c->unit, rec_trim(open + 1));
        *open = 0;
    } else {
        char *us = strrchr(p, '_');
        int q;
        double f;
        if (us && rec_unit(us + 1, &q, &f) == 0) {
            rec_copy(c->unit, sizeof c->unit, us + 1);
            *us = 0;
        }
    }
    rec_copy(c->name, sizeof c->name, rec_trim(p));
}

/* The column `want` names (a number, the header's words or the name), or -1. */
static int find_col(const col_t *c, int n, const char *want)
{
    char *end;
    long k = strtol(want, &end, 10);
    if (!*end && end != want) return k >= 1 && k <= n ? (int)k - 1 : -1;
    for (int i = 0; i < n; i++)
        if (rec_same(c[i].text, want) || rec_same(c[i].name, want)) return i;
    return -1;
}

static int named(const col_t *c, int n, const char *a, const char *b)
{
    for (int i = 0; i < n; i++)
        if (rec_same(c[i].name, a) || (b && rec_same(c[i].name, b))) return i;
    return -1;
}

/* The factor of column i's unit (or `given`) to quantity q's record unit. */
static int col_factor(rec_text_t *t, const col_t *c, int i, int q, const char *given, const char *option, double *f,
                      char *err, size_t errlen)
{
    const char *u = given ? given : c[i].unit;
    int got;
    if (!*u)
        return rec_fail(err, errlen, t->path, t->line, "column %d `%s` names no unit: write `%s (%s)` or give %s", i + 1,
                        c[i].text, c[i].name, rec_unit_of(q), option);
    if (rec_unit(u, &got, f) != 0 || got != q)
        return rec_fail(err, errlen, t->path, t->line, "column %d `%s`: unit `%s` is not %s", i + 1, c[i].text, u,
                        q == REC_Q_TIME ? "a time (s, ms, us)" : q == REC_Q_ACCEL ? "an acceleration (g, m/s^2)"
                                                                                  : "an angular rate (deg/s)");
    return 0;
}

typedef struct {
    char sep;
    int ncol, naxes;
    int use[COL_USED];          /* column of each role, -1 absent */
    double factor[COL_USED];
    col_t col[CSV_MAX_COLS];
} csv_head_t;

static int header(rec_text_t *t, csv_head_t *h, const rec_opts_t *o, char *err, size_t errlen)
{
    int rc;
    char *s = NULL;
    while ((rc = rec_next(t, err, errlen)) == 1) {
        s = rec_trim(t->buf);
        if (*s && *s != '#') break;
    }
    if (rc < 0) return -1;
    if (rc == 0) return rec_fail(err, errlen, t->path, t->line, "empty file: missing header `time_s,accel_g`");
    h->sep = strchr(s, '\t') ? '\t' : strchr(s, ';') ? ';' : ',';
    char *f[CSV_MAX_COLS + 1];
    int n = split(s, h->sep, f, CSV_MAX_COLS);
    if (n > CSV_MAX_COLS) return rec_fail(err, errlen, t->path, t->line, "more than %d columns", CSV_MAX_COLS);
    double num;
    if (rec_number(f[0], &num) == 0)
        return rec_fail(err, errlen, t->path, t->line,
                        "missing header: the first line is data; want column names such as `time_s,accel_g`");
    if (n < 2) return rec_fail(err, errlen, t->path, t->line, "missing header: want at least a time and an acceleration column");
    for (int i = 0; i < n; i++) parse_col(&h->col[i], f[i]);
    h->ncol = n;
    const char *tc = o->time_col, *ac = o->accel_col ? o->accel_col : o->channel;
    int *u = h->use;
    u[COL_T] = tc ? find_col(h->col, n, tc) : named(h->col, n, "time", "t");
    if (tc && u[COL_T] < 0) return rec_fail(err, errlen, t->path, t->line, "no column `%s` (--time-col)", tc);
    if (u[COL_T] < 0) u[COL_T] = 0;
    u[COL_A] = ac ? find_col(h->col, n, ac) : named(h->col, n, "accel", NULL);
    if (ac && u[COL_A] < 0) return rec_fail(err, errlen, t->path, t->line, "no column `%s` (--accel-col)", ac);
    if (u[COL_A] < 0) u[COL_A] = u[COL_T] == 0 ? 1 : 0;
    if (u[COL_A] == u[COL_T]) return rec_fail(err, errlen, t->path, t->line, "time and acceleration are the same column");
    u[COL_Y] = named(h->col, n, "ay", NULL);
    u[COL_Z] = named(h->col, n, "az", NULL);
    u[COL_YAW] = named(h->col, n, "yaw", NULL);
    if (u[COL_Y] < 0 || u[COL_Z] < 0 || ac) u[COL_Y] = u[COL_Z] = -1;
    h->naxes = u[COL_Y] >= 0 ? 3 : 1;
    if (col_factor(t, h->col, u[COL_T], REC_Q_TIME, o->time_unit, "--time-unit", &h->factor[COL_T], err, errlen) ||
        col_factor(t, h->col, u[COL_A], REC_Q_ACCEL, o->accel_unit, "--accel-unit", &h->factor[COL_A], err, errlen))
        return -1;
    for (int k = COL_Y; k <= COL_YAW; k++)
        if (u[k] >= 0 && col_factor(t, h->col, u[k], k == COL_YAW ? REC_Q_ANGVEL : REC_Q_ACCEL, NULL, "the unit",
                                    &h->factor[k], err, errlen))
            return -1;
    return 0;
}

/* A field as a number; with a tab or ';' separator a decimal comma too. */
static int field_number(char *s, char sep, double *v)
{
    if (sep != ',')
        for (char *p = s; *p; p++)
            if (*p == ',') *p = '.';
    return rec_number(s, v);
}

/* Where the rows are: how many, the first time and the last, the step, the
 * line of the first row and the blank lines after it. */
typedef struct {
    size_t n;
    double t0, t_last, step;
    long first, gaps;
} csv_span_t;

/* A CSV being read row by row (the whole-record reader and the cursor). */
typedef struct {
    rec_cursor_t c;            /* record_cursor_csv's view */
    rec_text_t *t;
    csv_head_t h;
    int role[COL_USED], nroles;   /* the columns taken, the time first */
    csv_span_t span;           /* of the rows read so far */
    csv_span_t whole;          /* the cursor: of the whole file (its first pass) */
    double dt;
    char path[1024];
} csv_rd_t;

static int csv_begin(csv_rd_t *d, const char *path, const rec_opts_t *o, char *err, size_t errlen)
{
    if (!(d->t = rec_text_new(path, err, errlen)) || header(d->t, &d->h, o, err, errlen) != 0) return -1;
    d->nroles = 0;
    for (int k = 0; k < COL_USED; k++)
        if (d->h.use[k] >= 0) d->role[d->nroles++] = k;
    memset(&d->span, 0, sizeof d->span);
    return 0;
}

static void csv_end(csv_rd_t *d)
{
    rec_text_free(d->t);
    d->t = NULL;
}

/* The next row's values (the roles', time first, in s and g) in row[]: its
 * fields and its step checked. 1, 0 at the end, -1 with err. */
static int csv_row(csv_rd_t *d, double *row, size_t max, char *err, size_t errlen)
{
    rec_text_t *t = d->t;
    const csv_head_t *h = &d->h;
    csv_span_t *sp = &d->span;
    int got;
    while ((got = rec_next(t, err, errlen)) == 1) {
        char *s = rec_trim(t->buf);
        if (!*s) { sp->gaps += sp->first > 0; continue; }
        if (!sp->first) sp->first = t->line;
        char *f[CSV_MAX_COLS + 1];
        int n = split(s, h->sep, f, CSV_MAX_COLS);
        if (n != h->ncol)
            return rec_fail(err, errlen, t->path, t->line, "%d fields, the header has %d", n > CSV_MAX_COLS ? CSV_MAX_COLS + 1 : n,
                            h->ncol);
        for (int j = 0; j < d->nroles; j++) {
            int c = h->use[d->role[j]];
            if (field_number(f[c], h->sep, &row[j]) != 0)
                return rec_fail(err, errlen, t->path, t->line, "%s `%s` is not a finite number", h->col[c].text, rec_trim(f[c]));
            row[j] *= h->factor[d->role[j]];
        }
        double ts = row[0];
        if (sp->n == 1) {
            sp->step = ts - sp->t_last;
            if (!(sp->step > 0)) return rec_fail(err, errlen, t->path, t->line, "time %.9g does not increase", ts);
        } else if (sp->n > 1 && fabs((ts - sp->t_last) - sp->step) > 0.05 * sp->step) {
            return rec_fail(err, errlen, t->path, t->line, "irregular time step %.9g s (the interval is %.9g s)",
                            ts - sp->t_last, sp->step);
        }
        if (sp->n >= max) return rec_fail(err, errlen, t->path, t->line, "more than %zu samples", max);
        if (sp->n == 0) sp->t0 = ts;
        sp->t_last = ts;
        sp->n++;
        return 1;
    }
    return got;
}

/* The fixed interval of the rows read (all of them), its rate checked. */
static int csv_interval(csv_rd_t *d, char *err, size_t errlen)
{
    const csv_span_t *sp = &d->span;
    char why[160];
    if (sp->n < REC_MIN_SAMPLES)
        return rec_fail(err, errlen, d->t->path, d->t->line, "%zu samples, need at least %d", sp->n, REC_MIN_SAMPLES);
    d->dt = (sp->t_last - sp->t0) / (double)(sp->n - 1);
    if (lim_check(LIM_RATE, 1 / d->dt, "1/interval", why, sizeof why) != 0)
        return rec_fail(err, errlen, d->t->path, 0, "%s", why);
    return 0;
}

/* Slow drift passes the per-step check: sample i's time against the straight
 * line through the first and last of the whole file (sp). */
static int csv_on_line(const csv_rd_t *d, const csv_span_t *sp, size_t i, double ts, char *err, size_t errlen)
{
    if (fabs(ts - (sp->t0 + (double)i * d->dt)) <= 0.1 * d->dt) return 0;
    return rec_fail(err, errlen, d->t->path, sp->gaps ? 0 : sp->first + (long)i,
                    "time %.9g of sample %zu drifts off the fixed interval %.9g s", ts, i + 1, d->dt);
}

/* The record's description of the CSV (all but its samples). */
static void csv_describe(record_t *r, const csv_rd_t *d, const char *path)
{
    const csv_head_t *h = &d->h;
    r->n = d->span.n;
    r->t0_s = d->span.t0;
    r->dt_s = d->dt;
    r->axes = h->naxes;
    rec_chan_t *c = &r->chan;
    c->number = h->use[COL_A] + 1;
    rec_copy(c->code, sizeof c->code, h->col[h->use[COL_A]].text);
    c->quantity = REC_Q_ACCEL;
    rec_copy(c->unit, sizeof c->unit, "g");
    c->vehicle_x = c->primary = c->present = 1;
    c->axis = 'X';
    c->valid_to_s = INFINITY;
    const char *base = strcmp(path, "-") ? strrchr(path, '/') : NULL;
    snprintf(r->name, sizeof r->name, "%s", strcmp(path, "-") ? (base ? base + 1 : path) : "standard input");
}

int record_read_csv(record_t *r, const char *path, const rec_opts_t *o, char *err, size_t errlen)
{
    csv_rd_t *d = calloc(1, sizeof *d);
    rec_buf_t b = {0};
    int rc = -1, got;
    if (!d) { rec_fail(err, errlen, path, 0, "out of memory"); goto out; }
    if (csv_begin(d, path, o, err, errlen) != 0) goto out;
    b.nch = d->nroles;   /* column 0: the time */
    double row[COL_USED];
    while ((got = csv_row(d, row, REC_MAX_SAMPLES, err, errlen)) == 1)
        if (rec_buf_push(&b, row) != 0) {
            rec_fail(err, errlen, d->t->path, d->t->line, "out of memory");
            goto out;
        }
    if (got < 0 || csv_interval(d, err, errlen) != 0) goto out;
    for (size_t i = 0; i < b.n; i++)
        if (csv_on_line(d, &d->span, i, b.ch[0][i], err, errlen) != 0) goto out;
    for (int j = 1; j < d->nroles; j++) {
        static const int slot[COL_USED] = {-1, REC_AX, REC_AY, REC_AZ, REC_YAW};
        r->ch[slot[d->role[j]]] = b.ch[j];
        b.ch[j] = NULL;
    }
    csv_describe(r, d, path);
    rc = 0;
out:
    if (d) csv_end(d);
    free(d);
    rec_buf_free(&b);
    return rc;
}

/* ---- the cursor: a second pass yields the rows the first checked ---------- */

static void cursor_close(rec_cursor_t *c)
{
    csv_rd_t *d = (csv_rd_t *)c;
    csv_end(d);
    free(d);
}

static int cursor_next(rec_cursor_t *c, double *v, char *err, size_t errlen)
{
    csv_rd_t *d = (csv_rd_t *)c;
    double row[COL_USED];
    int got = csv_row(d, row, d->whole.n, err, errlen);
    if (got < 0) return -1;
    c->line = d->t->line;
    if (got == 0)
        return d->span.n == d->whole.n ? 0 : rec_fail(err, errlen, d->t->path, d->t->line, "the file changed while read");
    if (csv_on_line(d, &d->whole, d->span.n - 1, row[0], err, errlen) != 0) return -1;
    for (int k = 0; k < c->width; k++) v[k] = row[1 + k];
    return 1;
}

int record_cursor_csv(record_t *r, const char *path, const rec_opts_t *o, rec_cursor_t **out, char *err, size_t errlen)
{
    static const rec_opts_t none;
    if (!o) o = &none;
    csv_rd_t *d = calloc(1, sizeof *d);
    if (!d) return rec_fail(err, errlen, path, 0, "out of memory");
    rec_copy(d->path, sizeof d->path, path);
    double row[COL_USED];
    int got;
    if (csv_begin(d, d->path, o, err, errlen) != 0) goto fail;
    while ((got = csv_row(d, row, REC_STREAM_MAX_SAMPLES, err, errlen)) == 1) continue;
    if (got < 0 || csv_interval(d, err, errlen) != 0) goto fail;
    d->whole = d->span;
    csv_describe(r, d, d->path);
    csv_end(d);
    if (csv_begin(d, d->path, o, err, errlen) != 0) goto fail;
    d->c = (rec_cursor_t){d->whole.n, d->dt, d->whole.t0, d->h.naxes, 0, cursor_next, cursor_close};
    *out = &d->c;
    return 0;
fail:
    cursor_close(&d->c);
    return -1;
}
