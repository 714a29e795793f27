/* fit_seed.c - equation-error NNLS starting points (see fit_seed.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cs_real.h"
#include "fit/fit_seed.h"
#include "lpm.h"
#include "numeric/nnls.h"

/* Breakpoints as shares of the upper knot: dense near 0, where the first
 * crush happens fast, and up to just below the top. */
static const double grid[] = {0.02, 0.05, 0.09, 0.14, 0.2, 0.27, 0.35, 0.44, 0.54, 0.64, 0.74, 0.83, 0.9, 0.95, 0.985};
#define NG ((int)(sizeof grid / sizeof grid[0]))

enum { K1, K2, K3, K4, X1, X2, CM, C1, C2, C3, C4, V1, V2, VCAL, MASS, EXTRAP, NKEY };
static const char *const key[NKEY] = {"k1", "k2", "k3", "k4", "x1_m", "x2_m", "cm_m", "c1", "c2",
                                      "c3", "c4", "v1_ms", "v2_ms", "vcal_kmh", "mass_kg", "extrapolate"};

/* Basis columns u * phi_j(u) of the hat functions over (0, b1, b2, top). */
static void basis(double *out, const double *u, int n, double b1, double b2, double top, int extrap)
{
    lpm_pwl_t hat[4];
    for (int j = 0; j < 4; j++) {
        hat[j].at[0] = 0; hat[j].at[1] = b1; hat[j].at[2] = b2; hat[j].at[3] = top;
        for (int k = 0; k < 4; k++) hat[j].val[k] = k == j;
    }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < 4; j++) out[i * 4 + j] = u[i] * lpm_pwl_eval(&hat[j], u[i], extrap);
}

/* G (4x4) = A'B and h = A'f over n rows of 4 columns. */
static void cross(double *G, const double *A, const double *B, int n)
{
    memset(G, 0, sizeof(double) * 16);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < 4; j++)
            for (int k = 0; k < 4; k++) G[j * 4 + k] += A[i * 4 + j] * B[i * 4 + k];
}

static void dot(double *h, const double *A, const double *f, int n)
{
    memset(h, 0, sizeof(double) * 4);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < 4; j++) h[j] += A[i * 4 + j] * f[i];
}

typedef struct {
    double cost;
    double sol[8];
    int xp, vp;
} cand_t;

/* A start for one piecewise element: knot values and breakpoints. */
typedef struct {
    double cost;
    double sol[8];          /* k1..k4, c1..c4 */
    double b[4];            /* deflection breakpoints 1, 2; rate breakpoints 1, 2 */
} block_t;

static int by_cost(const void *a, const void *b)
{
    const cand_t *p = a, *q = b;
    if (p->cost != q->cost) return p->cost < q->cost ? -1 : 1;
    return p->xp != q->xp ? p->xp - q->xp : p->vp - q->vp; /* a total order: same on every libc */
}

/* Equation-error fits of one element f = k(u) u + c(w) w over nr rows, for
 * every pair of breakpoints from shares g[0..ng) of the top knots utop and
 * wtop. Writes the best (at most two per breakpoint pair of either curve)
 * into out, best first; returns how many. */
static int block_seeds(const double *u, const double *w, const double *f, int nr, double utop, double wtop,
                       int extrap, const double *g, int ng, block_t *out, int max)
{
    int npair = ng * (ng - 1) / 2;
    int *pa = malloc(sizeof(int) * (size_t)npair), *pb = malloc(sizeof(int) * (size_t)npair), np = 0;
    for (int a = 0; a < ng; a++)
        for (int b = a + 1; b < ng; b++) { pa[np] = a; pb[np] = b; np++; }
    double ff = 0;
    for (int i = 0; i < nr; i++) ff += f[i] * f[i];
    double *Vb = malloc(sizeof(double) * (size_t)np * nr * 4), *Xb = malloc(sizeof(double) * (size_t)nr * 4);
    double (*Gvv)[16] = malloc(sizeof(double[16]) * (size_t)np), (*hv)[4] = malloc(sizeof(double[4]) * (size_t)np);
    cand_t *all = malloc(sizeof(cand_t) * (size_t)np * np);
    for (int q = 0; q < np; q++) {
        double *V = Vb + (size_t)q * nr * 4;
        basis(V, w, nr, g[pa[q]] * wtop, g[pb[q]] * wtop, wtop, extrap);
        cross(Gvv[q], V, V, nr);
        dot(hv[q], V, f, nr);
    }
    int nall = 0;
    for (int xq = 0; xq < np; xq++) {
        double Gxx[16], hx[4];
        basis(Xb, u, nr, g[pa[xq]] * utop, g[pb[xq]] * utop, utop, extrap);
        cross(Gxx, Xb, Xb, nr);
        dot(hx, Xb, f, nr);
        for (int vq = 0; vq < np; vq++) {
            double Gxv[16], G[64], h[8], x[8];
            cross(Gxv, Xb, Vb + (size_t)vq * nr * 4, nr);
            for (int i = 0; i < 4; i++)
                for (int j = 0; j < 4; j++) {
                    G[i * 8 + j] = Gxx[i * 4 + j];
                    G[(i + 4) * 8 + j + 4] = Gvv[vq][i * 4 + j];
                    G[i * 8 + j + 4] = G[(j + 4) * 8 + i] = Gxv[i * 4 + j];
                }
            memcpy(h, hx, sizeof hx);
            memcpy(h + 4, hv[vq], sizeof hx);
            if (nnls_gram(G, h, 8, x) < 0) continue;
            /* |A x - f|^2 = f'f - 2 h'x + x'G x */
            double c = ff;
            for (int i = 0; i < 8; i++) {
                double gx = 0;
                for (int j = 0; j < 8; j++) gx += G[i * 8 + j] * x[j];
                c += x[i] * gx - 2 * h[i] * x[i];
            }
            cand_t *q = &all[nall++];
            q->cost = c;
            memcpy(q->sol, x, sizeof x);
            q->xp = xq;
            q->vp = vq;
        }
    }
    /* The best, but at most two per breakpoint pair of either curve: the
     * neighbours of one grid point are nearly the same start. */
    qsort(all, (size_t)nall, sizeof *all, by_cost);
    int nout = 0, *used_x = calloc((size_t)np, sizeof(int)), *used_v = calloc((size_t)np, sizeof(int));
    for (int i = 0; i < nall && nout < max; i++) {
        if (used_x[all[i].xp] >= 2 || used_v[all[i].vp] >= 2) continue;
        used_x[all[i].xp]++;
        used_v[all[i].vp]++;
        block_t *o = &out[nout++];
        o->cost = all[i].cost;
        memcpy(o->sol, all[i].sol, sizeof o->sol);
        o->b[0] = g[pa[all[i].xp]] * utop;
        o->b[1] = g[pb[all[i].xp]] * utop;
        o->b[2] = g[pa[all[i].vp]] * wtop;
        o->b[3] = g[pb[all[i].vp]] * wtop;
    }
    free(pa); free(pb); free(Vb); free(Xb); free(Gvv); free(hv); free(all); free(used_x); free(used_v);
    return nout;
}

static double clampp(const model_kind_t *k, int i, double v)
{
    const model_param_t *mp = &k->params[i];
    return v < mp->lo ? mp->lo : v > mp->hi ? mp->hi : v;
}

/* Write block b into q at the parameter indices of one element's keys. */
static void put_block(const model_kind_t *k, double *q, const int *ix, const block_t *b)
{
    static const int kv[8] = {K1, K2, K3, K4, C1, C2, C3, C4};
    for (int j = 0; j < 8; j++) q[ix[kv[j]]] = clampp(k, ix[kv[j]], b->sol[j]);
    q[ix[X1]] = b->b[0];
    q[ix[X2]] = b->b[1];
    q[ix[V1]] = b->b[2];
    q[ix[V2]] = b->b[3];
}

/* Indices of the vehicle block's keys; -1 when the kind lacks one. */
static int find_keys(const model_kind_t *k, int *ix)
{
    for (int i = 0; i < NKEY; i++) {
        ix[i] = model_param_index(k, key[i]);
        if (ix[i] < 0 && i != EXTRAP) return -1;
    }
    return 0;
}

static int extrap_of(const model_t *m, const int *ix)
{
    if (ix[EXTRAP] < 0) return 0;
    int v0i = model_param_index(m->kind, "v0_kmh");
    double vcal = m->p[ix[VCAL]];
    return model_extrapolate_flag(m->p[ix[EXTRAP]], v0i >= 0 ? m->p[v0i] : vcal, vcal) > 0;
}

/* Seeds from nr equation-error rows (deflection u, rate w, force f): the
 * best knot blocks over the grid, each written into a copy of m's
 * parameters. Too few rows (< 16) give none. */
static int rows_to_seeds(const model_t *m, const int *ix, const double *u, const double *w, const double *f, int nr,
                         double cm, double vcal, double *seeds, int max_seeds)
{
    const model_kind_t *k = m->kind;
    if (nr < 16) return 0;
    block_t *b = malloc(sizeof(block_t) * (size_t)max_seeds);
    if (!b) return 0;
    int ns = block_seeds(u, w, f, nr, cm, vcal, extrap_of(m, ix), grid, NG, b, max_seeds);
    for (int s = 0; s < ns; s++) {
        double *q = seeds + (size_t)s * k->n_params;
        memcpy(q, m->p, sizeof(double) * (size_t)k->n_params);
        put_block(k, q, ix, &b[s]);
    }
    free(b);
    return ns;
}

int fit_seed_pwl(const model_t *m, const pulse_t *p, double *seeds, int max_seeds)
{
    const model_kind_t *k = m->kind;
    int ix[NKEY];
    if (find_keys(k, ix) || max_seeds < 1) return 0;
    double cm = m->p[ix[CM]], vcal = m->p[ix[VCAL]] / CS_KMH_PER_MS, mass = m->p[ix[MASS]];
    if (!(cm > 0) || !(vcal > 0) || !(mass > 0)) return 0;
    /* Contact rows: from first crush to the end of the pulse. */
    size_t iend = (size_t)floor(p->t_sep_s / p->dt_s + 1e-9);
    if (iend >= p->n) iend = p->n - 1;
    int nr = 0;
    double *xs = malloc(sizeof(double) * p->n * 3), *vs = xs + p->n, *f = vs + p->n;
    for (size_t i = 1; i <= iend; i++)
        if (p->x_m[i] > 0) {
            xs[nr] = p->x_m[i];
            vs[nr] = p->v_ms[i];
            f[nr] = -mass * p->a_ms2[i];
            nr++;
        }
    int ns = rows_to_seeds(m, ix, xs, vs, f, nr, cm, vcal, seeds, max_seeds);
    free(xs);
    return ns;
}

int fit_seed_occupant(const model_t *m, const pulse_t *veh, const pulse_t *occ, double *seeds, int max_seeds)
{
    static const char *const rkey[NKEY] = {"rk1", "rk2", "rk3", "rk4", "rx1_m", "rx2_m", "rcm_m", "rc1", "rc2",
                                           "rc3", "rc4", "rv1_ms", "rv2_ms", "rvmax_ms", "occupant_kg", "slack_m"};
    static const double slack_grid[] = {0, 0.01, 0.02, 0.04, 0.06, 0.09, 0.12, 0.16, 0.2};
    static const double rgrid[] = {0.05, 0.15, 0.3, 0.45, 0.6, 0.75, 0.88, 0.97};
    const model_kind_t *k = m->kind;
    int ix[NKEY], rx[NKEY];
    if (find_keys(k, ix) || max_seeds < 1) return 0;
    for (int i = 0; i < NKEY; i++)
        if ((rx[i] = model_param_index(k, rkey[i])) < 0) return 0;
    double cm = m->p[ix[CM]], vcal = m->p[ix[VCAL]] / CS_KMH_PER_MS, mv = m->p[ix[MASS]], mo = m->p[rx[MASS]];
    if (!(cm > 0) || !(vcal > 0) || !(mv > 0) || !(mo > 0) || veh->dt_s != occ->dt_s) return 0;
    size_t n = veh->n < occ->n ? veh->n : occ->n;
    size_t iend = (size_t)floor(veh->t_sep_s / veh->dt_s + 1e-9);
    if (iend >= n) iend = n - 1;
    int extrap = extrap_of(m, ix);
    double *u = malloc(sizeof(double) * n * 3), *w = u + n, *f = w + n;
    /* The structure carries both bodies: F = -(m_v a_v + m_o a_o). */
    int nr = 0;
    for (size_t i = 1; i <= iend; i++)
        if (veh->x_m[i] > 0) {
            u[nr] = veh->x_m[i];
            w[nr] = veh->v_ms[i];
            f[nr] = -(mv * veh->a_ms2[i] + mo * occ->a_ms2[i]);
            nr++;
        }
    block_t *sb = malloc(sizeof(block_t) * (size_t)max_seeds), rb = {INFINITY, {0}, {0}}, best_r = rb;
    int ns = nr >= 16 ? block_seeds(u, w, f, nr, cm, vcal, extrap, grid, NG, sb, max_seeds) : 0;
    /* The restraint holds the occupant back once the slack is taken up:
     * -m_o a_o = k(d) d + c(d') d', d = x_o - x_v - slack. */
    double best_slack = 0, best_top[2] = {0, 0};
    for (size_t s = 0; s < sizeof slack_grid / sizeof slack_grid[0] && ns > 0; s++) {
        int nq = 0;
        double dmax = 0, rmax = 0;
        for (size_t i = 1; i < n; i++) {
            double d = occ->x_m[i] - veh->x_m[i] - slack_grid[s];
            if (!(d > 0)) continue;
            u[nq] = d;
            w[nq] = occ->v_ms[i] - veh->v_ms[i];
            f[nq] = -mo * occ->a_ms2[i];
            dmax = fmax(dmax, d);
            rmax = fmax(rmax, w[nq]);
            nq++;
        }
        if (nq < 16 || !(rmax > 0)) continue;
        dmax *= 1.02, rmax *= 1.02; /* top knots just beyond what the record reaches */
        if (block_seeds(u, w, f, nq, dmax, rmax, extrap, rgrid, (int)(sizeof rgrid / sizeof rgrid[0]), &rb, 1) == 1 &&
            rb.cost < best_r.cost) {
            best_r = rb;
            best_slack = slack_grid[s];
            best_top[0] = dmax;
            best_top[1] = rmax;
        }
    }
    if (!isfinite(best_r.cost)) ns = 0;
    for (int s = 0; s < ns; s++) {
        double *q = seeds + (size_t)s * k->n_params;
        memcpy(q, m->p, sizeof(double) * (size_t)k->n_params);
        put_block(k, q, ix, &sb[s]);
        put_block(k, q, rx, &best_r);
        q[rx[CM]] = clampp(k, rx[CM], best_top[0]);
        q[rx[VCAL]] = clampp(k, rx[VCAL], best_top[1]);
        q[rx[EXTRAP]] = clampp(k, rx[EXTRAP], best_slack); /* EXTRAP's slot holds slack_m here */
    }
    free(u);
    free(sb);
    return ns;
}

int fit_seed_vtv(const model_t *m, const pulse_t *bul, const pulse_t *tgt, double sign, double *seeds, int max_seeds)
{
    const model_kind_t *k = m->kind;
    int ix[NKEY];
    /* The vehicle block's keys, with bullet_kg in the place of mass_kg. */
    for (int i = 0; i < NKEY; i++) {
        ix[i] = model_param_index(k, i == MASS ? "bullet_kg" : key[i]);
        if (ix[i] < 0 && i != EXTRAP) return 0;
    }
    int it = model_param_index(k, "target_kg");
    if (it < 0 || max_seeds < 1 || bul->dt_s != tgt->dt_s) return 0;
    double cm = m->p[ix[CM]], vcal = m->p[ix[VCAL]] / CS_KMH_PER_MS, mb = m->p[ix[MASS]], mt = m->p[it];
    if (!(cm > 0) || !(vcal > 0) || !(mb > 0) || !(mt > 0)) return 0;
    if (sign == 0) sign = 1;
    size_t n = bul->n < tgt->n ? bul->n : tgt->n;
    size_t iend = (size_t)floor(fmax(bul->t_sep_s, tgt->t_sep_s) / bul->dt_s + 1e-9);
    if (iend >= n) iend = n - 1;
    double *u = malloc(sizeof(double) * n * 3), *w = u + n, *f = w + n;
    int nr = 0;
    for (size_t i = 1; i <= iend; i++) {
        /* On the bullet's axis: approach alpha = x_b - x_t, contact force
         * f = -m_b a_b = +m_t a_t (the mean of the two halves the noise). */
        double alpha = bul->x_m[i] - sign * tgt->x_m[i];
        if (!(alpha > 0)) continue;
        u[nr] = alpha;
        w[nr] = bul->v_ms[i] - sign * tgt->v_ms[i];
        f[nr] = 0.5 * (-mb * bul->a_ms2[i] + mt * sign * tgt->a_ms2[i]);
        nr++;
    }
    int ns = rows_to_seeds(m, ix, u, w, f, nr, cm, vcal, seeds, max_seeds);
    free(u);
    return ns;
}
