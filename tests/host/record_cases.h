/* record_cases.h - what the record tests share: files written into a
 * private folder, and the shape of a refusal (-1, "FILE:LINE: what", and
 * no partial record). Included by tests/host/test_record*.c. */
#ifndef RECORD_CASES_H
#define RECORD_CASES_H

#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "check.h"
#include "io/record.h"

static char dir[64];   /* the private folder, made by main() */

static const char *put_file(const char *name, const char *text)
{
    static char path[8][256];
    static int k;
    char *p = path[k++ % 8];
    snprintf(p, 256, "%s/%s", dir, name);
    FILE *f = fopen(p, "w");
    fputs(text, f);
    fclose(f);
    return p;
}

/* The same for n bytes that may hold NUL. */
static inline const char *put_bytes(const char *name, const char *data, size_t n)
{
    static char path[4][256];
    static int k;
    char *p = path[k++ % 4];
    snprintf(p, 256, "%s/%s", dir, name);
    FILE *f = fopen(p, "wb");
    fwrite(data, 1, n, f);
    fclose(f);
    return p;
}

/* An ISO-MME test folder dir/NAME with its Channel folder; returns its path. */
static inline const char *mme_folder(const char *name)
{
    static char top[256];
    char sub[300];
    snprintf(top, sizeof top, "%s/%s", dir, name);
    snprintf(sub, sizeof sub, "%s/Channel", top);
    mkdir(top, 0755);
    mkdir(sub, 0755);
    return top;
}

static int empty(const record_t *r)
{
    for (int c = 0; c < REC_CHANNELS; c++)
        if (r->ch[c]) return 0;
    return r->n == 0;
}

/* Reading `path` (with o) must fail naming `named:line:` (line 0: the whole
 * file, `named: `; line -1: any line) and saying `what`. */
static void expect_refusal(const char *path, const rec_opts_t *o, const char *named, long line, const char *what)
{
    record_t r;
    char err[1024], want[300];
    int rc = record_read_opts(&r, path, o, err, sizeof err);
    CHECK(rc == -1, "%s: rc %d, want -1 (%s)", path, rc, what);
    if (line > 0) snprintf(want, sizeof want, "%s:%ld: ", named, line);
    else if (line == 0) snprintf(want, sizeof want, "%s: ", named);
    else snprintf(want, sizeof want, "%s:", named);
    CHECK(strncmp(err, want, strlen(want)) == 0, "error '%s' should start with '%s'", err, want);
    if (line < 0) {
        char *end;
        long l = strtol(err + strlen(want), &end, 10);
        CHECK(l > 0 && *end == ':', "error '%s' should name a line", err);
    }
    CHECK(strstr(err, what) != NULL, "error '%s' should say '%s'", err, what);
    CHECK(empty(&r), "%s: partial record kept after an error", path);
    record_free(&r);
}

static inline void expect_error_in(const char *path, const char *named, long line, const char *what)
{
    expect_refusal(path, NULL, named, line, what);
}

static inline void expect_error(const char *path, long line, const char *what)
{
    expect_error_in(path, path, line, what);
}

#endif
