/* svg.h - line plots as inline SVG.
 *
 * svg_plot writes one <svg> of SVG_WIDTH x SVG_HEIGHT pixels into a stream (an HTML
 * page holds it inline: no file, no script, no font beyond the browser's
 * sans-serif): up to SVG_MAX_SERIES series on shared axes, each axis widened
 * to whole 1-2-5 ticks with light grid lines, the zero line darker, the
 * legend in a row between the title and the plot frame (never over the
 * data), shaded spans along x, and marked points (a ring and a label). A
 * series is y over x (x NULL: x_i = x0 + i dx); non-finite points break the
 * line. A plot with no finite point shows its note instead of a frame.
 */
#ifndef REPORT_SVG_H
#define REPORT_SVG_H

#include <stddef.h>
#include <stdio.h>

#define SVG_WIDTH 720
#define SVG_HEIGHT 310
#define SVG_MAX_SERIES 6

typedef struct {
    const double *x;       /* NULL: x_i = x0 + i * dx */
    const double *y;
    size_t n;
    double x0, dx;
    const char *label, *color;
    int dots;              /* 1: a dot at every point, joined (predict); 2: dots alone (a scatter) */
} svg_series_t;

typedef struct {
    double x0, x1;
} svg_span_t;

typedef struct {
    double x, y;
    const char *label;
} svg_mark_t;

typedef struct {
    const char *title, *xlabel, *ylabel;
    const svg_series_t *s;
    int ns;
    const svg_span_t *shade;   /* spans along x, shaded, with shade_label in the legend */
    int nshade;
    const char *shade_label;
    const svg_mark_t *mark;
    int nmark;
    const char *note;          /* shown when nothing can be drawn */
} svg_plot_t;

/* Tick spacing for about `target` ticks over [lo, hi]: 1, 2 or 5 times a
 * power of ten, the one nearest the raw spacing (Heckbert's nice numbers),
 * so an axis reads 0, -10, -20 g rather than 5.08, -5.5, -16.1. */
double svg_tick_step(double lo, double hi, int target);

/* Write the plot as one <svg> element to f. */
void svg_plot(FILE *f, const svg_plot_t *p);

/* Write s with &, < and > escaped (text inside SVG or HTML). */
void svg_text(FILE *f, const char *s);

#endif
