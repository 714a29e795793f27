/* test_hal_fault - the host port's fault injection (hal/host/hal_fault.h):
 * each kind changes what hal_sample_read hands out exactly as stated, the
 * reference being the feed's own arrays (a ramp x[i] = i / 100 g at 10 kHz,
 * t0 = -0.01 s: sample i is at t = i / 10^4 - 0.01), and the parser takes
 * KIND[=VALUE][@T] and refuses everything else with a message. */
#include <math.h>
#include <string.h>
#include "check.h"
#include "host/hal_host.h"

#define N 1000
static double x[N], y[N], z[N];

typedef struct {
    int n;
    double a[3 * N][3];
    uint32_t flags[3 * N], tick[3 * N];
} got_t;

static got_t got;

/* Open on the ramp with faults `spec` (up to 4), read everything. */
static int run(const char *const *spec, int n_spec, double range_g)
{
    static hal_host_arrays_t arr;
    static hal_host_feed_t feed;
    hal_host_fault_t f[4];
    char err[256];
    for (int i = 0; i < n_spec; i++)
        if (hal_host_fault_parse(spec[i], &f[i], err, sizeof err)) {
            printf("  parse %s: %s\n", spec[i], err);
            return -1;
        }
    arr = (hal_host_arrays_t){N, 1e4, {x, y, z}, NULL, 0, -0.01, 0};
    hal_host_feed_arrays(&feed, &arr);
    hal_host_opts_t o = {.range_g = range_g, .faults = f, .n_faults = n_spec};
    if (hal_host_open(&feed, &o) != 0) return -1;
    hal_sample_t s;
    got.n = 0;
    while (got.n < 3 * N && hal_sample_read(&s)) {
        for (int k = 0; k < 3; k++) got.a[got.n][k] = s.accel_g[k];
        got.flags[got.n] = s.flags;
        got.tick[got.n++] = s.tick;
    }
    hal_host_close();
    return 0;
}

static int run1(const char *spec) { return run(&spec, 1, 0); }

/* Samples handed out = the feed's, ticks = indices, values = the ramp,
 * except for [from, to) of x, which `ok` judges. */
static int clean_but(int from, int to)
{
    if (got.n != N) return 0;
    for (int i = 0; i < N; i++)
        if (got.tick[i] != (uint32_t)i || got.flags[i] || ((i < from || i >= to) && got.a[i][0] != x[i]) ||
            got.a[i][1] != y[i] || got.a[i][2] != z[i])
            return 0;
    return 1;
}

static void parse_cases(void)
{
    hal_host_fault_t f;
    char err[256];
    CHECK(hal_host_fault_parse("dropout", &f, err, sizeof err) == 0 && f.kind == HAL_FAULT_DROPOUT && isnan(f.value) &&
              isnan(f.at_s),
          "dropout: the kind, VALUE and T defaulted");
    CHECK(hal_host_fault_parse("spike=-1999@-0.03", &f, err, sizeof err) == 0 && f.kind == HAL_FAULT_SPIKE &&
              f.value == -1999 && f.at_s == -0.03,
          "spike=-1999@-0.03");
    CHECK(hal_host_fault_parse("power-cut@0.03", &f, err, sizeof err) == 0 && f.kind == HAL_FAULT_POWER_CUT &&
              f.at_s == 0.03,
          "power-cut@0.03");
    static const char *bad[] = {"stuk", "dropout=1.5", "dropout=0", "clip=abc", "offset=5@", "power-cut=3",
                                "bitflip=2", "spike=nan", "offset=5@x", "jitter=-1", "", "dropout=10x"};
    int refused = 0;
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        err[0] = 0;
        int r = hal_host_fault_parse(bad[i], &f, err, sizeof err);
        refused += r == -1 && err[0];
        if (r == 0) printf("  accepted '%s'\n", bad[i]);
    }
    CHECK(refused == (int)(sizeof bad / sizeof bad[0]), "%d of %zu bad specs refused with a message", refused,
          sizeof bad / sizeof bad[0]);
    hal_host_fault_parse("stuk", &f, err, sizeof err);
    CHECK(strstr(err, "unknown fault 'stuk'") != NULL, "the message names the kind: %s", err);
}

static void transfer_cases(void)
{
    CHECK(run1("dropout=10@0.0") == 0, "dropout runs");
    int ok = got.n == N - 10;
    for (int i = 0; ok && i < got.n; i++) {
        int src = i < 100 ? i : i + 10;   /* t = 0 is sample 100 */
        ok = got.tick[i] == (uint32_t)src && got.a[i][0] == x[src] && !got.flags[i];
    }
    CHECK(ok, "dropout=10@0: samples 100-109 not handed out, the ticks jump from 99 to 110 (%d samples)", got.n);

    CHECK(run1("missing=5@0.0005") == 0, "missing runs");
    ok = got.n == N;
    for (int i = 0; ok && i < N; i++) {
        int miss = i >= 105 && i < 110;
        ok = got.tick[i] == (uint32_t)i && (got.flags[i] == (miss ? HAL_SAMPLE_MISSING : 0u)) &&
             got.a[i][0] == (miss ? 0 : x[i]);
    }
    CHECK(ok, "missing=5@0.0005: samples 105-109 flagged MISSING with no value, ticks kept");

    CHECK(run1("repeat=2@0.0") == 0, "repeat runs");
    ok = got.n == N + 2;
    for (int i = 0; ok && i < got.n; i++) {
        int src = i <= 100 ? i : i <= 102 ? 100 : i - 2;
        ok = got.tick[i] == (uint32_t)src && got.a[i][0] == x[src];
    }
    CHECK(ok, "repeat=2@0: sample 100 handed out three times with its tick, the rest in order");

    CHECK(run1("power-cut@0.0") == 0 && got.n == 100 && !hal_host_powered(),
          "power-cut@0: the power fails before sample 100 (%d handed out)", got.n);
}

static void sensor_cases(void)
{
    CHECK(run1("stuck=50@0.0") == 0, "stuck runs");
    int ok = clean_but(100, 150);
    for (int i = 100; ok && i < 150; i++) ok = got.a[i][0] == x[100];
    CHECK(ok, "stuck=50@0: x holds sample 100's value for 50 samples, then the ramp again");

    CHECK(run1("stuck") == 0, "stuck to the end runs");
    ok = clean_but(0, N);
    for (int i = 0; ok && i < N; i++) ok = got.a[i][0] == x[0];
    CHECK(ok, "stuck (from the start, to the end): x holds its first value");

    CHECK(run1("offset=5") == 0, "offset runs");
    ok = clean_but(0, N);
    for (int i = 0; ok && i < N; i++) ok = got.a[i][0] == x[i] + 5;
    CHECK(ok, "offset=5: 5 g on x from the first sample");

    CHECK(run1("spike=-1999@0.0") == 0 && clean_but(100, 101) && got.a[100][0] == -1999, "spike: sample 100 alone reads -1999 g");

    const char *clip = "clip=4";
    CHECK(run(&clip, 1, 2000) == 0, "clip runs");
    ok = got.n == N && hal_host_range_g() == 4;
    for (int i = 0; ok && i < N; i++)
        ok = got.a[i][0] == (x[i] > 4 ? 4 : x[i]) && got.a[i][1] == (y[i] < -4 ? -4 : y[i]) && got.a[i][2] == z[i];
    CHECK(ok, "clip=4: every axis within +-4 g, the rest as it was; the stated full scale becomes 4 g");
}

static void converter_cases(void)
{
    /* through a 16-bit converter of 20 g full scale: code = round(x 32768 / 20) */
    const char *spec = "bitflip=1";
    CHECK(run(&spec, 1, 20) == 0, "bitflip runs");
    int ok = got.n == N, flips = 0;
    for (int i = 0; ok && i < N; i++) {
        double c = nearbyint(x[i] * 32768.0 / 20.0);
        int32_t code = c > 32767 ? 32767 : (int32_t)c;
        int32_t g = (int32_t)nearbyint((double)got.a[i][0] * 32768.0 / 20.0);
        uint16_t d = (uint16_t)((uint16_t)code ^ (uint16_t)g);
        ok = d && !(d & (d - 1));   /* exactly one bit differs */
        flips += ok;
    }
    CHECK(ok, "bitflip=1: every sample's 16-bit code has exactly one bit flipped (%d of %d)", flips, N);

    spec = "bitflip=0.1";
    CHECK(run(&spec, 1, 20) == 0, "bitflip 0.1 runs");
    flips = 0;
    for (int i = 0; i < N; i++) flips += fabs((double)got.a[i][0] - x[i]) > 20.0 / 32768.0;
    /* binomial(1000, 0.1): 100 +- 9.5; 5 sigma */
    CHECK(flips >= 52 && flips <= 148, "bitflip=0.1: %d of 1000 samples flipped (100 expected)", flips);

    CHECK(run1("jitter=50@0.0") == 0 && got.n == N, "jitter runs");
    int before = 1;
    for (int i = 0; i < 100; i++) before &= got.a[i][0] == x[i] && got.a[i][1] == y[i] && got.a[i][2] == z[i];
    CHECK(before, "jitter: the samples before T untouched");
    double worst = 0;
    int moved = 0;
    for (int i = 100; i < N - 1; i++) {
        double d = fabs((double)got.a[i][0] - x[i]);
        worst = d > worst ? d : worst;
        moved += d > 0;
    }
    /* the ramp moves 0.01 g per 100 us: 50 us at most is 0.005 g */
    CHECK(worst <= 0.005 + 1e-6 && moved > (N - 101) / 2, "jitter=50: within 0.005 g of the ramp (worst %.6f), %d moved",
          worst, moved);
}

int main(void)
{
    for (int i = 0; i < N; i++) {
        x[i] = i / 100.0;
        y[i] = -i / 50.0;
        z[i] = 0.5;
    }
    parse_cases();
    transfer_cases();
    sensor_cases();
    converter_cases();
    return check_done("test_hal_fault");
}
