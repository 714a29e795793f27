/* page.c - the report page (page.h). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "io/out.h"
#include "report/page.h"

int page_open(page_t *pg, const char *dir, const char *cmd, const char *title, char *err, size_t errlen)
{
    memset(pg, 0, sizeof *pg);
    pg->dir = dir;
    if (out_dir_make(dir, err, errlen)) return -1;
    pg->plots = open_memstream(&pg->plots_buf, &pg->plots_len);
    pg->text = open_memstream(&pg->text_buf, &pg->text_len);
    if (!pg->plots || !pg->text) {
        page_abort(pg);
        snprintf(err, errlen, "%s: out of memory", dir);
        return -1;
    }
    fprintf(pg->text, "<h1 style=\"font-size:18px;margin:0 0 8px 0\">crashsim %s</h1>\n<p>", cmd);
    svg_text(pg->text, title);
    fprintf(pg->text, "</p>\n");
    return 0;
}

void page_plot(page_t *pg, const svg_plot_t *p)
{
    fprintf(pg->plots, "<div class=\"plot\" id=\"plot-%d\" style=\"position:absolute;left:%dpx;top:%dpx;width:%dpx;"
                       "height:%dpx\">\n", pg->nplots, PAGE_MARGIN, PAGE_MARGIN + pg->nplots * (SVG_HEIGHT + PAGE_GAP),
            SVG_WIDTH, SVG_HEIGHT);
    svg_plot(pg->plots, p);
    fprintf(pg->plots, "</div>\n");
    pg->nplots++;
}

void page_h2(page_t *pg, const char *heading)
{
    fprintf(pg->text, "<h2 style=\"font-size:15px;margin:14px 0 6px 0\">");
    svg_text(pg->text, heading);
    fprintf(pg->text, "</h2>\n");
}

static void vtext(page_t *pg, const char *fmt, va_list ap)
{
    char buf[2048];
    vsnprintf(buf, sizeof buf, fmt, ap);
    svg_text(pg->text, buf);
}

void page_p(page_t *pg, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(pg->text, "<p>");
    vtext(pg, fmt, ap);
    fprintf(pg->text, "</p>\n");
    va_end(ap);
}

void page_warn(page_t *pg, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(pg->text, "<div class=\"warn\" style=\"border:2px solid #c00;background:#fee;color:#900;padding:6px;"
                      "margin:8px 0\"><b>Warning:</b> ");
    vtext(pg, fmt, ap);
    fprintf(pg->text, "</div>\n");
    va_end(ap);
}

/* The tab-separated cells of s as <tag> elements (a tab, not "|": EV5
 * header fields such as `R|LCB` hold bars). */
static void cells(FILE *f, const char *s, const char *tag)
{
    fprintf(f, "<tr>");
    for (;;) {
        const char *bar = strchr(s, '\t');
        size_t n = bar ? (size_t)(bar - s) : strlen(s);
        char cell[512];
        snprintf(cell, sizeof cell, "%.*s", (int)n, s);
        fprintf(f, "<%s style=\"border:1px solid #bbb;padding:2px 5px;text-align:left\">", tag);
        svg_text(f, cell);
        fprintf(f, "</%s>", tag);
        if (!bar) break;
        s = bar + 1;
    }
    fprintf(f, "</tr>\n");
}

void page_table(page_t *pg, const char *heads)
{
    fprintf(pg->text, "<table style=\"border-collapse:collapse;margin:4px 0\">\n");
    if (heads) cells(pg->text, heads, "th");
}

void page_row(page_t *pg, const char *fmt, ...)
{
    char buf[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    cells(pg->text, buf, "td");
}

void page_table_end(page_t *pg) { fprintf(pg->text, "</table>\n"); }

void page_abort(page_t *pg)
{
    if (pg->plots) fclose(pg->plots);
    if (pg->text) fclose(pg->text);
    free(pg->plots_buf);
    free(pg->text_buf);
    memset(pg, 0, sizeof *pg);
}

int page_close(page_t *pg, char *err, size_t errlen)
{
    char path[4096];
    const char *dir = pg->dir;
    int bad = fclose(pg->plots) != 0;
    bad |= fclose(pg->text) != 0;
    pg->plots = pg->text = NULL;
    if (bad) {
        page_abort(pg);
        snprintf(err, errlen, "%s: out of memory", dir);
        return -1;
    }
    snprintf(path, sizeof path, "%s/index.html", dir);
    out_t o;
    int rc = out_open(&o, path, err, errlen);
    if (rc == 0) {
        fprintf(o.f, "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>crashsim report</title>"
                     "</head>\n<body style=\"margin:0;font-family:sans-serif;font-size:13px;background:#fff;color:#111\">\n");
        fwrite(pg->plots_buf, 1, pg->plots_len, o.f);
        fprintf(o.f, "<div class=\"text\" style=\"position:absolute;left:%dpx;top:%dpx;width:%dpx\">\n", PAGE_TEXT_X,
                PAGE_MARGIN, PAGE_TEXT_W);
        fwrite(pg->text_buf, 1, pg->text_len, o.f);
        fprintf(o.f, "</div>\n</body></html>\n");
        rc = out_close(&o, err, errlen);
    }
    page_abort(pg);
    return rc;
}
