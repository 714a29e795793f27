/* svg.c - line plots as inline SVG (svg.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "report/svg.h"

#define L 62
#define R 20
#define T 46 /* title, then the legend row */
#define B 40
#define CHAR_W 6.2 /* mean advance of an 11 px sans-serif character */
#define SHADE_COLOR "#f4c542"

double svg_tick_step(double lo, double hi, int target)
{
    double raw = (hi - lo) / (target > 1 ? target : 1);
    if (!(raw > 0) || !isfinite(raw)) return 1;
    double mag = pow(10, floor(log10(raw))), f = raw / mag;
    return mag * (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10);
}

void svg_text(FILE *f, const char *s)
{
    for (; s && *s; s++) {
        if (*s == '&') fputs("&amp;", f);
        else if (*s == '<') fputs("&lt;", f);
        else if (*s == '>') fputs("&gt;", f);
        else if (*s == '"') fputs("&quot;", f);
        else fputc(*s, f);
    }
}

static double sx(const svg_series_t *s, size_t i) { return s->x ? s->x[i] : s->x0 + (double)i * s->dx; }

/* An axis: [lo, hi] widened to whole ticks of step `step`. */
typedef struct {
    double lo, hi, step;
    int decimals;
} axis_t;

static axis_t axis(double lo, double hi, int target, int widen)
{
    axis_t a;
    if (!(hi > lo)) { lo -= 1; hi += 1; }
    a.step = svg_tick_step(lo, hi, target);
    a.lo = widen ? a.step * floor(lo / a.step - 1e-9) : lo;
    a.hi = widen ? a.step * ceil(hi / a.step + 1e-9) : hi;
    a.decimals = a.step < 1 ? (int)ceil(-log10(a.step) - 1e-9) : 0;
    return a;
}

typedef struct {
    axis_t x, y;
} frame_t;

static double px(const frame_t *g, double x) { return L + (SVG_WIDTH - L - R) * (x - g->x.lo) / (g->x.hi - g->x.lo); }
static double py(const frame_t *g, double y) { return T + (SVG_HEIGHT - T - B) * (g->y.hi - y) / (g->y.hi - g->y.lo); }

/* One legend entry at x: a line (or, for the shading, a box) and the label;
 * returns the next entry's x. */
static double legend_entry(FILE *f, double x, const char *label, const char *color, int box)
{
    if (box)
        fprintf(f, "<rect x=\"%.1f\" y=\"%d\" width=\"18\" height=\"10\" fill=\"%s\" opacity=\"0.3\"/>\n", x, T - 17,
                color);
    else
        fprintf(f, "<line x1=\"%.1f\" x2=\"%.1f\" y1=\"%d\" y2=\"%d\" stroke=\"%s\" stroke-width=\"2\"/>\n", x, x + 18,
                T - 12, T - 12, color);
    fprintf(f, "<text x=\"%.1f\" y=\"%d\" fill=\"%s\">", x + 23, T - 8, box ? "#444" : color);
    svg_text(f, label);
    fprintf(f, "</text>\n");
    return x + 23 + CHAR_W * (double)strlen(label) + 16;
}

/* The series as one path; a non-finite point breaks it. More points than
 * pixels: each pixel column keeps its first, lowest, highest and last point,
 * so a one-sample peak still shows. */
static void series_line(FILE *f, const frame_t *g, const svg_series_t *s)
{
    fprintf(f, "<path fill=\"none\" stroke=\"%s\" stroke-width=\"1.2\" d=\"", s->color);
    int pen = 0;
    long col = -1;
    size_t first = 0, lo = 0, hi = 0, last = 0;
    int have = 0;
    const int thin = s->n > 2 * (size_t)(SVG_WIDTH - L - R);
    for (size_t i = 0; i <= s->n; i++) {
        int ok = i < s->n && isfinite(s->y[i]) && isfinite(sx(s, i));
        long c = ok ? lround(px(g, sx(s, i))) : -2;
        if (have && (!ok || !thin || c != col)) {  /* flush the column */
            size_t idx[4] = {first, lo < hi ? lo : hi, lo < hi ? hi : lo, last};
            int k = thin ? 4 : 1;
            for (int j = 0; j < k; j++) {
                if (j && idx[j] == idx[j - 1]) continue;
                fprintf(f, "%c%.1f %.1f ", pen ? 'L' : 'M', px(g, sx(s, idx[j])), py(g, s->y[idx[j]]));
                pen = 1;
            }
            have = 0;
        }
        if (!ok) { pen = 0; continue; }
        if (!have) { first = lo = hi = i; col = c; have = 1; }
        if (s->y[i] < s->y[lo]) lo = i;
        if (s->y[i] > s->y[hi]) hi = i;
        last = i;
    }
    fprintf(f, "\"/>\n");
}

/* The series as a line (dots 0), a line with a dot at each point (1) or the
 * dots alone (2). */
static void series_path(FILE *f, const frame_t *g, const svg_series_t *s)
{
    if (s->dots != 2) series_line(f, g, s);
    if (s->dots)
        for (size_t i = 0; i < s->n; i++)
            if (isfinite(s->y[i]) && isfinite(sx(s, i)))
                fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"%s\"/>\n", px(g, sx(s, i)), py(g, s->y[i]),
                        s->color);
}

void svg_plot(FILE *f, const svg_plot_t *p)
{
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    for (int k = 0; k < p->ns; k++)
        for (size_t i = 0; i < p->s[k].n; i++) {
            double x = sx(&p->s[k], i), y = p->s[k].y[i];
            if (!isfinite(x) || !isfinite(y)) continue;
            xlo = fmin(xlo, x), xhi = fmax(xhi, x), ylo = fmin(ylo, y), yhi = fmax(yhi, y);
        }
    for (int k = 0; k < p->nmark; k++)
        if (isfinite(p->mark[k].x) && isfinite(p->mark[k].y)) ylo = fmin(ylo, p->mark[k].y), yhi = fmax(yhi, p->mark[k].y);
    fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"sans-serif\" "
               "font-size=\"11\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n", SVG_WIDTH, SVG_HEIGHT);
    fprintf(f, "<text x=\"%d\" y=\"16\" font-size=\"13\">", L);
    svg_text(f, p->title);
    fprintf(f, "</text>\n");
    if (!(xhi >= xlo)) { /* nothing finite to draw */
        fprintf(f, "<text x=\"%d\" y=\"%d\" fill=\"#a00\">", L, SVG_HEIGHT / 2);
        svg_text(f, p->note ? p->note : "no data");
        fprintf(f, "</text>\n</svg>\n");
        return;
    }
    frame_t g = {axis(xlo, xhi, 6, 0), axis(ylo, yhi, 5, 1)};
    if (g.x.lo == g.x.hi) g.x.lo -= 1, g.x.hi += 1;
    for (int k = 0; k < p->nshade; k++) {
        double a = fmax(px(&g, p->shade[k].x0), L), b = fmin(px(&g, p->shade[k].x1), SVG_WIDTH - R);
        if (b > a)
            fprintf(f, "<rect x=\"%.1f\" y=\"%d\" width=\"%.1f\" height=\"%d\" fill=\"%s\" opacity=\"0.3\"/>\n", a, T,
                    b - a + 1, SVG_HEIGHT - T - B, SHADE_COLOR);
    }
    /* ticks at whole multiples of the step, printed with the step's decimals
       (an exact zero, never -0 or 1e-17) */
    for (long i = lround(g.y.lo / g.y.step); i <= lround(g.y.hi / g.y.step); i++) {
        double v = (double)i * g.y.step;
        fprintf(f, "<line x1=\"%d\" x2=\"%d\" y1=\"%.1f\" y2=\"%.1f\" stroke=\"%s\"/>\n", L, SVG_WIDTH - R, py(&g, v),
                py(&g, v), i ? "#eee" : "#999");
        fprintf(f, "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">%.*f</text>\n", L - 4, py(&g, v) + 4, g.y.decimals,
                i ? v : 0.0);
    }
    for (long i = lround(ceil(g.x.lo / g.x.step - 1e-9)); (double)i * g.x.step <= g.x.hi + 1e-9 * g.x.step; i++) {
        double v = (double)i * g.x.step;
        fprintf(f, "<text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">%.*f</text>\n", px(&g, v), SVG_HEIGHT - B + 14,
                g.x.decimals, i ? v : 0.0);
    }
    fprintf(f, "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"none\" stroke=\"#444\"/>\n", L, T,
            SVG_WIDTH - L - R, SVG_HEIGHT - T - B);
    fprintf(f, "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">", (SVG_WIDTH + L) / 2, SVG_HEIGHT - 8);
    svg_text(f, p->xlabel);
    fprintf(f, "</text>\n<text x=\"14\" y=\"%d\" transform=\"rotate(-90 14 %d)\" text-anchor=\"middle\">",
            (SVG_HEIGHT + T - B) / 2, (SVG_HEIGHT + T - B) / 2);
    svg_text(f, p->ylabel);
    fprintf(f, "</text>\n");
    double lx = L;
    for (int k = 0; k < p->ns; k++) {
        series_path(f, &g, &p->s[k]);
        lx = legend_entry(f, lx, p->s[k].label, p->s[k].color, 0);
    }
    if (p->nshade) legend_entry(f, lx, p->shade_label ? p->shade_label : "shaded", SHADE_COLOR, 1);
    for (int k = 0; k < p->nmark; k++) {
        const svg_mark_t *m = &p->mark[k];
        if (!isfinite(m->x) || !isfinite(m->y)) continue;
        double x = px(&g, m->x), y = py(&g, m->y);
        fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"none\" stroke=\"#000\" stroke-width=\"1.5\"/>\n", x, y);
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\"%s>", x + (x > SVG_WIDTH / 2 ? -8 : 8), y - 8,
                x > SVG_WIDTH / 2 ? " text-anchor=\"end\"" : "");
        svg_text(f, m->label);
        fprintf(f, "</text>\n");
    }
    fprintf(f, "</svg>\n");
}
