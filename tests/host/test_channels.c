/* test_channels - whole tests: every channel of an unedited NHTSA header, the
 * choice of a channel, its status, sets of channels, the test's set-up, and
 * ISO-MME folders as other tools write them.
 *
 * References, computed from the files with awk, not with our reader:
 *   awk -F'\t' '{s+=$2; if(NR==1||$2<m){m=$2;mi=NR-1}} END{printf "%.6f %.6f %d %d\n",s,m,mi,NR}' v10146.NNN
 *     093 -> -18169.442768 -168.427994 1045 3500   094 -> -18859.497229 -144.582001 1042 3500
 *     095 -> -18082.817922 -215.423996  822 3500   100 -> -18641.955876 -147.121002 1042 3500
 *     096 -> -16849.063717 -488.927002  810 1170
 *   awk -F'|' 'NF==20 && $1 ~ /^[0-9]+$/ {print $18}' v10146.EV5 | sort | uniq -c
 *     -> 623 AM, 7 CF (one of them, curve 96, "No valid data after 67ms"), 4 NO
 * and from the header by eye: VEHTWT 1719 kg, CLSSPD 57.09 km/h, TSTCFN VTB,
 * BARRIER R|LCB. The synthetic curves below carry known values.
 */
#define _POSIX_C_SOURCE 200809L
#include <sys/stat.h>
#include "record_cases.h"

static const char *FULL = "tests/data/nhtsa-10146-full/v10146.EV5";
static const char *MME = "tests/data/mme-10146/10146";

typedef struct {
    double sum, min;
    size_t imin, n;
} shape_t;

static shape_t shape(const record_t *r)
{
    shape_t s = {0, 0, 0, r->n};
    for (size_t i = 0; i < r->n; i++) {
        s.sum += r->ch[REC_AX][i];
        if (i == 0 || r->ch[REC_AX][i] < s.min) { s.min = r->ch[REC_AX][i]; s.imin = i; }
    }
    return s;
}

static void expect_curve(const char *path, const char *sel, int curve, double sum, double min, size_t imin, size_t n)
{
    rec_opts_t o = {.channel = sel};
    record_t r;
    char err[1024];
    int rc = record_read_opts(&r, path, &o, err, sizeof err);
    CHECK(rc == 0, "%s --channel %s: %s", path, sel ? sel : "(default)", err);
    if (rc) return;
    shape_t s = shape(&r);
    CHECK(r.chan.number == curve, "--channel %s: curve %d, want %d", sel ? sel : "(default)", r.chan.number, curve);
    CHECK(s.n == n && r.axes == 1, "--channel %s: %zu samples, %d axes", sel ? sel : "(default)", s.n, r.axes);
    CHECK_NEAR(s.sum, sum, 1e-5, "sum of the curve (awk)");
    CHECK_NEAR(s.min, min, 1e-9, "minimum (awk)");
    CHECK(s.imin == imin, "minimum at %zu, awk %zu", s.imin, imin);
    record_free(&r);
}

static void unedited_header(void)
{
    /* the whole header, and the test's set-up from it */
    record_t r;
    char err[1024], text[400];
    CHECK(record_read(&r, FULL, err, sizeof err) == 0, "unedited v10146.EV5 (634 rows): %s", err);
    CHECK(r.chan.number == 93 && r.chan.vehicle_x && r.chan.primary, "default: the first vehicle x accelerometer, curve 93");
    CHECK(r.setup.test == REC_TEST_BARRIER && r.setup.barrier == REC_BARRIER_LOADCELL, "TSTCFN VTB, BARRIER R|LCB: %d %d",
          r.setup.test, r.setup.barrier);
    CHECK(r.mass_kg == 1719 && fabs(r.v0_kmh - 57.09) < 1e-12, "VEHTWT, CLSSPD: %g %g", r.mass_kg, r.v0_kmh);
    CHECK(strstr(r.setup.text, "LCB") && strstr(r.setup.text, "VTB"), "the header's words kept: %s", r.setup.text);
    record_setup_text(&r, text, sizeof text);
    CHECK(strstr(text, "rigid load-cell barrier") && strstr(text, "1719 kg"), "set-up in words: %s", text);
    CHECK(!*r.warn, "no warning on curve 93: %s", r.warn);
    record_free(&r);

    expect_curve(FULL, NULL, 93, -18169.442768, -168.427994, 1045, 3500);
    expect_curve(FULL, "94", 94, -18859.497229, -144.582001, 1042, 3500);
    expect_curve(FULL, "100", 100, -18641.955876, -147.121002, 1042, 3500);
    expect_curve(FULL, "FLRR:XG", 94, -18859.497229, -144.582001, 1042, 3500);    /* 94 primary, 100 redundant */
    expect_curve(FULL, "flrr:xg", 94, -18859.497229, -144.582001, 1042, 3500);
    expect_curve(FULL, "1:FLRR:XG", 94, -18859.497229, -144.582001, 1042, 3500);
    expect_curve(FULL, "ENGN:XG", 95, -18082.817922, -215.423996, 822, 3500);     /* 96 failed */
    expect_curve(FULL, "EN?N:*", 95, -18082.817922, -215.423996, 822, 3500);
    expect_curve("tests/data/nhtsa-10146-full/v10146.094", NULL, 94, -18859.497229, -144.582001, 1042, 3500);

    /* curve 96: STATUS CF "No valid data after 67ms": used to 67 ms, said so */
    rec_opts_t o = {.channel = "96"};
    CHECK(record_read_opts(&r, FULL, &o, err, sizeof err) == 0, "curve 96 is used up to its valid time: %s", err);
    CHECK(r.n == 1170 && shape(&r).imin == 810, "curve 96: %zu samples", r.n);
    CHECK(strstr(r.warn, "No valid data after 67ms") && strstr(r.warn, "used up to 0.067 s"), "curve 96's warning: %s",
          r.warn);
    record_free(&r);

    /* not vehicle structure x: refused, saying what it is; forced, read with a warning */
    static const struct { const char *sel, *what; } no[] = {
        {"1", "occupant"}, {"13", "occupant"}, {"97", "Z axis"}, {"98", "Z axis"},
        {"107", "in N, not an acceleration"}, {"45", "Not installed"}, {"FL*:XG", "names 4 channels"},
        {"ZZZZ:XG", "no channel `ZZZZ:XG`"}, {"9999", "no channel"},
    };
    for (size_t i = 0; i < sizeof no / sizeof *no; i++) {
        o.channel = no[i].sel;
        expect_refusal(FULL, &o, FULL, 0, no[i].what);
    }
    o.channel = "1";
    o.force = 1;
    CHECK(record_read_opts(&r, FULL, &o, err, sizeof err) == 0 && strstr(r.warn, "forced"),
          "--force-channel takes the head channel, with a warning: %s %s", err, r.warn);
    record_free(&r);

    /* a set: three channels of one test, in the header's order */
    const char *sel[] = {"95", "FLRR:XG", "93"};
    rec_set_t s;
    CHECK(record_read_set(&s, FULL, sel, 3, NULL, err, sizeof err) == 0, "set 95, FLRR:XG, 93: %s", err);
    CHECK(s.n == 4, "FLRR:XG names 94 and 100 in a set: %d records", s.n);
    if (s.n == 4) {
        CHECK(s.rec[0].chan.number == 93 && s.rec[1].chan.number == 94 && s.rec[2].chan.number == 95 &&
                  s.rec[3].chan.number == 100, "header order");
        CHECK_NEAR(shape(&s.rec[2]).sum, -18082.817922, 1e-5, "curve 95 in the set (awk)");
        CHECK(s.rec[3].n == 3500 && s.rec[3].dt_s == s.rec[0].dt_s && s.rec[3].mass_kg == 1719, "same test, same sampling");
    }
    rec_set_free(&s);
}

/* The unedited header beside a synthetic curve for every row the download
 * holds (sample i of curve k is k + i/1000 in the row's YUNITS): every curve
 * reads by number, in its unit, except the failed rows, each refused naming
 * its status. */
static void every_curve(void)
{
    char sub[128], cmd[400];
    snprintf(sub, sizeof sub, "%s/all", dir);
    mkdir(sub, 0755);
    snprintf(cmd, sizeof cmd, "cp %s %s/v10146.EV5", FULL, sub);
    CHECK(system(cmd) == 0, "copy the header");
    FILE *h = fopen(FULL, "r");
    char line[2048];
    int rows = 0, read_ok = 0, refused_ok = 0, fx = 0;
    while (h && fgets(line, sizeof line, h)) {
        char *f[24];
        int n = 0;
        for (char *p = line; n < 24;) {
            f[n++] = p;
            char *bar = strchr(p, '|');
            if (!bar) break;
            *bar = 0;
            p = bar + 1;
        }
        if (n != 20 || !strcmp(f[0], "V5")) continue;
        rows++;
        int curno = atoi(f[1]), nfp = atoi(f[14]), nlp = atoi(f[15]);
        double dt = atof(f[16]) * 1e-6, unit = !strcmp(f[7], "MM") ? 1e-3 : 1;
        const char *status = f[17];
        fx += !strncmp(f[4], "LC", 2) && !strcmp(f[5], "XG");
        if (strcmp(status, "NO")) {
            char cpath[160];
            snprintf(cpath, sizeof cpath, "%s/v10146.%03d", sub, curno);
            FILE *c = fopen(cpath, "w");
            for (int i = nfp; i <= nlp; i++) fprintf(c, "%.6f\t%.3f\n", i * dt, curno + (i - nfp) / 1000.0);
            fclose(c);
        }
        char path[160], num[16], err[1024];
        snprintf(path, sizeof path, "%s/v10146.EV5", sub);
        snprintf(num, sizeof num, "%d", curno);
        const char *sel[] = {num};
        rec_set_t s;
        int rc = record_read_set(&s, path, sel, 1, NULL, err, sizeof err);
        int readable = !strcmp(status, "AM") || strstr(f[19], "after");
        if (readable) {
            read_ok += rc == 0 && s.n == 1 && s.rec[0].n == (size_t)(nlp - nfp + 1) &&
                       fabs(s.rec[0].ch[REC_AX][5] - (curno + 0.005) * unit) < 1e-9 * (curno + 1);
        } else {
            refused_ok += rc == -1 && strstr(err, "STATUS") && strstr(err, status);
        }
        if (rc == 0) rec_set_free(&s);
    }
    if (h) fclose(h);
    CHECK(rows == 634, "%d instrumentation rows, awk counts 634", rows);
    CHECK(read_ok == 624, "%d curves read by number in their unit, want 623 AM + curve 96", read_ok);
    CHECK(refused_ok == 10, "%d failed curves refused naming their status, want 10", refused_ok);
    /* the barrier's load cells as one set, the failed ones left out and named */
    char path[160], err[1024];
    snprintf(path, sizeof path, "%s/v10146.EV5", sub);
    const char *cells[] = {"0:LC*:XG"};
    rec_opts_t o = {.skip_failed = 1};
    rec_set_t s;
    CHECK(record_read_set(&s, path, cells, 1, &o, err, sizeof err) == 0, "load cells: %s", err);
    CHECK(s.n == fx - 2 && strstr(s.warn, "curve 347") && strstr(s.warn, "curve 500"),
          "%d of %d LC*:XG rows, 347 and 500 (CF) left out: %s", s.n, fx, s.warn);
    int forces = 0;
    for (int i = 0; i < s.n; i++) forces += s.rec[i].chan.quantity == REC_Q_FORCE;
    CHECK(forces == s.n - 1, "%d forces: curve 109 is an Mz (NWM) on axis XG, its quantity says so", forces);
    rec_set_free(&s);
    CHECK(record_read_set(&s, path, cells, 1, NULL, err, sizeof err) == -1 && strstr(err, "curve 347"),
          "without skip_failed the set is refused at its first failed channel: %s", err);
}

/* A small EV5 test with a failed channel, to see the cut itself. */
static void status_cut(void)
{
    const char *head = "----- TEST -----\nV5|CUT|a|b|c|d|e|f|VTV|h|i|j|k|l|50|0\n"
                       "----- VEHICLE -----\n1|a|b|c|d|e|f|g|h|i|1500\n2|a|b|c|d|e|f|g|h|i|1200\n"
                       "----- INSTRUMENTATION -----\n"
                       "1|1|AC|NA|SILL|XG|SEC|G'S|2800|X|X|800|21|50|0|19|100|CF|P|SILL X: No valid data after 1.2 ms\n"
                       "1|2|AC|NA|SILL|XG|SEC|G'S|2800|X|X|800|21|50|0|19|100|CF|P|SILL X: no valid data\n"
                       "----- END -----\n";
    const char *p = put_file("cut.EV5", head);
    char curve[2048];
    size_t k = 0;
    for (int i = 0; i < 20; i++) k += (size_t)snprintf(curve + k, sizeof curve - k, "%.4f\t%d\n", i * 1e-4, -i);
    put_file("cut.001", curve);
    put_file("cut.002", curve);
    record_t r;
    char err[1024];
    rec_opts_t o = {.channel = "1"};
    CHECK(record_read_opts(&r, p, &o, err, sizeof err) == 0, "failed channel with a valid time: %s", err);
    CHECK(r.n == 13 && r.ch[REC_AX][12] == -12, "used to 1.2 ms: samples 0..12, %zu", r.n);
    CHECK(strstr(r.warn, "after 1.2 ms") && strstr(r.warn, "13 of its 20"), "said so: %s", r.warn);
    CHECK(r.setup.test == REC_TEST_VEHICLE && r.setup.other_kg == 1200, "TSTCFN VTV: the other vehicle's mass %g",
          r.setup.other_kg);
    record_free(&r);
    o.channel = "2";
    expect_refusal(p, &o, p, 0, "no valid data");
    o.force = 1;
    CHECK(record_read_opts(&r, p, &o, err, sizeof err) == 0 && r.n == 20 && strstr(r.warn, "forced"),
          "forced: the failed channel whole, with a warning: %s", r.warn);
    record_free(&r);
}

/* The ISO-MME folder written from the same curves (tests/data/mme-10146/make.sh):
 * the same samples, sampling, mass, speed and set-up as the EV5. */
static void mme_from_ev5(void)
{
    static const struct { const char *code; int curve; } same[] = {
        {"10SECMLE0000ACX0", 93}, {"10SECMRI0000ACX0", 94}, {"10ENGNTP0000ACX0", 95}, {"10ENGNBO*", 96},
    };
    for (size_t i = 0; i < sizeof same / sizeof *same; i++) {
        char num[8], err[1024];
        snprintf(num, sizeof num, "%d", same[i].curve);
        rec_opts_t om = {.channel = same[i].code}, oe = {.channel = num};
        record_t m, e;
        int rm = record_read_opts(&m, MME, &om, err, sizeof err);
        CHECK(rm == 0, "ISO-MME %s: %s", same[i].code, err);
        int re = record_read_opts(&e, FULL, &oe, err, sizeof err);
        CHECK(re == 0, "EV5 %s: %s", num, err);
        if (!rm && !re) {
            int equal = m.n == e.n;
            for (size_t j = 0; equal && j < m.n; j++) equal = m.ch[REC_AX][j] == e.ch[REC_AX][j];
            CHECK(equal, "%s: the EV5 curve's samples, exactly", same[i].code);
            CHECK_NEAR(m.dt_s, e.dt_s, 1e-18, "interval");
            CHECK_NEAR(m.t0_s, e.t0_s, 1e-15, "first sample");
            CHECK(m.mass_kg == e.mass_kg && fabs(m.v0_kmh - e.v0_kmh) < 1e-12, "mass, speed %g %g", m.mass_kg, m.v0_kmh);
            CHECK(m.setup.test == e.setup.test && m.setup.barrier == e.setup.barrier, "set-up from the test's words");
        }
        if (!rm) record_free(&m);
        if (!re) record_free(&e);
    }
    rec_opts_t o = {.channel = "6"};
    expect_refusal(MME, &o, "tests/data/mme-10146/10146/10146.mme", 0, "occupant");
    o.channel = "*ACZ0";
    expect_refusal(MME, &o, "tests/data/mme-10146/10146/10146.mme", 0, "Z axis");
}

/* ISO-MME as other tools write it: an explicit time channel, NOVALUE
 * samples, tab padding, CRLF, byte order marks, .CHN, a failed channel, a
 * direction against J211, speeds in mph. */
static void mme_variants(void)
{
    char path[256];
    snprintf(path, sizeof path, "%s", mme_folder("V"));
    put_file("V/V.mme", "\xEF\xBB\xBFNumber of test objects\t:2\r\nType of the test\t:car to car\r\n"
                        "Name of test object 2\t:sedan\r\nMass test object 1\t:1500 kg\r\n"
                        "Velocity test object 1\t:31.0686 mph\r\nMass test object 2\t:1200\r\n"
                        "Velocity test object 2\t:-10\r\n");
    put_file("V/Channel/V.CHN", "\xEF\xBB\xBFNumber of channels :4\r\nName of channel 001 :10TIRS000000TI00 / time\n"
                                "Name of channel 002 :10VEHC000000AC10 / vehicle x, positive rearward\n"
                                "Name of channel 003 :10SILL000000ACX0 / sill\n"
                                "Name of channel 004 :10BPIL000000ACX0 / B-pillar\n");
    char text[4096];
    size_t k = (size_t)snprintf(text, sizeof text, "Channel code :10TIRS000000TI00\nUnit :s\nNumber of samples :12\n");
    for (int i = 0; i < 12; i++) k += (size_t)snprintf(text + k, sizeof text - k, "%.4f\n", -0.001 + 1e-4 * i);
    put_file("V/Channel/V.001", text);
    k = (size_t)snprintf(text, sizeof text, "\xEF\xBB\xBFReference channel :explicit\nReference channel name :10TIRS000000TI00\n"
                                            "Unit :m/(s*s)\nNumber of samples :12\nData status :ok\n");
    for (int i = 0; i < 12; i++)
        k += i == 4 || i == 5 ? (size_t)snprintf(text + k, sizeof text - k, "NOVALUE\n")
                              : (size_t)snprintf(text + k, sizeof text - k, "%.10g\n", 9.80665 * i);
    put_file("V/Channel/V.002", text);
    k = (size_t)snprintf(text, sizeof text, "Unit :G\nTime of first sample :0\nSampling interval :0.0001\n"
                                            "Number of samples :12\nData status :channel defect\nComments :broken cable\n");
    for (int i = 0; i < 12; i++) k += (size_t)snprintf(text + k, sizeof text - k, "1\n");
    put_file("V/Channel/V.003", text);
    k = (size_t)snprintf(text, sizeof text, "Unit :g\nTime of first sample :0\nSampling interval :0.0001\n"
                                            "Number of samples :12\nReference channel :implicit\n");
    for (int i = 0; i < 12; i++) k += (size_t)snprintf(text + k, sizeof text - k, "%s\n", i == 0 ? "NOVALUE" : "2");
    put_file("V/Channel/V.004", text);

    snprintf(path, sizeof path, "%s/V", dir);
    record_t r;
    char err[1024];
    int rc = record_read(&r, path, err, sizeof err);
    CHECK(rc == 0, "ISO-MME variants: %s", err);
    if (rc) return;
    CHECK(r.chan.number == 2 && r.n == 12, "the VEHC channel by default: channel %d", r.chan.number);
    CHECK_NEAR(r.t0_s, -0.001, 1e-15, "explicit time axis: first time");
    CHECK_NEAR(r.dt_s, 1e-4, 1e-12, "explicit time axis: interval");
    CHECK_NEAR(r.ch[REC_AX][3], -3.0, 1e-12, "direction 1: against J211, the sign turned; m/(s*s) in g");
    CHECK_NEAR(r.ch[REC_AX][4], -4.0, 1e-12, "NOVALUE filled between its neighbours");
    CHECK(r.missing == 2 && r.flags && (r.flags[4] & 1) && (r.flags[5] & 1) && !(r.flags[3] & 1),
          "two samples flagged missing: %zu", r.missing);
    CHECK(strstr(r.warn, "2 samples missing"), "missing samples said: %s", r.warn);
    CHECK_NEAR(r.v0_kmh, 50.0, 1e-3, "31.0686 mph = 50 km/h");
    CHECK(r.mass_kg == 1500 && r.setup.test == REC_TEST_VEHICLE && r.setup.other_kg == 1200 &&
              fabs(r.setup.other_kmh - 36) < 1e-9, "car to car: the other %g kg at %g km/h", r.setup.other_kg,
          r.setup.other_kmh);
    record_free(&r);
    const char *mme = put_file("V/V.mme", "Mass test object 1 :1500 kg\nVelocity test object 1 :15\n");
    rec_opts_t o = {.channel = "10SILL*"};
    expect_refusal(path, &o, mme, 0, "Data status channel defect: broken cable");
    o.channel = "4";
    CHECK(record_read_opts(&r, path, &o, err, sizeof err) == 0 && r.missing == 1 && r.ch[REC_AX][0] == 2,
          "a NOVALUE first sample takes its neighbour: %s", err);
    record_free(&r);
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/test_channels.XXXXXX");
    if (!mkdtemp(dir)) return 1;
    unedited_header();
    every_curve();
    status_cut();
    mme_from_ev5();
    mme_variants();
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0) printf("note: could not remove %s\n", dir);
    return check_done("test_channels");
}
