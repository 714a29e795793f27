/* record_mme.c - ISO-MME (ISO/TS 13499): a test folder or its .mme file, as a
 * test index (record_io.h).
 *
 * Layout: TEST/TEST.mme, TEST/Channel/TEST.chn, TEST/Channel/TEST.001 ...
 * Header lines are `key :value`, split at the first colon (blanks or tabs
 * pad the key; NOVALUE or an empty value = not given). The .chn lists
 * `Name of channel NNN :CODE / description`; a channel code has 16
 * characters: test object (1), position (1), main location (4), three fine
 * locations (2 each), physical dimension (2), direction (1), filter class (1).
 * A channel file's header ends at the first line without a colon; its
 * samples follow, one per line, `NOVALUE` for a missing one. The time axis is
 * implicit (`Time of first sample` + i * `Sampling interval`) or explicit
 * (`Reference channel :explicit`, `Reference channel name :CODE` of a time
 * channel holding every sample's time). The .mme gives `Mass test object N`
 * (kg), `Velocity test object N` (m/s unless a unit follows: km/h, mph) and
 * the test's type in words (io/README.md).
 */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "io/limits.h"
#include "io/record_io.h"

/* Main locations of a human body or a dummy (ISO/TS 13499 RED B): a channel
 * there is an occupant's, never the vehicle structure. */
static const char *const body[] = {
    "ACHI", "ACRO", "FIBU", "LLEG", "RADI", "SCAP", "SKUL", "ULEG", "ULNA", "BRAI", "HUMS", "HEAD", "CESP", "NECK",
    "SHLD", "CLAV", "UPAR", "ELBJ", "FOAR", "WRIS", "SHRI", "TRRI", "RIBS", "CHRI", "TRSP", "SPIN", "THSP", "BAPL",
    "MUSU", "CHST", "STRN", "CHBA", "ABRI", "ABSP", "ABDO", "LUSP", "PELV", "ACTB", "HPNT", "ILUM", "ILAC", "PUBC",
    "CROB", "SACR", "FEAC", "FEMR", "KNEE", "CLEV", "KNSL", "TIRA", "TIBI", "ANKL", "FOOT", "HEEL", "TOES", "DAMP",
    "OCCU", "SUMA",
};

typedef struct {
    char dir[1024], chdir[1100], stem[256], mme[1400];
    int depth;                 /* explicit time channels being read (no chains) */
} mme_t;

/* Split a header line into key and value; 0, or -1 when there is no colon. */
static int key_value(char *line, char **key, char **val)
{
    char *c = strchr(line, ':');
    if (!c) return -1;
    *c = 0;
    *key = rec_trim(line);
    *val = rec_trim(c + 1);
    return 0;
}

static int given(const char *v)
{
    return *v && !rec_same(v, "NOVALUE");
}

static int contains(const char *hay, const char *needle)
{
    size_t n = strlen(needle);
    for (; *hay; hay++)
        if (!strncasecmp(hay, needle, n)) return 1;
    return 0;
}

static int is_dir(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && S_ISDIR(st.st_mode);
}

static int is_file(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && !S_ISDIR(st.st_mode);
}

/* The single file in dir whose name ends with `ext` (case-insensitive). */
static int find_one(const char *dir, const char *ext, char *out, size_t n, char *err, size_t errlen)
{
    DIR *d = opendir(dir);
    if (!d) return rec_fail(err, errlen, dir, 0, "cannot open folder");
    struct dirent *e;
    int found = 0;
    size_t k = strlen(ext);
    while ((e = readdir(d))) {
        size_t m = strlen(e->d_name);
        if (m > k && rec_same(e->d_name + m - k, ext)) {
            if (found++) break;
            snprintf(out, n, "%s/%s", dir, e->d_name);
        }
    }
    closedir(d);
    if (found == 1) return 0;
    return rec_fail(err, errlen, dir, 0, found ? "more than one %s file" : "no %s file: not an ISO-MME test folder", ext);
}

/* ---- the .mme: masses, speeds, the test's type -------------------------- */

/* "Mass test object 2" -> 2, or 0 when key is not `prefix N` (or `prefix N lon.`). */
static int object_key(const char *key, const char *prefix)
{
    size_t n = strlen(prefix);
    if (strncasecmp(key, prefix, n) || !isdigit((unsigned char)key[n])) return 0;
    if (key[n + 1] && strncasecmp(key + n + 1, " lon", 4)) return 0;   /* "Velocity test object 1 lon." */
    return key[n] - '0';
}

static int quantity_of(rec_test_t *t, char *val, int speed, double *out, long line, char *err, size_t errlen)
{
    char *unit;
    double v;
    if (rec_number_unit(val, &v, &unit) != 0)
        return rec_fail(err, errlen, t->path, line, "`%s` is not a number", val);
    if (!speed) {
        if (*unit && !rec_same(unit, "kg")) return rec_fail(err, errlen, t->path, line, "mass unit `%s`, want kg", unit);
        *out = v;
        return 0;
    }
    int q;
    double f = 1;
    if (*unit && (rec_unit(unit, &q, &f) != 0 || q != REC_Q_VELOCITY))
        return rec_fail(err, errlen, t->path, line, "speed unit `%s`, want m/s, km/h or mph", unit);
    *out = fabs(v) * f * 3.6;   /* a velocity's sign is its direction */
    return 0;
}

static int read_mme(rec_test_t *t, mme_t *m, char *err, size_t errlen)
{
    rec_text_t *x = rec_text_new(m->mme, err, errlen);
    if (!x) return -1;
    char words[512] = "", name2[96] = "";
    int rc = -1, got, objects = 0;
    const unsigned g = t->setup.given;
    while ((got = rec_next(x, err, errlen)) == 1) {
        char *k, *v;
        if (key_value(x->buf, &k, &v) != 0 || !given(v)) continue;
        int o;
        char why[160], field[64];
        double d;
        snprintf(field, sizeof field, "%.40s", k);
        if ((o = object_key(k, "Mass test object "))) {
            if (quantity_of(t, v, 0, &d, x->line, err, errlen)) goto out;
            if (d < 0 && !(g & REC_GIVEN_MASS)) { rec_fail(err, errlen, t->path, x->line, "%s = %g kg: a mass is not negative", field, d); goto out; }
            if (d != 0 && lim_check(LIM_MASS, d, field, why, sizeof why) != 0) {
                if (!(g & (REC_GIVEN_MASS | REC_GIVEN_OTHER))) { rec_fail(err, errlen, t->path, x->line, "%s", why); goto out; }
                rec_warn(t->warn, sizeof t->warn, "%s:%ld: %s: ignored", t->path, x->line, why);
                d = 0;
            }
            t->mass_kg[o] = d > 0 ? d : 0;
        } else if ((o = object_key(k, "Velocity test object "))) {
            if (quantity_of(t, v, 1, &d, x->line, err, errlen)) goto out;
            if (d != 0 && lim_check(LIM_SPEED, d, field, why, sizeof why) != 0) {
                if (!(g & REC_GIVEN_V0)) { rec_fail(err, errlen, t->path, x->line, "%s", why); goto out; }
                rec_warn(t->warn, sizeof t->warn, "%s:%ld: %s: ignored", t->path, x->line, why);
                d = 0;
            }
            t->v_kmh[o] = d;
        } else if (rec_same(k, "Number of test objects")) {
            if (rec_number(v, &d) == 0 && d >= 1 && d <= REC_MAX_OBJECT) objects = (int)d;
        } else if (rec_same(k, "Type of the test") || rec_same(k, "Subtype of the test") || rec_same(k, "Test type")) {
            rec_warn(words, sizeof words, "%s", v);
        } else if (object_key(k, "Name of test object ") == 2 || object_key(k, "Type of test object ") == 2) {
            rec_warn(name2, sizeof name2, "%s", v);
        } else if (rec_same(k, "Title")) {
            rec_copy(t->title, sizeof t->title, v);
        }
    }
    if (got < 0) goto out;
    /* the test's type from its words: a second vehicle (a moving barrier is one) or a barrier */
    rec_setup_t *s = &t->setup;
    int barrier_word = contains(words, "barrier") || contains(words, "wall") || contains(words, "ODB") ||
                       contains(words, "MPDB") || contains(words, "FWRB") || contains(words, "FWDB") ||
                       contains(words, "LCW");
    if (objects >= 2 && *name2 && (!contains(name2, "barrier") || contains(name2, "mobile") || contains(name2, "moving")))
        s->test = REC_TEST_VEHICLE;
    else if (contains(words, "vehicle to vehicle") || contains(words, "car to car") || contains(words, "C2C") ||
             contains(words, "vehicle into vehicle"))
        s->test = REC_TEST_VEHICLE;
    else if (barrier_word)
        s->test = REC_TEST_BARRIER;
    else if (*words)
        s->test = contains(words, "pole") || contains(words, "sled") ? REC_TEST_OTHER : REC_TEST_UNKNOWN;
    if (contains(words, "deformable") || contains(words, "ODB") || contains(words, "MPDB") || contains(words, "FWDB") ||
        contains(words, "honeycomb"))
        s->barrier = REC_BARRIER_DEFORMABLE;
    else if (contains(words, "load cell") || contains(words, "loadcell") || contains(words, "LCW") ||
             contains(words, "LCB"))
        s->barrier = REC_BARRIER_LOADCELL;
    else if (contains(words, "rigid") || contains(words, "FWRB"))
        s->barrier = REC_BARRIER_RIGID;
    snprintf(s->text, sizeof s->text, "%.70s%s%.40s", words, *name2 ? "; test object 2: " : "", name2);
    t->closing_kmh = t->v_kmh[1];
    rc = 0;
out:
    rec_text_free(x);
    return rc;
}

/* ---- the .chn: the channel list ------------------------------------------ */

static int is_body(const char *loc)
{
    for (size_t i = 0; i < sizeof body / sizeof *body; i++)
        if (!strncasecmp(loc, body[i], 4)) return 1;
    return 0;
}

/* What a 16-character code says of its channel. */
static void classify(rec_chan_t *c)
{
    const char *k = c->code;
    if (strlen(k) < 16) return;
    c->object = k[0] >= '1' && k[0] <= '9' ? k[0] - '0' : 0;
    if (is_body(k + 2)) c->seat = isdigit((unsigned char)k[1]) && k[1] != '0' ? k[1] - '0' : 1;
    static const struct { const char *dim; int q; } dims[] = {
        {"AC", REC_Q_ACCEL}, {"FO", REC_Q_FORCE}, {"MO", REC_Q_MOMENT}, {"DS", REC_Q_LENGTH}, {"DC", REC_Q_LENGTH},
        {"VE", REC_Q_VELOCITY}, {"VA", REC_Q_VELOCITY}, {"AV", REC_Q_ANGVEL}, {"TI", REC_Q_TIME},
    };
    for (size_t i = 0; i < sizeof dims / sizeof *dims; i++)
        if (!strncasecmp(k + 12, dims[i].dim, 2)) c->quantity = dims[i].q;
    char d = (char)toupper((unsigned char)k[14]);
    c->axis = d == 'X' || d == '1' ? 'X' : d == 'Y' || d == '2' ? 'Y' : d == 'Z' || d == '3' ? 'Z' : '?';
    c->vehicle_x = c->object >= 1 && !c->seat && c->axis == 'X';
    snprintf(c->place, sizeof c->place, "%.14s?%c", k, k[15]);
}

static void channel_path(const mme_t *m, int number, char *out, size_t n)
{
    snprintf(out, n, "%s/%s.%03d", m->chdir, m->stem, number);
}

static int read_chn(rec_test_t *t, mme_t *m, const char *path, char *err, size_t errlen)
{
    rec_text_t *x = rec_text_new(path, err, errlen);
    if (!x) return -1;
    int rc = -1, got, declared = -1;
    while ((got = rec_next(x, err, errlen)) == 1) {
        char *k, *v;
        if (key_value(x->buf, &k, &v) != 0) continue;
        if (rec_same(k, "Number of channels")) {
            double d;
            if (rec_number(v, &d) != 0 || d < 1 || d > REC_MAX_CHANNELS || d != floor(d)) {
                rec_fail(err, errlen, path, x->line, "Number of channels `%s` is not 1..%d", v, REC_MAX_CHANNELS);
                goto out;
            }
            declared = (int)d;
        } else if (!strncasecmp(k, "Name of channel", 15)) {
            double d;
            if (rec_number(k + 15, &d) != 0 || d < 1 || d > REC_MAX_CHANNELS || d != floor(d)) {
                rec_fail(err, errlen, path, x->line, "channel number `%s` out of range", k + 15);
                goto out;
            }
            rec_chan_t *c = rec_test_add(t, x->line, err, errlen);
            if (!c) goto out;
            c->number = (int)d;
            char *slash = strchr(v, '/');
            if (slash) {
                *slash = 0;
                rec_copy(c->what, sizeof c->what, rec_trim(slash + 1));
            }
            rec_copy(c->code, sizeof c->code, rec_trim(v));
            classify(c);
            char cpath[1500];
            channel_path(m, c->number, cpath, sizeof cpath);
            c->present = is_file(cpath);
        }
    }
    if (got < 0) goto out;
    if (declared < 0) { rec_fail(err, errlen, path, x->line, "no `Number of channels`"); goto out; }
    for (int i = 0; i < t->n; i++)
        if (t->chan[i].number > declared) {
            rec_fail(err, errlen, path, x->line, "lists channel %d of %d", t->chan[i].number, declared);
            goto out;
        }
    rc = 0;
out:
    rec_text_free(x);
    return rc;
}

/* ---- a channel file ---------------------------------------------------------- */

static int read_channel(rec_test_t *t, int i, rec_samples_t *s, char *err, size_t errlen);

/* The explicit time axis: channel `code`'s samples, at a fixed interval. */
static int explicit_time(rec_test_t *t, const char *code, const char *path, long line, rec_samples_t *s,
                         char *err, size_t errlen)
{
    mme_t *m = t->fmt;
    int j = -1;
    for (int i = 0; i < t->n && j < 0; i++)
        if (rec_same(t->chan[i].code, code)) j = i;
    if (j < 0) return rec_fail(err, errlen, path, line, "reference channel `%s` is not in the channel list", code);
    if (m->depth) return rec_fail(err, errlen, path, line, "reference channel `%s` has an explicit time axis itself", code);
    rec_samples_t tm = {0};
    m->depth++;
    int rc = read_channel(t, j, &tm, err, errlen);
    m->depth--;
    if (rc) return -1;
    char tpath[1500];
    channel_path(m, t->chan[j].number, tpath, sizeof tpath);
    if (t->chan[j].quantity != REC_Q_TIME || tm.missing || tm.n != s->n) {
        rc = rec_fail(err, errlen, tpath, 0, "time channel `%s`: %zu samples in %s%s, want %zu times in s", code, tm.n,
                      t->chan[j].unit, tm.missing ? " with NOVALUE" : "", s->n);
    } else {
        double dt = (tm.v[tm.n - 1] - tm.v[0]) / (double)(tm.n - 1);
        for (size_t k = 0; k < tm.n && !rc; k++)
            if (!(dt > 0) || fabs(tm.v[k] - (tm.v[0] + (double)k * dt)) > 0.1 * dt)
                rc = rec_fail(err, errlen, tpath, 0, "time channel `%s`: sample %zu at %.9g s is off the fixed interval "
                              "%.9g s (irregular time step)", code, k + 1, tm.v[k], dt);
        s->t0_s = tm.v[0];
        s->dt_s = dt;
    }
    rec_samples_free(&tm);
    return rc;
}

static int read_channel(rec_test_t *t, int i, rec_samples_t *s, char *err, size_t errlen)
{
    mme_t *m = t->fmt;
    rec_chan_t *c = &t->chan[i];
    char path[1500], ref[32] = "", why[160];
    channel_path(m, c->number, path, sizeof path);
    rec_text_t *x = rec_text_new(path, err, errlen);
    if (!x) return -1;
    int rc = -1, got, data = 0, have_dt = 0, have_t0 = 0, is_explicit = 0;
    double n_decl = -1, factor = 0, sign = strlen(c->code) >= 16 && strchr("123", c->code[14]) ? -1 : 1;
    long unit_line = 0, time_line = 0;
    char comment[96] = "", status[64] = "";
    size_t cap = 0;
    while ((got = rec_next(x, err, errlen)) == 1) {
        char *line = x->buf, *k, *v;
        if (!data && key_value(line, &k, &v) == 0) {
            double d = 0;
            int num = rec_number(v, &d) == 0;
            if (rec_same(k, "Sampling interval") && given(v)) {
                if (!num || !(d > 0)) { rec_fail(err, errlen, path, x->line, "Sampling interval `%s` is not a positive number (s)", v); goto out; }
                if (lim_check(LIM_RATE, 1 / d, "1/Sampling interval", why, sizeof why)) { rec_fail(err, errlen, path, x->line, "%s", why); goto out; }
                s->dt_s = d; have_dt = 1;
            } else if (rec_same(k, "Time of first sample") && given(v)) {
                if (!num) { rec_fail(err, errlen, path, x->line, "Time of first sample `%s` is not a number (s)", v); goto out; }
                s->t0_s = d; have_t0 = 1;
            } else if (rec_same(k, "Number of samples")) {
                if (!num || d < REC_MIN_SAMPLES || d > REC_MAX_SAMPLES || d != floor(d)) {
                    rec_fail(err, errlen, path, x->line, "Number of samples `%s`: need an integer %d..%u", v, REC_MIN_SAMPLES, REC_MAX_SAMPLES);
                    goto out;
                }
                n_decl = d;
            } else if (rec_same(k, "Unit")) {
                int q;
                unit_line = x->line;
                if (rec_unit(v, &q, &factor) == 0) {
                    c->quantity = q;
                    rec_copy(c->unit, sizeof c->unit, rec_unit_of(q));
                } else if (c->quantity == REC_Q_ACCEL || !given(v)) {
                    rec_fail(err, errlen, path, x->line, "unknown %s unit `%s`", c->quantity == REC_Q_ACCEL ? "acceleration" : "", v);
                    goto out;
                } else {
                    c->quantity = REC_Q_OTHER;
                    factor = 1;
                    rec_copy(c->unit, sizeof c->unit, v);
                }
            } else if (rec_same(k, "Reference channel") || rec_same(k, "Time axis") || rec_same(k, "Time axis type")) {
                is_explicit = rec_same(v, "explicit");
                if (!is_explicit && given(v) && !rec_same(v, "implicit")) {
                    rec_fail(err, errlen, path, x->line, "time axis `%s`: want implicit or explicit", v);
                    goto out;
                }
                time_line = x->line;
            } else if (rec_same(k, "Reference channel name") && given(v)) {
                rec_copy(ref, sizeof ref, v);
            } else if (rec_same(k, "Data status") && given(v)) {
                rec_copy(status, sizeof status, v);
            } else if (rec_same(k, "Comments") && given(v)) {
                rec_warn(comment, sizeof comment, "%s", v);
            } else if (rec_same(k, "Name of the channel") && given(v) && !*c->what) {
                rec_copy(c->what, sizeof c->what, v);
            }
            continue;
        }
        char *sv = rec_trim(line);
        if (!*sv) continue;
        if (!data) {
            if (!unit_line) { rec_fail(err, errlen, path, x->line, "header has no `Unit`"); goto out; }
            if (n_decl < 0) { rec_fail(err, errlen, path, x->line, "header has no `Number of samples`"); goto out; }
            if (!is_explicit && !have_dt && !m->depth) {   /* a time channel read for its values needs no axis */
                rec_fail(err, errlen, path, x->line, "header has no `Sampling interval` (nor an explicit time channel)");
                goto out;
            }
            data = 1;
        }
        double a;
        int missing = rec_same(sv, "NOVALUE");
        if (!missing && rec_number(sv, &a) != 0) { rec_fail(err, errlen, path, x->line, "sample `%s` is not a finite number", sv); goto out; }
        if ((double)s->n == n_decl) { rec_fail(err, errlen, path, x->line, "more samples than Number of samples = %.0f", n_decl); goto out; }
        if (rec_samples_push(s, missing ? 0 : sign * a * factor, missing, &cap) != 0) {
            rec_fail(err, errlen, path, x->line, "out of memory");
            goto out;
        }
    }
    if (got < 0) goto out;
    if (!data) { rec_fail(err, errlen, path, x->line, "no samples after the header"); goto out; }
    if ((double)s->n != n_decl) { rec_fail(err, errlen, path, x->line, "%zu samples, Number of samples says %.0f", s->n, n_decl); goto out; }
    if (*status && strncasecmp(status, "ok", 2)) {
        c->failed = !contains(status, "question") && !contains(status, "doubt");
        snprintf(c->status, sizeof c->status, "Data status %.24s%s%.56s", status, *comment ? ": " : "", comment);
        double until = rec_valid_until(comment);
        if (!isfinite(until)) until = rec_valid_until(status);
        if (c->failed) c->valid_to_s = until;
    }
    if (is_explicit) {
        if (!*ref) { rec_fail(err, errlen, path, time_line, "explicit time axis without `Reference channel name`"); goto out; }
        if (explicit_time(t, ref, path, time_line, s, err, errlen)) goto out;
    } else if (!have_t0 && !m->depth) {
        s->t0_s = 0;
        rec_warn(t->warn, sizeof t->warn, "%s: no `Time of first sample`: taken as 0", path);
    }
    rc = 0;
out:
    rec_text_free(x);
    if (rc) rec_samples_free(s);
    return rc;
}

static void release(rec_test_t *t)
{
    free(t->fmt);
    t->fmt = NULL;
}

int rec_mme_open(rec_test_t *t, const char *path, char *err, size_t errlen)
{
    mme_t *m = calloc(1, sizeof *m);
    if (!m) return rec_fail(err, errlen, path, 0, "out of memory");
    t->fmt = m;
    t->release = release;
    t->samples = read_channel;
    t->word = "channel";
    t->selectors = "a channel code or a glob on it such as 10SECM*ACX?";
    if (is_dir(path)) {
        rec_copy(m->dir, sizeof m->dir, path);
        if (find_one(m->dir, ".mme", m->mme, sizeof m->mme, err, errlen) != 0) return -1;
    } else {
        rec_copy(m->mme, sizeof m->mme, path);
        const char *sl = strrchr(path, '/');
        snprintf(m->dir, sizeof m->dir, "%.*s", sl ? (int)(sl - path) : 1, sl ? path : ".");
    }
    t->path = m->mme;
    const char *base = strrchr(m->mme, '/');
    base = base ? base + 1 : m->mme;
    snprintf(m->stem, sizeof m->stem, "%.*s", (int)(strlen(base) - 4), base);
    static const char *names[] = {"Channel", "CHANNEL", "channel"};
    char chn[1500] = "";
    for (int i = 0; i < 3 && !*chn; i++) {
        snprintf(m->chdir, sizeof m->chdir, "%s/%s", m->dir, names[i]);
        if (!is_dir(m->chdir)) continue;
        snprintf(chn, sizeof chn, "%s/%s.chn", m->chdir, m->stem);
        if (!is_file(chn)) snprintf(chn, sizeof chn, "%s/%s.CHN", m->chdir, m->stem);
        if (!is_file(chn) && find_one(m->chdir, ".chn", chn, sizeof chn, err, errlen) != 0) *chn = 0;
    }
    if (!*chn) return rec_fail(err, errlen, m->mme, 0, "no channel list %s/Channel/%s.chn", m->dir, m->stem);
    if (err && errlen) err[0] = 0;
    rec_copy(t->title, sizeof t->title, m->stem);
    if (read_mme(t, m, err, errlen) != 0 || read_chn(t, m, chn, err, errlen) != 0) return -1;
    if (t->n == 0) return rec_fail(err, errlen, chn, 0, "lists no channel");
    return 0;
}
