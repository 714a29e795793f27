/* test_mme_write - the ISO-MME writer (io/mme_write.h) in a round trip:
 * the shipped NHTSA 10146 record read, filtered at CFC 180, written as an
 * ISO-MME folder and read back by our reader (io/record_mme.c) keeps every
 * sample to the printed precision (the value read is strtod of its %.9g
 * text, bit for bit), the time base, the mass and the impact speed; the
 * filter class letter and the field names other readers (pyisomme) look
 * for are in the files; a bad channel code and a missing parent are refused
 * with nothing written. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "check.h"
#include "io/mme_write.h"
#include "io/record.h"
#include "standards/j211.h"

static char text[1 << 20];


/* The value in the line "KEY<pad>:VALUE" of s, or "" */
static const char *field(const char *s, const char *key, char *out, size_t n)
{
    out[0] = 0;
    for (const char *p = s; (p = strstr(p, key)); p++) {
        if (p != s && p[-1] != '\n') continue;
        const char *c = strchr(p, ':'), *e = strchr(p, '\n');
        if (!c || (e && c > e)) continue;
        snprintf(out, n, "%.*s", (int)((e ? e : c + strlen(c)) - c - 1), c + 1);
        return out;
    }
    return out;
}

/* The shipped NHTSA 10146 record filtered at CFC 180 and written as the
 * ISO-MME folder out (dir/T10146), once. */
static char dir[] = "build/tests/host/test_mme.XXXXXX", out[1100];
typedef struct {
    record_t r;
    double *y;            /* the filtered channel written */
    mme_channel_t c;
    mme_test_t t;
} written_t;

static written_t *written(void)
{
    static written_t w;
    static int made;
    char err[1024];
    if (made) return &w;
    made = 1;
    record_t *r = &w.r;
    CHECK(record_read(r, "tests/data/nhtsa-10146/v10146.EV5", err, sizeof err) == 0, "read the NHTSA record: %s", err);
    w.y = malloc(r->n * sizeof *w.y);
    CHECK(w.y && j211_filter(w.y, r->ch[REC_AX], r->n, 1.0 / r->dt_s, 180, J211_SAE) == 0, "CFC 180");
    CHECK(mkdtemp(dir) != NULL, "temporary directory");
    snprintf(out, sizeof out, "%s/T10146", dir);
    w.c = (mme_channel_t){"10VEHC000000ACXC", "vehicle acceleration X, CFC 180", "g", w.y, 180};
    w.t = (mme_test_t){"T10146", "NHTSA 10146, CFC 180", r->mass_kg, r->v0_kmh, r->n, r->dt_s, r->t0_s, &w.c, 1};
    CHECK(mme_write(out, &w.t, err, sizeof err) == 0, "mme_write: %s", err);
    return &w;
}

/* Read back by our reader: every sample equals strtod of its %.9g text, and
 * the time base, mass and speed are the record's. */
static void read_back_keeps_every_sample_as_printed(void)
{
    const written_t *w = written();
    const record_t *r = &w->r;
    const double *y = w->y;
    char err[1024];
    record_t back;
    CHECK(record_read(&back, out, err, sizeof err) == 0, "read the folder back: %s", err);
    CHECK(back.n == r->n, "samples %zu, wrote %zu", back.n, r->n);
    CHECK(back.dt_s == r->dt_s && back.t0_s == r->t0_s, "time base bit-identical (dt %.17g, t0 %.17g)", back.dt_s,
          back.t0_s);
    CHECK(back.mass_kg == r->mass_kg, "mass %.17g kg", back.mass_kg);
    CHECK(fabs(back.v0_kmh - r->v0_kmh) <= 1e-12 * r->v0_kmh, "speed %.17g km/h (m/s in the file)", back.v0_kmh);
    size_t same = 0;
    double worst = 0;
    for (size_t i = 0; i < r->n && i < back.n; i++) {
        char s[40];
        snprintf(s, sizeof s, "%.9g", y[i]);
        same += back.ch[REC_AX][i] == strtod(s, NULL);
        worst = fmax(worst, fabs(back.ch[REC_AX][i] - y[i]) / fmax(fabs(y[i]), 1e-300));
    }
    CHECK(same == r->n, "%zu of %zu samples equal their printed value", same, r->n);
    CHECK(worst <= 5e-9, "relative difference to the filtered double at most %.3g", worst);
    record_free(&back);
}

/* The files carry the field names other readers (pyisomme) look for, keys
 * padded to 28 characters, with the values written. */
static void files_carry_the_fields_other_readers_use(void)
{
    written();
    char path[1200], v[256];
    snprintf(path, sizeof path, "%s/Channel/T10146.001", out);
    const char *s = check_read_file(path, text, sizeof text);
    CHECK(!strcmp(field(s, "Channel code", v, sizeof v), "10VEHC000000ACXC"), "Channel code %s (class C last)", v);
    CHECK(!strcmp(field(s, "Channel frequency class", v, sizeof v), "180"), "Channel frequency class %s", v);
    CHECK(!strcmp(field(s, "Unit", v, sizeof v), "g"), "Unit %s", v);
    CHECK(!strcmp(field(s, "Reference channel", v, sizeof v), "implicit"), "Reference channel %s", v);
    CHECK(!strcmp(field(s, "Number of samples", v, sizeof v), "3500"), "Number of samples %s", v);
    CHECK(*field(s, "Sampling interval", v, sizeof v) && *field(s, "Time of first sample", v, sizeof v),
          "Sampling interval and Time of first sample");
    CHECK(strstr(s, "Name of the channel         :") == s, "keys padded to 28 characters");
    snprintf(path, sizeof path, "%s/Channel/T10146.chn", out);
    s = check_read_file(path, text, sizeof text);
    CHECK(!strcmp(field(s, "Number of channels", v, sizeof v), "1"), "Number of channels %s", v);
    CHECK(strstr(field(s, "Name of channel 001", v, sizeof v), "10VEHC000000ACXC / ") == v, "Name of channel 001 %s",
          v);
    snprintf(path, sizeof path, "%s/T10146.mme", out);
    s = check_read_file(path, text, sizeof text);
    CHECK(!strcmp(field(s, "Mass test object 1", v, sizeof v), "1719"), "Mass test object 1 %s", v);
    CHECK(fabs(atof(field(s, "Velocity test object 1", v, sizeof v)) - 57.09 / 3.6) < 1e-12,
          "Velocity test object 1 %s m/s", v);
    CHECK(!strcmp(field(s, "Data format edition number", v, sizeof v), "1.6"), "edition %s", v);
}

/* The filter class letters of ISO/TS 13499: 0 A B C D S. */
static void filter_class_letters_are_iso_mme(void)
{
    CHECK(mme_filter_letter(0) == '0' && mme_filter_letter(1000) == 'A' && mme_filter_letter(600) == 'B' &&
              mme_filter_letter(180) == 'C' && mme_filter_letter(60) == 'D' && mme_filter_letter(30) == 'S',
          "filter class letters 0 A B C D S");
}

/* Refusals: a code not of 16 characters, a missing parent; nothing written. */
static void bad_code_and_missing_parent_refused(void)
{
    const written_t *w = written();
    char err[1024], path[1100];
    mme_channel_t bad = {"10VEHCACX", "x", "g", w->y, 0};
    mme_test_t tb = w->t;
    tb.ch = &bad;
    snprintf(path, sizeof path, "%s/bad", dir);
    CHECK(mme_write(path, &tb, err, sizeof err) != 0 && strstr(err, "16 characters"), "short code refused: %s", err);
    struct stat st;
    CHECK(stat(path, &st) != 0, "nothing written for it");
    snprintf(path, sizeof path, "%s/no/such", dir);
    CHECK(mme_write(path, &w->t, err, sizeof err) != 0 && strstr(err, "no/such"), "missing parent refused: %s", err);
}

/* The written folder and the record removed. */
static void clean_up(void)
{
    written_t *w = written();
    record_free(&w->r);
    free(w->y);
    char cmd[1300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    CHECK(system(cmd) == 0, "clean up");
}

int main(void)
{
    read_back_keeps_every_sample_as_printed();
    files_carry_the_fields_other_readers_use();
    filter_class_letters_are_iso_mme();
    bad_code_and_missing_parent_refused();
    clean_up();
    return check_done("test_mme_write");
}
