/* test_record - the record readers against independent references.
 *
 * NHTSA 10146: numbers read from the shipped files with awk, not with our
 * reader:
 *   awk -F'\t' '{s+=$2; if($2<m){m=$2;mi=NR-1}} NR==1001{v=$2}
 *     END{printf "%.6f %.6f %d %s %s %d\n",s,m,mi,v,$2,NR}' v10146.093
 *   -> sum -18169.442768, min -168.427994 at index 1045, sample 1000 is
 *      61.040401, last -0.204469, 3500 rows
 * and from the header by eye: VEHTWT 1719 kg, CLSSPD 57.09 km/h, NFP -500,
 * DELT 100 us. CSV and ISO-MME files are written here with known values.
 * Every error case checks: return -1, "FILE:LINE:" of the offending line in
 * the message, and an empty record (no partial data).
 */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <sys/stat.h>
#include "check.h"
#include "io/record.h"
#include "record_cases.h"

/* The shipped NHTSA 10146 recording read once by each of its two names
 * (the EV5 header, the .093 curve); NULL when it cannot be read. */
static const char *const nhtsa_paths[2] = {"tests/data/nhtsa-10146/v10146.EV5", "tests/data/nhtsa-10146/v10146.093"};
static record_t nhtsa_rec[2];

static const record_t *nhtsa(int i)
{
    static int read[2], ok[2];
    if (!read[i]) {
        read[i] = 1;
        char err[512];
        int rc = record_read(&nhtsa_rec[i], nhtsa_paths[i], err, sizeof err);
        CHECK(rc == 0, "read %s: %s", nhtsa_paths[i], err);
        ok[i] = rc == 0;
    }
    return ok[i] ? &nhtsa_rec[i] : NULL;
}

/* By either name: 3500 samples of one axis at DELT 100 us from t0 = NFP * DELT,
 * with VEHTWT 1719 kg and CLSSPD 57.09 km/h from the header. */
static void nhtsa_header_gives_rate_start_mass_and_speed(void)
{
    for (int i = 0; i < 2; i++) {
        const record_t *r = nhtsa(i);
        if (!r) continue;
        CHECK(r->n == 3500, "%s: %zu samples, awk counts 3500", nhtsa_paths[i], r->n);
        CHECK(r->axes == 1, "one axis");
        CHECK_NEAR(r->dt_s, 100e-6, 1e-15, "DELT 100 us");
        CHECK_NEAR(r->t0_s, -0.05, 1e-12, "t0 = NFP * DELT");
        CHECK_NEAR(r->mass_kg, 1719, 0, "VEHTWT");
        CHECK_NEAR(r->v0_kmh, 57.09, 1e-12, "CLSSPD");
    }
}

/* The curve is awk's: its sum, its minimum and where, the first, 1000th and
 * last samples. */
static void nhtsa_curve_is_awk_s(void)
{
    for (int i = 0; i < 2; i++) {
        const record_t *r = nhtsa(i);
        if (!r || r->n != 3500) continue;
        double s = 0, m = 0;
        size_t mi = 0;
        for (size_t j = 0; j < r->n; j++) {
            s += r->ch[REC_AX][j];
            if (r->ch[REC_AX][j] < m) { m = r->ch[REC_AX][j]; mi = j; }
        }
        CHECK_NEAR(s, -18169.442768, 1e-5, "sum of the curve (awk)");
        CHECK_NEAR(m, -168.427994, 1e-9, "minimum (awk)");
        CHECK(mi == 1045, "minimum at index %zu, awk 1045", mi);
        CHECK_NEAR(r->ch[REC_AX][0], 0.114681, 1e-12, "first sample");
        CHECK_NEAR(r->ch[REC_AX][1000], 61.040401, 1e-12, "sample 1000 (awk)");
        CHECK_NEAR(r->ch[REC_AX][3499], -0.204469, 1e-12, "last sample (awk)");
    }
}

/* t = 0 at sample 500 (NFP = -500), both ways; the name from the TEST line. */
static void nhtsa_time_zero_at_sample_500_and_the_name_from_test(void)
{
    for (int i = 0; i < 2; i++) {
        const record_t *r = nhtsa(i);
        if (!r || r->n != 3500) continue;
        CHECK_NEAR(record_time(r, 500), 0.0, 1e-12, "t = 0 at sample 500 (NFP = -500)");
        CHECK(record_index(r, 0.0) == 500, "record_index(0) = 500");
        CHECK(strstr(r->name, "CAMRY") != NULL, "name from TEST: '%s'", r->name);
    }
}

/* A copy of the shipped EV5 header with one line replaced, beside `curve`. */
static const char *ev5_variant(const char *stem, const char *from, const char *to, const char *curve_text)
{
    FILE *f = fopen("tests/data/nhtsa-10146/v10146.EV5", "r");
    static char text[16384];
    size_t n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = 0;
    char out[16384];
    char *p = strstr(text, from);
    if (p) {
        size_t k = (size_t)(p - text);
        snprintf(out, sizeof out, "%.*s%s%s", (int)k, text, to, p + strlen(from));
    } else {
        snprintf(out, sizeof out, "%s", text);
    }
    char name[64];
    snprintf(name, sizeof name, "%s.093", stem);
    put_file(name, curve_text);
    snprintf(name, sizeof name, "%s.EV5", stem);
    return put_file(name, out);
}

static char *curve(int n, double t0, double dt, int skip)
{
    static char buf[1 << 18];
    size_t k = 0;
    for (int i = 0; i < n; i++) {
        if (i == skip) continue;
        k += (size_t)snprintf(buf + k, sizeof buf - k, "%.6f\t%.6f\n", t0 + i * dt, -0.5 * i);
    }
    return buf;
}

static const char *curve_of(const char *stem)
{
    static char p[4][256];
    static int k;
    char *q = p[k++ % 4];
    snprintf(q, 256, "%s/%s.093", dir, stem);
    return q;
}

/* The shipped header's instrumentation row, replaced in the cases below. */
static const char *const ev5_row = "1|93|AC|NA|FLLR|XG|SEC|G'S|2800|MFG: PCB MODEL: 3641A122KG SN: PCB842|12/APR/2017|800|21|57.09|-500|2999|100|AM|P|LEFT REAR SEAT CROSSMEMBER X";

/* A small consistent pair (NFP 0..19, DELT 100 us) reads. */
static void a_small_ev5_pair_reads(void)
{
    const char *ok = ev5_variant("ok", ev5_row, "1|93|AC|NA|FLLR|XG|SEC|G'S|2800|X|X|800|21|57.09|0|19|100|AM|P|SMALL",
                                 curve(20, 0, 1e-4, -1));
    record_t r;
    char err[512];
    CHECK(record_read(&r, ok, err, sizeof err) == 0, "small EV5 pair: %s", err);
    CHECK(r.n == 20 && fabs(r.ch[REC_AX][19] + 9.5) < 1e-12, "small EV5 values");
    record_free(&r);
}

/* With two vehicles the mass is that of the vehicle carrying the sensor. */
static void two_vehicles_give_the_mass_of_the_sensor_s(void)
{
    record_t r;
    char err[512];
    put_file("two.093", curve(20, 0, 1e-4, -1));
    const char *two = put_file("two.EV5", "----- TEST -----\nV5|TWO CARS|a|b|c|d|e|f|g|h|i|j|k|l|48.5|0\n"
                                          "----- VEHICLE -----\n1|a|b|c|d|e|f|g|h|i|1500\n2|a|b|c|d|e|f|g|h|i|1300\n"
                                          "----- INSTRUMENTATION -----\n"
                                          "2|93|AC|NA|FLLR|XG|SEC|G'S|2800|X|X|800|21|48.5|0|19|100|AM|P|V2\n"
                                          "----- END -----\n");
    CHECK(record_read(&r, two, err, sizeof err) == 0, "two-vehicle EV5: %s", err);
    CHECK(r.mass_kg == 1300 && r.v0_kmh == 48.5, "vehicle 2's mass %g, speed %g", r.mass_kg, r.v0_kmh);
    record_free(&r);
}

/* Refused at the header's line: unknown units, an NFP that is no number, no
 * END line. */
static void a_bad_ev5_header_is_refused_at_its_line(void)
{
    expect_error(ev5_variant("units", ev5_row, "1|93|AC|NA|FLLR|XG|SEC|FT/S2|2800|X|X|800|21|57.09|0|19|100|AM|P|SMALL",
                             curve(20, 0, 1e-4, -1)), 21, "unknown units");
    expect_error(ev5_variant("nfp", ev5_row, "1|93|AC|NA|FLLR|XG|SEC|G'S|2800|X|X|800|21|57.09|zero|19|100|AM|P|SMALL",
                             curve(20, 0, 1e-4, -1)), 21, "NFP");
    expect_error(ev5_variant("noend", "----- END -----", "", curve(20, 0, 1e-4, -1)), 22, "END");
}

/* Refused at the curve file's line: fewer samples than NLP says, a time step
 * other than DELT, a gap, a NaN. */
static void a_curve_unlike_its_header_is_refused_at_its_line(void)
{
    const char *small = "1|93|AC|NA|FLLR|XG|SEC|G'S|2800|X|X|800|21|57.09|0|19|100|AM|P|SMALL";
    expect_error_in(ev5_variant("count", ev5_row, "1|93|AC|NA|FLLR|XG|SEC|G'S|2800|X|X|800|21|57.09|0|24|100|AM|P|SMALL",
                                curve(20, 0, 1e-4, -1)), curve_of("count"), 20, "NLP");
    expect_error_in(ev5_variant("delt", ev5_row, "1|93|AC|NA|FLLR|XG|SEC|G'S|2800|X|X|800|21|57.09|0|19|50|AM|P|SMALL",
                                curve(20, 0, 1e-4, -1)), curve_of("delt"), 2, "irregular time step");
    expect_error_in(ev5_variant("gap", ev5_row, small, curve(21, 0, 1e-4, 7)), curve_of("gap"), 8,
                    "irregular time step");
    expect_error_in(ev5_variant("nan", ev5_row, small, "0.0\t1\n0.0001\tnan\n"), curve_of("nan"), 2,
                    "not a finite number");
}

/* The curve file given, its header missing: refused. */
static void a_curve_without_its_header_is_refused(void)
{
    expect_error(put_file("lonely.093", curve(20, 0, 1e-4, -1)), 0, "header");
}

/* A CSV with a comment line and a header reads: 10 samples of one axis at
 * 1 ms from -2 ms, its values, no mass or speed. */
static void a_csv_with_a_comment_and_a_header_reads(void)
{
    record_t r;
    char err[512];
    const char *p = put_file("one.csv", "# comment\ntime_s,accel_g\n-0.002,0\n-0.001,0.5\n0,1\n0.001,-2\n0.002,-4\n"
                                       "0.003,-8\n0.004,-16\n0.005,-8\n0.006,-4\n0.007,0\n");
    CHECK(record_read(&r, p, err, sizeof err) == 0, "one.csv: %s", err);
    CHECK(r.n == 10 && r.axes == 1, "one.csv: %zu samples, %d axes", r.n, r.axes);
    CHECK_NEAR(r.dt_s, 0.001, 1e-15, "CSV interval");
    CHECK_NEAR(r.t0_s, -0.002, 1e-15, "CSV t0");
    CHECK(r.ch[REC_AX] && r.ch[REC_AX][6] == -16.0 && !r.ch[REC_AY], "CSV values");
    CHECK(r.mass_kg == 0 && r.v0_kmh == 0, "CSV has no mass or speed");
    record_free(&r);
}

/* A byte order mark (before the header or a comment), the header's case and
 * blanks are tolerated. */
static void a_byte_order_mark_header_case_and_blanks_are_tolerated(void)
{
    record_t r;
    char err[512];
    const char *p = put_file("bom.csv", "\xEF\xBB\xBFTime_s, Accel_g\n0,1\n1e-3,2\n2e-3,3\n3e-3,4\n4e-3,5\n5e-3,6\n6e-3,7\n7e-3,8\n8e-3,9\n9e-3,10\n");
    CHECK(record_read(&r, p, err, sizeof err) == 0 && r.n == 10 && r.ch[REC_AX][9] == 10,
          "byte order mark, header case and blanks tolerated: %s", err);
    record_free(&r);

    p = put_file("bomc.csv", "\xEF\xBB\xBF# exported\ntime_s,accel_g\n0,1\n1e-3,2\n2e-3,3\n3e-3,4\n4e-3,5\n5e-3,6\n6e-3,7\n7e-3,8\n8e-3,9\n9e-3,10\n");
    CHECK(record_read(&r, p, err, sizeof err) == 0 && r.n == 10 && r.ch[REC_AX][0] == 1,
          "byte order mark before a comment line: %s", err);
    record_free(&r);
}

/* Three axes and a yaw rate read from a CSV with CRLF line ends. */
static void three_axes_and_yaw_read_from_crlf_lines(void)
{
    record_t r;
    char err[512];
    char text[4096] = "time_s,accel_g,ay_g,az_g,yaw_dps\r\n";
    for (int i = 0; i < 12; i++) {
        size_t k = strlen(text);
        snprintf(text + k, sizeof text - k, "%.4f,%d,%d,%d,%d\r\n", 1e-4 * i, -i, 2 * i, 3 * i, 4 * i);
    }
    const char *p = put_file("three.csv", text);
    CHECK(record_read(&r, p, err, sizeof err) == 0, "three.csv: %s", err);
    CHECK(r.n == 12 && r.axes == 3, "three.csv: %zu samples, %d axes", r.n, r.axes);
    CHECK(r.ch[REC_AY][11] == 22 && r.ch[REC_AZ][11] == 33 && r.ch[REC_YAW][11] == 44, "three axes and yaw");
    record_free(&r);
}

/* A bad CSV is refused at its line: no header, a header without units, a
 * value that is not a finite number, a wrong field count, an irregular or
 * backward step, too few samples. */
static void a_bad_csv_is_refused_at_its_line(void)
{
    const char *rows = "0,0\n0.001,0\n0.002,0\n0.003,0\n0.004,0\n0.005,0\n0.006,0\n0.007,0\n0.008,0\n0.009,0\n";
    char t2[4096];
    expect_error(put_file("nohdr.csv", rows), 1, "missing header");
    expect_error(put_file("empty.csv", ""), 0, "missing header");
    expect_error(put_file("badhdr.csv", "time,accel\n0,0\n"), 1, "names no unit");
    snprintf(t2, sizeof t2, "time_s,accel_g\n0,0\n0.001,abc\n%s", rows);
    expect_error(put_file("nonnum.csv", t2), 3, "not a finite number");
    snprintf(t2, sizeof t2, "time_s,accel_g\n0,0\n0.001,nan\n");
    expect_error(put_file("nan.csv", t2), 3, "not a finite number");
    snprintf(t2, sizeof t2, "time_s,accel_g\n0,0\n0.001,inf\n");
    expect_error(put_file("inf.csv", t2), 3, "not a finite number");
    expect_error(put_file("fields.csv", "time_s,accel_g\n0,0\n0.001,1,2\n"), 3, "3 fields");
    expect_error(put_file("irregular.csv", "time_s,accel_g\n0,0\n0.001,0\n0.002,0\n0.004,0\n0.005,0\n"), 5,
                 "irregular time step");
    expect_error(put_file("back.csv", "time_s,accel_g\n0,0\n-0.001,0\n"), 3, "does not increase");
    expect_error(put_file("few.csv", "time_s,accel_g\n0,0\n0.001,0\n0.002,0\n"), 4, "need at least");
}

/* Drift: steps growing by 0.1% each stay within 5% of the first for 40
 * steps, but the times bow 0.2 intervals off the straight line: refused. */
static void times_drifting_off_the_line_are_refused(void)
{
    char t3[4096] = "time_s,accel_g\n0,0\n";
    double t = 0;
    for (int i = 0; i < 40; i++) {
        t += 0.001 * (1 + 0.001 * i);
        size_t k = strlen(t3);
        snprintf(t3 + k, sizeof t3 - k, "%.6f,0\n", t);
    }
    expect_error(put_file("drift.csv", t3), -1, "drifts");
}

/* A file that cannot be opened is refused, named. */
static void a_file_that_cannot_be_opened_is_refused(void)
{
    expect_error("/nonexistent/file.csv", 0, "cannot open");
}

/* An ISO-MME channel file's header; its unit is the format's argument. */
static const char *const mme_head = "Name of the channel         :test\nLaboratory channel code     :NOVALUE\n"
                                    "Unit                        :%s\nSampling interval           :0.0001\n"
                                    "Time of first sample        :-0.001\nNumber of samples           :12\n";

/* The ISO-MME test T1, written once: 1500 kg at 15 m/s; four channels, the
 * head's X first, the vehicle's X in m/s**2, Y and Z in g. Its folder's path. */
static const char *mme_t1(void)
{
    static char path[256];
    if (path[0]) return path;
    mme_folder("T1");
    put_file("T1/T1.mme", "Data format edition number  :1.6\nLaboratory test ref. number :T1\n"
                          "Mass test object 1          :1500 kg\nVelocity test object 1      :15.0\n");
    put_file("T1/Channel/T1.chn", "Instrumentation standard    :ISO 6487\nNumber of channels          :4\n"
                                  "Name of channel 001         :11HEAD0000H3ACXP / head\n"
                                  "Name of channel 002         :10VEHCCG0000ACXP\n"
                                  "Name of channel 003         :10VEHCCG0000ACYP / y\n"
                                  "Name of channel 004         :10VEHCCG0000ACZP / z\n");
    for (int c = 1; c <= 4; c++) {
        char text[2048], name[64];
        size_t k = (size_t)snprintf(text, sizeof text, mme_head, c == 2 ? "m/s**2" : "g");
        for (int i = 0; i < 12; i++) k += (size_t)snprintf(text + k, sizeof text - k, "%.17g\n",
                                                             c == 2 ? -9.80665 * i : (double)(c * 100 + i));
        snprintf(name, sizeof name, "T1/Channel/T1.%03d", c);
        put_file(name, text);
    }
    snprintf(path, sizeof path, "%s/T1", dir);
    return path;
}

/* An ISO-MME folder reads the vehicle's channels (not the head's), X
 * converted from m/s**2 to g, with its interval, first sample, mass and
 * velocity (15 m/s = 54 km/h). */
static void an_iso_mme_folder_reads_the_vehicle_s_channels(void)
{
    record_t r;
    char err[512];
    CHECK(record_read(&r, mme_t1(), err, sizeof err) == 0, "ISO-MME folder: %s", err);
    CHECK(r.n == 12 && r.axes == 3, "MME: %zu samples, %d axes", r.n, r.axes);
    if (r.n == 12 && r.axes == 3) {
        CHECK_NEAR(r.ch[REC_AX][5], -5.0, 1e-12, "m/s**2 converted to g (vehicle X, not the head)");
        CHECK_NEAR(r.ch[REC_AY][5], 305, 0, "vehicle Y channel");
        CHECK_NEAR(r.ch[REC_AZ][5], 405, 0, "vehicle Z channel");
    }
    CHECK_NEAR(r.dt_s, 1e-4, 1e-15, "MME interval");
    CHECK_NEAR(r.t0_s, -0.001, 1e-15, "MME first sample");
    CHECK_NEAR(r.mass_kg, 1500, 0, "MME mass");
    CHECK_NEAR(r.v0_kmh, 54.0, 1e-9, "MME velocity 15 m/s = 54 km/h");
    record_free(&r);
}

/* The test's .mme file reads as its folder does. */
static void an_iso_mme_file_reads_as_its_folder(void)
{
    char path[300];
    record_t r;
    char err[512];
    snprintf(path, sizeof path, "%s/T1.mme", mme_t1());
    CHECK(record_read(&r, path, err, sizeof err) == 0, "ISO-MME .mme file: %s", err);
    record_free(&r);
}

/* An unknown unit on a channel is refused at its line of that channel's
 * file, with no partial record. */
static void an_unknown_mme_unit_is_refused_at_its_line(void)
{
    const char *t1 = mme_t1();
    char err[512];
    char text[2048];
    size_t k = (size_t)snprintf(text, sizeof text, mme_head, "furlong/fortnight");
    for (int i = 0; i < 12; i++) k += (size_t)snprintf(text + k, sizeof text - k, "0\n");
    const char *bad = put_file("T1/Channel/T1.002", text);
    record_t r2;
    CHECK(record_read(&r2, t1, err, sizeof err) == -1, "MME unknown unit fails");
    char want[300];
    snprintf(want, sizeof want, "%s:3: unknown acceleration unit", bad);
    CHECK(strstr(err, want) != NULL, "MME error '%s' names %s", err, want);
    CHECK(empty(&r2), "MME: no partial record");
}

/* CSV as labs write it: a lab export with columns named with units
 * (Time (s), ACXD (g), Temp (C)), written once; its path. */
static const char *lab_export(void)
{
    static char path[256];
    if (path[0]) return path;
    char text[4096];
    size_t k = (size_t)snprintf(text, sizeof text, "# lab export\nTime (s),ACXD (g),Temp (C)\n");
    for (int i = 0; i < 12; i++) k += (size_t)snprintf(text + k, sizeof text - k, "%.4f,%d,20\n", 1e-4 * i, -i);
    snprintf(path, sizeof path, "%s", put_file("named.csv", text));
    return path;
}

/* The acceleration column is the one whose unit is one (ACXD (g)); the
 * column's name is kept. */
static void the_acceleration_column_is_found_by_its_unit(void)
{
    record_t r;
    char err[1024];
    CHECK(record_read(&r, lab_export(), err, sizeof err) == 0, "`Time (s),ACXD (g)`: %s", err);
    CHECK(r.n == 12 && r.ch[REC_AX][11] == -11 && fabs(r.dt_s - 1e-4) < 1e-15, "ACXD is the acceleration column");
    CHECK(!strcmp(r.chan.code, "ACXD (g)"), "the column's name kept: %s", r.chan.code);
    record_free(&r);
}

/* Columns are chosen by name or number (--accel-col ACXD --time-col 1). */
static void columns_are_chosen_by_name_or_number(void)
{
    record_t r;
    char err[1024];
    rec_opts_t o = {.accel_col = "ACXD", .time_col = "1"};
    CHECK(record_read_opts(&r, lab_export(), &o, err, sizeof err) == 0 && r.ch[REC_AX][3] == -3,
          "--accel-col ACXD --time-col 1: %s", err);
    record_free(&r);
}

/* A chosen column must be an acceleration and must exist: refused at the
 * header's line. */
static void a_chosen_column_must_exist_and_be_an_acceleration(void)
{
    const char *p = lab_export();
    rec_opts_t o = {.accel_col = "3"};
    expect_refusal(p, &o, p, 2, "unit `C` is not an acceleration");
    o = (rec_opts_t){.accel_col = "nope"};
    expect_refusal(p, &o, p, 2, "no column `nope`");
}

/* `;` with decimal commas, time in ms and acceleration in m/s^2: 0,1 ms
 * steps = 1e-4 s, -19,6133 m/s^2 = -2 g. */
static void semicolons_with_decimal_commas_read_in_ms_and_m_s2(void)
{
    char text[4096];
    record_t r;
    char err[1024];
    size_t k = (size_t)snprintf(text, sizeof text, "Zeit [ms];a [m/s^2]\n");
    for (int i = 0; i < 12; i++) k += (size_t)snprintf(text + k, sizeof text - k, "%d,%d;-19,6133\n", i / 10, i % 10);
    const char *p = put_file("semicolon.csv", text);
    CHECK(record_read(&r, p, err, sizeof err) == 0, "`;` with decimal commas, ms and m/s^2: %s", err);
    CHECK(r.n == 12 && fabs(r.dt_s - 1e-4) < 1e-12 && fabs(r.ch[REC_AX][5] + 2.0) < 1e-9,
          "0,1 ms steps = 1e-4 s; -19,6133 m/s^2 = -2 g: %g %g", r.dt_s, r.n ? r.ch[REC_AX][5] : 0);
    record_free(&r);
}

/* Tab-separated columns without units are refused, read when the units are
 * given (--time-unit ms --accel-unit g), refused when the given one is not
 * an acceleration. */
static void units_may_be_given_when_the_header_has_none(void)
{
    char text[4096];
    record_t r;
    char err[1024];
    size_t k = (size_t)snprintf(text, sizeof text, "t\ta\n");
    for (int i = 0; i < 12; i++) k += (size_t)snprintf(text + k, sizeof text - k, "%d\t%d\n", i, i);
    const char *p = put_file("tab.csv", text);
    expect_error(p, 1, "names no unit");
    rec_opts_t o = {.time_unit = "ms", .accel_unit = "g"};
    CHECK(record_read_opts(&r, p, &o, err, sizeof err) == 0 && fabs(r.dt_s - 1e-3) < 1e-15 && r.ch[REC_AX][7] == 7,
          "tabs, --time-unit ms --accel-unit g: %s", err);
    record_free(&r);
    o = (rec_opts_t){.time_unit = "ms", .accel_unit = "s"};
    expect_refusal(p, &o, p, 1, "is not an acceleration");
}

/* Header values outside the limits table (io/limits.h) are refused naming
 * the file, line, field and limit: speed, mass, a negative mass, the
 * sampling rate. */
static void ev5_header_values_outside_their_limits_are_refused(void)
{
    const char *c20 = curve(20, 0, 1e-4, -1);
    const char *p = ev5_variant("spd", "|OTH|OTH|57.09|", "|OTH|OTH|1e30|", c20);
    expect_error(p, 5, "CLSSPD = 1e+30 km/h is outside the plausible speed 0.1..300 km/h");
    p = ev5_variant("twt", "|AF|1719|", "|AF|1e30|", c20);
    expect_error(p, 7, "VEHTWT = 1e+30 kg is outside the plausible mass 1..100000 kg");
    p = ev5_variant("neg", "|AF|1719|", "|AF|-1719|", c20);
    expect_error(p, 7, "VEHTWT = -1719 kg: a mass is not negative");
    p = ev5_variant("delt", "|-500|2999|100|AM|P|LEFT", "|-500|2999|1e-30|AM|P|LEFT", c20);
    expect_error(p, 21, "1/DELT = 1e+36 Hz is outside the plausible sampling rate");
}

/* Overridden on the command line (--mass), the header's value is ignored,
 * with a warning. */
static void a_mass_given_overrides_the_header_s_with_a_warning(void)
{
    record_t r;
    char err[1024];
    const char *p = ev5_variant("twt2", "|AF|1719|", "|AF|1e30|", curve(3500, -0.05, 1e-4, -1));
    rec_opts_t o = {.mass_kg = 1500};
    CHECK(record_read_opts(&r, p, &o, err, sizeof err) == 0 && r.mass_kg == 1500 && strstr(r.warn, "ignored"),
          "--mass over VEHTWT 1e30: %s %s", err, r.warn);
    record_free(&r);
}

/* VEHTWT 0 means not given: read, the mass unknown, said. */
static void a_zero_mass_is_unknown_and_said(void)
{
    record_t r;
    char err[1024];
    const char *p = ev5_variant("twt0", "|AF|1719|", "|AF|0|", curve(3500, -0.05, 1e-4, -1));
    CHECK(record_read(&r, p, err, sizeof err) == 0 && r.mass_kg == 0 && strstr(r.warn, "no mass for vehicle 1"),
          "VEHTWT 0: unknown, said: %s %s", err, r.warn);
    record_free(&r);
}

/* The ISO-MME test P: one vehicle X channel of 12 samples in g at 0.1 ms;
 * its .mme file written by each case. One folder through the cases below,
 * in order. */
static char p_chan[256];   /* its channel file P/Channel/P.001 */
static const char *mme_p(void)
{
    static char path[256];
    if (path[0]) return path;
    char text[512];
    mme_folder("P");
    put_file("P/Channel/P.chn", "Number of channels :1\nName of channel 001 :10VEHC000000ACX0\n");
    size_t k = (size_t)snprintf(text, sizeof text, "Unit :g\nSampling interval :1e-4\nTime of first sample :0\nNumber of samples :12\n");
    for (int i = 0; i < 12; i++) k += (size_t)snprintf(text + k, sizeof text - k, "%d\n", -i);
    snprintf(p_chan, sizeof p_chan, "%s", put_file("P/Channel/P.001", text));
    snprintf(path, sizeof path, "%s/P", dir);
    return path;
}

/* ISO-MME test fields outside their limits, or in unknown units, are
 * refused at their line of the .mme file. */
static void mme_test_fields_outside_their_limits_are_refused(void)
{
    static const struct { const char *line, *what; } mme_bad[] = {
        {"Mass test object 1          :1e30", "Mass test object 1 = 1e+30 kg is outside the plausible mass"},
        {"Mass test object 1          :-3 kg", "a mass is not negative"},
        {"Velocity test object 1      :1e30", "is outside the plausible speed"},
        {"Velocity test object 1      :35 furlongs", "speed unit `furlongs`"},
        {"Mass test object 1          :12 stone", "mass unit `stone`"},
    };
    const char *path = mme_p();
    char text[512];
    for (size_t i = 0; i < sizeof mme_bad / sizeof *mme_bad; i++) {
        snprintf(text, sizeof text, "Title :P\n%s\n", mme_bad[i].line);
        const char *mme = put_file("P/P.mme", text);
        expect_error_in(path, mme, 2, mme_bad[i].what);
    }
}

/* A mass of 0 kg is unknown and said; 35 mph = 56.32704 km/h. */
static void mme_zero_mass_is_unknown_and_mph_is_converted(void)
{
    record_t r;
    char err[1024];
    const char *path = mme_p();
    put_file("P/P.mme", "Mass test object 1 :0 kg\nVelocity test object 1 :35 mph\n");
    CHECK(record_read(&r, path, err, sizeof err) == 0 && r.mass_kg == 0 && fabs(r.v0_kmh - 56.32704) < 1e-9 &&
              strstr(r.warn, "no mass"), "0 kg unknown and said; 35 mph = 56.32704 km/h: %s %g %s", err, r.v0_kmh, r.warn);
    record_free(&r);
}

/* A sampling rate outside the plausible one is refused: on an ISO-MME
 * channel at its line, on a CSV (1 Hz) for the whole file. */
static void a_sampling_rate_outside_the_plausible_is_refused(void)
{
    char text[512];
    const char *path = mme_p();
    snprintf(text, sizeof text, "Unit :g\nSampling interval :1e-12\nTime of first sample :0\nNumber of samples :12\n");
    put_file("P/Channel/P.001", text);
    expect_error_in(path, p_chan, 2, "1/Sampling interval = 1e+12 Hz is outside the plausible sampling rate");
    size_t k = (size_t)snprintf(text, sizeof text, "time_s,accel_g\n");
    for (int i = 0; i < 12; i++) k += (size_t)snprintf(text + k, sizeof text - k, "%d,0\n", i);
    expect_error(put_file("slow.csv", text), 0, "1/interval = 1 Hz is outside the plausible sampling rate");
}

/* NUL bytes are refused at their line and column (also endless /dev/zero). */
static void a_nul_byte_is_refused_at_its_line_and_column(void)
{
    static const char nul[] = "time_s,accel_g\n0,0\n0.001,1\0 junk\n0.002,2\n";
    expect_error(put_bytes("nul.csv", nul, sizeof nul - 1), 3, "NUL byte at column 8");
    expect_error("/dev/zero", 1, "NUL byte at column 1");
}

/* A line longer than the reader's bound (4094 bytes) is refused at its line. */
static void a_line_longer_than_4094_bytes_is_refused(void)
{
    char *lng = malloc(REC_LINE_MAX + 100);
    memset(lng, '1', REC_LINE_MAX + 99);
    lng[REC_LINE_MAX + 99] = 0;
    memcpy(lng, "time_s,accel_g\n", 15);
    expect_error(put_file("long.csv", lng), 2, "line longer than 4094 bytes");
    free(lng);
}

/* Subnormal samples are numbers, read exactly. */
static void subnormal_samples_are_numbers(void)
{
    record_t r;
    char err[1024];
    char text[4096];
    size_t k = (size_t)snprintf(text, sizeof text, "time_s,accel_g\n");
    for (int i = 0; i < 12; i++) k += (size_t)snprintf(text + k, sizeof text - k, "%.4f,%s\n", 1e-4 * i, i == 3 ? "4.9e-324" : "1e-310");
    CHECK(record_read(&r, put_file("denormal.csv", text), err, sizeof err) == 0 && r.ch[REC_AX][3] == 4.9e-324 &&
              r.ch[REC_AX][4] == 1e-310, "subnormal samples are numbers: %s", err);
    record_free(&r);
}

/* A byte order mark on the EV5 header and on its curve is accepted. */
static void a_byte_order_mark_on_the_ev5_header_and_curve_is_accepted(void)
{
    record_t r;
    char err[1024];
    static char bom[1 << 18] = "\xEF\xBB\xBF";
    strcat(bom, curve(3500, -0.05, 1e-4, -1));
    const char *p = ev5_variant("bom", "# Source", "\xEF\xBB\xBF# Source", bom);
    CHECK(record_read(&r, p, err, sizeof err) == 0 && r.n == 3500, "BOM on the EV5 header and curve: %s", err);
    record_free(&r);
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/test_record.XXXXXX");
    if (!mkdtemp(dir)) return 1;
    nhtsa_header_gives_rate_start_mass_and_speed();
    nhtsa_curve_is_awk_s();
    nhtsa_time_zero_at_sample_500_and_the_name_from_test();
    a_small_ev5_pair_reads();
    two_vehicles_give_the_mass_of_the_sensor_s();
    a_bad_ev5_header_is_refused_at_its_line();
    a_curve_unlike_its_header_is_refused_at_its_line();
    a_curve_without_its_header_is_refused();
    a_csv_with_a_comment_and_a_header_reads();
    a_byte_order_mark_header_case_and_blanks_are_tolerated();
    three_axes_and_yaw_read_from_crlf_lines();
    a_bad_csv_is_refused_at_its_line();
    times_drifting_off_the_line_are_refused();
    a_file_that_cannot_be_opened_is_refused();
    an_iso_mme_folder_reads_the_vehicle_s_channels();
    an_iso_mme_file_reads_as_its_folder();
    an_unknown_mme_unit_is_refused_at_its_line();
    the_acceleration_column_is_found_by_its_unit();
    columns_are_chosen_by_name_or_number();
    a_chosen_column_must_exist_and_be_an_acceleration();
    semicolons_with_decimal_commas_read_in_ms_and_m_s2();
    units_may_be_given_when_the_header_has_none();
    ev5_header_values_outside_their_limits_are_refused();
    a_mass_given_overrides_the_header_s_with_a_warning();
    a_zero_mass_is_unknown_and_said();
    mme_test_fields_outside_their_limits_are_refused();
    mme_zero_mass_is_unknown_and_mph_is_converted();
    a_sampling_rate_outside_the_plausible_is_refused();
    a_nul_byte_is_refused_at_its_line_and_column();
    a_line_longer_than_4094_bytes_is_refused();
    subnormal_samples_are_numbers();
    a_byte_order_mark_on_the_ev5_header_and_curve_is_accepted();
    record_free(&nhtsa_rec[0]);
    record_free(&nhtsa_rec[1]);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0) printf("note: could not remove %s\n", dir);
    return check_done("test_record");
}
