/* world.c - what the models describe (world.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "cs_real.h"
#include "fit/world.h"


int fit_world(const pulse_t *p, const rec_setup_t *s, char *why, size_t n)
{
    why[0] = 0;
    double amax = 0, amin = 0;
    for (size_t i = 0; i < p->n; i++) {
        amax = fmax(amax, p->a_g[i]);
        amin = fmin(amin, p->a_g[i]);
    }
    double v_end = p->v_ms[p->n - 1], v0 = p->v0_ms;
    int stops = 0;
    for (size_t i = 0; i < p->n && !stops; i++) stops = p->v_ms[i] <= 0;
    if (amax > -amin)
        snprintf(why, n, "the vehicle is pushed forward (largest acceleration %+.3g g): a rear impact, not a vehicle "
                 "stopping against a barrier", amax);
    else if (!stops || v_end > FIT_MOVING_SHARE * v0)
        snprintf(why, n, "the vehicle keeps moving: %s, %.3g of its %.3g km/h left at the end (a small overlap or a "
                 "glancing impact: it slides past what it hit)",
                 stops ? "it is still going forward when the pulse is over" : "its velocity never reaches zero",
                 CS_KMH_PER_MS * (v_end), CS_KMH_PER_MS * (v0));
    else if (s && s->barrier == REC_BARRIER_DEFORMABLE)
        snprintf(why, n, "a deformable barrier: its crush is in the record's and no model here has the barrier's own "
                 "force law (the fitted crush law is the car's and the barrier's together)");
    else if (s && s->test == REC_TEST_OTHER)
        snprintf(why, n, "the test is neither into a barrier nor vehicle to vehicle (%s)", *s->text ? s->text : "set-up");
    return why[0] != 0;
}

int fit_on_bounds(const fit_opts_t *o, const model_t *m, int *idx, int max)
{
    const model_kind_t *k = o->model.kind;
    int cnt = 0;
    for (int i = 0; i < k->n_params && cnt < max; i++) {
        const model_param_t *q = &k->params[i];
        int free_ = o->free_mask ? (int)(o->free_mask >> i & 1) : !(q->flags & MP_INPUT);
        size_t ln = strlen(q->name);
        int knot = (ln >= 4 && (!strcmp(q->name + ln - 4, "x1_m") || !strcmp(q->name + ln - 4, "x2_m"))) ||
                   (ln >= 5 && (!strcmp(q->name + ln - 5, "v1_ms") || !strcmp(q->name + ln - 5, "v2_ms")));
        if (!free_ || knot) continue;
        double lo, hi, v = m->p[i];
        fit_param_box(o, i, &lo, &hi);
        int lg = (q->flags & MP_LOG) && lo > 0 && v > 0;
        double a = lg ? log10(lo) : lo, b = lg ? log10(hi) : hi, x = lg ? log10(v) : v, tol = FIT_PIN_TOL * (b - a);
        int at_lo = x <= a + tol && !(q->flags & (MP_LOG | MP_LIMIT_LO)), at_hi = x >= b - tol;
        if (at_lo || at_hi) idx[cnt++] = i;
    }
    return cnt;
}

int fit_on_bounds_text(const fit_opts_t *o, const model_t *m, char *buf, size_t n)
{
    int idx[64], cnt = fit_on_bounds(o, m, idx, 64);
    buf[0] = 0;
    for (int j = 0; j < cnt; j++) {
        int i = idx[j];
        double lo, hi;
        fit_param_box(o, i, &lo, &hi);
        size_t l = strlen(buf);
        snprintf(buf + l, n - l, "%s%s %.4g (its %s bound)", j ? ", " : "", o->model.kind->params[i].name, m->p[i],
                 fabs(m->p[i] - hi) < fabs(m->p[i] - lo) ? "upper" : "lower");
    }
    return cnt;
}
