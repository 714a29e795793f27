/* fit_seed.c - equation-error NNLS starting points (see fit_seed.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "fit_seed.h"
#include "lpm.h"
#include "nnls.h"

/* Breakpoints as shares of the upper knot: dense near 0, where the first
 * crush happens fast, and up to just below the top. */
static const double grid[] = {0.02, 0.05, 0.09, 0.14, 0.2, 0.27, 0.35, 0.44, 0.54, 0.64, 0.74, 0.83, 0.9, 0.95, 0.985};
#define NG ((int)(sizeof grid / sizeof grid[0]))
#define NPAIR (NG * (NG - 1) / 2)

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

static int by_cost(const void *a, const void *b)
{
    const cand_t *p = a, *q = b;
    if (p->cost != q->cost) return p->cost < q->cost ? -1 : 1;
    return p->xp != q->xp ? p->xp - q->xp : p->vp - q->vp; /* a total order: same on every libc */
}

int fit_seed_pwl(const model_t *m, const pulse_t *p, double *seeds, int max_seeds)
{
    const model_kind_t *k = m->kind;
    int ix[NKEY];
    for (int i = 0; i < NKEY; i++) {
        ix[i] = model_param_index(k, key[i]);
        if (ix[i] < 0 && i != EXTRAP) return 0;
    }
    double cm = m->p[ix[CM]], vcal = m->p[ix[VCAL]] / 3.6, mass = m->p[ix[MASS]];
    int extrap = 0;
    if (ix[EXTRAP] >= 0) {
        int v0i = model_param_index(k, "v0_kmh");
        extrap = model_extrapolate_flag(m->p[ix[EXTRAP]], v0i >= 0 ? m->p[v0i] : vcal * 3.6, vcal * 3.6);
        extrap = extrap > 0;
    }
    if (max_seeds < 1 || !(cm > 0) || !(vcal > 0) || !(mass > 0)) return 0;

    /* Contact rows: from first crush to the end of the pulse. */
    size_t iend = (size_t)floor(p->t_sep_s / p->dt_s + 1e-9);
    if (iend >= p->n) iend = p->n - 1;
    int nr = 0;
    double *xs = malloc(sizeof(double) * p->n), *vs = malloc(sizeof(double) * p->n);
    double *f = malloc(sizeof(double) * p->n);
    for (size_t i = 1; i <= iend; i++)
        if (p->x_m[i] > 0) {
            xs[nr] = p->x_m[i];
            vs[nr] = p->v_ms[i];
            f[nr] = -mass * p->a_ms2[i];
            nr++;
        }
    if (nr < 16) { free(xs); free(vs); free(f); return 0; }
    double ff = 0;
    for (int i = 0; i < nr; i++) ff += f[i] * f[i];

    double *Vb = malloc(sizeof(double) * (size_t)NPAIR * nr * 4), *Xb = malloc(sizeof(double) * (size_t)nr * 4);
    double Gvv[NPAIR][16], hv[NPAIR][4];
    int pa[NPAIR], pb[NPAIR], np = 0;
    for (int a = 0; a < NG; a++)
        for (int b = a + 1; b < NG; b++) { pa[np] = a; pb[np] = b; np++; }
    for (int q = 0; q < np; q++) {
        double *V = Vb + (size_t)q * nr * 4;
        basis(V, vs, nr, grid[pa[q]] * vcal, grid[pb[q]] * vcal, vcal, extrap);
        cross(Gvv[q], V, V, nr);
        dot(hv[q], V, f, nr);
    }
    cand_t *all = malloc(sizeof(cand_t) * (size_t)np * np);
    int nall = 0;
    for (int xq = 0; xq < np; xq++) {
        double Gxx[16], hx[4];
        basis(Xb, xs, nr, grid[pa[xq]] * cm, grid[pb[xq]] * cm, cm, extrap);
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
    cand_t *best = malloc(sizeof(cand_t) * (size_t)max_seeds);
    int nbest = 0, used_x[NPAIR] = {0}, used_v[NPAIR] = {0};
    for (int i = 0; i < nall && nbest < max_seeds; i++) {
        if (used_x[all[i].xp] >= 2 || used_v[all[i].vp] >= 2) continue;
        used_x[all[i].xp]++;
        used_v[all[i].vp]++;
        best[nbest++] = all[i];
    }
    free(all);
    for (int s = 0; s < nbest; s++) {
        double *q = seeds + (size_t)s * k->n_params;
        memcpy(q, m->p, sizeof(double) * (size_t)k->n_params);
        static const int kv[8] = {K1, K2, K3, K4, C1, C2, C3, C4};
        for (int j = 0; j < 8; j++) {
            const model_param_t *mp = &k->params[ix[kv[j]]];
            double v = best[s].sol[j];
            q[ix[kv[j]]] = v < mp->lo ? mp->lo : v > mp->hi ? mp->hi : v;
        }
        q[ix[X1]] = grid[pa[best[s].xp]] * cm;
        q[ix[X2]] = grid[pb[best[s].xp]] * cm;
        q[ix[V1]] = grid[pa[best[s].vp]] * vcal;
        q[ix[V2]] = grid[pb[best[s].vp]] * vcal;
    }
    free(xs); free(vs); free(f); free(Vb); free(Xb); free(best);
    return nbest;
}
