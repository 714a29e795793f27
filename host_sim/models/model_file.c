/* model_file.c - read and write `key = value` model files (model_file.h). */
#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "io/limits.h"
#include "models/model_file.h"
#include "io/out.h"

#define LINE_MAX_CHARS 512

/* Trim s[0..n) in place to its non-blank middle; returns its start. */
static char *trim(char *s)
{
    size_t n;
    while (*s && isspace((unsigned char)*s)) s++;
    n = strlen(s);
    while (n > 0 && isspace((unsigned char)s[n - 1])) s[--n] = '\0';
    return s;
}

static int fail(char *err, size_t errlen, const char *name, int line, const char *fmt, const char *arg)
{
    char what[256];
    snprintf(what, sizeof what, fmt, arg);
    snprintf(err, errlen, "%s:%d: %s", name, line, what);
    return -1;
}

int model_file_parse(model_t *m, const char *text, const char *name, char *err, size_t errlen)
{
    model_t out;
    int seen_line[MODEL_MAX_PARAMS] = {0};
    int line = 0, have_kind = 0;
    const char *p = text;

    if (!strncmp(p, "\xEF\xBB\xBF", 3)) p += 3;   /* a UTF-8 byte order mark, as editors save it */
    memset(&out, 0, sizeof out);
    while (*p) {
        char buf[LINE_MAX_CHARS], *key, *val, *eq, *hash, *end;
        size_t n = strcspn(p, "\n");
        line++;
        if (n >= sizeof buf) return fail(err, errlen, name, line, "line too long%s", "");
        memcpy(buf, p, n);
        buf[n] = '\0';
        p += n + (p[n] == '\n');
        if ((hash = strchr(buf, '#'))) *hash = '\0';
        key = trim(buf);
        if (!*key) continue;
        if (!(eq = strchr(key, '='))) return fail(err, errlen, name, line, "expected `key = value`, got '%s'", key);
        *eq = '\0';
        val = trim(eq + 1);
        key = trim(key);
        if (!have_kind) {
            if (strcmp(key, "model"))
                return fail(err, errlen, name, line, "the first key must be `model`, got '%s'", key);
            if (!(out.kind = model_kind(val)))
                return fail(err, errlen, name, line, "unknown model '%s'", val);
            have_kind = 1;
            continue;
        }
        if (!strcmp(key, "model")) return fail(err, errlen, name, line, "duplicate key '%s'", key);
        int i = model_param_index(out.kind, key);
        if (i < 0) {
            char what[200];
            snprintf(what, sizeof what, "unknown key '%.60s' for model %.40s", key, out.kind->name);
            return fail(err, errlen, name, line, "%s", what);
        }
        if (seen_line[i]) return fail(err, errlen, name, line, "duplicate key '%s'", key);
        errno = 0;
        double v = strtod(val, &end);   /* an underflow (a subnormal) is a number; an overflow is not */
        if (!*val || *end || (errno == ERANGE && !(fabs(v) <= DBL_MIN)) || !isfinite(v))
            return fail(err, errlen, name, line, "value of %s is not a finite number",
                        key);
        out.p[i] = v;
        seen_line[i] = line;
    }
    if (!have_kind) return fail(err, errlen, name, line, "no `model = NAME` line%s", "");
    for (int i = 0; i < out.kind->n_params; i++) {
        const model_param_t *q = &out.kind->params[i];
        if (seen_line[i]) continue;
        if (q->flags & MP_OPTIONAL) { out.p[i] = q->lo; continue; }
        return fail(err, errlen, name, line, "missing key '%s'", q->name);
    }
    {
        model_sys_t sys;
        char why[256] = "";
        if (model_build(&out, &sys, why, sizeof why)) {
            /* the builder names the offending key first: point at its line */
            char key[64];
            size_t k = strcspn(why, ":");
            int at = line, i;
            snprintf(key, sizeof key, "%.*s", (int)(k < sizeof key ? k : sizeof key - 1), why);
            if ((i = model_param_index(out.kind, key)) >= 0 && seen_line[i]) at = seen_line[i];
            return fail(err, errlen, name, at, "%s", why);
        }
    }
    for (int i = 0; i < out.kind->n_params; i++) {   /* a file's value as plausible as a fitted one */
        const model_param_t *q = &out.kind->params[i];
        if (!seen_line[i] || (out.p[i] >= q->lo && out.p[i] <= q->hi)) continue;
        const lim_t *row = lim_match(q->lo, q->hi);
        char what[200];
        snprintf(what, sizeof what, "%s = %g is outside its range %g..%g%s%s%s%s", q->name, out.p[i], q->lo, q->hi,
                 row ? " " : "", row ? row->unit : "", row ? ", the plausible " : "", row ? row->quantity : "");
        return fail(err, errlen, name, seen_line[i], "%s", what);
    }
    *m = out;
    return 0;
}

int model_file_read(model_t *m, const char *path, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    char *text;
    long n;
    int rc;

    if (!f) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    if (fseek(f, 0, SEEK_END) || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET)) {
        fclose(f);
        snprintf(err, errlen, "%s: cannot read", path);
        return -1;
    }
    if (n > 1 << 20) {
        fclose(f);
        snprintf(err, errlen, "%s: too large for a model file", path);
        return -1;
    }
    text = malloc((size_t)n + 1);
    if (!text || fread(text, 1, (size_t)n, f) != (size_t)n) {
        free(text);
        fclose(f);
        snprintf(err, errlen, "%s: cannot read", path);
        return -1;
    }
    fclose(f);
    text[n] = '\0';
    size_t k = strlen(text);
    if (k != (size_t)n) {
        int line = 1;
        for (size_t i = 0; i < k; i++) line += text[i] == '\n';
        free(text);
        snprintf(err, errlen, "%s:%d: NUL byte: not a text file", path, line);
        return -1;
    }
    rc = model_file_parse(m, text, path, err, errlen);
    free(text);
    return rc;
}

int model_file_print(FILE *f, const model_t *m, const char *comment)
{
    const char *c = comment;
    while (c && *c) {
        size_t n = strcspn(c, "\n");
        fprintf(f, "# %.*s\n", (int)n, c);
        c += n + (c[n] == '\n');
    }
    fprintf(f, "model = %s\n", m->kind->name);
    for (int i = 0; i < m->kind->n_params; i++)
        fprintf(f, "%s = %.17g\n", m->kind->params[i].name, m->p[i]);
    return ferror(f) ? -1 : 0;
}

int model_file_write(const char *path, const model_t *m, const char *comment, char *err, size_t errlen)
{
    out_t o;
    if (out_open(&o, path, err, errlen)) return -1;
    if (model_file_print(o.f, m, comment)) {
        out_abort(&o);
        snprintf(err, errlen, "%s: cannot write: %s", path, strerror(errno));
        return -1;
    }
    return out_close(&o, err, errlen);
}
