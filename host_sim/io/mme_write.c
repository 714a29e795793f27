/* mme_write.c - an ISO-MME test folder (mme_write.h). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include "cs_real.h"
#include "io/mme_write.h"
#include "io/out.h"

char mme_filter_letter(int cfc)
{
    switch (cfc) {
    case 0: return '0';
    case 1000: return 'A';
    case 600: return 'B';
    case 180: return 'C';
    case 60: return 'D';
    default: return 'S';
    }
}

/* "Key                         :value" (ISO/TS 13499: the key padded to 28). */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static void kv(FILE *f, const char *key, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(f, "%-28s:", key);
    vfprintf(f, fmt, ap);
    fputc('\n', f);
    va_end(ap);
}

static void kv_num(FILE *f, const char *key, double v)
{
    if (isfinite(v)) kv(f, key, "%.17g", v);   /* read back as the same double */
    else kv(f, key, "NOVALUE");
}

static void write_test(FILE *f, const mme_test_t *t)
{
    kv(f, "Data format edition number", "1.6");
    kv(f, "Laboratory name", "NOVALUE");
    kv(f, "Laboratory test ref. number", "%s", t->test);
    kv(f, "Customer test ref. number", "NOVALUE");
    kv(f, "Title", "%s", t->title && *t->title ? t->title : "NOVALUE");
    kv(f, "Comments", "written by crashsim");
    kv(f, "Number of test objects", "1");
    kv(f, "Name of test object 1", "vehicle");
    kv_num(f, "Velocity test object 1", t->v0_kmh > 0 ? t->v0_kmh / CS_KMH_PER_MS : NAN);
    kv_num(f, "Mass test object 1", t->mass_kg > 0 ? t->mass_kg : NAN);
}

static void write_list(FILE *f, const mme_test_t *t)
{
    kv(f, "Instrumentation standard", "SAE J211");
    kv(f, "Number of channels", "%d", t->nch);
    for (int k = 0; k < t->nch; k++) {
        char key[32];
        snprintf(key, sizeof key, "Name of channel %03d", k + 1);
        kv(f, key, "%s / %s", t->ch[k].code, t->ch[k].name);
    }
}

static void write_channel(FILE *f, const mme_test_t *t, const mme_channel_t *c)
{
    size_t imax = 0, imin = 0;
    for (size_t i = 1; i < t->n; i++) {
        if (c->y[i] > c->y[imax]) imax = i;
        if (c->y[i] < c->y[imin]) imin = i;
    }
    kv(f, "Name of the channel", "%s", c->name);
    kv(f, "Laboratory channel code", "%s", c->code);
    kv(f, "Customer channel code", "NOVALUE");
    kv(f, "Channel code", "%s", c->code);
    kv(f, "Unit", "%s", c->unit);
    kv(f, "Reference system", "local");
    kv(f, "Reference channel", "implicit");
    kv(f, "Data source", c->cfc ? "calculation" : "transducer");
    kv(f, "Test object number", "1");
    kv(f, "Direction", "%c", c->code[14]);
    kv(f, "Dimension", "%.2s", c->code + 12);
    if (c->cfc) kv(f, "Channel frequency class", "%d", c->cfc);
    else kv(f, "Channel frequency class", "NOVALUE");
    kv_num(f, "Sampling interval", t->dt_s);
    kv_num(f, "Time of first sample", t->t0_s);
    kv(f, "Number of samples", "%zu", t->n);
    kv(f, "First global maximum value", "%.9g", c->y[imax]);
    kv(f, "Time of maximum value", "%.9g", t->t0_s + (double)imax * t->dt_s);
    kv(f, "First global minimum value", "%.9g", c->y[imin]);
    kv(f, "Time of minimum value", "%.9g", t->t0_s + (double)imin * t->dt_s);
    for (size_t i = 0; i < t->n; i++) fprintf(f, "%.9g\n", c->y[i]);
}

/* Write one file of the folder with fill(). */
static int file(const char *path, void (*fill)(FILE *, const mme_test_t *, const mme_channel_t *),
                const mme_test_t *t, const mme_channel_t *c, char *err, size_t errlen)
{
    out_t o;
    if (out_open(&o, path, err, errlen)) return -1;
    fill(o.f, t, c);
    return out_close(&o, err, errlen);
}

static void fill_test(FILE *f, const mme_test_t *t, const mme_channel_t *c) { (void)c; write_test(f, t); }
static void fill_list(FILE *f, const mme_test_t *t, const mme_channel_t *c) { (void)c; write_list(f, t); }

int mme_write(const char *dir, const mme_test_t *t, char *err, size_t errlen)
{
    char path[4096];
    if (t->nch < 1 || t->nch > 999 || t->n < 1) {
        snprintf(err, errlen, "%s: nothing to write (%d channels, %zu samples)", dir, t->nch, t->n);
        return -1;
    }
    for (int k = 0; k < t->nch; k++)
        if (strlen(t->ch[k].code) != 16) {
            snprintf(err, errlen, "%s: channel code '%s' is not 16 characters", dir, t->ch[k].code);
            return -1;
        }
    if (out_dir_make(dir, err, errlen)) return -1;
    snprintf(path, sizeof path, "%s/Channel", dir);
    if (out_dir_make(path, err, errlen)) return -1;
    for (int k = 0; k < t->nch; k++) {
        snprintf(path, sizeof path, "%s/Channel/%s.%03d", dir, t->test, k + 1);
        if (file(path, write_channel, t, &t->ch[k], err, errlen)) return -1;
    }
    snprintf(path, sizeof path, "%s/Channel/%s.chn", dir, t->test);
    if (file(path, fill_list, t, NULL, err, errlen)) return -1;
    snprintf(path, sizeof path, "%s/%s.mme", dir, t->test);   /* last: the folder reads as a test once it is whole */
    return file(path, fill_test, t, NULL, err, errlen);
}
