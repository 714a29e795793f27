/* record_ev5.c - NHTSA EV5 ASCII: the FILE.EV5 header and its FILE.NNN curves,
 * as a test index (record_io.h).
 *
 * Header sections `----- TEST -----`, `VEHICLE`, `BARRIER`, ...,
 * `INSTRUMENTATION`, `END`; fields separated by `|` (io/README.md, firmware/REFERENCE.md §11):
 *   TEST     9 TSTCFN (VTB vehicle into barrier, VTV vehicle to vehicle,
 *            ITV impactor into vehicle), 15 CLSSPD (closing speed, km/h)
 *   VEHICLE  1 VEHNO, 11 VEHTWT (test weight, kg), 42 VEHSPD (km/h)
 *   BARRIER  1 BARRIG (R rigid, D deformable), 2 BARSHP (LCB load cells),
 *            5 BARCOM
 *   INSTRUMENTATION  VEHNO CURNO SENTYP SENLOC SENATT AXIS XUNITS YUNITS
 *            PREFIL INSMAN CALDAT INSRAT CHLMAX INIVEL NFP NLP DELT DASTAT
 *            CHSTAT INSCOM, one row per curve; the rows are held in memory
 *            (about sizeof(rec_chan_t) + 48 bytes each, REC_MAX_CHANNELS at most).
 * A curve must agree with its row: NLP - NFP + 1 samples, times
 * (NFP + i) * DELT (DELT in microseconds) to a tenth of an interval.
 * NHTSA's XG is positive forward: the frontal deceleration is negative (J211).
 */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "io/limits.h"
#include "io/record_io.h"

#define EV5_FIELDS 64

typedef struct {
    long line;
    int sentyp_ac;             /* SENTYP AC: an accelerometer */
    double inivel, nfp, nlp, delt_us, factor;
    char xunits[16], yunits[16];
} ev5_row_t;

typedef struct {
    char stem[1024];
    char hpath[1040];          /* the header, when the path named a curve */
    const char *curve_path;    /* the curve file the user named, or NULL */
    int curno;                 /* its number */
    ev5_row_t *row;            /* parallel to the test's channels */
    int cap;
} ev5_t;

/* Split s at '|' into at most max fields (the rest are dropped); returns the count. */
static int split_bar(char *s, char **f, int max)
{
    int n = 0;
    for (;;) {
        char *c = strchr(s, '|');
        if (c) *c = 0;
        if (n < max) f[n] = rec_trim(s);
        n++;
        if (!c) return n;
        s = c + 1;
    }
}

static int int_field(const char *s, int *v)
{
    double d;
    if (rec_number(s, &d) != 0 || d != floor(d) || fabs(d) > 2147483647.0) return -1;   /* (int) of more is undefined */
    *v = (int)d;
    return 0;
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && !S_ISDIR(st.st_mode);
}

/* A header speed or mass: 0 = not given; outside the limits refused at its
 * line, or dropped with a warning when the command line gives the value. */
static int plausible(rec_test_t *t, lim_kind_t k, double *v, const char *field, long line, unsigned given,
                     char *err, size_t errlen)
{
    char why[160];
    if (*v == 0 || lim_check(k, *v, field, why, sizeof why) == 0) return 0;
    if (!given) return rec_fail(err, errlen, t->path, line, "%s", why);
    rec_warn(t->warn, sizeof t->warn, "%s:%ld: %s: ignored", t->path, line, why);
    *v = 0;
    return 0;
}

static int parse_row(rec_test_t *t, ev5_t *e, char **f, int n, long line, char *err, size_t errlen)
{
    if (n < 17)
        return rec_fail(err, errlen, t->path, line, "instrumentation row has %d fields, need at least 17", n);
    rec_chan_t *c = rec_test_add(t, line, err, errlen);
    if (!c) return -1;
    if (t->n > e->cap) {
        int cap = t->cap;
        ev5_row_t *p = realloc(e->row, (size_t)cap * sizeof *p);
        if (!p) return rec_fail(err, errlen, t->path, line, "out of memory");
        e->row = p;
        e->cap = cap;
    }
    ev5_row_t *r = &e->row[t->n - 1];
    memset(r, 0, sizeof *r);
    r->line = line;
    if (int_field(f[0], &c->object) || int_field(f[1], &c->number))
        return rec_fail(err, errlen, t->path, line, "VEHNO `%s` / CURNO `%s` is not an integer", f[0], f[1]);
    r->sentyp_ac = rec_same(f[2], "AC");
    int seat = 0;
    if (int_field(f[3], &seat) == 0 && seat > 0) c->seat = seat;   /* SENLOC: 01 driver, 02 passenger, NA */
    snprintf(c->code, sizeof c->code, "%.10s:%.8s", f[4], f[5]);
    c->axis = (char)toupper((unsigned char)f[5][0]);
    if (c->axis != 'X' && c->axis != 'Y' && c->axis != 'Z') c->axis = '?';
    rec_copy(r->xunits, sizeof r->xunits, f[6]);
    rec_copy(r->yunits, sizeof r->yunits, f[7]);
    if (rec_unit(f[7], &c->quantity, &r->factor) == 0) rec_copy(c->unit, sizeof c->unit, rec_unit_of(c->quantity));
    else {   /* an accelerometer in an unknown unit is refused when read (factor 0) */
        c->quantity = r->sentyp_ac ? REC_Q_ACCEL : REC_Q_OTHER;
        r->factor = r->sentyp_ac ? 0 : 1;
        rec_copy(c->unit, sizeof c->unit, f[7]);
    }
    if (rec_number(f[13], &r->inivel) != 0) r->inivel = 0;
    if (rec_number(f[14], &r->nfp) || rec_number(f[15], &r->nlp) || rec_number(f[16], &r->delt_us))
        return rec_fail(err, errlen, t->path, line, "NFP `%s`, NLP `%s` or DELT `%s` is not a number", f[14], f[15],
                        f[16]);
    /* indices are 32-bit integers: a larger one would not convert to a count */
    if (r->nfp != floor(r->nfp) || r->nlp != floor(r->nlp) || r->nlp < r->nfp || fabs(r->nfp) > 2147483647.0 ||
        fabs(r->nlp) > 2147483647.0)
        return rec_fail(err, errlen, t->path, line, "NFP %g / NLP %g are not an index range", r->nfp, r->nlp);
    if (!(r->delt_us > 0))
        return rec_fail(err, errlen, t->path, line, "DELT %g us is not a positive sample interval", r->delt_us);
    const char *dastat = n > 17 ? f[17] : "", *comment = n > 19 ? f[19] : "";
    rec_copy(c->what, sizeof c->what, comment);
    c->primary = !(n > 18 && rec_same(f[18], "R"));
    c->vehicle_x = c->object >= 1 && c->object <= REC_MAX_OBJECT && !c->seat && c->axis == 'X';
    if (rec_same(dastat, "CF") || rec_same(dastat, "NO")) {
        c->failed = 1;
        snprintf(c->status, sizeof c->status, "STATUS %s (%s): %.60s", dastat,
                 rec_same(dastat, "CF") ? "channel failed" : "no data", comment);
        c->valid_to_s = rec_valid_until(comment);
    } else if (*dastat && !rec_same(dastat, "AM")) {
        snprintf(c->status, sizeof c->status, "STATUS %.8s (not as measured): %.60s", dastat, comment);
    }
    snprintf(c->place, sizeof c->place, "%d:%.3s:%.3s:%.10s:%d", c->object, f[2], f[3], f[4], c->primary);
    char cpath[1040];
    snprintf(cpath, sizeof cpath, "%s.%03d", e->stem, c->number);
    c->present = e->curve_path && c->number == e->curno ? 1 : exists(cpath);
    return 0;
}

static int read_head(rec_test_t *t, ev5_t *e, char *err, size_t errlen)
{
    rec_text_t *x = rec_text_new(t->path, err, errlen);
    if (!x) return -1;
    int rc = -1, got, have_test = 0, ended = 0;
    char section[32] = "";
    const unsigned given = t->setup.given;
    while ((got = rec_next(x, err, errlen)) == 1) {
        char *s = rec_trim(x->buf);
        if (!*s || *s == '#') continue;
        if (!strncmp(s, "-----", 5)) {
            char *name = rec_trim(s + 5);
            char *end = strstr(name, "-----");
            if (end) *end = 0;
            rec_copy(section, sizeof section, rec_trim(name));
            if (rec_same(section, "END")) { ended = 1; break; }
            continue;
        }
        char *f[EV5_FIELDS];
        int n = split_bar(s, f, EV5_FIELDS);
        if (rec_same(section, "TEST") && !have_test) {
            if (n < 15 || rec_number(f[14], &t->closing_kmh) != 0) {
                rec_fail(err, errlen, t->path, x->line, "TEST row: field 15 (CLSSPD, km/h) missing or not a number");
                goto out;
            }
            if (plausible(t, LIM_SPEED, &t->closing_kmh, "CLSSPD", x->line, given & REC_GIVEN_V0, err, errlen)) goto out;
            rec_copy(t->title, sizeof t->title, n > 1 ? f[1] : "");
            const char *cfn = n > 8 ? f[8] : "";
            t->setup.test = rec_same(cfn, "VTB")                         ? REC_TEST_BARRIER
                            : rec_same(cfn, "VTV") || rec_same(cfn, "ITV") ? REC_TEST_VEHICLE
                            : *cfn                                       ? REC_TEST_OTHER
                                                                         : REC_TEST_UNKNOWN;
            if (*cfn) rec_warn(t->setup.text, sizeof t->setup.text, "TSTCFN %.8s", cfn);
            have_test = 1;
        } else if (rec_same(section, "VEHICLE")) {
            int veh;
            double m, v = 0;
            if (n < 11 || int_field(f[0], &veh) != 0 || rec_number(f[10], &m) != 0) {
                rec_fail(err, errlen, t->path, x->line, "VEHICLE row: VEHNO or field 11 (VEHTWT, kg) missing or not a number");
                goto out;
            }
            if (n >= 42 && rec_number(f[41], &v) != 0) v = 0;
            if (m < 0 && !(given & REC_GIVEN_MASS)) {
                rec_fail(err, errlen, t->path, x->line, "VEHTWT = %g kg: a mass is not negative", m);
                goto out;
            }
            if (plausible(t, LIM_MASS, &m, "VEHTWT", x->line, given & (REC_GIVEN_MASS | REC_GIVEN_OTHER), err, errlen) ||
                plausible(t, LIM_SPEED, &v, "VEHSPD", x->line, given & REC_GIVEN_V0, err, errlen))
                goto out;
            if (veh >= 1 && veh <= REC_MAX_OBJECT) {
                t->mass_kg[veh] = m > 0 ? m : 0;
                t->v_kmh[veh] = v;
            }
        } else if (rec_same(section, "BARRIER") && n >= 2) {
            t->setup.barrier = rec_same(f[0], "R") ? (rec_same(f[1], "LCB") ? REC_BARRIER_LOADCELL : REC_BARRIER_RIGID)
                               : rec_same(f[0], "D") ? REC_BARRIER_DEFORMABLE
                                                     : REC_BARRIER_UNKNOWN;
            rec_warn(t->setup.text, sizeof t->setup.text, "BARRIER %.4s|%.6s%s%.60s", f[0], f[1], n > 4 ? " " : "",
                     n > 4 ? f[4] : "");
        } else if (rec_same(section, "INSTRUMENTATION")) {
            if (parse_row(t, e, f, n, x->line, err, errlen) != 0) goto out;
        }
    }
    if (got < 0) goto out;
    if (!have_test) { rec_fail(err, errlen, t->path, x->line, "no `----- TEST -----` row: not an EV5 header"); goto out; }
    if (!ended) { rec_fail(err, errlen, t->path, x->line, "no `----- END -----` line: truncated header"); goto out; }
    if (t->n == 0) { rec_fail(err, errlen, t->path, x->line, "no INSTRUMENTATION rows"); goto out; }
    /* no speed of its own and no closing speed: a row's INIVEL */
    for (int i = 0; i < t->n && t->closing_kmh == 0; i++) {
        double v = e->row[i].inivel;
        if (v > 0 && lim_check(LIM_SPEED, v, "INIVEL", NULL, 0) == 0) t->closing_kmh = v;
    }
    rc = 0;
out:
    rec_text_free(x);
    return rc;
}

/* A curve read as it goes: its header row (copied: the cursor outlives the
 * test's index) and its file. */
typedef struct {
    rec_cursor_t c;
    ev5_row_t rw;
    rec_text_t *x;
    char cpath[1040], hpath[1040];
    size_t got;
} ev5_cur_t;

static void curve_close(rec_cursor_t *c)
{
    ev5_cur_t *k = (ev5_cur_t *)c;
    rec_text_free(k->x);
    free(k);
}

/* The next sample, in the unit its quantity is held in: each line checked
 * against the header's row (NFP..NLP at DELT). */
static int curve_next(rec_cursor_t *c, double *v, char *err, size_t errlen)
{
    ev5_cur_t *k = (ev5_cur_t *)c;
    const ev5_row_t *rw = &k->rw;
    rec_text_t *x = k->x;
    const double want = (double)c->n;
    int got;
    while ((got = rec_next(x, err, errlen)) == 1) {
        char *p = rec_trim(x->buf);
        if (!*p) continue;
        c->line = x->line;
        char *sep = p + strcspn(p, "\t ,");
        if (!*sep) return rec_fail(err, errlen, k->cpath, x->line, "want two columns: time and value");
        *sep = 0;
        double ts, a;
        if (rec_number(p, &ts) != 0 || rec_number(sep + 1, &a) != 0)
            return rec_fail(err, errlen, k->cpath, x->line, "time `%s` or value `%s` is not a finite number", p,
                            rec_trim(sep + 1));
        if ((double)k->got == want)
            return rec_fail(err, errlen, k->cpath, x->line, "more samples than NLP - NFP + 1 = %.0f (header %s:%ld)",
                            want, k->hpath, rw->line);
        double expect = (rw->nfp + (double)k->got) * c->dt_s;
        if (fabs(ts - expect) > 0.1 * c->dt_s)
            return rec_fail(err, errlen, k->cpath, x->line,
                            "time %.9g, want %.9g for sample %.0f at DELT %g us (irregular time step)", ts, expect,
                            rw->nfp + (double)k->got, rw->delt_us);
        k->got++;
        *v = a * rw->factor;
        return 1;
    }
    if (got < 0) return -1;
    if ((double)k->got != want)
        return rec_fail(err, errlen, k->cpath, x->line, "%zu samples, the header (%s:%ld) says NFP..NLP = %.0f..%.0f (%.0f)",
                        k->got, k->hpath, rw->line, rw->nfp, rw->nlp, want);
    return 0;
}

/* Curve i as a cursor, at most max samples. */
static int curve_cursor(rec_test_t *t, int i, size_t max, rec_cursor_t **out, char *err, size_t errlen)
{
    ev5_t *e = t->fmt;
    const rec_chan_t *ch = &t->chan[i];
    const ev5_row_t *rw = &e->row[i];
    char why[160];
    if (rw->factor == 0)
        return rec_fail(err, errlen, t->path, rw->line, "unknown units `%s` for curve %d (want G'S or m/s**2)",
                        rw->yunits, ch->number);
    if (!rec_same(rw->xunits, "SEC"))
        return rec_fail(err, errlen, t->path, rw->line, "time units `%s`, want SEC", rw->xunits);
    double want = rw->nlp - rw->nfp + 1;
    if (want < REC_MIN_SAMPLES || want > (double)max)
        return rec_fail(err, errlen, t->path, rw->line, "%.0f samples (NFP..NLP), need %d..%zu", want, REC_MIN_SAMPLES,
                        max);
    if (lim_check(LIM_RATE, 1e6 / rw->delt_us, "1/DELT", why, sizeof why) != 0)
        return rec_fail(err, errlen, t->path, rw->line, "%s", why);
    ev5_cur_t *k = calloc(1, sizeof *k);
    if (!k) return rec_fail(err, errlen, t->path, rw->line, "out of memory");
    if (e->curve_path && ch->number == e->curno) snprintf(k->cpath, sizeof k->cpath, "%s", e->curve_path);
    else snprintf(k->cpath, sizeof k->cpath, "%s.%03d", e->stem, ch->number);
    rec_copy(k->hpath, sizeof k->hpath, t->path);
    k->rw = *rw;
    const double dt = rw->delt_us * 1e-6;
    k->c = (rec_cursor_t){(size_t)want, dt, rw->nfp * dt, 1, 0, curve_next, curve_close};
    if (!(k->x = rec_text_new(k->cpath, err, errlen))) {
        free(k);
        return -1;
    }
    *out = &k->c;
    return 0;
}

/* The samples of curve i, whole. */
static int curve(rec_test_t *t, int i, rec_samples_t *s, char *err, size_t errlen)
{
    rec_cursor_t *c;
    if (curve_cursor(t, i, REC_MAX_SAMPLES, &c, err, errlen) != 0) return -1;
    size_t cap = 0;
    double v;
    int got;
    while ((got = c->next(c, &v, err, errlen)) == 1)
        if (rec_samples_push(s, v, 0, &cap) != 0) {
            got = rec_fail(err, errlen, ((ev5_cur_t *)c)->cpath, c->line, "out of memory");
            break;
        }
    s->dt_s = c->dt_s;
    s->t0_s = c->t0_s;
    c->close(c);
    if (got) rec_samples_free(s);
    return got ? -1 : 0;
}

static void release(rec_test_t *t)
{
    ev5_t *e = t->fmt;
    if (e) free(e->row);
    free(e);
    t->fmt = NULL;
}

int rec_ev5_open(rec_test_t *t, const char *path, char *err, size_t errlen)
{
    ev5_t *e = calloc(1, sizeof *e);
    if (!e) return rec_fail(err, errlen, path, 0, "out of memory");
    t->fmt = e;
    t->release = release;
    t->samples = curve;
    t->cursor = curve_cursor;
    t->word = "curve";
    t->selectors = "LOC:AXIS such as FLRR:XG, or a glob on it";
    const char *dot = strrchr(path, '.');
    size_t k = (size_t)(dot - path);
    if (k >= sizeof e->stem) return rec_fail(err, errlen, path, 0, "path too long");
    memcpy(e->stem, path, k);
    e->stem[k] = 0;
    t->path = path;
    if (isdigit((unsigned char)dot[1])) {
        e->curve_path = path;
        e->curno = atoi(dot + 1);
        snprintf(e->hpath, sizeof e->hpath, "%s.EV5", e->stem);
        if (!exists(e->hpath)) snprintf(e->hpath, sizeof e->hpath, "%s.ev5", e->stem);
        if (!exists(e->hpath))
            return rec_fail(err, errlen, path, 0, "curve without its header %s.EV5 (mass, speed, interval)", e->stem);
        t->path = e->hpath;
    }
    if (read_head(t, e, err, errlen) != 0) return -1;
    if (e->curve_path) {
        for (int i = 0; i < t->n && t->preset < 0; i++)
            if (t->chan[i].number == e->curno) t->preset = i;
        if (t->preset < 0) return rec_fail(err, errlen, t->path, 0, "no INSTRUMENTATION row for curve %d", e->curno);
    }
    return 0;
}
