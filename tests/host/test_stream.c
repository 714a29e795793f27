/* test_stream - replay from a stream against replay from the whole record.
 *
 * The reference is the whole-record path (record_read_opts + replay_run),
 * which test_record, test_logger_nhtsa and the CLI tests check against awk
 * and closed forms: a stream must describe the record as it does (set-up,
 * channel, sampling, warnings), give its report byte for byte, and fail with
 * its errors, FILE:LINE included, wherever in the file the bad row is.
 *
 * Then the long run: one hour of armed noise at 10 kHz before the shipped
 * crash (tests/long_record.h: 36,000,000 samples more) must give the
 * trigger 36,000,000 samples later at the same time from contact, a single
 * event, and the crash's figures, as NHTSA EV5 and as CSV, in a process
 * whose peak resident memory (getrusage) stays below 16 MB: the samples
 * alone would take 288 MB in memory. The tolerances on the figures are the
 * noise's doing: the logger's learnt zero level and filter state at contact
 * carry the hour's noise (sd 0.1 g) instead of the recording's 50 ms.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <sys/resource.h>
#include <unistd.h>
#include "check.h"
#include "long_record.h"
#include "io/record.h"
#include "replay/replay.h"

static char dir[512];

static const char *tmp(const char *name)
{
    static char p[4][1024];
    static int k;
    k = (k + 1) % 4;
    snprintf(p[k], sizeof p[k], "%s/%s", dir, name);
    return p[k];
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (f) { fputs(text, f); fclose(f); }
}

/* The shipped curve as CSV rows through awk-free C: sep between, optional
 * constant y and z columns, and a replacement for row `bad` (1-based data
 * row; 0 none). */
static void csv_of_shipped(const char *path, const char *header, const char *fmt3, long bad, const char *bad_row)
{
    FILE *in = fopen(LONG_SHIPPED ".093", "rb"), *out = fopen(path, "wb");
    char line[256];
    long k = 0;
    fprintf(out, "%s\n", header);
    while (in && fgets(line, sizeof line, in)) {
        double t, a;
        if (sscanf(line, "%lf %lf", &t, &a) != 2) continue;
        if (++k == bad) fprintf(out, "%s\n", bad_row);
        else fprintf(out, fmt3, t, a);
    }
    if (in) fclose(in);
    fclose(out);
}

/* The shipped pair as STEM.EV5 / STEM.093 with the row's DASTAT and comment
 * replaced (NULL: as shipped) and curve line `bad` replaced (0: none). */
static void ev5_copy(const char *stem, const char *dastat, long bad, const char *bad_line)
{
    char path[1024], line[4096];
    snprintf(path, sizeof path, "%s.EV5", stem);
    FILE *in = fopen(LONG_SHIPPED ".EV5", "rb"), *out = fopen(path, "wb");
    while (in && fgets(line, sizeof line, in)) {
        char *p = line;
        if (dastat && !strncmp(line, "1|93|", 5)) {
            for (int k = 0; k < 17; k++) p = strchr(p, '|') + 1;
            fprintf(out, "%.*s%s\n", (int)(p - line), line, dastat);
        } else
            fputs(line, out);
    }
    fclose(in);
    fclose(out);
    snprintf(path, sizeof path, "%s.093", stem);
    in = fopen(LONG_SHIPPED ".093", "rb");
    out = fopen(path, "wb");
    for (long k = 1; in && fgets(line, sizeof line, in); k++) fputs(k == bad ? bad_line : line, out);
    fclose(in);
    fclose(out);
}

static void same_record(const record_t *a, const record_t *b, const char *what)
{
    CHECK(a->n == b->n && a->dt_s == b->dt_s && a->t0_s == b->t0_s && a->axes == b->axes,
          "%s: sampling %zu %.17g %.17g %d, whole %zu %.17g %.17g %d", what, a->n, a->dt_s, a->t0_s, a->axes, b->n,
          b->dt_s, b->t0_s, b->axes);
    CHECK(a->mass_kg == b->mass_kg && a->v0_kmh == b->v0_kmh, "%s: mass, speed", what);
    CHECK(!strcmp(a->name, b->name) && !strcmp(a->path, b->path), "%s: name '%s' path '%s'", what, a->name, a->path);
    CHECK(!strcmp(a->warn, b->warn), "%s: warning '%s', whole '%s'", what, a->warn, b->warn);
    const rec_chan_t *x = &a->chan, *y = &b->chan;
    CHECK(x->number == y->number && !strcmp(x->code, y->code) && !strcmp(x->unit, y->unit) &&
              !strcmp(x->status, y->status) && x->failed == y->failed && x->valid_to_s == y->valid_to_s,
          "%s: channel %d %s", what, x->number, x->code);
    const rec_setup_t *s = &a->setup, *t = &b->setup;
    CHECK(s->test == t->test && s->barrier == t->barrier && s->other_kg == t->other_kg && s->given == t->given &&
              !strcmp(s->text, t->text),
          "%s: set-up", what);
    CHECK(a->ch[REC_AX] == NULL, "%s: a stream holds no samples", what);
}

/* Whole and streamed: the same record, report (JSON and text) and error. */
static void both(const char *path, const rec_opts_t *o, const char *what)
{
    static record_t w, s;
    static replay_result_t rw, rs;
    static char ew[1024], es[1024], jw[8192], js[8192];
    rec_stream_t *st = NULL;
    int rcw = record_read_opts(&w, path, o, ew, sizeof ew);
    if (rcw == 0) rcw = replay_run(&w, NULL, &rw, ew, sizeof ew);
    int rcs = record_stream_open(&st, &s, path, o, es, sizeof es);
    CHECK(rcs != 0, "%s: does not stream", what);
    if (rcs == 0) { record_free(&w); return; }
    if (rcs > 0) {
        if (rcw == 0) same_record(&s, &w, what);
        rcs = replay_stream(&s, st, NULL, &rs, es, sizeof es);
        record_stream_close(st);
    }
    CHECK((rcw == 0) == (rcs == 0), "%s: whole %d '%s', stream %d '%s'", what, rcw, ew, rcs, es);
    if (rcw != 0 || rcs != 0) {
        CHECK(!strcmp(ew, es), "%s: error '%s', whole '%s'", what, es, ew);
    } else {
        report_json(jw, sizeof jw, &rw.report, &rw.meta);
        report_json(js, sizeof js, &rs.report, &rs.meta);
        CHECK(!strcmp(jw, js), "%s: JSON\n  stream %s\n  whole  %s", what, js, jw);
        report_text(jw, sizeof jw, &rw.report, &rw.meta);
        report_text(js, sizeof js, &rs.report, &rs.meta);
        CHECK(!strcmp(jw, js), "%s: text report differs", what);
        CHECK(rs.samples == rw.samples && rs.ticks == rw.ticks && rs.record_ok == rw.record_ok, "%s: run", what);
    }
    record_free(&w);
    record_free(&s);
}

static void same_as_whole(void)
{
    rec_opts_t o = {0};
    both(LONG_SHIPPED ".EV5", NULL, "NHTSA 10146 .EV5");
    both(LONG_SHIPPED ".093", NULL, "NHTSA 10146 .093");
    o.v0_kmh = 50;
    o.mass_kg = 1500;
    both(LONG_SHIPPED ".EV5", &o, "EV5 with --v0 50 --mass 1500");
    csv_of_shipped(tmp("t.csv"), "time_s,accel_g", "%.6f,%.6f\n", 0, NULL);
    both(tmp("t.csv"), NULL, "CSV");
    o.v0_kmh = 57.09;
    o.mass_kg = 1719;
    both(tmp("t.csv"), &o, "CSV with --v0 --mass");
    csv_of_shipped(tmp("t3.csv"), "Time (s);ACX (g);ay (g);az (m/s^2)", "%.6f;%.6f;0,5;-1\n", 0, NULL);
    rec_opts_t ms = {0};
    both(tmp("t3.csv"), &ms, "3-axis CSV, decimal comma");
    csv_of_shipped(tmp("bad1.csv"), "time_s,accel_g", "%.6f,%.6f\n", 3001, "0.25,1,2");
    both(tmp("bad1.csv"), NULL, "CSV: row 3001 with 3 fields");
    csv_of_shipped(tmp("bad2.csv"), "time_s,accel_g", "%.6f,%.6f\n", 3400, "0.29,x");
    both(tmp("bad2.csv"), NULL, "CSV: not a number at row 3400");
    csv_of_shipped(tmp("bad3.csv"), "time_s,accel_g", "%.6f,%.6f\n", 5, "-0.04955,0");
    both(tmp("bad3.csv"), NULL, "CSV: a time off the line at row 5");
    write_file(tmp("few.csv"), "time_s,accel_g\n0,0\n0.001,0\n");
    both(tmp("few.csv"), NULL, "CSV: too few samples");
    const char *stem = tmp("c");
    ev5_copy(stem, NULL, 3000, "0.2499\tzz\n");
    both(tmp("c.EV5"), NULL, "EV5: bad value at curve line 3000");
    ev5_copy(stem, NULL, 3499, "0.2498\t1\n");
    both(tmp("c.EV5"), NULL, "EV5: time off DELT at curve line 3499");
    ev5_copy(stem, "CF|P|NO VALID DATA AFTER 67MS", 0, NULL);
    both(tmp("c.EV5"), NULL, "EV5: failed, valid to 67 ms");
    ev5_copy(stem, "CF|P|NO VALID DATA AFTER 67MS", 3000, "0.2499\tzz\n");
    both(tmp("c.EV5"), NULL, "EV5: valid to 67 ms, a bad line after");
    ev5_copy(stem, "CF|P|CHANNEL FAILED", 0, NULL);
    both(tmp("c.EV5"), NULL, "EV5: failed without a valid time");

    /* what does not stream says so and is left alone */
    rec_stream_t *st = (rec_stream_t *)1;
    record_t r;
    char err[256];
    CHECK(record_stream_open(&st, &r, "-", NULL, err, sizeof err) == 0 && st == NULL, "standard input: read whole");
    CHECK(record_stream_open(&st, &r, "tests/data/mme-10146/10146", NULL, err, sizeof err) == 0,
          "ISO-MME: read whole");
    remove(tmp("t.csv")), remove(tmp("t3.csv")), remove(tmp("bad1.csv")), remove(tmp("bad2.csv"));
    remove(tmp("bad3.csv")), remove(tmp("few.csv")), remove(tmp("c.EV5")), remove(tmp("c.093"));
}

/* The hour of noise, then the crash: as the crash alone. */
static void long_run(const char *path, const logger_report_t *alone, long long extra, const char *what)
{
    static record_t r;
    static replay_result_t res;
    rec_stream_t *st;
    char err[1024];
    rec_opts_t o = {.v0_kmh = 57.09, .mass_kg = 1719};   /* the CSV has no header values */
    int rc = record_stream_open(&st, &r, path, &o, err, sizeof err);
    CHECK(rc == 1, "%s: open %d %s", what, rc, err);
    if (rc != 1) return;
    CHECK(r.n == (size_t)extra + 3500, "%s: %zu samples", what, r.n);
    rc = replay_stream(&r, st, NULL, &res, err, sizeof err);
    record_stream_close(st);
    CHECK(rc == 0, "%s: replay: %s", what, err);
    const logger_report_t *g = &res.report;
    CHECK(res.events == 1 && g->triggered, "%s: %u events (the noise triggers nothing)", what, res.events);
    CHECK(g->trigger_index == alone->trigger_index + (uint32_t)extra, "%s: trigger at sample %u, alone %u + %lld",
          what, g->trigger_index, alone->trigger_index, extra);
    CHECK_NEAR(g->trigger_time_s, alone->trigger_time_s, 0.5 / LONG_RATE_HZ, "trigger time from contact");
    CHECK(g->origin == alone->origin, "%s: origin (contact switch)", what);
    CHECK_REL(g->asi, alone->asi, 0.005, "ASI");
    CHECK_REL(g->delta_v_kmh, alone->delta_v_kmh, 0.005, "delta-V");
    CHECK_REL(g->max_crush_m, alone->max_crush_m, 0.01, "max crush");
    CHECK_REL(g->peak_g, alone->peak_g, 0.01, "peak");
    CHECK(!strcmp(g->asi_class, alone->asi_class), "%s: ASI class %s, alone %s", what, g->asi_class, alone->asi_class);
    CHECK(g->faults == 0, "%s: %u faults (the noise is a sensor's)", what, g->faults);
    CHECK(res.samples == (uint32_t)r.n, "%s: every sample consumed (%u)", what, res.samples);
    printf("  %s: trigger %u (alone %u + %lld), t %+.4f s, ASI %.4f (%.4f), dv %.3f (%.3f) km/h, crush %.4f (%.4f) m\n",
           what, g->trigger_index, alone->trigger_index, extra, g->trigger_time_s, g->asi, alone->asi, g->delta_v_kmh,
           alone->delta_v_kmh, g->max_crush_m, alone->max_crush_m);
}

int main(void)
{
    const char *t = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/test_stream.XXXXXX", t && *t ? t : "/tmp");
    if (!mkdtemp(dir)) { printf("FAIL: mkdtemp %s\n", dir); return 1; }
    same_as_whole();

    static record_t r;
    static replay_result_t alone;
    char err[512];
    rec_opts_t o = {.v0_kmh = 57.09, .mass_kg = 1719};
    int rc = record_read_opts(&r, LONG_SHIPPED ".EV5", &o, err, sizeof err);
    if (rc == 0) rc = replay_run(&r, NULL, &alone, err, sizeof err);
    CHECK(rc == 0 && alone.report.triggered, "the crash alone: %s", err);
    record_free(&r);
    const long long hour = (long long)(3600 * LONG_RATE_HZ);
    const char *stem = tmp("long");
    CHECK(long_record_write(stem, hour, 1) == 0, "writing the hour's record in %s", dir);
    long_run(tmp("long.EV5"), &alone.report, hour, "1 h + crash, EV5");
    remove(tmp("long.093"));
    long_run(tmp("long.csv"), &alone.report, hour, "1 h + crash, CSV");
    remove(tmp("long.csv")), remove(tmp("long.EV5"));
    rmdir(dir);
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    printf("  peak resident memory %ld KB (two 1 h streams, 36 M samples each)\n", ru.ru_maxrss);
    CHECK(ru.ru_maxrss < 16 * 1024, "peak resident %ld KB, bound 16 MB", ru.ru_maxrss);
    return check_done("test_stream");
}
