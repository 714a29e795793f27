/* test_target_fmt.c - the target image's heap-free vsnprintf
 * (hal/cortexm/fmt.c) against the host C library's, the independent
 * reference: every conversion hal/report.c uses, on floats spread over the
 * whole exponent range (random bit patterns), on the halfway cases that
 * test round-half-even (k + 1/8 at 2^21..2^24 has exactly ten significant
 * digits, the tenth a 5), on doubles, and on integers. If they agree the
 * target prints the same report bytes as build/crashsim-f32. */
#include <stdarg.h>
#include <stdint.h>
#include <string.h>
#include "check.h"

#define vsnprintf fmt_vsnprintf
#define snprintf fmt_snprintf
#include "../../hal/cortexm/fmt.c"
#undef vsnprintf
#undef snprintf

static uint64_t rng = 88172645463325252ull;
static uint64_t next(void) { rng ^= rng << 13; rng ^= rng >> 7; rng ^= rng << 17; return rng; }

static int same(const char *f, double v)
{
    char a[512], b[512];
    snprintf(a, sizeof a, f, v);
    fmt_snprintf(b, sizeof b, f, v);
    if (strcmp(a, b)) { printf("  %s of %.17g: libc \"%s\", fmt \"%s\"\n", f, v, a, b); return 0; }
    return 1;
}

static const char *ffmt[] = { "%.9g", "%.0f", "%.1f", "%.2f", "%.3f", "%4.0f", "%+.4f", "%+.9g", "%08.2f", "% .1f" };
enum { NF = sizeof ffmt / sizeof *ffmt };

/* Floats from random bit patterns (the whole exponent range) print as libc
 * does in every float conversion report.c uses (fixed ones below 1e7). */
static void random_floats_print_as_libc(void)
{
    int bad = 0, n = 0;
    for (int i = 0; i < 100000; i++) {
        uint32_t u = (uint32_t)next();
        float f;
        memcpy(&f, &u, 4);
        if (f != f) continue;
        n++;
        bad += !same("%.9g", (double)f);
        if (f > -1e7f && f < 1e7f)
            for (int j = 1; j < NF; j++) bad += !same(ffmt[j], (double)f);
    }
    CHECK(bad == 0, "random floats: %d mismatches in %d", bad, n);
}

/* Halfway cases (k + 1/8 at 2^21..: ten significant digits, the tenth a 5)
 * round half to even as libc does. */
static void halfway_cases_round_half_even_as_libc(void)
{
    int bad = 0;
    for (uint32_t k = 1u << 21; k < (1u << 21) + 20000; k++) {
        bad += !same("%.9g", (double)k + 0.125);
        bad += !same("%.9g", (double)k + 0.375);
        bad += !same("%.1f", (double)k + 0.25);
        bad += !same("%.2f", (double)(k >> 8) + 0.125);
    }
    CHECK(bad == 0, "halfway cases: %d mismatches", bad);
}

/* Doubles from random bit patterns and special values (zeros, infinities,
 * the smallest subnormal, 9.999999995 on a digit boundary) print as libc does. */
static void random_doubles_and_special_values_print_as_libc(void)
{
    int bad = 0;
    for (int i = 0; i < 20000; i++) {
        uint64_t u = next();
        double d;
        memcpy(&d, &u, 8);
        if (d != d) continue;
        bad += !same("%.9g", d);
    }
    static const double special[] = { 0.0, -0.0, 1.0, 9.9999999949, 9.999999995, 1e-5, 1e-4, 0.0001234567891,
                                      123456789.0, 1234567890.0, 1e300, 5e-324, 1.0 / 0.0, -1.0 / 0.0, 57.09, 0.05 };
    for (unsigned i = 0; i < sizeof special / sizeof *special; i++)
        for (int j = 0; j < NF; j++) bad += !same(ffmt[j], special[i]);
    CHECK(bad == 0, "random doubles and special values: %d mismatches", bad);
}

/* Integers, characters, strings, padding and %% print as libc does. */
static void integers_and_strings_print_as_libc(void)
{
    char a[128], b[128];
    snprintf(a, sizeof a, "%s|%c|%u|%lu|%04x|%d|%d|%%|%6s|%+d", "ab", 'x', 4000000000u, 123456789ul, 0xbeu, -17, 0,
             "q", 5);
    fmt_snprintf(b, sizeof b, "%s|%c|%u|%lu|%04x|%d|%d|%%|%6s|%+d", "ab", 'x', 4000000000u, 123456789ul, 0xbeu, -17,
                 0, "q", 5);
    CHECK(strcmp(a, b) == 0, "integers and strings: libc \"%s\", fmt \"%s\"", a, b);
}

/* A truncated output returns the full length, as C99's snprintf; an
 * unsupported conversion shows as <?>. */
static void truncation_and_unsupported_conversions(void)
{
    char b[128];
    CHECK(fmt_snprintf(b, 4, "%s", "abcdef") == 6 && strcmp(b, "abc") == 0, "truncation returns the full length");
    fmt_snprintf(b, sizeof b, "%q");
    CHECK(strcmp(b, "<?>") == 0, "unsupported conversion shows");
}

int main(void)
{
    random_floats_print_as_libc();
    halfway_cases_round_half_even_as_libc();
    random_doubles_and_special_values_print_as_libc();
    integers_and_strings_print_as_libc();
    truncation_and_unsupported_conversions();
    return check_done("test_target_fmt");
}
