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

static model_t f1;   /* the Table F.1 file, parsed once */

/* The Table F.1 file parsed once (its CHECK counted once). */
static const model_t *table_f1(void)
{
    static int read;
    if (!read) {
        read = 1;
        char err[512] = "";
        int rc = model_file_parse(&f1, pwlpm_text, "t.model", err, sizeof err);
        CHECK(rc == 0, "Table F.1 file parses: %s", err);
    }
    return &f1;
}

/* The Table F.1 file parses to a pwlpm with its values (k4 711060). */
static void table_f1_file_parses_to_its_pwlpm(void)
{
    const model_t *m = table_f1();
    CHECK(m->kind && !strcmp(m->kind->name, "pwlpm"), "kind pwlpm");
    CHECK_NEAR(m->p[model_param_index(m->kind, "k4")], 711060, 0, "k4 read");
}

/* A comment may follow a value on its line. */
static void a_comment_may_follow_a_value(void)
{
    const model_t *m = table_f1();
    CHECK_NEAR(m->p[model_param_index(m->kind, "v0_kmh")], 56, 0, "value before a comment");
}

/* An optional key left out takes its lower bound (extrapolate: -1, auto). */
static void an_optional_key_defaults_to_its_lower_bound(void)
{
    const model_t *m = table_f1();
    CHECK_NEAR(m->p[model_param_index(m->kind, "extrapolate")], -1, 0, "optional key defaults to lo (auto)");
}

/* Written and read back, a model is bit-identical, also for values with 17
 * digits, under a two-line comment. */
static void write_and_read_back_is_bit_identical(void)
{
    const char *path = "build/tests/roundtrip.model";
    model_t m = *table_f1(), back;
    char err[512] = "";
    m.p[model_param_index(m.kind, "k1")] = 7195.0 + 1.0 / 3.0;
    m.p[model_param_index(m.kind, "c4")] = 1382.0000000000002;
    int rc = model_file_write(path, &m, "written by test_model_file\nsecond line", err, sizeof err);
    CHECK(rc == 0, "write: %s", err);
    rc = model_file_read(&back, path, err, sizeof err);
    CHECK(rc == 0, "read back: %s", err);
    CHECK(back.kind == m.kind, "kind survives");
    int same = 1;
    for (int i = 0; i < m.kind->n_params; i++) same &= memcmp(&m.p[i], &back.p[i], sizeof(double)) == 0;
    CHECK(same, "all parameters bit-identical after the round trip");
    remove(path);
}

/* The registry finds every kind by its name; no kind has a key "nope" or
 * more parameters than MODEL_MAX_PARAMS. */
static void the_registry_finds_every_kind_by_its_name(void)
{
    for (int i = 0; model_kind_at(i); i++) {
        const model_kind_t *k = model_kind_at(i);
        CHECK(model_kind(k->name) == k, "registry finds %s", k->name);
        CHECK(model_param_index(k, "nope") == -1, "no such key in %s", k->name);
        CHECK(k->n_params <= MODEL_MAX_PARAMS, "%s fits MODEL_MAX_PARAMS", k->name);
    }
}

/* An unknown kind gives NULL. */
static void an_unknown_kind_gives_null(void)
{
    CHECK(model_kind("nope") == NULL, "unknown kind gives NULL");
}

/* A line's error names the file and the line: a duplicate key, an unknown
 * key, a value that is not a finite number, a line without `key = value`. */
static void a_bad_line_is_named_with_file_and_line(void)
{
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = 7195\nk1 = 7195", NULL), "t.model:6: duplicate key 'k1'");
    EXPECT_ERR(try_edit(pwlpm_text, 5, "kx = 3", NULL), "t.model:5: unknown key 'kx'");
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = 7e3x", NULL), "t.model:5: value of k1 is not a finite number");
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = ", NULL), "t.model:5: value of k1");
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = nan", NULL), "t.model:5: value of k1");
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = 1e999", NULL), "t.model:5: value of k1");
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 7195", NULL), "t.model:5: expected `key = value`");
}

/* A key left out is named. */
static void a_missing_key_is_named(void)
{
    EXPECT_ERR(try_edit(pwlpm_text, 5, NULL, NULL), "missing key 'k1'");
}

/* The file names a known model, in its first key, once. */
static void the_model_is_named_first_and_once(void)
{
    EXPECT_ERR(try_edit(pwlpm_text, 2, "model = pwlpmx", NULL), "t.model:2: unknown model 'pwlpmx'");
    EXPECT_ERR(try_edit(pwlpm_text, 2, "mass_kg = 1", NULL), "t.model:2: the first key must be `model`");
    EXPECT_ERR(try_edit(pwlpm_text, 0, NULL, "model = msd1\n"), "t.model:20: duplicate key 'model'");
    EXPECT_ERR(try_edit("# nothing\n\n", 0, NULL, NULL), "t.model:2: no `model = NAME` line");
}

/* Knots out of order (x2_m below x1_m, ...) are reported at the later
 * knot's line. */
static void knots_out_of_order_are_reported_at_the_later_knot(void)
{
    EXPECT_ERR(try_edit(pwlpm_text, 10, "x2_m = 0.05", NULL), "t.model:10: x2_m: knots out of order");
    EXPECT_ERR(try_edit(pwlpm_text, 11, "cm_m = 0.1", NULL), "t.model:11: cm_m: knots out of order");
    EXPECT_ERR(try_edit(pwlpm_text, 18, "v2_ms = 16", NULL), "t.model:19: vcal_kmh: knots out of order");
    EXPECT_ERR(try_edit(pwlpm_text, 17, "v1_ms = 9", NULL), "t.model:18: v2_ms: knots out of order");
}

/* A negative stiffness is not a valid value. */
static void a_negative_stiffness_is_not_a_valid_value(void)
{
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = -1", NULL), "t.model:5: k1: -1 is not a valid value");
}

/* A value outside its parameter's range is named with the limit (io/limits.h). */
static void a_value_outside_its_range_is_named_with_the_limit(void)
{
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = 1e30", NULL),
               "t.model:5: k1 = 1e+30 is outside its range 10..1e+08 N/m, the plausible stiffness");
    EXPECT_ERR(try_edit(pwlpm_text, 3, "mass_kg = 1e30", NULL),
               "t.model:3: mass_kg = 1e+30 is outside its range 1..100000 kg, the plausible mass");
    EXPECT_ERR(try_edit(pwlpm_text, 13, "c1 = 5e9", NULL), "t.model:13: c1 = 5e+09 is outside its range 1..1e+06 N s/m");
    EXPECT_ERR(try_edit(pwlpm_text, 4, "v0_kmh = 1e30   # fast", NULL), "t.model:4: v0_kmh = 1e+30 is outside");
}

/* A subnormal value is a number (and then outside its range). */
static void a_subnormal_value_is_a_number(void)
{
    EXPECT_ERR(try_edit(pwlpm_text, 5, "k1 = 4.9e-324", NULL), "t.model:5: k1 = 4.94066e-324 is outside its range");
}

/* The mass must be > 0. */
static void the_mass_must_be_positive(void)
{
    EXPECT_ERR(try_edit(pwlpm_text, 3, "mass_kg = 0", NULL), "t.model:3: mass_kg: must be > 0");
}

/* extrapolate takes its listed values: 0.5 refused, 1 accepted. */
static void extrapolate_takes_only_its_listed_values(void)
{
    EXPECT_ERR(try_edit(pwlpm_text, 0, NULL, "extrapolate = 0.5\n"), "t.model:20: extrapolate: must be");
    CHECK(try_edit(pwlpm_text, 0, NULL, "extrapolate = 1\n")[0] == '\0', "extrapolate = 1 accepted");
}

/* A file that cannot be opened is named. */
static void a_file_that_cannot_be_opened_is_named(void)
{
    model_t m;
    char err[512] = "";
    int rc = model_file_read(&m, "build/tests/no-such.model", err, sizeof err);
    CHECK(rc == -1 && strstr(err, "no-such.model: cannot open"), "missing file: %s", err);
}

int main(void)
{
    table_f1_file_parses_to_its_pwlpm();
    a_comment_may_follow_a_value();
    an_optional_key_defaults_to_its_lower_bound();
    write_and_read_back_is_bit_identical();
    the_registry_finds_every_kind_by_its_name();
    an_unknown_kind_gives_null();
    a_bad_line_is_named_with_file_and_line();
    a_missing_key_is_named();
    the_model_is_named_first_and_once();
    knots_out_of_order_are_reported_at_the_later_knot();
    a_negative_stiffness_is_not_a_valid_value();
    a_value_outside_its_range_is_named_with_the_limit();
    a_subnormal_value_is_a_number();
    the_mass_must_be_positive();
    extrapolate_takes_only_its_listed_values();
    a_file_that_cannot_be_opened_is_named();
    return check_done("test_model_file");
}
