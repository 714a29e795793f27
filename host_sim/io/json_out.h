/* json_out.h - the little JSON writing the severity commands share. */
#ifndef JSON_OUT_H
#define JSON_OUT_H

#include <math.h>
#include <stdio.h>

/* A JSON string literal of s (quotes, backslashes, control characters escaped). */
static inline void json_put_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        if (ch == '"' || ch == '\\') fprintf(f, "\\%c", ch);
        else if (ch < 0x20) fprintf(f, "\\u%04x", ch);
        else fputc(ch, f);
    }
    fputc('"', f);
}

/* A number to `digits` significant digits, or null when it is NaN (unknown)
 * or infinite: JSON has neither. */
static inline void json_put_g(FILE *f, double x, int digits)
{
    if (!isfinite(x)) fputs("null", f);
    else fprintf(f, "%.*g", digits, x);
}

/* The same to 6 digits. */
static inline void json_put_num(FILE *f, double x) { json_put_g(f, x, 6); }

#endif
