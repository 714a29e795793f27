/* test_svg - the report's plots: tick spacing against hand-worked nice
 * numbers, and a plot's SVG read back (ticks at whole steps, the zero line,
 * the legend above the plot frame, shading drawn, a one-sample peak kept
 * when points outnumber pixels, a gap at a non-finite point, the note of a
 * plot with nothing to draw, text escaped). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "report/svg.h"

/* The SVG of plot p, as a string the caller frees. */
static char *render(const svg_plot_t *p)
{
    char *f = NULL;
    size_t len = 0;
    FILE *m = open_memstream(&f, &len);
    svg_plot(m, p);
    fclose(m);
    return f;
}

/* Tick spacing: raw spacing (hi - lo) / target, then 1, 2, 5 or 10 x 10^k
 * nearest it (cut-offs 1.5, 3, 7), against hand-worked axes:
 * 52.88 / 5 = 10.6 -> 10; 249.9 / 6 = 41.7 -> 50; 0.79 / 5 = 0.158 -> 0.2;
 * 0.003 / 5 = 6e-4 -> 5e-4; 160 / 6 = 26.7 -> 20. */
static void tick_step_is_the_nice_number_nearest_range_over_target(void)
{
    CHECK_NEAR(svg_tick_step(-47.8, 5.08, 5), 10, 1e-12, "NHTSA accel axis");
    CHECK_NEAR(svg_tick_step(0, 249.9, 6), 50, 1e-12, "250 ms time axis");
    CHECK_NEAR(svg_tick_step(-0.405, 0.385, 5), 0.2, 1e-12, "residual axis");
    CHECK_NEAR(svg_tick_step(0, 0.003, 5), 5e-4, 1e-15, "small axis");
    CHECK_NEAR(svg_tick_step(0, 160, 6), 20, 1e-12, "160 ms time axis");
    CHECK_NEAR(svg_tick_step(1, 1, 5), 1, 0, "empty range");
}

/* A ramp from -37 to 3 g over 100 ms: step 10 (40 / 5 = 8 -> 10), the axis
 * widened to whole steps around [-37, 3]: -40 .. 10 (by hand); the zero line,
 * the shading in the legend, and the legend row above the plot frame. */
static void ramp_plot_ticks_at_whole_steps_legend_above(void)
{
    enum { N = 1001 };
    static double y[N];
    for (int i = 0; i < N; i++) y[i] = -37 + 40.0 * i / (N - 1);
    svg_series_t s = {NULL, y, N, 0.0, 0.1, "ramp", "#123456", 0};
    svg_span_t w = {20, 30};
    svg_plot_t p = {"t", "time (ms)", "g", &s, 1, &w, 1, "mismatch window", NULL, 0, NULL};
    char *f = render(&p);
    CHECK(f && strstr(f, "<svg") == f, "one <svg> element");
    if (f) {
        CHECK(strstr(f, ">-40</text>") && strstr(f, ">0</text>") && strstr(f, ">10</text>"),
              "value ticks -40, 0, 10 at whole steps");
        CHECK(!strstr(f, ">-0</text>") && !strstr(f, ">-37"), "no -0 and no data-driven tick");
        CHECK(strstr(f, ">100</text>") && strstr(f, ">20</text>"), "time ticks 20 .. 100 ms");
        CHECK(strstr(f, "stroke=\"#999\"") != NULL, "zero line drawn");
        CHECK(strstr(f, ">mismatch window</text>") != NULL, "shading in the legend");
        /* the legend row sits above the plot frame (y < T = 46) */
        const char *lg = strstr(f, ">ramp</text>");
        const char *ty = lg ? lg : f;
        while (ty > f && strncmp(ty, " y=\"", 4)) ty--;
        CHECK(lg && atof(ty + 4) < 46, "legend above the frame (y %.0f)", lg ? atof(ty + 4) : -1);
    }
    free(f);
}

/* 20000 points on 638 pixels: a one-sample peak of -50 g survives the
 * thinning and sets the axis; a NaN breaks the line (a second M); the title
 * and the series name are XML-escaped. */
static void thinning_keeps_a_one_sample_peak_and_nan_gaps(void)
{
    enum { M = 20000 };
    static double z[M];
    for (int i = 0; i < M; i++) z[i] = i == 12345 ? -50 : i == 300 ? NAN : 1.0;
    svg_series_t sz = {NULL, z, M, 0.0, 0.01, "spike & <noise>", "#654321", 0};
    svg_plot_t pz = {"a < b", "t", "g", &sz, 1, NULL, 0, NULL, NULL, 0, NULL};
    char *f = render(&pz);
    const char *d = strstr(f, " d=\"");
    int moves = 0, points = 0;
    for (const char *q = d ? d + 4 : ""; *q && *q != '"'; q++) moves += *q == 'M', points += *q == 'M' || *q == 'L';
    CHECK(moves == 2, "a NaN breaks the line (%d moves)", moves);
    CHECK(points < 4 * 640 && points > 600, "thinned to the pixels (%d points)", points);
    CHECK(strstr(f, ">-50</text>") != NULL, "the one-sample peak sets the axis and is drawn");
    CHECK(strstr(f, "spike &amp; &lt;noise&gt;") && strstr(f, ">a &lt; b</text>"), "text escaped");
    free(f);
}

/* Nothing finite to draw: the plot's note instead of a frame. */
static void nothing_to_draw_gives_the_note_not_a_frame(void)
{
    static double nan3[3] = {NAN, NAN, NAN};
    svg_series_t sn = {NULL, nan3, 3, 0, 1, "x", "#000000", 0};
    svg_plot_t pn = {"Crush", "t", "m", &sn, 1, NULL, 0, NULL, NULL, 0, "crush needs the impact speed"};
    char *f = render(&pn);
    CHECK(strstr(f, ">crush needs the impact speed</text>") && !strstr(f, "stroke=\"#444\""), "the note, no frame");
    free(f);
}

int main(void)
{
    tick_step_is_the_nice_number_nearest_range_over_target();
    ramp_plot_ticks_at_whole_steps_legend_above();
    thinning_keeps_a_one_sample_peak_and_nan_gaps();
    nothing_to_draw_gives_the_note_not_a_frame();
    return check_done("test_svg");
}
