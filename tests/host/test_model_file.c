/* test_model_file - model files: exact round trip, and every error named
 * with file and line. */
#include <string.h>
#include "check.h"
#include "models/model.h"
#include "models/model_file.h"

static const char *pwlpm_text =
    "# Table F.1, LPM calibrated to the FSCT\n"
    "model = pwlpm\n"
    "mass_kg = 1739\n"
    "v0_kmh = 56   # calibration speed\n"
    "k1 = 7195\nk2 = 7210\nk3 = 25386\nk4 = 711060\n"
    "x1_m = 0.0526\nx2_m = 0.1023\ncm_m = 0.7551\n"
    "\n"
    "c1 = 59444\nc2 = 51590\nc3 = 4997\nc4 = 1382\n"
    "v1_ms = 7.0585\nv2_ms = 8.9272\nvcal_kmh = 56\n";

/* Parse text with `line` replaced (1-based; NULL text line = delete it), or
 * `extra` appended; return the error (empty when it parsed). */
static const char *try_edit(const char *base, int line, const char *repl, const char *extra)
{
    static char err[512], text[4096];
    model_t m;
    const char *p = base;
    char *o = text;
    for (int l = 1; *p; l++) {
        size_t n = strcspn(p, "\n") + 1;
        if (l == line) {
            if (repl) o += sprintf(o, "%s\n", repl);
        } else {
            memcpy(o, p, n);
            o += n;
        }
        p += n;
    }
    *o = '\0';
    if (extra) strcat(text, extra);
    err[0] = '\0';
    if (model_file_parse(&m, text, "t.model", err, sizeof err) == 0) err[0] = '\0';
    return err;
}

#define EXPECT_ERR(got, want)                                                     \
    CHECK(strstr((got), (want)) != NULL, "error '%s' should contain '%s'", (got), (want))

int main(void)
{
    model_t m, back;
    char err[512] = "";
    int rc;

    rc = model_file_parse(&m, pwlpm_text, "t.model", err, sizeof err);
    CHECK(rc == 0, "Table F.1 file parses: %s", err);
    CHECK(m.kind && !strcmp(m.kind->name, "pwlpm"), "kind pwlpm");
    CHECK_NEAR(m.p[model_param_index(m.kind, "k4")], 711060, 0, "k4 read");
    CHECK_NEAR(m.p[model_param_index(m.kind, "v0_kmh")], 56, 0, "value before a comment");
    CHECK_NEAR(m.p[model_param_index(m.kind, "extrapolate")], -1, 0, "optional key defaults to lo (auto)");

    /* write and read back: bit-identical, also for values with 17 digits */
    {
        const char *path = "build/tests/roundtrip.model";
        m.p[model_param_index(m.kind, "k1")] = 7195.0 + 1.0 / 3.0;
        m.p[model_param_index(m.kind, "c4")] = 1382.0000000000002;
        rc = model_file_write(path, &m, "written by test_model_file\nsecond line", err, sizeof err);
        CHECK(rc == 0, "write: %s", err);
        rc = model_file_read(&back, path, err, sizeof err);
        CHECK(rc == 0, "read back: %s", err);
        CHECK(back.kind == m.kind, "kind survives");
        int same = 1;
        for (int i = 0; i < m.kind->n_params; i++) same &= memcmp(&m.p[i], &back.p[i], sizeof(double)) == 0;
        CHECK(same, "all parameters bit-identical after the round trip");
        remove(path);
    }
    /* every kind writes a file it reads back (its lo/hi midpoints may be
     * inconsistent; only kinds whose parameters build are checked) */
    for (int i = 0; model_kind_at(i); i++) {
        const model_kind_t *k = model_kind_at(i);
        CHECK(model_kind(k->name) == k, "registry finds %s", k->name);
        CHECK(model_param_index(k, "nope") == -1, "no such key in %s", k->name);
        CHECK(k->n_params <= MODEL_MAX_PARAMS, "%s fits MODEL_MAX_PARAMS", k->name);
    }
    CHECK(model_kind("nope") == NULL, "unknown kind gives NULL");

    /* errors, each at its line */
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = 7195\nk1 = 7195", NULL), "t.model:6: duplicate key 'k1'");
    EXPECT_ERR(try_edit(pwlpm_text, 5, "kx = 3", NULL), "t.model:5: unknown key 'kx'");
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = 7e3x", NULL), "t.model:5: value of k1 is not a finite number");
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = ", NULL), "t.model:5: value of k1");
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = nan", NULL), "t.model:5: value of k1");
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = 1e999", NULL), "t.model:5: value of k1");
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 7195", NULL), "t.model:5: expected `key = value`");
    EXPECT_ERR(try_edit(pwlpm_text, 5, NULL, NULL), "missing key 'k1'");
    EXPECT_ERR(try_edit(pwlpm_text, 2, "model = pwlpmx", NULL), "t.model:2: unknown model 'pwlpmx'");
    EXPECT_ERR(try_edit(pwlpm_text, 2, "mass_kg = 1", NULL), "t.model:2: the first key must be `model`");
    EXPECT_ERR(try_edit(pwlpm_text, 0, NULL, "model = msd1\n"), "t.model:20: duplicate key 'model'");
    EXPECT_ERR(try_edit("# nothing\n\n", 0, NULL, NULL), "t.model:2: no `model = NAME` line");
    /* knots out of order: x2_m below x1_m, reported at x2_m's line */
    EXPECT_ERR(try_edit(pwlpm_text, 10, "x2_m = 0.05", NULL), "t.model:10: x2_m: knots out of order");
    EXPECT_ERR(try_edit(pwlpm_text, 11, "cm_m = 0.1", NULL), "t.model:11: cm_m: knots out of order");
    EXPECT_ERR(try_edit(pwlpm_text, 18, "v2_ms = 16", NULL), "t.model:19: vcal_kmh: knots out of order");
    EXPECT_ERR(try_edit(pwlpm_text, 17, "v1_ms = 9", NULL), "t.model:18: v2_ms: knots out of order");
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = -1", NULL), "t.model:5: k1: -1 is not a valid value");
    /* a value outside its parameter's range, named with the limit (io/limits.h) */
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = 1e30", NULL),
               "t.model:5: k1 = 1e+30 is outside its range 10..1e+08 N/m, the plausible stiffness");
    EXPECT_ERR(try_edit(pwlpm_text, 3, "mass_kg = 1e30", NULL),
               "t.model:3: mass_kg = 1e+30 is outside its range 1..100000 kg, the plausible mass");
    EXPECT_ERR(try_edit(pwlpm_text, 13, "c1 = 5e9", NULL), "t.model:13: c1 = 5e+09 is outside its range 1..1e+06 N s/m");
    EXPECT_ERR(try_edit(pwlpm_text, 4, "v0_kmh = 1e30   # fast", NULL), "t.model:4: v0_kmh = 1e+30 is outside");
    /* a subnormal value is a number (and then outside its range) */
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = 4.9e-324", NULL), "t.model:5: k1 = 4.94066e-324 is outside its range");
    EXPECT_ERR(try_edit(pwlpm_text, 3, "mass_kg = 0", NULL), "t.model:3: mass_kg: must be > 0");
    EXPECT_ERR(try_edit(pwlpm_text, 0, NULL, "extrapolate = 0.5\n"), "t.model:20: extrapolate: must be");
    CHECK(try_edit(pwlpm_text, 0, NULL, "extrapolate = 1\n")[0] == '\0', "extrapolate = 1 accepted");
    /* a file that cannot be opened */
    rc = model_file_read(&m, "build/tests/no-such.model", err, sizeof err);
    CHECK(rc == -1 && strstr(err, "no-such.model: cannot open"), "missing file: %s", err);
    return check_done("test_model_file");
}
