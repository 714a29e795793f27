/* long_record.h - a long logger record for the streaming test and bench:
 * SAMPLES of armed noise at 10 kHz, then the shipped crash (NHTSA 10146,
 * curve 93, its 3500 samples from -0.05 s as recorded), written as an NHTSA
 * EV5 pair (the shipped header, NFP moved back by SAMPLES) and, on request,
 * as a tab-separated CSV of the same rows. t = 0 stays first contact.
 *
 * The noise is a sensor at rest: the sum of four uniform deviates, zero
 * mean, standard deviation 0.1 g (about the shipped pre-crash noise),
 * from a fixed 64-bit LCG, so every run writes the same bytes.
 */
#ifndef LONG_RECORD_H
#define LONG_RECORD_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LONG_SHIPPED "tests/data/nhtsa-10146/v10146"
#define LONG_RATE_HZ 10000.0
#define LONG_NFP (-500L)          /* the shipped curve's first sample */

/* The shipped header with NFP of curve 93 set to nfp: dst ("STEM.EV5"). */
static int long_header(const char *dst, long nfp)
{
    FILE *in = fopen(LONG_SHIPPED ".EV5", "rb"), *out = fopen(dst, "wb");
    char line[4096];
    int done = 0;
    while (in && out && fgets(line, sizeof line, in)) {
        if (!strncmp(line, "1|93|", 5)) {   /* the row: field 15 is NFP */
            char *p = line;
            for (int k = 0; k < 14 && p; k++) p = strchr(p, '|') + 1;
            char *end = p ? strchr(p, '|') : NULL;
            if (!end) break;
            fprintf(out, "%.*s%ld%s", (int)(p - line), line, nfp, end);
            done = 1;
        } else
            fputs(line, out);
    }
    int rc = in && out && done && !ferror(out) ? 0 : -1;
    if (in) fclose(in);
    if (out && fclose(out) != 0) rc = -1;
    return rc;
}

/* v / 10^decimals in fixed point at p ("-0.000012"); returns the end. */
static char *long_fixed(char *p, long long v, int decimals)
{
    char d[24];
    int n = 0;
    if (v < 0) { *p++ = '-'; v = -v; }
    do { d[n++] = (char)('0' + v % 10); v /= 10; } while (v || n <= decimals);
    while (n > decimals) *p++ = d[--n];
    *p++ = '.';
    while (n) *p++ = d[--n];
    return p;
}

/* n samples of noise from time index i0 (s = i / LONG_RATE_HZ; in micro-g),
 * then the shipped curve, as "time<TAB>value" rows into out. */
static int long_rows(FILE *out, long long n, long long i0)
{
    unsigned long long s = 0x2545F4914F6CDD1DULL;
    char row[64];
    for (long long i = 0; i < n; i++) {
        double u = 0;
        for (int k = 0; k < 4; k++) {
            s = s * 6364136223846793005ULL + 1442695040888963407ULL;
            u += (double)(s >> 11) * (1.0 / 9007199254740992.0) - 0.5;
        }
        /* four uniforms on [-0.5, 0.5): variance 4/12, scaled to sd 0.1 g */
        char *p = long_fixed(row, i0 + i, 4);
        *p++ = '\t';
        p = long_fixed(p, (long long)floor(u * 0.1 * 1.7320508075688772 * 1e6 + 0.5), 6);
        *p++ = '\n';
        fwrite(row, 1, (size_t)(p - row), out);
    }
    FILE *in = fopen(LONG_SHIPPED ".093", "rb");
    if (!in) return -1;
    char line[256];
    while (fgets(line, sizeof line, in)) fputs(line, out);
    fclose(in);
    return ferror(out) ? -1 : 0;
}

/* STEM.EV5 and STEM.093 with n samples of noise before the crash; with csv,
 * STEM.csv as well (header `time_s<TAB>accel_g`, the same rows). */
static int long_record_write(const char *stem, long long n, int csv)
{
    char path[1024];
    snprintf(path, sizeof path, "%s.EV5", stem);
    if (long_header(path, LONG_NFP - (long)n) != 0) return -1;
    for (int k = 0; k < 1 + (csv != 0); k++) {
        snprintf(path, sizeof path, "%s.%s", stem, k ? "csv" : "093");
        FILE *out = fopen(path, "wb");
        if (!out) return -1;
        static char buf[1 << 16];
        setvbuf(out, buf, _IOFBF, sizeof buf);
        if (k) fputs("time_s\taccel_g\n", out);
        int rc = long_rows(out, n, LONG_NFP - n);
        if (fclose(out) != 0 || rc != 0) return -1;
    }
    return 0;
}

#endif
