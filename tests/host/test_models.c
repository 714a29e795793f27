/* test_models - the model kinds run by sim against the thesis's tables and
 * against closed forms / a second algorithm computed here. */
#include <math.h>
#include <string.h>
#include "check.h"
#include "models/model.h"
#include "models/model_msd1.h"
#include "models/pwlpm.h"
#include "models/sim.h"

#define KMH (1.0 / 3.6)

static int build(const char *kind, const double *p, model_sys_t *sys)
{
    model_t m = {model_kind(kind), {0}};
    char err[256] = "";
    if (!m.kind) return -1;
    memcpy(m.p, p, sizeof(double) * (size_t)m.kind->n_params);
    int rc = model_build(&m, sys, err, sizeof err);
    CHECK(rc == 0, "%s builds: %s", kind, err);
    return rc;
}

/* Fine run: histories every 0.1 ms, integration at 10 us, automatic end. */
static int run(const model_sys_t *sys, sim_result_t *r, double t_end)
{
    sim_opts_t o = sim_opts_default();
    char err[256] = "";
    o.t_end_s = t_end;
    int rc = sim_run(sys, &o, r, err, sizeof err);
    CHECK(rc == 0, "sim_run: %s", err);
    return rc;
}

/* ---- msd1: Table 3.3 and the damped oscillator -------------------------- */
static void table_3_3(void)
{
    const double m = 873, k = 321540, c = 33.5, v0 = 35 * KMH;
    const double p[] = {m, k, c, 35};
    model_sys_t sys;
    sim_result_t r;
    if (build("msd1", p, &sys) || run(&sys, &r, 0)) return;
    /* closed form, worked here: x = v0/wd e^(-z wn t) sin(wd t) */
    double wn = sqrt(k / m), z = c / (2 * sqrt(k * m)), wd = wn * sqrt(1 - z * z);
    double tm = atan(wd / (z * wn)) / wd, cm = v0 / wd * exp(-z * wn * tm) * sin(wd * tm);
    CHECK_NEAR(r.mass[0].max_crush_m, cm, 2e-4, "Table 3.3 crush vs damped-oscillator closed form (m)");
    CHECK_NEAR(r.mass[0].t_max_crush_s, tm, 2e-4, "Table 3.3 time of crush vs closed form (s)");
    CHECK_REL(r.mass[0].max_crush_m, 0.5051, 0.005, "Table 3.3 printed C_m 50.51 cm");
    CHECK_NEAR(r.mass[0].t_max_crush_s, 0.081, 0.001, "Table 3.3 printed t_m 0.081 s");
    /* compressive contact: it separates near half a period, then flies free
     * at -v0 e^(-z wn pi/wd) (the thesis prints V_r = -35 km/h) */
    CHECK_NEAR(r.mass[0].rebound_kmh, -35 * exp(-z * wn * M_PI / wd), 0.05, "Table 3.3 rebound (km/h)");
    CHECK_NEAR(r.t_separation_s, M_PI / wd, 0.001, "separation near half a period");
    size_t is = (size_t)(r.t_separation_s / r.dt_s) + 2;
    int free_flight = is + 10 < r.n;
    for (size_t i = is; i < r.n; i++) free_flight &= r.a_g[0][i] == 0 && r.contact_n[i] == 0;
    CHECK(free_flight, "no force and no acceleration after separation");
    sim_free(&r);

    /* Huang's route: Table 3.3's "3.0544 rad/s" is in Hz */
    double kk, cc;
    msd1_from_modal(873, 3.0544, 0.001, &kk, &cc);
    CHECK_REL(kk, 321540, 0.001, "Huang k from 3.0544 Hz");
    CHECK_REL(cc, 33.5082, 0.001, "Huang c from zeta 0.001");
    /* the route back from crush and its time, on a damped oscillator */
    double fn, zz, zt = 0.3, wt = 2 * M_PI * 2.5, wdt = wt * sqrt(1 - zt * zt);
    double tt = atan(wdt / (zt * wt)) / wdt, ct = 10 / wdt * exp(-zt * wt * tt) * sin(wdt * tt);
    CHECK(msd1_modal_from_crush(10, ct, tt, &fn, &zz) == 0, "modal from crush solves");
    CHECK_NEAR(fn, 2.5, 1e-6, "fn recovered from crush and time");
    CHECK_NEAR(zz, 0.3, 1e-6, "zeta recovered from crush and time");
    /* the thesis's record (50.63 cm at 0.075 s, 35 km/h) peaks earlier than
     * any Kelvin oscillator can (t v0 / C = 1.44 < pi/2) */
    CHECK(msd1_modal_from_crush(35 * KMH, 0.5063, 0.075, &fn, &zz) == -1,
          "no damped Kelvin model reaches the thesis's record crush that early");
}

/* ---- cubic: energy balance of the undamped cubic spring ----------------- */
static void cubic(void)
{
    const double m = 1000, k = 2e5, k3 = 4e6, v0 = 50 * KMH;
    const double p[] = {m, k, k3, 0, 0, 50};
    model_sys_t sys;
    sim_result_t r;
    if (build("cubic", p, &sys) || run(&sys, &r, 0)) return;
    /* m v0^2 / 2 = k x^2 / 2 + k3 x^4 / 4 */
    double x2 = (-k / 2 + sqrt(k * k / 4 + k3 * m * v0 * v0 / 2)) / (k3 / 2);
    CHECK_NEAR(r.mass[0].max_crush_m, sqrt(x2), 2e-4, "cubic crush from the energy balance");
    CHECK_NEAR(r.mass[0].rebound_kmh, -50, 0.05, "undamped cubic rebounds at -v0");
    sim_free(&r);
}

/* ---- msd2: Table A.1 and the matrix exponential -------------------------- */

/* exp(A h) for the 4x4 state matrix by a Taylor series (h small). */
static void expm4(double A[4][4], double h, double E[4][4])
{
    double T[4][4], N[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) E[i][j] = T[i][j] = (i == j);
    for (int n = 1; n < 30; n++) {
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                double s = 0;
                for (int l = 0; l < 4; l++) s += T[i][l] * A[l][j];
                N[i][j] = s * h / n;
            }
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) E[i][j] += (T[i][j] = N[i][j]);
    }
}

/* Linear A.1 from x = 0, v = v0: positions at every 0.1 ms, exactly. */
static void a1_exact(double m1, double m2, double k1, double c1, double k2, double c2, double v0,
                     size_t n, double *x1, double *x2)
{
    double A[4][4] = {{0, 1, 0, 0},
                      {-(k1 + k2) / m1, -(c1 + c2) / m1, k2 / m1, c2 / m1},
                      {0, 0, 0, 1},
                      {k2 / m2, c2 / m2, -k2 / m2, -c2 / m2}};
    double E[4][4], s[4] = {0, v0, 0, v0}, t[4];
    expm4(A, 1e-4, E);
    for (size_t i = 0; i < n; i++) {
        x1[i] = s[0];
        x2[i] = s[2];
        for (int a = 0; a < 4; a++) {
            t[a] = 0;
            for (int b = 0; b < 4; b++) t[a] += E[a][b] * s[b];
        }
        memcpy(s, t, sizeof s);
    }
}

static void table_a1(const char *name, double share1, double k1, double k2, double c1, double c2,
                     double cm2, double tm2, double cm1, double tm1, double ttol2, double ttol1)
{
    const double mt = 873, m1 = share1 * mt, m2 = mt - m1;
    const double p[] = {m1, m2, k1, c1, k2, c2, 35};
    static double x1[6000], x2[6000];
    model_sys_t sys;
    sim_result_t r;
    if (build("msd2", p, &sys) || run(&sys, &r, 0.5)) return;
    CHECK(!strcmp(r.mass[1].name, "compartment") && sys.sensor == 1, "sensor on the compartment m2");
    CHECK_REL(r.mass[1].max_crush_m, cm2, 0.025, name);
    CHECK_NEAR(r.mass[1].t_max_crush_s, tm2, ttol2, name);
    CHECK_REL(r.mass[0].max_crush_m, cm1, 0.025, name);
    if (tm1 > 0) CHECK_NEAR(r.mass[0].t_max_crush_s, tm1, ttol1, name);

    /* second algorithm: the exact linear response while the chassis is in
     * contact (the barrier spring pushes) */
    size_t n = r.n < 6000 ? r.n : 6000, end = n;
    a1_exact(m1, m2, k1, c1, k2, c2, 35 * KMH, n, x1, x2);
    for (size_t i = 0; i < n; i++)
        if (r.contact_n[i] <= 0 && i > 0) { end = i; break; }
    double e1 = 0, e2 = 0, xm1 = 0, xm2 = 0, t1 = 0, t2 = 0;
    for (size_t i = 0; i < end; i++) {
        e1 = fmax(e1, fabs(r.x_m[0][i] - x1[i]));
        e2 = fmax(e2, fabs(r.x_m[1][i] - x2[i]));
        if (x1[i] > xm1) { xm1 = x1[i]; t1 = i * 1e-4; }
        if (x2[i] > xm2) { xm2 = x2[i]; t2 = i * 1e-4; }
    }
    CHECK(end > 100, "%s: in contact for a while", name);
    CHECK_NEAR(e1, 0, 2e-4, "msd2 chassis vs matrix exponential (m)");
    CHECK_NEAR(e2, 0, 2e-4, "msd2 compartment vs matrix exponential (m)");
    CHECK_NEAR(r.mass[1].max_crush_m, xm2, 2e-4, "msd2 compartment crush vs matrix exponential");
    CHECK_NEAR(r.mass[1].t_max_crush_s, t2, 3e-4, "msd2 compartment t_m vs matrix exponential");
    CHECK_NEAR(r.mass[0].max_crush_m, xm1, 2e-4, "msd2 chassis crush vs matrix exponential");
    CHECK_NEAR(r.mass[0].t_max_crush_s, t1, 3e-4, "msd2 chassis t_m vs matrix exponential");
    sim_free(&r);
}

/* ---- pwlpm: Table F.1 parameters, predictions F.6 ------------------------ */
static void table_f2(void)
{
    /* mass_kg v0 k1..k4 x1 x2 cm c1..c4 v1 v2 vcal extrapolate */
    double p[] = {1739, 56, 7195, 7210, 25386, 711060, 0.0526, 0.1023, 0.7551,
                  59444, 51590, 4997, 1382, 7.0585, 8.9272, 56, 1};
    const double v[5] = {40, 48, 56, 64, 72};
    double cm[5], tm[5], asi[5];
    for (int i = 0; i < 5; i++) {
        model_sys_t sys;
        sim_result_t r;
        p[PWLPM_V0_KMH] = v[i];
        if (build("pwlpm", p, &sys) || run(&sys, &r, 0)) return;
        cm[i] = r.mass[0].max_crush_m;
        tm[i] = r.mass[0].t_max_crush_s;
        asi[i] = r.asi;
        if (i == 4) {
            /* F.6 clamping: the printed c(v) continued to 20 m/s is negative */
            double slope = (1382.0 - 4997) / (56 * KMH - 8.9272);
            CHECK(1382 + slope * (72 * KMH - 56 * KMH) < 0, "F.1's c(v) extrapolates negative at 72 km/h");
            CHECK_NEAR(lpm_pwl_eval(&sys.lpm.elem[0].c, (cs_real)(72 * KMH), 1), 0, 0, "F.6 damping clamped at 0");
        }
        sim_free(&r);
    }
    /* firmware/REFERENCE.md §7: the printed F.1 gives about 0.83 m at 56 km/h (F.2: 0.75) */
    CHECK_NEAR(cm[2], 0.83, 0.015, "F.1 parameters at 56 km/h give ~0.83 m");
    double mean = (cm[4] - cm[0]) / 4;
    CHECK_NEAR(mean, 0.108, 0.025, "Table F.2 trend: ~10.8 cm more crush per 8 km/h");
    for (int i = 1; i < 5; i++) {
        CHECK(cm[i] - cm[i - 1] > 0.07 && cm[i] - cm[i - 1] < 0.15, "crush step %g->%g km/h: %.3f m",
              v[i - 1], v[i], cm[i] - cm[i - 1]);
        CHECK(asi[i] > asi[i - 1], "ASI rises with speed");
    }
    for (int i = 0; i < 5; i++) CHECK_NEAR(tm[i], 0.074, 0.008, "t_m near Table F.2's 0.074 s");
}

/* ---- vtv: momentum and the effective-mass closed form ------------------- */
static void vtv(void)
{
    const double M1 = 2059.5, M2 = 1378, v1 = 56.5, v2 = -55.9, k = 1.2e6;
    /* bullet target v0 target_kmh k1..k4 x1 x2 cm c1..c4 v1 v2 vcal */
    const double p[] = {M1, M2, v1, v2, k, k, k, k, 0.1, 0.2, 0.8, 0, 0, 0, 0, 5, 10, 112.4, 0};
    model_sys_t sys;
    sim_result_t r;
    if (build("vtv", p, &sys) || run(&sys, &r, 0)) return;
    double p0 = M1 * v1 * KMH + M2 * v2 * KMH, worst = 0;
    for (size_t i = 0; i < r.n; i++)
        worst = fmax(worst, fabs(M1 * r.v_ms[0][i] + M2 * r.v_ms[1][i] - p0));
    CHECK_NEAR(worst, 0, 1e-9 * M1 * v1, "momentum conserved (kg m/s)");
    double Me = M1 * M2 / (M1 + M2), we = sqrt(k / Me), v12 = (v1 - v2) * KMH;
    double g1 = M2 / (M1 + M2), g2 = M1 / (M1 + M2);
    CHECK_NEAR(r.mass[0].max_crush_m, g1 * v12 / we, 2e-4, "bullet crush gamma1 v12/we");
    CHECK_NEAR(r.mass[1].max_crush_m, g2 * v12 / we, 2e-4, "target crush gamma2 v12/we");
    CHECK_NEAR(r.mass[0].t_max_crush_s, M_PI / (2 * we), 2e-4, "time of maximum approach pi/(2 we)");
    CHECK_NEAR(r.t_separation_s, M_PI / we, 2e-4, "separation after half a period");
    CHECK_NEAR(r.mass[0].rebound_kmh, -g1 * v12 * 3.6, 0.05, "elastic: bullet leaves the CM at -gamma1 v12");
    double amax = 0;
    for (size_t i = 0; i < r.n; i++) amax = fmax(amax, fabs(r.a_g[0][i]));
    CHECK_NEAR(amax * CS_G, g1 * v12 * we, 0.01 * g1 * v12 * we, "bullet peak decel gamma1 v12 we (E.14-E.15)");
    sim_free(&r);
}

/* ---- occupant: slack and restraint ---------------------------------------- */
static void occupant(void)
{
    /* mass occ v0 | k1..k4 x1 x2 cm c1..c4 v1 v2 vcal | slack | r-block rvmax | ex */
    const double p[] = {1200, 75, 50,
                        6e5, 6e5, 6e5, 6e5, 0.1, 0.2, 0.6, 2e4, 2e4, 2e4, 2e4, 4, 8, 50,
                        0.08,
                        6e4, 6e4, 6e4, 6e4, 0.05, 0.1, 0.3, 1e3, 1e3, 1e3, 1e3, 2, 4, 8, 0};
    model_sys_t sys;
    sim_result_t r;
    if (build("occupant", p, &sys) || run(&sys, &r, 0.2)) return;
    int quiet = 1, engaged = 0, newton = 1;
    for (size_t i = 0; i < r.n; i++) {
        double rel = r.x_m[1][i] - r.x_m[0][i];
        if (rel < 0.08 - 1e-6) quiet &= r.a_g[1][i] == 0;
        if (rel > 0.09) engaged |= r.a_g[1][i] < 0;
        /* the barrier force is the only external one: m_v a_v + m_o a_o = -F */
        double sum = 1200 * r.a_g[0][i] * CS_G + 75 * r.a_g[1][i] * CS_G;
        newton &= fabs(sum + r.contact_n[i]) <= 1e-6 * (1 + fabs(r.contact_n[i]));
    }
    CHECK(quiet, "occupant free until the slack (8 cm) is taken up (E.5)");
    CHECK(engaged, "restraint decelerates the occupant beyond the slack");
    CHECK(newton, "internal restraint forces cancel: m_v a_v + m_o a_o = -F_barrier");
    CHECK(!strcmp(r.mass[1].name, "occupant") && sys.sensor == 0, "masses vehicle, occupant");
    sim_free(&r);
}

/* ---- the pwlpm's parameters by name (models/pwlpm.h) -------------------- */
static void pwlpm_names(void)
{
    /* the thesis's F.5 order, written out here: each name at its enum */
    static const struct { int id; const char *name; } want[] = {
        {PWLPM_MASS_KG, "mass_kg"}, {PWLPM_V0_KMH, "v0_kmh"}, {PWLPM_K1, "k1"}, {PWLPM_K2, "k2"},
        {PWLPM_K3, "k3"}, {PWLPM_K4, "k4"}, {PWLPM_X1_M, "x1_m"}, {PWLPM_X2_M, "x2_m"}, {PWLPM_CM_M, "cm_m"},
        {PWLPM_C1, "c1"}, {PWLPM_C2, "c2"}, {PWLPM_C3, "c3"}, {PWLPM_C4, "c4"}, {PWLPM_V1_MS, "v1_ms"},
        {PWLPM_V2_MS, "v2_ms"}, {PWLPM_VCAL_KMH, "vcal_kmh"}, {PWLPM_EXTRAPOLATE, "extrapolate"}};
    const int n = (int)(sizeof want / sizeof want[0]);
    const model_kind_t *k = model_kind("pwlpm");
    CHECK(k == &model_pwlpm && k->n_params == PWLPM_N && PWLPM_N == n, "pwlpm: %d parameters, PWLPM_N %d",
          k ? k->n_params : -1, PWLPM_N);
    for (int i = 0; i < n && k; i++)
        CHECK(model_param_index(k, want[i].name) == want[i].id, "pwlpm: %s at PWLPM index %d", want[i].name,
              want[i].id);
    /* the piecewise block k1 .. v2_ms is model_pwl_elem's, in its order */
    CHECK(PWLPM_V2_MS - PWLPM_K1 + 1 == MODEL_PWL_BLOCK && PWLPM_CM_M - PWLPM_K1 == 6 && PWLPM_C1 - PWLPM_K1 == 7,
          "pwlpm: k1 .. v2_ms is one MODEL_PWL_BLOCK");
}

int main(void)
{
    pwlpm_names();
    table_3_3();
    cubic();
    /* Table A.1 (A.1 as printed: m1 the chassis on k1, c1 against the
     * barrier, m2 the compartment on k2, c2). Crushes within 2.5%; the
     * printed times only partly reproduce: case 4 m2 (0.116 s vs 0.11) does,
     * case 4 m1 (0.111 vs 0.10) and case 1 (0.188 / 0.186 vs 0.17) do not,
     * with any step or integrator (firmware/REFERENCE.md §7). Those are checked at the
     * discrepancy's size, the exact response at 0.3 ms. */
    table_a1("Table A.1 case 1 (m1 = mt/3)", 1.0 / 3, 45929, 40731, 13687, 9952, 0.80, 0.17, 0.425, 0.17,
             0.02, 0.02);
    table_a1("Table A.1 case 4 (m1 = 3mt/4)", 0.75, 74681, 45821, 18176, 11196, 0.498, 0.11, 0.355, 0.10,
             0.01, 0.012);
    table_f2();
    vtv();
    occupant();
    return check_done("test_models");
}
