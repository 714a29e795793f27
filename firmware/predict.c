/* predict.c - on-logger severity prediction (see predict.h). */
#include "predict.h"
#include "cs_math.h"

#define ASI_LIMIT_X_MS2 ((cs_real)(12.0 * CS_G))

static const cs_real default_at_s[PREDICT_MAX] = { (cs_real)0.010, (cs_real)0.020, (cs_real)0.030 };

void predict_reset(predict_t *p)
{
    p->started = 0;
    p->busy = 0;
    p->hold = 0;
    p->hist_next = 0;
    p->next = 0;
    p->n_done = 0;
    p->n_made = 0;
    p->due_j = 0;
    p->over = 0;
}

int predict_init(predict_t *p, const lpm_model_t *m, cs_real v0_ms, double fs_hz)
{
    double g, w;

    p->m = 0;
    predict_reset(p);
    for (int i = 0; i < PREDICT_MAX; i++) p->at_s[i] = default_at_s[i];
    if (!m || m->n_mass < 1 || !(v0_ms > 0) || !(fs_hz > 0))
        return m ? -1 : 0;
    g = (double)(uint32_t)(0.001 * fs_hz + 0.5);
    if (g < 1) g = 1;
    w = (double)(uint32_t)(0.050 * fs_hz / g + 0.5);
    if (w < 1 || w > PREDICT_WIN_MAX)
        return -1;
    p->m = m;
    p->v0_ms = v0_ms;
    p->dt = (cs_real)(1.0 / fs_hz);
    p->grid_n = (uint32_t)g;
    p->grid_dt = (cs_real)(g / fs_hz);
    p->win = (uint32_t)w;
    p->asi_k = (cs_real)(1.0 / (w * g / fs_hz)) / ASI_LIMIT_X_MS2;
    p->h = p->grid_dt / (cs_real)PREDICT_SUBSTEPS;
    p->every_j = (uint32_t)(PREDICT_EVERY_S / (g / fs_hz) + 0.5);
    if (p->every_j < 1) p->every_j = 1;
    p->tick_per_model = p->dt / (p->h * (cs_real)p->spt);
    /* work per tick: PREDICT_WORK element-steps, but never slower than the
     * logger records grid points (see advance) */
    p->spt = PREDICT_WORK / (m->n_elem ? m->n_elem : 1u);
    uint32_t need = (PREDICT_SUBSTEPS + p->grid_n - 1) / p->grid_n;
    if (p->spt < need) p->spt = need;
    if (p->spt < 1) p->spt = 1;
    return 0;
}

/* Measured closing velocity at grid index j (v0 before contact). */
static cs_real hist_at(const predict_t *p, int64_t j)
{
    return j < 0 ? p->v0_ms : p->hist[(uint32_t)j % (p->win + 1)];
}

static cs_real closing(const predict_t *p, const kin_result_t *r)
{
    return p->v0_ms - (cs_real)r->pol * r->dv_ms;
}

/* Record the grid points up to sample k after contact. On the trigger tick
 * the points since contact are filled in along the straight line from
 * (0, v0) to (k, v): the detector has not kept them (at most W + 1 points). */
static void record(predict_t *p, uint32_t k, cs_real v)
{
    uint32_t last = k / p->grid_n;
    uint32_t j = p->hist_next;
    if (last >= j + p->win) j = last - p->win;
    for (; j <= last; j++)
        p->hist[j % (p->win + 1)] = j * p->grid_n == k ? v
            : p->v0_ms + (v - p->v0_ms) * (cs_real)(j * p->grid_n) / (cs_real)k;
    p->hist_next = last + 1;
}

static void start(predict_t *p, const kin_result_t *r, uint32_t k, cs_real asi_so_far)
{
    const lpm_model_t *m = p->m;
    uint32_t j = k / p->grid_n;
    cs_real x = r->crush_m, v = closing(p, r);
    cs_real deepest = r->max_crush_m > x ? r->max_crush_m : x;

    p->s.t = (cs_real)k * p->dt;
    for (int i = 0; i < LPM_MAX_MASS; i++) {
        p->s.x[i] = i < m->n_mass ? x : 0;
        p->s.v[i] = i < m->n_mass ? v : 0;
        p->s.load_n[i] = 0;
    }
    for (int e = 0; e < LPM_MAX_ELEM; e++) {
        cs_real d = 0;
        if (e < m->n_elem)
            d = (m->elem[e].b == LPM_GROUND ? deepest : 0) - m->elem[e].gap;
        p->s.dmax[e] = d > 0 ? d : 0;
    }
    lpm_eval(&p->s, m);
    p->j0 = p->fj = j;
    p->sub = 0;
    p->t_end = (cs_real)PREDICT_HORIZON_S;
    p->asi_meas = asi_so_far;
    p->asi_max = 0;
    p->best_x = x;
    p->best_t = p->s.t;
    p->v_prev = v;
    p->peaked = r->crush_done;
    if (p->peaked) {
        p->best_x = r->max_crush_m;
        p->best_t = r->t_max_crush_s;
    }
    p->cur_at = p->s.t;
    /* the reported slots whose time this start is the first at or after */
    p->feeds = 0;
    while (p->next < PREDICT_MAX && r->t_s + p->dt / 2 >= p->at_s[p->next])
        p->feeds |= 1u << p->next++;
    p->due_j = (j / p->every_j + 1) * p->every_j;
    p->busy = 1;
}

static void finish(predict_t *p)
{
    predict_result_t *o = &p->latest;
    o->at_s = p->cur_at;
    o->max_crush_m = p->best_x;
    o->t_max_crush_s = p->peaked ? p->best_t : p->s.t;  /* horizon reached */
    o->asi = p->asi_max > p->asi_meas ? p->asi_max : p->asi_meas;
    for (int i = 0; i < PREDICT_MAX; i++)
        if (p->feeds >> i & 1u) {
            p->res[i] = *o;
            p->n_done = i + 1;
        }
    p->n_made++;
    p->end_prev = p->s.t;
    p->busy = 0;
}

/* No element holds the model against the barrier: free flight, the
 * vehicle's velocity changes no more but for its own masses' exchange. */
static int off_barrier(const predict_t *p)
{
    for (int e = 0; e < p->m->n_elem; e++)
        if (p->m->elem[e].b == LPM_GROUND && p->s.force[e] != 0) return 0;
    return 1;
}

/* n model steps (1, or a whole grid interval in one call); at the end of a
 * grid interval the crush, time and ASI bookkeeping. Returns 1 when the
 * forecast is over. */
static int advance(predict_t *p, uint32_t n)
{
    cs_real v, dv, a;
    uint32_t ring = p->win + 1, j;
    int64_t q;

    if (n == PREDICT_SUBSTEPS) lpm_step(&p->s, p->m, p->grid_dt, PREDICT_SUBSTEPS);  /* h = grid_dt / SUBSTEPS */
    else lpm_step(&p->s, p->m, p->h, 1);
    p->sub += n;
    if (p->sub < PREDICT_SUBSTEPS) return 0;
    p->sub = 0;
    j = ++p->fj;
    q = (int64_t)j - (int64_t)p->win;   /* the point W grid intervals back */
    v = p->s.v[0];
    if (p->s.x[0] > p->best_x && !p->peaked) p->best_x = p->s.x[0];
    if (!p->peaked && v <= 0) {
        p->peaked = 1;
        p->best_t = p->s.t - p->grid_dt * (-v) / (p->v_prev - v);
    }
    p->v_prev = v;
    /* q is measured (hist: the logger records one grid point per G ticks
     * while the forecast advances spt/SUBSTEPS >= 1/G per tick, so hist
     * never overwrites a point the forecast still needs) or modelled (fw) */
    dv = v - (q <= (int64_t)p->j0 ? hist_at(p, q) : p->fw[(uint32_t)q % ring]);
    p->fw[j % ring] = v;
    a = (dv < 0 ? -dv : dv) * p->asi_k;
    if (a > p->asi_max) p->asi_max = a;
    return (p->peaked && off_barrier(p)) || p->s.t >= p->t_end;
}

void predict_step(predict_t *p, const kin_result_t *r, const asi_t *w)
{
    uint32_t k;

    if (!p->m || !r->triggered || !r->crush_known || p->over)
        return;
    k = (uint32_t)(r->t_s / p->dt + (cs_real)0.5);
    if (!p->started || k % p->grid_n == 0) {
        record(p, k, closing(p, r));
        p->started = 1;
    }
    if (p->busy) {
        if (p->hold) return;
        for (uint32_t left = p->spt; left;) {
            uint32_t n = (p->sub == 0 && left >= PREDICT_SUBSTEPS) ? PREDICT_SUBSTEPS : 1;
            if (advance(p, n)) {
                finish(p);
                break;
            }
            left -= n;
        }
        return;
    }
    if (k % p->grid_n || k / p->grid_n < p->due_j)
        return;
    if ((p->next >= PREDICT_MAX && r->crush_done) || r->t_s >= (cs_real)PREDICT_HORIZON_S) {
        p->over = 1;   /* the measured crush has peaked, or the horizon: nothing left to forecast */
        return;
    }
    /* a forecast that would still run when the next reported one is due
     * is skipped (its duration estimated from where the previous one
     * ended), so that the reported ones start on time */
    if (p->n_made && p->next < PREDICT_MAX &&
        r->t_s + (p->end_prev - r->t_s) * p->tick_per_model + p->grid_dt > p->at_s[p->next] + p->dt / 2 &&
        r->t_s + p->dt / 2 < p->at_s[p->next]) {
        p->due_j = (k / p->grid_n / p->every_j + 1) * p->every_j;
        return;
    }
    start(p, r, k, asi_max(w));
}

int predict_count(const predict_t *p)
{
    return p->n_done;
}

const predict_result_t *predict_get(const predict_t *p, int i)
{
    return (i >= 0 && i < p->n_done) ? &p->res[i] : 0;
}

uint32_t predict_made(const predict_t *p)
{
    return p->n_made;
}

const predict_result_t *predict_latest(const predict_t *p)
{
    return p->n_made ? &p->latest : 0;
}
