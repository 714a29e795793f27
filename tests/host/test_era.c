/* test_era - the classical msd2 identification routes (ERA, exponential-sum
 * curve fitting, state space B.8) recover a known two-mass system from its
 * simulated free response. Reference modes: the roots of the quartic (A.9)
 * found here by Bairstow's method (a different algorithm from the code's). */
#include <math.h>
#include <string.h>
#include "check.h"
#include "identify/era.h"
#include "identify/expfit.h"
#include "models/model.h"
#include "identify/polyroots.h"
#include "models/sim.h"
#include "identify/statespace.h"

/* A known system (case-4-like masses, stiffer so that both modes ring). */
static const double M1 = 654.75, M2 = 218.25, K1 = 7.5e5, C1 = 6000, K2 = 3.0e5, C2 = 1500;

/* Bairstow: split s^4 + t s^3 + u s^2 + v s + w into two quadratics. */
static void bairstow(const double *a, double q[2][2])
{
    double r = 1, s = 1, b[5], c[5];
    for (int it = 0; it < 500; it++) {
        b[0] = a[0]; b[1] = a[1] + r * b[0];
        for (int i = 2; i <= 4; i++) b[i] = a[i] + r * b[i - 1] + s * b[i - 2];
        c[0] = b[0]; c[1] = b[1] + r * c[0];
        for (int i = 2; i <= 4; i++) c[i] = b[i] + r * c[i - 1] + s * c[i - 2];
        double det = c[2] * c[2] - c[3] * c[1];
        if (det == 0) { r += 0.5; continue; }
        double dr = (-b[3] * c[2] + b[4] * c[1]) / det, ds = (-b[4] * c[2] + b[3] * c[3]) / det;
        r += dr;
        s += ds;
        if (fabs(dr) + fabs(ds) < 1e-13 * (fabs(r) + fabs(s))) break;
    }
    /* factor s^2 - r s - s0; the other is the deflated quotient */
    q[0][0] = -r; q[0][1] = -s;
    b[0] = a[0]; b[1] = a[1] + r * b[0]; b[2] = a[2] + r * b[1] + s * b[0];
    q[1][0] = b[1]; q[1][1] = b[2];
}

/* fn, zeta of z^2 + p z + q (complex pair); by frequency */
static void quad_modes(double q[2][2], double *fn, double *zeta)
{
    for (int i = 0; i < 2; i++) {
        double wn = sqrt(q[i][1]);
        fn[i] = wn / (2 * M_PI);
        zeta[i] = q[i][0] / (2 * wn);
    }
    if (fn[0] > fn[1]) {
        double t = fn[0]; fn[0] = fn[1]; fn[1] = t;
        t = zeta[0]; zeta[0] = zeta[1]; zeta[1] = t;
    }
}

/* The known system's free response and its reference modes, built once. */
typedef struct {
    sim_result_t r;
    double fn[2], zeta[2];
} known_t;

static known_t *known_system(void)
{
    static known_t k;
    static int made;
    if (made) return &k;
    made = 1;
    /* the free response of the linear A.1 (chassis tied to the barrier) */
    const double p[] = {M1, M2, K1, C1, K2, C2, 35};
    model_t m = {model_kind("msd2"), {0}};
    model_sys_t sys;
    char err[256] = "";
    memcpy(m.p, p, sizeof p);
    CHECK(model_build(&m, &sys, err, sizeof err) == 0, "build: %s", err);
    sys.lpm.elem[0].flags = 0;   /* bilateral: the linear system A.1 */
    sim_opts_t o = {1e-3, 1000, 0.6};   /* 1 kHz record of a 1 us integration */
    CHECK(sim_run(&sys, &o, &k.r, err, sizeof err) == 0, "sim: %s", err);

    double mm = M1 * M2;
    double a[5] = {1, (M1 * C2 + M2 * (C1 + C2)) / mm, (M1 * K2 + M2 * (K1 + K2) + C1 * C2) / mm,
                   (K1 * C2 + K2 * C1) / mm, K1 * K2 / mm};
    double q[2][2];
    bairstow(a, q);
    quad_modes(q, k.fn, k.zeta);
    CHECK(q[0][1] > q[0][0] * q[0][0] / 4 && q[1][1] > q[1][0] * q[1][0] / 4,
          "reference system has two oscillatory modes");
    return &k;
}

/* ERA on both positions of the known system (0.6 s at 1 kHz, order 4). */
static int era_of_known(era_result_t *e, char *err, size_t n_err)
{
    static double y[601 * 2];
    const sim_result_t *r = &known_system()->r;
    size_t n = r->n < 601 ? r->n : 601;
    for (size_t k = 0; k < n; k++) {
        y[2 * k] = r->x_m[0][k];
        y[2 * k + 1] = r->x_m[1][k];
    }
    return era_identify(y, n, 2, 1e-3, 4, 100, 200, e, err, n_err);
}

/* ERA finds both modes within 1 % of the quartic's roots (Bairstow), on a Hankel matrix of rank 4. */
static void era_finds_both_modes_within_1pct(void)
{
    const known_t *k = known_system();
    char err[256] = "";
    era_result_t e;
    CHECK(era_of_known(&e, err, sizeof err) == 0, "era: %s", err);
    CHECK(e.n_modes == 2, "ERA finds two modes (got %d)", e.n_modes);
    for (int i = 0; i < 2 && e.n_modes == 2; i++) {
        CHECK_REL(e.fn_hz[i], k->fn[i], 0.01, "ERA natural frequency");
        CHECK_REL(e.zeta[i], k->zeta[i], 0.01, "ERA damping ratio");
    }
    CHECK(e.sv[4] < 1e-6 * e.sv[0], "Hankel rank 4: sigma5/sigma1 = %.3g", e.sv[4] / e.sv[0]);
}

/* The state space route B.8 on ERA's poles: one of its solutions is the true
 * system (springs and dampers within 1 %), and every solution reproduces the denominator. */
static void b8_on_era_poles_holds_the_true_system(void)
{
    char err[256] = "";
    era_result_t e;
    era_of_known(&e, err, sizeof err);
    double den[5];
    poly_from_roots(e.s, 4, den);
    ss_msd2_t sol[SS_MAX_SOL];
    int ns = ss_msd2_solve(M1, M2, den, sol), hit = -1;
    CHECK(ns >= 1, "B.8 has a physical solution (%d)", ns);
    for (int i = 0; i < ns; i++)
        if (fabs(sol[i].k1 / K1 - 1) < 0.01 && fabs(sol[i].k2 / K2 - 1) < 0.01) hit = i;
    CHECK(hit >= 0, "one of B.8's %d solutions is the true system", ns);
    if (hit >= 0) {
        CHECK_REL(sol[hit].c1, C1, 0.01, "B.8 c1");
        CHECK_REL(sol[hit].c2, C2, 0.01, "B.8 c2");
    }
    /* every solution reproduces the denominator (they are all exact) */
    for (int i = 0; i < ns; i++) {
        double back[5];
        ss_msd2_denominator(M1, M2, &sol[i], back);
        CHECK_REL(back[3], den[3], 1e-6, "B.8 solution satisfies the s^1 equation");
    }
}

/* Curve fitting A.13-A.21: the exponential sum finds both modes (Bairstow's
 * roots) and A.14-A.21 the known springs and dampers, each within 1 %. */
static void curve_fit_recovers_modes_and_parameters_within_1pct(void)
{
    const known_t *kn = known_system();
    char err[256] = "";
    static double x1[301], x2[301];
    const double *ys[2] = {x1, x2};
    for (int k = 0; k < 301; k++) {   /* every 2 ms over 0.6 s */
        x1[k] = kn->r.x_m[0][2 * k];
        x2[k] = kn->r.x_m[1][2 * k];
    }
    expfit_t f;
    int rc = expfit_fit(ys, 2, 301, 2e-3, 4, &f, err, sizeof err);
    CHECK(rc == 0, "expfit: %s", err);
    double efn[4], ez[4];
    int nm = era_modes(f.s, 4, efn, ez);
    CHECK(nm == 2, "curve fit finds two modes");
    for (int i = 0; i < 2 && nm == 2; i++) {
        CHECK_REL(efn[i], kn->fn[i], 0.01, "curve fit natural frequency");
        CHECK_REL(ez[i], kn->zeta[i], 0.01, "curve fit damping ratio");
    }
    CHECK(f.rms < 1e-4 * 0.3, "exponential sum fits the displacements (rms %.3g m)", f.rms);
    double k1, c1, k2, c2;
    CHECK(expfit_msd2(&f, M1, M2, &k1, &c1, &k2, &c2) == 0, "A.14-A.21 solve");
    CHECK_REL(k1, K1, 0.01, "curve fit k1");
    CHECK_REL(c1, C1, 0.01, "curve fit c1");
    CHECK_REL(k2, K2, 0.01, "curve fit k2");
    CHECK_REL(c2, C2, 0.01, "curve fit c2");
}

/* Table B.1 from the identified denominator (B.1), against the printed table:
 * it reproduces from B.1's polynomial only with its k1 and c2 columns swapped
 * (dimensionally, B.8 admits no other reading). */
static void table_b1_reproduces_with_k1_and_c2_swapped(void)
{
    const double den[5] = {1, 97, 3810, 87170, 35718}, mt = 873;
    /* case, m1 share, then the two printed solutions: k1 k2 c1 c2 */
    const double tab[2][9] = {
        {1.0 / 3, 3498.37, 640808, 22989, 9440, 15324.66, 6293.37, 5247, 961212.45},
        {0.75, 6734.92, 337670.38, 36588.11, 15115.54, 9147, 3778.88, 26939.66, 1350681.54}};
    for (int c = 0; c < 2; c++) {
        ss_msd2_t sol[SS_MAX_SOL];
        double m1 = tab[c][0] * mt;
        int ns = ss_msd2_solve(m1, mt - m1, den, sol);
        CHECK(ns == 2, "B.8 on (B.1): two physical solutions (got %d)", ns);
        for (int i = 0; i < 2 && ns == 2; i++) {
            const double *t = &tab[c][1 + 4 * i];
            /* ss_msd2_solve lists the "+" branch of the k2 quadratic first, as the table */
            const ss_msd2_t *so = &sol[i];
            CHECK_REL(so->c2, t[0], 0.005, "Table B.1 'k1' is c2");
            CHECK_REL(so->k2, t[1], 0.005, "Table B.1 k2");
            CHECK_REL(so->c1, t[2], 0.005, "Table B.1 c1");
            CHECK_REL(so->k1, t[3], 0.005, "Table B.1 'c2' is k1");
        }
    }
}

/* The SVD of a 3x2 matrix against its hand-worked singular values:
 * A^T A = [[2,1],[1,2]] for A = [[1,1],[1,0],[0,1]]: 3 and 1. */
static void svd_has_hand_worked_singular_values(void)
{
    const double A[6] = {1, 1, 1, 0, 0, 1};
    double U[6], s[2], V[4];
    CHECK(era_svd(A, 3, 2, U, s, V) == 0, "svd runs");
    CHECK_NEAR(s[0], sqrt(3.0), 1e-14, "sigma1 = sqrt 3");
    CHECK_NEAR(s[1], 1, 1e-14, "sigma2 = 1");
    double worst = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 2; j++) {
            double v = U[i * 2] * s[0] * V[j * 2] + U[i * 2 + 1] * s[1] * V[j * 2 + 1];
            worst = fmax(worst, fabs(v - A[i * 2 + j]));
        }
    CHECK_NEAR(worst, 0, 1e-14, "U S V^T reproduces A");
}

/* The roots of a quartic and the characteristic polynomial of a companion
 * matrix, against their hand-worked factors. */
static void polynomials_have_hand_worked_roots(void)
{
    /* roots of (z-1)(z+2)(z^2+2z+5) = z^4 + 3z^3 + 5z^2 + 9z - 10... worked: */
    const double c[5] = {1, 3, 5, 1, -10};
    double complex z[4];
    CHECK(poly_roots(c, 4, z) == 0, "roots converge");
    CHECK_NEAR(creal(z[0]), -1, 1e-12, "root -1-2i (re)");
    CHECK_NEAR(cimag(z[0]), -2, 1e-12, "root -1-2i (im)");
    CHECK(fabs(creal(z[1]) + 2) < 1e-12 && fabs(creal(z[2]) - 1) < 1e-12, "real roots -2, 1");
    const double B[4] = {0, 1, -6, -5};   /* char poly z^2 + 5z + 6 */
    double cp[3];
    poly_charpoly(B, 2, cp);
    CHECK(cp[0] == 1 && fabs(cp[1] - 5) < 1e-15 && fabs(cp[2] - 6) < 1e-15, "charpoly of a companion matrix");
}

int main(void)
{
    era_finds_both_modes_within_1pct();
    b8_on_era_poles_holds_the_true_system();
    curve_fit_recovers_modes_and_parameters_within_1pct();
    table_b1_reproduces_with_k1_and_c2_swapped();
    svd_has_hand_worked_singular_values();
    polynomials_have_hand_worked_roots();
    sim_free(&known_system()->r);
    return check_done("test_era");
}
