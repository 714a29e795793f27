/* record.c - record_read*(): the format by the path, the channel by its
 * selector, and one record assembled from the format's samples.
 *
 * A directory or *.mme is ISO-MME, *.EV5 or a three-digit extension (*.093)
 * the NHTSA EV5 pair, anything else (and `-`, standard input) our CSV, whose
 * reader insists on its header, so that a stray file fails clearly.
 * Selectors (io/README.md): a number (EV5 curve, ISO-MME channel), `LOC:AXIS`
 * or `VEH:LOC:AXIS` (EV5), or a channel code or a glob on it (`*`, `?`).
 */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "hal.h"
#include "io/limits.h"
#include "io/record_io.h"

rec_chan_t *rec_test_add(rec_test_t *t, long line, char *err, size_t errlen)
{
    if (t->n == t->cap) {
        if (t->n >= REC_MAX_CHANNELS) {
            rec_fail(err, errlen, t->path, line, "more than %d channels", REC_MAX_CHANNELS);
            return NULL;
        }
        int cap = t->cap ? 2 * t->cap : 64;
        rec_chan_t *p = realloc(t->chan, (size_t)cap * sizeof *p);
        if (!p) { rec_fail(err, errlen, t->path, line, "out of memory"); return NULL; }
        t->chan = p;
        t->cap = cap;
    }
    rec_chan_t *c = &t->chan[t->n++];
    memset(c, 0, sizeof *c);
    c->valid_to_s = INFINITY;
    c->primary = 1;
    c->axis = '?';
    c->quantity = REC_Q_OTHER;
    return c;
}

void rec_test_free(rec_test_t *t)
{
    if (t->release) t->release(t);
    free(t->chan);
    memset(t, 0, sizeof *t);
}

static const char *extension(const char *path)
{
    const char *slash = strrchr(path, '/');
    const char *dot = strrchr(path, '.');
    return dot && (!slash || dot > slash) ? dot + 1 : "";
}

enum { FMT_CSV, FMT_EV5, FMT_MME };

static int format_of(const char *path, char *err, size_t errlen)
{
    if (!strcmp(path, "-")) return FMT_CSV;
    struct stat st;
    if (stat(path, &st) != 0) return rec_fail(err, errlen, path, 0, "cannot open: %s", strerror(errno));
    const char *ext = extension(path);
    if (S_ISDIR(st.st_mode) || rec_same(ext, "mme")) return FMT_MME;
    if (rec_same(ext, "ev5") || (strlen(ext) == 3 && isdigit((unsigned char)ext[0]) &&
                                 isdigit((unsigned char)ext[1]) && isdigit((unsigned char)ext[2])))
        return FMT_EV5;
    return FMT_CSV;
}

static int open_test(rec_test_t *t, int fmt, const char *path, unsigned given, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    t->preset = -1;
    t->setup.given = given;
    int rc = fmt == FMT_EV5 ? rec_ev5_open(t, path, err, errlen) : rec_mme_open(t, path, err, errlen);
    if (rc) rec_test_free(t);
    return rc;
}

/* ---- choosing ------------------------------------------------------------ */

static int all_digits(const char *s)
{
    if (!*s) return 0;
    for (; *s; s++)
        if (!isdigit((unsigned char)*s)) return 0;
    return 1;
}

static int matches(const rec_chan_t *c, const char *sel)
{
    if (all_digits(sel)) return c->number == atoi(sel);
    const char *colon = strchr(sel, ':');
    if (colon && strchr(colon + 1, ':')) {   /* VEH:LOC:AXIS */
        char full[40];
        snprintf(full, sizeof full, "%d:%s", c->object, c->code);
        return rec_glob(sel, full);
    }
    return rec_glob(sel, c->code);
}

/* "curve 96 (ENGN:XG, BOTTOM OF ENGINE X)" */
static const char *chan_name(const rec_test_t *t, const rec_chan_t *c, char *buf, size_t n)
{
    snprintf(buf, n, "%s %d (%s%s%.60s)", t->word, c->number, c->code, *c->what ? ", " : "", c->what);
    return buf;
}

/* Why c is not vehicle structure x, in words. */
static const char *not_vehicle_x(const rec_chan_t *c, char *buf, size_t n)
{
    if (c->seat) snprintf(buf, n, "an occupant (dummy) channel, seat %d", c->seat);
    else if (c->object == 0) snprintf(buf, n, "not on a vehicle (test object 0: the barrier or another object)");
    else if (c->axis != 'X') snprintf(buf, n, "on the %c axis", c->axis);
    else snprintf(buf, n, "not the vehicle structure");
    return buf;
}

/* The one channel `sel` names: the only match, else the only primary sensor
 * among them that is not failed. -1 with err. */
static int choose(const rec_test_t *t, const char *sel, char *err, size_t errlen)
{
    int first = -1, count = 0, best = -1, nbest = 0;
    char list[256] = "";
    for (int i = 0; i < t->n; i++) {
        const rec_chan_t *c = &t->chan[i];
        if (!matches(c, sel)) continue;
        if (first < 0) first = i;
        count++;
        if (strlen(list) < 200) rec_warn(list, sizeof list, "%d %s", c->number, c->code);
        if (c->primary && !c->failed) { if (nbest++ == 0) best = i; }
    }
    if (count == 1) return first;
    if (count > 1 && nbest == 1) return best;
    if (count == 0)
        return rec_fail(err, errlen, t->path, 0, "no channel `%s` among the %d the header lists (give a %s number, "
                        "%s)", sel, t->n, t->word, t->selectors);
    return rec_fail(err, errlen, t->path, 0, "`%s` names %d channels (%s%s): choose one by number", sel, count, list,
                    count > 8 ? ", ..." : "");
}

/* The test's own vehicle x accelerometer: primary, not failed, its samples
 * present; ISO-MME's VEHC location first. */
static int default_channel(const rec_test_t *t, char *err, size_t errlen)
{
    int best = -1, score = -1;
    for (int i = 0; i < t->n; i++) {
        const rec_chan_t *c = &t->chan[i];
        if (!c->vehicle_x || c->quantity != REC_Q_ACCEL || c->failed || !c->present) continue;
        int s = (c->primary ? 1 : 0) + (!strncmp(c->code + 2, "VEHC", 4) ? 2 : 0);
        if (s > score) { score = s; best = i; }
    }
    if (best < 0)
        return rec_fail(err, errlen, t->path, 0, "no vehicle x accelerometer among the %d channels the header lists "
                        "(choose one with --channel)", t->n);
    return best;
}

/* ---- assembling ------------------------------------------------------------ */

/* NOVALUE samples: linear interpolation between the valid neighbours (the
 * nearest one at either end). -1 when every sample is missing. */
static int fill_missing(rec_samples_t *s)
{
    if (!s->missing) return 0;
    if (s->missing == s->n) return -1;
    size_t prev = s->n;   /* last valid index, none yet */
    for (size_t i = 0; i <= s->n; i++) {
        if (i < s->n && s->miss[i]) continue;
        size_t lo = prev == s->n ? i : prev;
        size_t hi = i == s->n ? prev : i;
        for (size_t j = (prev == s->n ? 0 : prev + 1); j < i; j++)
            s->v[j] = lo == hi ? s->v[lo] : s->v[lo] + (s->v[hi] - s->v[lo]) * (double)(j - lo) / (double)(hi - lo);
        prev = i;
    }
    return 0;
}

/* A channel marked failed with no valid time stated is refused unless forced. */
static int refuse_failed(const rec_test_t *t, const rec_chan_t *c, int force, char *err, size_t errlen)
{
    char nm[160];
    if (!c->failed || isfinite(c->valid_to_s) || force) return 0;
    return rec_fail(err, errlen, t->path, 0, "%s is marked failed: %s (--force-channel reads it anyway)",
                    chan_name(t, c, nm, sizeof nm), c->status);
}

/* What a stream holds: a cursor per axis (y and z NULL when x's rows carry
 * them, or one axis), the samples to yield (to the valid time) and yielded. */
struct rec_stream {
    rec_cursor_t *cur[3];
    size_t n, i;
};

/* Channel i's samples: read whole, or (st) a cursor on them in st->cur[slot]
 * with the header's count and sampling in s. */
static int samples_of(rec_test_t *t, int i, int slot, rec_stream_t *st, rec_samples_t *s, char *err, size_t errlen)
{
    if (!st) return t->samples(t, i, s, err, errlen);
    if (t->cursor(t, i, REC_STREAM_MAX_SAMPLES, &st->cur[slot], err, errlen) != 0) return -1;
    s->n = st->cur[slot]->n;
    s->dt_s = st->cur[slot]->dt_s;
    s->t0_s = st->cur[slot]->t0_s;
    return 0;
}

/* Read channel i of t into r->ch[slot] (r's sampling set by the first), or
 * open a cursor on it in st. */
static int take(record_t *r, rec_test_t *t, int i, int slot, int force, rec_stream_t *st, char *err, size_t errlen)
{
    rec_chan_t *c = &t->chan[i];
    char nm[160];
    rec_samples_t s = {0};
    if (refuse_failed(t, c, force, err, errlen) || samples_of(t, i, slot, st, &s, err, errlen) != 0) return -1;
    if (refuse_failed(t, c, force, err, errlen)) {   /* ISO-MME: the status is in the channel file */
        rec_samples_free(&s);
        return -1;
    }
    snprintf(nm, sizeof nm, "%s %d (%s)", t->word, c->number, c->code);
    if (*c->status) rec_warn(r->warn, sizeof r->warn, "%s %s%s", nm, c->status, c->failed ? "" : ": used as it is");
    if (c->failed && !isfinite(c->valid_to_s)) rec_warn(r->warn, sizeof r->warn, "read anyway (forced)");
    if (isfinite(c->valid_to_s)) {
        double k = floor((c->valid_to_s - s.t0_s) / s.dt_s + 1e-9) + 1;
        size_t keep = k <= 0 ? 0 : k >= (double)s.n ? s.n : (size_t)k;
        if (keep < REC_MIN_SAMPLES) {
            rec_samples_free(&s);
            return rec_fail(err, errlen, t->path, 0, "%s: %zu valid samples before %.6g s, need at least %d", nm, keep,
                            c->valid_to_s, REC_MIN_SAMPLES);
        }
        rec_warn(r->warn, sizeof r->warn, "used up to %.6g s: %zu of its %zu samples, to %.6g s", c->valid_to_s, keep,
                 s.n, s.t0_s + (double)(keep - 1) * s.dt_s);
        if (keep < s.n) {
            s.missing = 0;
            for (size_t j = 0; s.miss && j < keep; j++) s.missing += s.miss[j];
            s.n = keep;
        }
    }
    if (fill_missing(&s) != 0) {
        rec_samples_free(&s);
        return rec_fail(err, errlen, t->path, 0, "%s: every sample is missing (NOVALUE)", nm);
    }
    if (slot == REC_AX) {
        r->n = s.n;
        r->dt_s = s.dt_s;
        r->t0_s = s.t0_s;
        r->chan = *c;
    } else if (s.n != r->n || s.dt_s != r->dt_s || s.t0_s != r->t0_s) {
        rec_samples_free(&s);
        return rec_fail(err, errlen, t->path, 0, "%s does not share the sampling of %s %d", nm, t->word,
                        r->chan.number);
    }
    if (s.missing) {
        if (!r->flags && !(r->flags = calloc(r->n, sizeof *r->flags))) {
            rec_samples_free(&s);
            return rec_fail(err, errlen, t->path, 0, "out of memory");
        }
        for (size_t j = 0; j < r->n; j++)
            if (s.miss[j] && !(r->flags[j] & HAL_SAMPLE_MISSING)) { r->flags[j] |= HAL_SAMPLE_MISSING; r->missing++; }
        rec_warn(r->warn, sizeof r->warn, "%s: %zu samples missing (NOVALUE), interpolated; replay flags them missing",
                 nm, s.missing);
    }
    r->ch[slot] = s.v;
    s.v = NULL;
    rec_samples_free(&s);
    return 0;
}

/* The set-up, mass and speed of the vehicle carrying channel c. */
static void fill_test(record_t *r, const rec_test_t *t, const rec_chan_t *c)
{
    int veh = c->object >= 1 && c->object <= REC_MAX_OBJECT ? c->object : 0;
    r->mass_kg = veh ? t->mass_kg[veh] : 0;
    r->v0_kmh = veh && t->v_kmh[veh] > 0 ? t->v_kmh[veh] : t->closing_kmh;
    r->setup = t->setup;
    if (r->setup.test == REC_TEST_VEHICLE && veh) {
        for (int o = 1; o <= REC_MAX_OBJECT; o++)
            if (o != veh && t->mass_kg[o] > 0) {
                r->setup.other_kg = t->mass_kg[o];
                r->setup.other_kmh = t->v_kmh[o];
                break;
            }
    }
    rec_copy(r->path, sizeof r->path, t->path);
    snprintf(r->name, sizeof r->name, "%.90s, %s %d", t->title, t->word, c->number);
    if (*t->warn) rec_warn(r->warn, sizeof r->warn, "%s", t->warn);
}

/* The y and z axes of channel x's place, or -1 each. */
static void find_yz(const rec_test_t *t, int x, int *y, int *z)
{
    const rec_chan_t *cx = &t->chan[x];
    *y = *z = -1;
    if (cx->axis != 'X' || !*cx->place) return;
    for (int i = 0; i < t->n; i++) {
        const rec_chan_t *c = &t->chan[i];
        if (i == x || c->failed || !c->present || c->quantity != REC_Q_ACCEL || strcmp(c->place, cx->place)) continue;
        if (c->axis == 'Y' && *y < 0) *y = i;
        if (c->axis == 'Z' && *z < 0) *z = i;
    }
    if (*y < 0 || *z < 0) *y = *z = -1;
}

static void apply(record_t *r, const rec_opts_t *o)
{
    if (o->mass_kg > 0) { r->mass_kg = o->mass_kg; r->setup.given |= REC_GIVEN_MASS; }
    if (o->v0_kmh > 0) { r->v0_kmh = o->v0_kmh; r->setup.given |= REC_GIVEN_V0; }
    if (o->test) { r->setup.test = o->test; r->setup.given |= REC_GIVEN_TEST; }
    if (o->barrier) { r->setup.barrier = o->barrier; r->setup.given |= REC_GIVEN_BARRIER; }
    if (o->other_kg > 0) { r->setup.other_kg = o->other_kg; r->setup.given |= REC_GIVEN_OTHER; }
}

static unsigned given_of(const rec_opts_t *o)
{
    return (o->mass_kg > 0 ? REC_GIVEN_MASS : 0) | (o->v0_kmh > 0 ? REC_GIVEN_V0 : 0) |
           (o->other_kg > 0 ? REC_GIVEN_OTHER : 0);
}

static int read_one(record_t *r, rec_test_t *t, const rec_opts_t *o, rec_stream_t *st, char *err, size_t errlen)
{
    const char *sel = o->channel;
    int i = sel ? choose(t, sel, err, errlen) : t->preset >= 0 ? t->preset : default_channel(t, err, errlen);
    if (i < 0) return -1;
    const rec_chan_t *c = &t->chan[i];
    char nm[160], why[96];
    chan_name(t, c, nm, sizeof nm);
    if (refuse_failed(t, c, o->force, err, errlen)) return -1;
    if (c->quantity != REC_Q_ACCEL && c->quantity != REC_Q_OTHER)
        return rec_fail(err, errlen, t->path, 0, "%s is in %s, not an acceleration", nm, c->unit);
    if (!c->vehicle_x) {
        if (!o->force)
            return rec_fail(err, errlen, t->path, 0, "%s is %s, not vehicle structure x: its figures are not the "
                            "vehicle's (--force-channel takes it anyway)", nm, not_vehicle_x(c, why, sizeof why));
        rec_warn(r->warn, sizeof r->warn, "%s is %s, taken as the vehicle's x (forced)", nm, not_vehicle_x(c, why, sizeof why));
    }
    if (take(r, t, i, REC_AX, o->force, st, err, errlen) != 0) return -1;
    if (r->chan.quantity != REC_Q_ACCEL)   /* ISO-MME: the unit is in the channel file */
        return rec_fail(err, errlen, t->path, 0, "%s is in %s, not an acceleration", nm,
                        *r->chan.unit ? r->chan.unit : "an unknown unit");
    int y, z;
    find_yz(t, i, &y, &z);
    r->axes = 1;
    if (y >= 0) {
        if (take(r, t, y, REC_AY, 0, st, err, errlen) != 0 || take(r, t, z, REC_AZ, 0, st, err, errlen) != 0) return -1;
        r->axes = 3;
    }
    fill_test(r, t, c);
    return 0;
}

static void check_known(record_t *r)
{
    if (r->mass_kg <= 0 && r->chan.object > 0)
        rec_warn(r->warn, sizeof r->warn, "the header gives no mass for vehicle %d (give --mass)", r->chan.object);
}

/* record_read_opts, or (st) record_stream_open's reading. */
static int read_record(record_t *r, const char *path, const rec_opts_t *o, rec_stream_t *st, char *err, size_t errlen)
{
    static const rec_opts_t none;
    if (!o) o = &none;
    memset(r, 0, sizeof *r);
    if (err && errlen) err[0] = 0;
    int fmt = format_of(path, err, errlen), rc;
    if (fmt < 0) return -1;
    if (fmt == FMT_CSV) {
        rc = st ? record_cursor_csv(r, path, o, &st->cur[REC_AX], err, errlen) : record_read_csv(r, path, o, err, errlen);
        if (!rc) rec_copy(r->path, sizeof r->path, path);
    } else {
        rec_test_t t;
        if (open_test(&t, fmt, path, given_of(o), err, errlen) != 0) return -1;
        rc = read_one(r, &t, o, st, err, errlen);
        rec_test_free(&t);
    }
    if (rc != 0) {
        record_free(r);
        return -1;
    }
    apply(r, o);
    check_known(r);
    return 0;
}

int record_read_opts(record_t *r, const char *path, const rec_opts_t *o, char *err, size_t errlen)
{
    return read_record(r, path, o, NULL, err, errlen);
}

/* ---- streams ------------------------------------------------------------- */

/* A regular file (a CSV is read twice) in a format with a cursor. */
static int streams(const char *path)
{
    char err[8];
    struct stat st;
    int fmt = format_of(path, err, sizeof err);
    return fmt == FMT_EV5 || (fmt == FMT_CSV && strcmp(path, "-") && stat(path, &st) == 0 && S_ISREG(st.st_mode));
}

int record_stream_open(rec_stream_t **sp, record_t *r, const char *path, const rec_opts_t *o, char *err, size_t errlen)
{
    *sp = NULL;
    if (!streams(path)) return 0;
    rec_stream_t *s = calloc(1, sizeof *s);
    if (!s) return rec_fail(err, errlen, path, 0, "out of memory");
    if (read_record(r, path, o, s, err, errlen) != 0) {
        record_stream_close(s);
        return -1;
    }
    s->n = r->n;
    *sp = s;
    return 1;
}

int record_stream_next(rec_stream_t *s, double accel_g[3], char *err, size_t errlen)
{
    double rest[3];
    int got = 1;
    if (s->i == s->n) {   /* past the valid time the file is still checked to its end */
        for (int k = 0; k < 3; k++)
            while (s->cur[k] && (got = s->cur[k]->next(s->cur[k], rest, err, errlen)) != 0)
                if (got < 0) return -1;
        return 0;
    }
    accel_g[0] = accel_g[1] = accel_g[2] = 0;
    for (int k = 0; k < 3 && got == 1; k++)
        if (s->cur[k]) got = s->cur[k]->next(s->cur[k], accel_g + k, err, errlen);
    if (got == 0) return rec_fail(err, errlen, "stream", 0, "ended at sample %zu of %zu", s->i, s->n);
    if (got < 0) return -1;
    s->i++;
    return 1;
}

void record_stream_close(rec_stream_t *s)
{
    if (!s) return;
    for (int k = 0; k < 3; k++)
        if (s->cur[k]) s->cur[k]->close(s->cur[k]);
    free(s);
}

int record_read(record_t *r, const char *path, char *err, size_t errlen)
{
    return record_read_opts(r, path, NULL, err, errlen);
}

int record_read_set(rec_set_t *s, const char *path, const char *const *sel, int nsel, const rec_opts_t *o,
                    char *err, size_t errlen)
{
    static const rec_opts_t none;
    if (!o) o = &none;
    memset(s, 0, sizeof *s);
    if (err && errlen) err[0] = 0;
    int fmt = format_of(path, err, errlen);
    if (fmt < 0) return -1;
    if (fmt == FMT_CSV) return rec_fail(err, errlen, path, 0, "a CSV file holds one channel: no channel set");
    rec_test_t t;
    if (open_test(&t, fmt, path, given_of(o), err, errlen) != 0) return -1;
    int rc = -1, want = 0;
    char *pick = calloc((size_t)t.n + 1, 1);
    if (!pick) { rec_fail(err, errlen, path, 0, "out of memory"); goto out; }
    for (int k = 0; k < nsel; k++) {
        int any = 0;
        for (int i = 0; i < t.n; i++)
            if (matches(&t.chan[i], sel[k])) { any = 1; want += !pick[i]; pick[i] = 1; }
        if (!any) { choose(&t, sel[k], err, errlen); goto out; }
    }
    s->rec = calloc((size_t)want + 1, sizeof *s->rec);
    if (!s->rec) { rec_fail(err, errlen, path, 0, "out of memory"); goto out; }
    for (int i = 0; i < t.n; i++) {
        if (!pick[i]) continue;
        rec_chan_t *c = &t.chan[i];
        char nm[160];
        if (o->skip_failed && !o->force && (!c->present || (c->failed && !isfinite(c->valid_to_s)))) {
            if (strlen(s->warn) < 400)
                rec_warn(s->warn, sizeof s->warn, "left out %s: %s", chan_name(&t, c, nm, sizeof nm),
                         c->present ? c->status : "no samples");
            continue;
        }
        record_t *r = &s->rec[s->n];
        if (take(r, &t, i, REC_AX, o->force, NULL, err, errlen) != 0) { record_free(r); goto out; }
        r->axes = 1;
        fill_test(r, &t, c);
        apply(r, o);
        s->n++;
    }
    rc = 0;
out:
    free(pick);
    rec_test_free(&t);
    if (rc) rec_set_free(s);
    return rc;
}

void rec_set_free(rec_set_t *s)
{
    for (int i = 0; s->rec && i < s->n; i++) record_free(&s->rec[i]);
    free(s->rec);
    memset(s, 0, sizeof *s);
}

void record_free(record_t *r)
{
    for (int c = 0; c < REC_CHANNELS; c++) free(r->ch[c]);
    free(r->flags);
    memset(r, 0, sizeof *r);
}

size_t record_index(const record_t *r, double t_s)
{
    if (r->n == 0 || r->dt_s <= 0) return 0;
    double k = ceil((t_s - r->t0_s) / r->dt_s - 1e-9);
    if (k <= 0) return 0;
    if (k >= (double)r->n) return r->n;
    return (size_t)k;
}

/* ---- the set-up in words ------------------------------------------------- */

const char *rec_test_name(int test)
{
    static const char *name[] = {"unknown", "barrier", "vehicle", "other"};
    return test >= 0 && test <= REC_TEST_OTHER ? name[test] : "unknown";
}

const char *rec_barrier_name(int barrier)
{
    static const char *name[] = {"unknown", "rigid", "loadcell", "deformable"};
    return barrier >= 0 && barrier <= REC_BARRIER_DEFORMABLE ? name[barrier] : "unknown";
}

const char *record_setup_text(const record_t *r, char *buf, size_t n)
{
    const rec_setup_t *s = &r->setup;
    static const char *barrier[] = {"a barrier", "a rigid barrier", "a rigid load-cell barrier", "a deformable barrier"};
    char what[160];
    if (s->test == REC_TEST_BARRIER)
        snprintf(what, sizeof what, "vehicle into %s", barrier[s->barrier >= 0 && s->barrier <= 3 ? s->barrier : 0]);
    else if (s->test == REC_TEST_VEHICLE && s->other_kg > 0)
        snprintf(what, sizeof what, "vehicle to vehicle (the other %.6g kg at %.6g km/h)", s->other_kg, s->other_kmh);
    else if (s->test == REC_TEST_VEHICLE)
        snprintf(what, sizeof what, "vehicle to vehicle (the other's mass unknown)");
    else if (s->test == REC_TEST_OTHER)
        snprintf(what, sizeof what, "neither into a barrier nor vehicle to vehicle");
    else
        snprintf(what, sizeof what, "test type unknown");
    char m[32] = "mass unknown", v[32] = "speed unknown";
    if (r->mass_kg > 0) snprintf(m, sizeof m, "%.6g kg", r->mass_kg);
    if (r->v0_kmh > 0) snprintf(v, sizeof v, "%.6g km/h", r->v0_kmh);
    snprintf(buf, n, "%s; %s%s, %s%s%s%s%s", what, m, s->given & REC_GIVEN_MASS ? " (given)" : "", v,
             s->given & REC_GIVEN_V0 ? " (given)" : "", s->given & (REC_GIVEN_TEST | REC_GIVEN_BARRIER) ? "; set-up given" : "",
             *s->text ? "; header: " : "", s->text);
    return buf;
}
