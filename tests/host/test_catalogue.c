/* test_catalogue - the diagnosis catalogue's contract (host_sim/diagnose/ext/
 * README.md): every line of the one list (ext/catalogue.h) is a registered
 * model kind that heads its parameters with the pwlpm's, and a descriptor
 * complete enough for the diagnosis to fit, bound, score, name and
 * describe it without knowing its name. */
#include <math.h>
#include <string.h>
#include "check.h"
#include "diagnose/ext.h"
#include "diagnose/ext/catalogue.h"
#include "models/pwlpm.h"

#define NAME(name) #name,
static const char *const names[] = {EXT_CATALOGUE(NAME)};
#define N_EXT ((int)(sizeof names / sizeof names[0]))

/* A 1500 kg car at 54 km/h whose base fit crushed 0.6 m. */
static const double MASS = 1500, DMAX = 0.6;

static model_t car(const model_kind_t *k)
{
    model_t m;
    memset(&m, 0, sizeof m);
    m.kind = k;
    m.p[PWLPM_MASS_KG] = MASS;
    m.p[PWLPM_V0_KMH] = m.p[PWLPM_VCAL_KMH] = 54;
    for (int j = 0; j < 4; j++) {
        m.p[PWLPM_K1 + j] = 1e6;
        m.p[PWLPM_C1 + j] = 1e4;
    }
    m.p[PWLPM_X1_M] = 0.2;
    m.p[PWLPM_X2_M] = 0.45;
    m.p[PWLPM_CM_M] = 0.7;
    m.p[PWLPM_V1_MS] = 4;
    m.p[PWLPM_V2_MS] = 10;
    return m;
}

/* The list, the table and the registry are one: the i-th line is ext_at(i),
 * its kind is called by the line's name, and the registry finds it. */
static void one_list(void)
{
    int n_base = 0;
    while (model_kind_at(n_base) && !ext_of(model_kind_at(n_base))) n_base++;
    for (int i = 0; i < N_EXT; i++) {
        const ext_t *e = ext_at(i);
        CHECK(e && e->kind, "%s: line %d has a descriptor with a kind", names[i], i);
        if (!e || !e->kind) continue;
        CHECK(!strcmp(e->kind->name, names[i]), "line %d: kind named %s, the line %s", i, e->kind->name, names[i]);
        CHECK(model_kind(names[i]) == e->kind, "%s: the registry finds it by name", names[i]);
        CHECK(model_kind_at(n_base + i) == e->kind, "%s: listed after the base kinds, in the list's order", names[i]);
        CHECK(ext_of(e->kind) == e, "%s: ext_of its kind", names[i]);
    }
    CHECK(ext_at(N_EXT) == NULL && model_kind_at(n_base + N_EXT) == NULL, "nothing past the list's end");
    CHECK(ext_of(&model_pwlpm) == NULL, "the base pwlpm is no extension");
    for (int i = 0; model_kind_at(i); i++)
        for (int j = 0; j < i; j++)
            CHECK(strcmp(model_kind_at(i)->name, model_kind_at(j)->name), "kind name %s registered twice",
                  model_kind_at(i)->name);
}

/* Every kind starts with the pwlpm's own parameter table. */
static void pwlpm_head(void)
{
    for (int i = 0; ext_at(i); i++) {
        const model_kind_t *k = ext_at(i)->kind;
        CHECK(k->n_params > EXT_N_BASE && model_pwlpm.n_params == EXT_N_BASE, "%s: parameter count", k->name);
        for (int j = 0; j < EXT_N_BASE && j < model_pwlpm.n_params; j++)
            CHECK(!strcmp(k->params[j].name, model_pwlpm.params[j].name) &&
                      k->params[j].lo == model_pwlpm.params[j].lo && k->params[j].hi == model_pwlpm.params[j].hi &&
                      k->params[j].flags == model_pwlpm.params[j].flags,
                  "%s: parameter %d matches pwlpm's %s", k->name, j, model_pwlpm.params[j].name);
    }
}

/* Starts: at least one, all of them (twice with adapt) within
 * EXT_MAX_START, inside the kind's ranges and the extension's bounds, and
 * each builds a model. */
static void starts(void)
{
    for (int i = 0; ext_at(i); i++) {
        const ext_t *e = ext_at(i);
        const model_kind_t *k = e->kind;
        CHECK(e->start != NULL, "%s: has starts", k->name);
        if (!e->start) continue;
        double ext[DIAG_MAX_EXT_P] = {0};
        int ns = e->start(0, MASS, DMAX, ext);
        CHECK(ns >= 1 && (e->adapt ? 2 * ns : ns) <= EXT_MAX_START, "%s: %d start(s), at most EXT_MAX_START", k->name,
              ns);
        for (int s = 0; s < ns && s < EXT_MAX_START; s++) {
            model_t m = car(k);
            e->start(s, MASS, DMAX, m.p + EXT_N_BASE);
            for (int j = EXT_N_BASE; j < k->n_params; j++) {
                const model_param_t *q = &k->params[j];
                double lo = q->lo, hi = q->hi;
                if (e->bounds) e->bounds(j - EXT_N_BASE, m.p, &lo, &hi);
                CHECK(lo >= q->lo && hi <= q->hi && lo <= hi, "%s: %s's bounds [%g, %g] lie in its range", k->name,
                      q->name, lo, hi);
                CHECK(m.p[j] >= lo && m.p[j] <= hi, "%s start %d: %s = %g in [%g, %g]", k->name, s, q->name, m.p[j],
                      lo, hi);
            }
            model_sys_t sys;
            char err[128] = "";
            CHECK(model_build(&m, &sys, err, sizeof err) == 0, "%s start %d builds: %s", k->name, s, err);
        }
    }
}

/* Scoring and naming: a known region (an event where the region needs
 * one), parameters and derived quantities that fit a candidate's table,
 * look-alikes in pairs at least, each with its rejection note. */
static void scoring(void)
{
    for (int i = 0; ext_at(i); i++) {
        const ext_t *e = ext_at(i);
        const model_kind_t *k = e->kind;
        CHECK(e->region >= EXT_ALL && e->region <= EXT_AFTER_EVENT, "%s: region %d", k->name, e->region);
        CHECK(e->region != EXT_AFTER_EVENT || e->event, "%s: acts after its event, so it has one", k->name);
        int own = k->n_params - EXT_N_BASE, n_derived = 0;
        if (e->derived) {
            model_t m = car(k);
            const char *name[DIAG_MAX_EXT_P];
            double val[DIAG_MAX_EXT_P];
            e->start(0, MASS, DMAX, m.p + EXT_N_BASE);
            n_derived = e->derived(m.p, DMAX, name, val, DIAG_MAX_EXT_P);
            CHECK(n_derived >= 1, "%s: derives something", k->name);
            for (int j = 0; j < n_derived; j++)
                CHECK(name[j] && *name[j] && isfinite(val[j]), "%s: derived %d named and finite", k->name, j);
            CHECK(e->derived(m.p, DMAX, name, val, 0) == 0, "%s: derives nothing into no room", k->name);
        }
        /* a candidate of the one-channel diagnosis holds its values; an
         * extension fitted only with an engine channel is never one */
        CHECK(e->needs_engine || own + n_derived <= DIAG_MAX_EXT_P, "%s: %d parameters and %d derived fit a candidate",
              k->name, own, n_derived);
        if (e->alike) {
            int mates = 0;
            for (int j = 0; ext_at(j); j++) mates += j != i && ext_at(j)->alike == e->alike;
            CHECK(mates >= 1 && e->alike_note && *e->alike_note, "%s: a look-alike class with a mate and a note",
                  k->name);
        }
    }
}

/* The words: every extension describes a candidate of its own, in words
 * that are not just its name. */
static void words(void)
{
    for (int i = 0; ext_at(i); i++) {
        const ext_t *e = ext_at(i);
        const model_kind_t *k = e->kind;
        CHECK(e->describe != NULL, "%s: describes its finding", k->name);
        if (!e->describe || e->needs_occupant) continue; /* the two-channel one's words need its fits */
        diag_cand_t c;
        diag_result_t r;
        memset(&c, 0, sizeof c);
        memset(&r, 0, sizeof r);
        c.effect = k->name;
        c.model = car(k);
        c.t_event = 0.05;
        e->start(0, MASS, DMAX, c.model.p + EXT_N_BASE);
        for (int j = EXT_N_BASE; j < k->n_params; j++) {
            c.p_name[c.n_p] = k->params[j].name;
            c.p_val[c.n_p++] = c.model.p[j];
        }
        if (e->derived)
            c.n_p += e->derived(c.model.p, DMAX, c.p_name + c.n_p, c.p_val + c.n_p, DIAG_MAX_EXT_P - c.n_p);
        char buf[256] = "";
        e->describe(&c, &r, buf, sizeof buf);
        CHECK(strlen(buf) > 20 && strcmp(buf, k->name) && !strstr(buf, "nan"), "%s: \"%s\"", k->name, buf);
    }
}

int main(void)
{
    one_list();
    pwlpm_head();
    starts();
    scoring();
    words();
    return check_done("test_catalogue");
}
