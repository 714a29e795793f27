/* record_text.c - the readers' text, number, unit and sample helpers (record_io.h). */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "cs_real.h"
#include "io/record_io.h"

int rec_fail(char *err, size_t errlen, const char *path, long line, const char *fmt, ...)
{
    if (!err || !errlen) return -1;
    int k = line > 0 ? snprintf(err, errlen, "%s:%ld: ", path, line) : snprintf(err, errlen, "%s: ", path);
    if (k < 0 || (size_t)k >= errlen) return -1;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err + k, errlen - (size_t)k, fmt, ap);
    va_end(ap);
    return -1;
}

void rec_warn(char *w, size_t n, const char *fmt, ...)
{
    size_t k = strlen(w);
    if (k && k + 2 < n) { strcpy(w + k, "; "); k += 2; }
    if (k + 1 >= n) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(w + k, n - k, fmt, ap);
    va_end(ap);
}

int rec_open(rec_text_t *t, const char *path, char *err, size_t errlen)
{
    t->path = strcmp(path, "-") ? path : "standard input";
    t->line = 0;
    t->pos = t->len = 0;
    t->eof = 0;
    t->f = strcmp(path, "-") ? fopen(path, "rb") : stdin;
    if (!t->f) return rec_fail(err, errlen, path, 0, "cannot open: %s", strerror(errno));
    return 0;
}

void rec_close(rec_text_t *t)
{
    if (t->f && t->f != stdin) fclose(t->f);
    t->f = NULL;
}

rec_text_t *rec_text_new(const char *path, char *err, size_t errlen)
{
    rec_text_t *t = malloc(sizeof *t);
    if (!t) { rec_fail(err, errlen, path, 0, "out of memory"); return NULL; }
    if (rec_open(t, path, err, errlen) != 0) { free(t); return NULL; }
    return t;
}

void rec_text_free(rec_text_t *t)
{
    if (!t) return;
    rec_close(t);
    free(t);
}

/* The next byte, or -1 at the end (-2 on a read error). */
static int next_byte(rec_text_t *t)
{
    if (t->pos == t->len) {
        if (t->eof) return -1;
        t->len = fread(t->in, 1, sizeof t->in, t->f);
        t->pos = 0;
        if (t->len < sizeof t->in) {
            t->eof = 1;
            if (ferror(t->f)) return -2;
        }
        if (t->len == 0) return -1;
    }
    return (unsigned char)t->in[t->pos++];
}

int rec_next(rec_text_t *t, char *err, size_t errlen)
{
    size_t n = 0;
    int c;
    for (;;) {
        size_t avail = t->len - t->pos, k = sizeof t->buf - 1 - n;   /* bytes that may still be stored */
        if (avail) {   /* the clean run in the read-ahead at once: up to a newline, a NUL or the room */
            const char *p = t->in + t->pos, *end;
            if (avail < k) k = avail;
            if ((end = memchr(p, '\n', k))) k = (size_t)(end - p);
            if ((end = memchr(p, 0, k))) k = (size_t)(end - p);
            memcpy(t->buf + n, p, k);
            n += k;
            t->pos += k;
        }
        c = next_byte(t);
        if (c < 0 || c == '\n') break;
        if (c == 0)
            return rec_fail(err, errlen, t->path, t->line + 1, "NUL byte at column %zu: not a text file", n + 1);
        if (n + 2 > sizeof t->buf)
            return rec_fail(err, errlen, t->path, t->line + 1, "line longer than %d bytes", REC_LINE_MAX - 2);
        t->buf[n++] = (char)c;
    }
    if (c == -2) return rec_fail(err, errlen, t->path, t->line + 1, "read error: %s", strerror(errno));
    if (c == -1 && n == 0) return 0;
    t->line++;
    t->buf[n] = 0;
    while (n && t->buf[n - 1] == '\r') t->buf[--n] = 0;
    if (t->line == 1 && !strncmp(t->buf, "\xEF\xBB\xBF", 3)) memmove(t->buf, t->buf + 3, n - 2);
    return 1;
}

char *rec_trim(char *s)
{
    while (*s == ' ' || *s == '\t') s++;
    size_t n = strlen(s);
    while (n && (s[n - 1] == ' ' || s[n - 1] == '\t')) s[--n] = 0;
    return s;
}

/* A plain decimal (sign, digits, a point; no exponent) of at most 15
 * significant digits, scaled by at most 10^-22: M / 10^k of two exact
 * doubles, one correctly rounded division, which is strtod's correctly
 * rounded result (Clinger's fast path), at a tenth of its cost. -1: leave
 * it to strtod. */
static int fast_decimal(const char *s, double *v, char **end)
{
    static const double ten[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
                                 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const char *p = s;
    int neg = *p == '-', digits = 0, scale = 0, any = 0, point = 0;
    unsigned long long m = 0;
    if (*p == '-' || *p == '+') p++;
    for (;; p++) {
        if (*p == '.' && !point) { point = 1; continue; }
        if (*p < '0' || *p > '9') break;
        if ((m || *p != '0') && ++digits > 15) return -1;
        m = m * 10 + (unsigned)(*p - '0');
        scale += point;
        any = 1;
    }
    if (!any || scale > 22 || *p == 'e' || *p == 'E' || *p == 'x' || *p == 'X') return -1;
    double x = (double)m / ten[scale];
    *v = neg ? -x : x;
    *end = (char *)p;
    return 0;
}

/* strtod with an underflow (a subnormal or zero result) taken as a number. */
static int to_double(const char *s, double *v, char **end)
{
    if (fast_decimal(s, v, end) == 0) return 0;
    errno = 0;
    double x = strtod(s, end);
    if (*end == s) return -1;
    if (errno == ERANGE && !(fabs(x) <= DBL_MIN)) return -1;   /* overflow */
    if (!isfinite(x)) return -1;                               /* "nan", "inf" */
    *v = x;
    return 0;
}

int rec_number(const char *s, double *v)
{
    while (*s == ' ' || *s == '\t') s++;
    char *end;
    double x;
    if (!*s || to_double(s, &x, &end) != 0) return -1;
    while (*end == ' ' || *end == '\t') end++;
    if (*end) return -1;
    *v = x;
    return 0;
}

int rec_number_unit(char *s, double *v, char **unit)
{
    s = rec_trim(s);
    char *end;
    if (!*s || to_double(s, v, &end) != 0) return -1;
    *unit = rec_trim(end);
    return 0;
}

int rec_same(const char *a, const char *b)
{
    for (; *a && *b; a++, b++)
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b)) return 0;
    return *a == *b;
}

int rec_glob(const char *p, const char *s)
{
    const char *star = NULL, *back = NULL;
    while (*s) {
        if (*p == '*') { star = p++; back = s; continue; }
        if (*p && (*p == '?' || tolower((unsigned char)*p) == tolower((unsigned char)*s))) { p++; s++; continue; }
        if (!star) return 0;
        p = star + 1;
        s = ++back;
    }
    while (*p == '*') p++;
    return *p == 0;
}

void rec_copy(char *dst, size_t n, const char *src)
{
    snprintf(dst, n, "%s", src);
}

typedef struct {
    const char *name;   /* without blanks, compared case-insensitively */
    int quantity;
    double factor;
} unit_t;

static const unit_t units[] = {
    {"g", REC_Q_ACCEL, 1}, {"g's", REC_Q_ACCEL, 1}, {"gs", REC_Q_ACCEL, 1}, {"g'", REC_Q_ACCEL, 1},
    {"m/s**2", REC_Q_ACCEL, 1 / CS_G}, {"m/s^2", REC_Q_ACCEL, 1 / CS_G}, {"m/s2", REC_Q_ACCEL, 1 / CS_G},
    {"m/(s*s)", REC_Q_ACCEL, 1 / CS_G}, {"m/(s^2)", REC_Q_ACCEL, 1 / CS_G}, {"m/s/s", REC_Q_ACCEL, 1 / CS_G},
    {"mps2", REC_Q_ACCEL, 1 / CS_G}, {"m*s-2", REC_Q_ACCEL, 1 / CS_G}, {"m/sec**2", REC_Q_ACCEL, 1 / CS_G},
    {"m/sec2", REC_Q_ACCEL, 1 / CS_G}, {"m/s\xC2\xB2", REC_Q_ACCEL, 1 / CS_G},
    {"n", REC_Q_FORCE, 1}, {"nwt", REC_Q_FORCE, 1}, {"newton", REC_Q_FORCE, 1}, {"kn", REC_Q_FORCE, 1e3},
    {"nm", REC_Q_MOMENT, 1}, {"n*m", REC_Q_MOMENT, 1}, {"n.m", REC_Q_MOMENT, 1}, {"n-m", REC_Q_MOMENT, 1},
    {"nwm", REC_Q_MOMENT, 1}, {"knm", REC_Q_MOMENT, 1e3},
    {"m", REC_Q_LENGTH, 1}, {"mm", REC_Q_LENGTH, 1e-3}, {"cm", REC_Q_LENGTH, 1e-2}, {"um", REC_Q_LENGTH, 1e-6},
    {"\xC2\xB5m", REC_Q_LENGTH, 1e-6}, {"\xCE\xBCm", REC_Q_LENGTH, 1e-6},
    {"m/s", REC_Q_VELOCITY, 1}, {"km/h", REC_Q_VELOCITY, 1 / CS_KMH_PER_MS}, {"kph", REC_Q_VELOCITY, 1 / CS_KMH_PER_MS},
    {"kmh", REC_Q_VELOCITY, 1 / CS_KMH_PER_MS}, {"mph", REC_Q_VELOCITY, 0.44704},
    {"deg/s", REC_Q_ANGVEL, 1}, {"dps", REC_Q_ANGVEL, 1}, {"deg/sec", REC_Q_ANGVEL, 1},
    {"\xC2\xB0/s", REC_Q_ANGVEL, 1}, {"rad/s", REC_Q_ANGVEL, 180 / M_PI},
    {"s", REC_Q_TIME, 1}, {"sec", REC_Q_TIME, 1}, {"ms", REC_Q_TIME, 1e-3}, {"us", REC_Q_TIME, 1e-6},
};

int rec_unit(const char *unit, int *quantity, double *factor)
{
    char u[32];
    size_t k = 0;
    for (const char *p = unit; *p && k + 1 < sizeof u; p++)
        if (*p != ' ' && *p != '\t') u[k++] = *p;
    u[k] = 0;
    for (size_t i = 0; i < sizeof units / sizeof *units; i++)
        if (rec_same(u, units[i].name)) {
            *quantity = units[i].quantity;
            *factor = units[i].factor;
            return 0;
        }
    return -1;
}

const char *rec_unit_of(int quantity)
{
    static const char *name[] = {"g", "N", "N m", "m", "m/s", "deg/s", "s", ""};
    return quantity >= 0 && quantity <= REC_Q_OTHER ? name[quantity] : "";
}

double rec_valid_until(const char *comment)
{
    for (const char *p = comment; *p; p++) {
        if (strncasecmp(p, "after", 5) != 0) continue;
        const char *q = p + 5;
        while (*q == ' ') q++;
        char *end;
        double v = strtod(q, &end);
        if (end == q || !isfinite(v) || v < 0) continue;
        while (*end == ' ') end++;
        if (!strncasecmp(end, "ms", 2)) return v * 1e-3;
        if (*end == 's' || *end == 'S') return v;
    }
    return INFINITY;
}

int rec_buf_push(rec_buf_t *b, const double *row)
{
    if (b->n == b->cap) {
        if (b->n >= REC_MAX_SAMPLES) return -1;
        size_t cap = b->cap ? 2 * b->cap : 4096;
        for (int c = 0; c < b->nch; c++) {
            double *p = realloc(b->ch[c], cap * sizeof *p);
            if (!p) return -1;
            b->ch[c] = p;
        }
        b->cap = cap;
    }
    for (int c = 0; c < b->nch; c++) b->ch[c][b->n] = row[c];
    b->n++;
    return 0;
}

void rec_buf_free(rec_buf_t *b)
{
    for (int c = 0; c < REC_CHANNELS + 1; c++) free(b->ch[c]);
    memset(b, 0, sizeof *b);
}

void rec_samples_free(rec_samples_t *s)
{
    free(s->v);
    free(s->miss);
    memset(s, 0, sizeof *s);
}

int rec_samples_push(rec_samples_t *s, double v, int missing, size_t *cap)
{
    if (s->n == *cap) {
        if (s->n >= REC_MAX_SAMPLES) return -1;
        size_t c2 = *cap ? 2 * *cap : 4096;
        double *p = realloc(s->v, c2 * sizeof *p);
        if (!p) return -1;
        s->v = p;
        if (s->miss) {
            unsigned char *m = realloc(s->miss, c2);
            if (!m) return -1;
            memset(m + *cap, 0, c2 - *cap);
            s->miss = m;
        }
        *cap = c2;
    }
    if (missing && !s->miss) {
        s->miss = calloc(*cap, 1);
        if (!s->miss) return -1;
    }
    if (missing) {
        s->miss[s->n] = 1;
        s->missing++;
        v = 0;
    }
    s->v[s->n++] = v;
    return 0;
}
