/* channels.c - several vehicle channels, the engine's, the validation
 * channels (channels.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli/channels.h"
#include "cli/cli.h"
#include "io/json_out.h"

#define MAX_SEL 16

/* Split a comma list into sel[] (pointers into buf); the count, -1 when too many. */
static int split(char *buf, const char **sel, int max)
{
    int n = 0;
    for (char *s = buf, *t; s; s = t) {
        t = strchr(s, ',');
        if (t) *t++ = 0;
        if (!*s) continue;
        if (n == max) return -1;
        sel[n++] = s;
    }
    return n;
}

/* The mean of the set's channels as one record: r takes s->rec[0]'s header
 * and the mean samples. */
static int mean_of(record_t *r, rec_set_t *s, const char *path, char *err, size_t errlen)
{
    record_t *a = &s->rec[0];
    for (int k = 1; k < s->n; k++) {
        const record_t *b = &s->rec[k];
        if (b->n != a->n || fabs(b->dt_s - a->dt_s) > 1e-9 * a->dt_s || fabs(b->t0_s - a->t0_s) > 0.5 * a->dt_s) {
            snprintf(err, errlen, "%s: channels %d and %d have different time bases: no mean", path, a->chan.number,
                     b->chan.number);
            return -1;
        }
    }
    char names[96] = "";
    for (int k = 0; k < s->n; k++)
        snprintf(names + strlen(names), sizeof names - strlen(names), "%s%d", k ? "+" : "", s->rec[k].chan.number);
    for (size_t i = 0; i < a->n; i++) {
        double m = 0;
        for (int k = 0; k < s->n; k++) m += s->rec[k].ch[REC_AX][i];
        a->ch[REC_AX][i] = m / s->n;
    }
    *r = *a;
    memset(a, 0, sizeof *a);   /* r owns the samples */
    char nm[sizeof r->name];
    snprintf(nm, sizeof nm, "mean of %s (%.80s)", names, r->name);
    snprintf(r->name, sizeof r->name, "%s", nm);
    return 0;
}

int cli_read_vehicle(const char *cmd, record_t *r, const char *path, const rec_opts_t *o)
{
    if (!o || !o->channel || !strchr(o->channel, ',')) return cli_read(cmd, r, path, o);
    char buf[256], err[1024];
    const char *sel[MAX_SEL];
    snprintf(buf, sizeof buf, "%s", o->channel);
    int n = split(buf, sel, MAX_SEL);
    if (n < 0) { fprintf(stderr, "crashsim %s: --channel: more than %d channels\n", cmd, MAX_SEL); return -1; }
    /* each as the one vehicle channel it must be: checked one by one */
    for (int k = 0; k < n; k++) {
        rec_opts_t one = *o;
        one.channel = sel[k];
        record_t t;
        if (record_read_opts(&t, path, &one, err, sizeof err)) { fprintf(stderr, "crashsim %s: %s\n", cmd, err); return -1; }
        record_free(&t);
    }
    rec_set_t s;
    if (record_read_set(&s, path, sel, n, o, err, sizeof err)) { fprintf(stderr, "crashsim %s: %s\n", cmd, err); return -1; }
    int rc = mean_of(r, &s, path, err, sizeof err);
    if (rc) fprintf(stderr, "crashsim %s: %s\n", cmd, err);
    else if (*r->warn) fprintf(stderr, "crashsim %s: warning: %s\n", cmd, r->warn);
    rec_set_free(&s);
    return rc;
}

static int is_engine(const rec_chan_t *c)
{
    return strstr(c->code, "ENGN") || strstr(c->code, "ENGI");
}

/* One validation channel from selector sel. */
static int read_one(const char *cmd, val_chan_t *c, const char *path, const char *sel, const pulse_t *p)
{
    char err[1024];
    rec_set_t s;
    int barrier = !strcmp(sel, "barrier");
    rec_opts_t o = {0};
    o.skip_failed = 1;
    const char *all = "*";
    if (record_read_set(&s, path, barrier ? &all : &sel, 1, &o, err, sizeof err)) {
        fprintf(stderr, "crashsim %s: --validate %s: %s\n", cmd, sel, err);
        return -1;
    }
    if (*s.warn) fprintf(stderr, "crashsim %s: warning: --validate %s: %s\n", cmd, sel, s.warn);
    int n = 0, kind = VAL_ACCEL, eng = 0, other = 0;
    record_t *use = calloc((size_t)s.n + 1, sizeof *use);
    if (!use) { rec_set_free(&s); fprintf(stderr, "crashsim %s: out of memory\n", cmd); return -1; }
    for (int k = 0; k < s.n; k++) /* a selector that names forces takes its forces only */
        if (s.rec[k].chan.quantity == REC_Q_FORCE) kind = VAL_FORCE;
    for (int k = 0; k < s.n; k++) {
        const rec_chan_t *ch = &s.rec[k].chan;
        if (barrier && !(ch->object == 0 && ch->axis == 'X')) continue;
        if (ch->quantity != (kind == VAL_FORCE ? REC_Q_FORCE : REC_Q_ACCEL)) { other++; continue; }
        eng |= is_engine(ch);
        use[n++] = s.rec[k];
    }
    if (other && !barrier)
        fprintf(stderr, "crashsim %s: warning: --validate %s: %d channel%s not %s left out\n", cmd, sel, other,
                other > 1 ? "s" : "", kind == VAL_FORCE ? "a force" : "an acceleration");
    char name[96];
    if (barrier && n != 1) snprintf(name, sizeof name, "barrier force (sum of %d channels)", n);
    else if (n == 1) snprintf(name, sizeof name, "%d %s %.60s", use[0].chan.number, use[0].chan.code, use[0].chan.what);
    else snprintf(name, sizeof name, "%s (%s of %d channels)", sel, kind == VAL_FORCE ? "sum" : "mean", n);
    int rc = 0;
    if (n == 0) {
        fprintf(stderr, "crashsim %s: --validate %s: %s\n", cmd, sel,
                barrier ? "the test has no barrier force channel in x" : "no channel");
        rc = -1;
    } else if (val_chan_make(c, use, n, kind, kind == VAL_ACCEL && eng ? "engine" : NULL, name, p, err, sizeof err)) {
        fprintf(stderr, "crashsim %s: --validate %s: %s\n", cmd, sel, err);
        rc = -1;
    }
    free(use);
    rec_set_free(&s);
    return rc;
}

int cli_val_read(const char *cmd, cli_val_t *v, const char *path, const char *list, const pulse_t *p)
{
    memset(v, 0, sizeof *v);
    if (!list) return 0;
    char buf[512];
    const char *sel[CLI_MAX_VALIDATE];
    snprintf(buf, sizeof buf, "%s", list);
    int n = split(buf, sel, CLI_MAX_VALIDATE);
    if (n < 0) { fprintf(stderr, "crashsim %s: --validate: more than %d channels\n", cmd, CLI_MAX_VALIDATE); return -1; }
    for (int k = 0; k < n; k++) {
        if (read_one(cmd, &v->ch[v->n], path, sel[k], p)) { cli_val_free(v); return -1; }
        v->n++;
    }
    return 0;
}

void cli_val_free(cli_val_t *v)
{
    for (int k = 0; k < v->n; k++) val_chan_free(&v->ch[k]);
    v->n = 0;
}

int cli_val_run(const cli_val_t *v, const model_t *m, const model_t *base, int substeps, val_fig_t *f, val_fig_t *fb,
                double **pred)
{
    for (int k = 0; k < v->n; k++) {
        if (pred && !(pred[k] = malloc(sizeof(double) * v->ch[k].n))) return -1;
        if (val_predict(m, &v->ch[k], substeps, pred ? pred[k] : NULL, &f[k])) return -1;
        if (base && val_predict(base, &v->ch[k], substeps, NULL, &fb[k])) return -1;
    }
    return 0;
}

void cli_val_print_text(const cli_val_t *v, const val_fig_t *f, const val_fig_t *fb, const char *model_label)
{
    if (v->n) printf("validation (channels the fit did not see, CFC 60):\n");
    for (int k = 0; k < v->n; k++) {
        val_print_text(stdout, &v->ch[k], &f[k], model_label);
        if (fb) val_print_text(stdout, &v->ch[k], &fb[k], "base");
    }
}

void cli_val_print_json(const cli_val_t *v, const val_fig_t *f, const val_fig_t *fb)
{
    printf(", \"validation\": [");
    for (int k = 0; k < v->n; k++) {
        printf("%s\n    {\"channel\": ", k ? "," : "");
        json_put_str(stdout, v->ch[k].name);
        printf(", ");
        val_print_json(stdout, &v->ch[k], &f[k]);
        if (fb) {
            printf(", \"base\": {");
            val_print_json(stdout, &v->ch[k], &fb[k]);
            printf("}");
        }
        printf("}");
    }
    printf("%s]", v->n ? "\n  " : "");
}
