/* opt.c - options from a table (opt.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli/cli.h"
#include "cli/cmd.h"
#include "cli/opt.h"

int cli_usage(const cli_cmd_t *c)
{
    fprintf(stderr, "usage: crashsim %s %s\n       crashsim %s --help   (every option, its unit and default)\n",
            c->name, c->synopsis, c->name);
    return CS_EXIT_USAGE;
}

/* The index of word w in "a|b|c", or -1. */
static int word_index(const char *words, const char *w)
{
    size_t n = strlen(w);
    int k = 0;
    for (const char *p = words; *p; k++) {
        const char *bar = strchr(p, '|');
        size_t len = bar ? (size_t)(bar - p) : strlen(p);
        if (len == n && !strncmp(p, w, n)) return k;
        if (!bar) break;
        p = bar + 1;
    }
    return -1;
}

static void word_at(const char *words, int k, char *out, size_t n)
{
    const char *p = words;
    for (; k > 0 && p; k--) p = strchr(p, '|') ? strchr(p, '|') + 1 : NULL;
    size_t len = p ? strcspn(p, "|") : 0;
    snprintf(out, n, "%.*s", (int)len, p ? p : "");
}

static const cli_opt_t *find(const cli_cmd_t *c, const char *name, size_t len)
{
    const cli_opt_t *tabs[2] = {c->opt, c->opt2};
    for (int t = 0; t < 2; t++)
        for (const cli_opt_t *o = tabs[t]; o && o->name; o++)
            if ((strlen(o->name) == len && !strncmp(o->name, name, len)) ||
                (o->alias && strlen(o->alias) == len && !strncmp(o->alias, name, len)))
                return o;
    return NULL;
}

static int set(const cli_cmd_t *c, const cli_opt_t *o, const char *val)
{
    double v;
    int k;
    switch (o->kind) {
    case CLI_STR_T: *(const char **)o->dst = val; return 0;
    case CLI_NUM_T:
        if (cli_number(c->name, o->name, val, o->lo, o->hi, &v)) return -1;
        *(double *)o->dst = v;
        return 0;
    case CLI_INT_T:
        if (cli_number(c->name, o->name, val, o->lo, o->hi, &v)) return -1;
        if (v != floor(v)) {
            fprintf(stderr, "crashsim %s: %s: '%s' is not a whole number\n", c->name, o->name, val);
            return -1;
        }
        *(int *)o->dst = (int)v;
        return 0;
    case CLI_WORD_T:
        if ((k = word_index(o->words, val)) < 0) {
            fprintf(stderr, "crashsim %s: %s: '%s' is not one of %s\n", c->name, o->name, val, o->words);
            return -1;
        }
        *(int *)o->dst = k;
        return 0;
    case CLI_LIST_T: {
        cli_list_t *l = o->dst;
        if (l->n == CLI_LIST_MAX) {
            fprintf(stderr, "crashsim %s: %s given more than %d times\n", c->name, o->name, CLI_LIST_MAX);
            return -1;
        }
        l->v[l->n++] = val;
        return 0;
    }
    case CLI_CALL_T: return o->parse(c->name, o->name, val, o->dst);
    default: return -1;
    }
}

int cli_parse(const cli_cmd_t *c, int argc, char **argv)
{
    int nop = 0, opts_done = 0;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (opts_done || a[0] != '-' || !a[1]) {
            if (nop == c->max_operands) {
                fprintf(stderr, "crashsim %s: unexpected operand '%s'\n", c->name, a);
                return cli_usage(c);
            }
            c->operand[nop++] = a;
            continue;
        }
        if (!strcmp(a, "--")) { opts_done = 1; continue; }
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            cli_help(c, stdout);
            return CS_EXIT_OK;
        }
        const char *eq = a[1] == '-' ? strchr(a, '=') : NULL;
        size_t len = eq ? (size_t)(eq - a) : strlen(a);
        const cli_opt_t *o = find(c, a, len);
        if (!o) {
            fprintf(stderr, "crashsim %s: unknown option '%.*s'\n", c->name, (int)len, a);
            return cli_usage(c);
        }
        if (o->kind == CLI_FLAG_T) {
            if (eq) {
                fprintf(stderr, "crashsim %s: %s takes no value\n", c->name, o->name);
                return cli_usage(c);
            }
            *(int *)o->dst = 1;
            continue;
        }
        const char *val = eq ? eq + 1 : i + 1 < argc ? argv[++i] : NULL;
        if (!val) {
            fprintf(stderr, "crashsim %s: %s needs a value (%s)\n", c->name, o->name, o->arg);
            return cli_usage(c);
        }
        if (set(c, o, val)) return CS_EXIT_USAGE;
    }
    if (nop < c->min_operands) {
        fprintf(stderr, "crashsim %s: missing operand\n", c->name);
        return cli_usage(c);
    }
    return CLI_RUN;
}

/* The default of o in words. */
static const char *default_text(const cli_opt_t *o, char *buf, size_t n)
{
    if (o->dflt) return o->dflt;
    switch (o->kind) {
    case CLI_NUM_T: snprintf(buf, n, "%g", *(const double *)o->dst); break;
    case CLI_INT_T: snprintf(buf, n, "%d", *(const int *)o->dst); break;
    case CLI_WORD_T: word_at(o->words, *(const int *)o->dst, buf, n); break;
    case CLI_STR_T: snprintf(buf, n, "%s", *(const char *const *)o->dst ? *(const char *const *)o->dst : "none"); break;
    default: snprintf(buf, n, "none"); break;
    }
    return buf;
}

static void help_table(const cli_opt_t *t, FILE *f)
{
    for (const cli_opt_t *o = t; o && o->name; o++) {
        char head[80], dbuf[64], range[64] = "";
        snprintf(head, sizeof head, "%s%s%s%s%s", o->alias ? o->alias : "", o->alias ? ", " : "", o->name,
                 o->arg ? " " : "", o->arg ? o->arg : "");
        if (o->kind == CLI_NUM_T || o->kind == CLI_INT_T) snprintf(range, sizeof range, "; %.10g to %.10g", o->lo, o->hi);
        int unit = strcmp(o->unit, "-") != 0;
        if (strlen(head) > 26) fprintf(f, "  %s\n", head), *head = 0;
        fprintf(f, "  %-26s %s\n  %-26s [%s%sdefault %s%s]\n", head, o->help, "", unit ? o->unit : "", unit ? "; " : "",
                default_text(o, dbuf, sizeof dbuf), range);
    }
}

void cli_help(const cli_cmd_t *c, FILE *f)
{
    fprintf(f, "usage: crashsim %s %s\n%s\n\noptions:\n", c->name, c->synopsis, c->summary);
    help_table(c->opt, f);
    help_table(c->opt2, f);
    fprintf(f, "  %-26s %s\n", "-h, --help", "this help, on standard output");
    if (c->more) fprintf(f, "\n%s", c->more);
    fprintf(f, "\nExit status: " CS_EXIT_TEXT ".\n");
}
