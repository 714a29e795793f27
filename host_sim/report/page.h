/* page.h - a report: DIR/index.html, one self-contained page.
 *
 * The page carries everything inline: the plots as SVG, the style in a
 * style attribute; no script, no font file, no link to anything. Plots sit in
 * a column on the left, each in a box of SVG_WIDTH x SVG_HEIGHT pixels at a fixed
 * place (left PAGE_MARGIN, top PAGE_MARGIN + k (SVG_HEIGHT + PAGE_GAP) for plot
 * k), stated in its box's style, so that a test can find every plot in a
 * screenshot; the text (the test's identity, the figures, the tables, the
 * warnings) flows in a column to the right of them.
 *
 * Usage: page_open, then any order of page_plot and the text calls, then
 * page_close, which writes index.html whole (io/out.h) or not at all.
 */
#ifndef PAGE_H
#define PAGE_H

#include <stddef.h>
#include <stdio.h>
#include "report/svg.h"

#define PAGE_MARGIN 10
#define PAGE_GAP 10
#define PAGE_TEXT_X (PAGE_MARGIN + SVG_WIDTH + 20)   /* left of the text column */
#define PAGE_TEXT_W 520

typedef struct {
    const char *dir;
    FILE *plots, *text;        /* the two columns, collected in memory */
    char *plots_buf, *text_buf;
    size_t plots_len, text_len;
    int nplots;
    int bad;                   /* out of memory on the way */
} page_t;

/* Start the report of `cmd` in directory dir (created if missing). The
 * title goes to the top of the text column. 0, or -1 with err. */
int page_open(page_t *pg, const char *dir, const char *cmd, const char *title, char *err, size_t errlen);

/* The next plot in the plot column. */
void page_plot(page_t *pg, const svg_plot_t *p);

/* Text: a heading, a paragraph (plain text, escaped), a warning (a red box),
 * and tables: page_table opens one with its column heads (tab-separated; NULL: none),
 * page_row adds a row of cells (tab-separated, printf-formatted, escaped),
 * page_table_end closes it. */
void page_h2(page_t *pg, const char *heading);
void page_p(page_t *pg, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void page_warn(page_t *pg, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void page_table(page_t *pg, const char *heads);
void page_row(page_t *pg, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void page_table_end(page_t *pg);

/* Write DIR/index.html and free the page. 0, or -1 with err. */
int page_close(page_t *pg, char *err, size_t errlen);

/* Free without writing (after an error elsewhere). */
void page_abort(page_t *pg);

#endif
