/* check.h - the test harness: every test program counts its checks and ends
 * with one line "NAME: N ok, M failed"; tests/run.sh adds them up.
 * A check names what it compares and against which independent reference. */
#ifndef CHECK_H
#define CHECK_H

#include <math.h>
#include <stdio.h>

static int check_ok, check_bad;

#define CHECK(cond, ...)                                                     \
    do {                                                                     \
        if (cond) {                                                          \
            check_ok++;                                                      \
        } else {                                                             \
            check_bad++;                                                     \
            printf("FAIL %s:%d: ", __FILE__, __LINE__);                      \
            printf(__VA_ARGS__);                                             \
            printf("\n");                                                    \
        }                                                                    \
    } while (0)

/* |got - want| <= tol */
#define CHECK_NEAR(got, want, tol, what)                                     \
    CHECK(fabs((double)(got) - (double)(want)) <= (double)(tol),             \
          "%s: got %.9g, want %.9g +- %.3g", (what), (double)(got),          \
          (double)(want), (double)(tol))

/* |got - want| <= rel * |want| */
#define CHECK_REL(got, want, rel, what)                                      \
    CHECK(fabs((double)(got) - (double)(want)) <=                            \
              (double)(rel) * fabs((double)(want)),                          \
          "%s: got %.9g, want %.9g within %.3g%%", (what), (double)(got),    \
          (double)(want), 100.0 * (double)(rel))

/* The file at path into buf[n] as a string ("" when it cannot be read). */
static inline const char *check_read_file(const char *path, char *buf, size_t n)
{
    FILE *f = fopen(path, "rb");
    buf[0] = 0;
    if (!f) return buf;
    size_t got = fread(buf, 1, n - 1, f);
    buf[got] = 0;
    fclose(f);
    return buf;
}

static int check_done(const char *name)
{
    printf("%s: %d ok, %d failed\n", name, check_ok, check_bad);
    return check_bad != 0;
}

#endif
