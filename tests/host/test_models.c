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

/* One run shared by the cases that read it: built and run at its first use. */
typedef struct {
    int made, ok;
    model_sys_t sys;
    sim_result_t r;
} once_t;

/* kind with parameters p built and run to t_end into u, once; NULL when
 * either fails (its CHECK counted once). */
static const once_t *once(once_t *u, const char *kind, const double *p, double t_end)
{
    if (!u->made) {
        u->made = 1;
        u->ok = build(kind, p, &u->sys) == 0 && run(&u->sys, &u->r, t_end) == 0;
    }
    return u->ok ? u : NULL;
}

static void once_free(once_t *u)
{
    if (u->ok) sim_free(&u->r);
}

/* ---- the pwlpm's parameters by name (models/pwlpm.h) -------------------- */
/* Each of the pwlpm's parameters is found by its name at its enum, in the
 * thesis's F.5 order (written out here). */
static void pwlpm_parameters_sit_at_their_names_in_f5_order(void)
{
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
}

/* The piecewise block k1 .. v2_ms is model_pwl_elem's, in its order. */
static void pwlpm_k1_to_v2_is_one_piecewise_block(void)
{
    CHECK(PWLPM_V2_MS - PWLPM_K1 + 1 == MODEL_PWL_BLOCK && PWLPM_CM_M - PWLPM_K1 == 6 && PWLPM_C1 - PWLPM_K1 == 7,
          "pwlpm: k1 .. v2_ms is one MODEL_PWL_BLOCK");
}

/* ---- msd1: Table 3.3 and the damped oscillator -------------------------- */
static once_t t33;

/* Table 3.3's single mass (873 kg, k 321540 N/m, c 33.5 Ns/m at 35 km/h),
 * with its closed form, worked here: x = v0/wd e^(-z wn t) sin(wd t). */
static const double m33 = 873, k33 = 321540, c33 = 33.5, v33 = 35 * KMH;
static const once_t *table_3_3(void)
{
    static const double p[] = {m33, k33, c33, 35};
    return once(&t33, "msd1", p, 0);
}

static double wn33(void) { return sqrt(k33 / m33); }
static double z33(void) { return c33 / (2 * sqrt(k33 * m33)); }
static double wd33(void) { return wn33() * sqrt(1 - z33() * z33()); }

/* msd1 on Table 3.3: crush and its time as the damped oscillator's closed
 * form (0.2 mm, 0.2 ms). */
static void msd1_crush_and_its_time_match_the_damped_oscillator(void)
{
    const once_t *u = table_3_3();
    if (!u) return;
    double wn = wn33(), z = z33(), wd = wd33();
    double tm = atan(wd / (z * wn)) / wd, cm = v33 / wd * exp(-z * wn * tm) * sin(wd * tm);
    CHECK_NEAR(u->r.mass[0].max_crush_m, cm, 2e-4, "Table 3.3 crush vs damped-oscillator closed form (m)");
    CHECK_NEAR(u->r.mass[0].t_max_crush_s, tm, 2e-4, "Table 3.3 time of crush vs closed form (s)");
}

/* msd1 on Table 3.3 gives its printed C_m 50.51 cm (0.5 %) at t_m 0.081 s (1 ms). */
static void msd1_gives_table_3_3_s_printed_crush_and_time(void)
{
    const once_t *u = table_3_3();
    if (!u) return;
    CHECK_REL(u->r.mass[0].max_crush_m, 0.5051, 0.005, "Table 3.3 printed C_m 50.51 cm");
    CHECK_NEAR(u->r.mass[0].t_max_crush_s, 0.081, 0.001, "Table 3.3 printed t_m 0.081 s");
}

/* A compressive contact separates near half a period, then flies free at
 * -v0 e^(-z wn pi/wd) (the thesis prints V_r = -35 km/h): no force and no
 * acceleration after it. */
static void msd1_separates_at_half_a_period_and_flies_free(void)
{
    const once_t *u = table_3_3();
    if (!u) return;
    const sim_result_t *r = &u->r;
    double wn = wn33(), z = z33(), wd = wd33();
    CHECK_NEAR(r->mass[0].rebound_kmh, -35 * exp(-z * wn * M_PI / wd), 0.05, "Table 3.3 rebound (km/h)");
    CHECK_NEAR(r->t_separation_s, M_PI / wd, 0.001, "separation near half a period");
    size_t is = (size_t)(r->t_separation_s / r->dt_s) + 2;
    int free_flight = is + 10 < r->n;
    for (size_t i = is; i < r->n; i++) free_flight &= r->a_g[0][i] == 0 && r->contact_n[i] == 0;
    CHECK(free_flight, "no force and no acceleration after separation");
}

/* Huang's route from modal values: Table 3.3's "3.0544 rad/s" is in Hz, and
 * gives its k and c back (0.1 %). */
static void huang_s_route_reads_table_3_3_s_frequency_in_hz(void)
{
    double kk, cc;
    msd1_from_modal(873, 3.0544, 0.001, &kk, &cc);
    CHECK_REL(kk, 321540, 0.001, "Huang k from 3.0544 Hz");
    CHECK_REL(cc, 33.5082, 0.001, "Huang c from zeta 0.001");
}

/* The route back: a damped oscillator's crush and its time give its natural
 * frequency and damping ratio back (1e-6). */
static void modal_values_come_back_from_crush_and_its_time(void)
{
    double fn, zz, zt = 0.3, wt = 2 * M_PI * 2.5, wdt = wt * sqrt(1 - zt * zt);
    double tt = atan(wdt / (zt * wt)) / wdt, ct = 10 / wdt * exp(-zt * wt * tt) * sin(wdt * tt);
    CHECK(msd1_modal_from_crush(10, ct, tt, &fn, &zz) == 0, "modal from crush solves");
    CHECK_NEAR(fn, 2.5, 1e-6, "fn recovered from crush and time");
    CHECK_NEAR(zz, 0.3, 1e-6, "zeta recovered from crush and time");
}

/* The thesis's record (50.63 cm at 0.075 s, 35 km/h) peaks earlier than any
 * Kelvin oscillator can (t v0 / C = 1.44 < pi/2): refused. */
static void no_kelvin_oscillator_reaches_the_record_s_crush_that_early(void)
{
    double fn, zz;
    CHECK(msd1_modal_from_crush(35 * KMH, 0.5063, 0.075, &fn, &zz) == -1,
          "no damped Kelvin model reaches the thesis's record crush that early");
}

/* ---- cubic: energy balance of the undamped cubic spring ----------------- */

/* The undamped cubic spring keeps its energy: the crush of the balance
 * m v0^2 / 2 = k x^2 / 2 + k3 x^4 / 4 (0.2 mm), the rebound at -v0. */
static void undamped_cubic_spring_keeps_its_energy(void)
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

/* Table A.1 (A.1 as printed: m1 the chassis on k1, c1 against the barrier,
 * m2 the compartment on k2, c2) at 35 km/h of 873 kg. Crushes within 2.5%;
 * the printed times only partly reproduce: case 4 m2 (0.116 s vs 0.11) does,
 * case 4 m1 (0.111 vs 0.10) and case 1 (0.188 / 0.186 vs 0.17) do not, with
 * any step or integrator (firmware/REFERENCE.md §7). Those are checked at the
 * discrepancy's size, the exact response at 0.3 ms. */
typedef struct {
    const char *name;
    double share1, k1, k2, c1, c2, cm2, tm2, cm1, tm1, ttol2, ttol1;
} a1_case_t;

static const a1_case_t a1_cases[2] = {
    {"Table A.1 case 1 (m1 = mt/3)", 1.0 / 3, 45929, 40731, 13687, 9952, 0.80, 0.17, 0.425, 0.17, 0.02, 0.02},
    {"Table A.1 case 4 (m1 = 3mt/4)", 0.75, 74681, 45821, 18176, 11196, 0.498, 0.11, 0.355, 0.10, 0.01, 0.012},
};
static once_t a1_runs[2];
static const double mt_a1 = 873;

/* Case i of Table A.1 run by msd2 to 0.5 s, once. */
static const once_t *table_a1(int i)
{
    const a1_case_t *c = &a1_cases[i];
    const double m1 = c->share1 * mt_a1, m2 = mt_a1 - m1;
    const double p[] = {m1, m2, c->k1, c->c1, c->k2, c->c2, 35};
    return once(&a1_runs[i], "msd2", p, 0.5);
}

/* msd2 senses on the compartment m2 and gives Table A.1's crushes (2.5 %)
 * and times (within the discrepancy above). */
static void msd2_gives_table_a1_s_crushes_and_times(void)
{
    for (int i = 0; i < 2; i++) {
        const a1_case_t *c = &a1_cases[i];
        const once_t *u = table_a1(i);
        if (!u) continue;
        const sim_result_t *r = &u->r;
        CHECK(!strcmp(r->mass[1].name, "compartment") && u->sys.sensor == 1, "sensor on the compartment m2");
        CHECK_REL(r->mass[1].max_crush_m, c->cm2, 0.025, c->name);
        CHECK_NEAR(r->mass[1].t_max_crush_s, c->tm2, c->ttol2, c->name);
        CHECK_REL(r->mass[0].max_crush_m, c->cm1, 0.025, c->name);
        if (c->tm1 > 0) CHECK_NEAR(r->mass[0].t_max_crush_s, c->tm1, c->ttol1, c->name);
    }
}

/* A second algorithm: while the chassis is in contact (the barrier spring
 * pushes) msd2 follows the exact linear response by the matrix exponential:
 * positions within 0.2 mm, crushes 0.2 mm, their times 0.3 ms. */
static void msd2_follows_the_matrix_exponential_while_in_contact(void)
{
    static double x1[6000], x2[6000];
    for (int c = 0; c < 2; c++) {
        const a1_case_t *a = &a1_cases[c];
        const once_t *u = table_a1(c);
        if (!u) continue;
        const sim_result_t *r = &u->r;
        const double m1 = a->share1 * mt_a1, m2 = mt_a1 - m1;
        size_t n = r->n < 6000 ? r->n : 6000, end = n;
        a1_exact(m1, m2, a->k1, a->c1, a->k2, a->c2, 35 * KMH, n, x1, x2);
        for (size_t i = 0; i < n; i++)
            if (r->contact_n[i] <= 0 && i > 0) { end = i; break; }
        double e1 = 0, e2 = 0, xm1 = 0, xm2 = 0, t1 = 0, t2 = 0;
        for (size_t i = 0; i < end; i++) {
            e1 = fmax(e1, fabs(r->x_m[0][i] - x1[i]));
            e2 = fmax(e2, fabs(r->x_m[1][i] - x2[i]));
            if (x1[i] > xm1) { xm1 = x1[i]; t1 = i * 1e-4; }
            if (x2[i] > xm2) { xm2 = x2[i]; t2 = i * 1e-4; }
        }
        CHECK(end > 100, "%s: in contact for a while", a->name);
        CHECK_NEAR(e1, 0, 2e-4, "msd2 chassis vs matrix exponential (m)");
        CHECK_NEAR(e2, 0, 2e-4, "msd2 compartment vs matrix exponential (m)");
        CHECK_NEAR(r->mass[1].max_crush_m, xm2, 2e-4, "msd2 compartment crush vs matrix exponential");
        CHECK_NEAR(r->mass[1].t_max_crush_s, t2, 3e-4, "msd2 compartment t_m vs matrix exponential");
        CHECK_NEAR(r->mass[0].max_crush_m, xm1, 2e-4, "msd2 chassis crush vs matrix exponential");
        CHECK_NEAR(r->mass[0].t_max_crush_s, t1, 3e-4, "msd2 chassis t_m vs matrix exponential");
    }
}

/* ---- pwlpm: Table F.1 parameters, predictions F.6 ------------------------ */
/* Table F.1's parameters run at the speeds of Table F.2, once: crush, its
 * time and the ASI at each, and the model built at 72 km/h. */
static const double f2_kmh[5] = {40, 48, 56, 64, 72};
static struct {
    int made, ok;
    double cm[5], tm[5], asi[5];
    model_sys_t sys72;
} f2;

static int table_f2(void)
{
    if (f2.made) return f2.ok;
    f2.made = 1;
    /* mass_kg v0 k1..k4 x1 x2 cm c1..c4 v1 v2 vcal extrapolate */
    double p[] = {1739, 56, 7195, 7210, 25386, 711060, 0.0526, 0.1023, 0.7551,
                  59444, 51590, 4997, 1382, 7.0585, 8.9272, 56, 1};
    for (int i = 0; i < 5; i++) {
        model_sys_t sys;
        sim_result_t r;
        p[PWLPM_V0_KMH] = f2_kmh[i];
        if (build("pwlpm", p, &sys) || run(&sys, &r, 0)) return 0;
        f2.cm[i] = r.mass[0].max_crush_m;
        f2.tm[i] = r.mass[0].t_max_crush_s;
        f2.asi[i] = r.asi;
        if (i == 4) f2.sys72 = sys;
        sim_free(&r);
    }
    return f2.ok = 1;
}

/* F.6 clamping: F.1's printed c(v) continued to 72 km/h (20 m/s) is
 * negative; the model's damping there is 0. */
static void f1_damping_extrapolates_negative_and_is_clamped_at_zero(void)
{
    if (!table_f2()) return;
    double slope = (1382.0 - 4997) / (56 * KMH - 8.9272);
    CHECK(1382 + slope * (72 * KMH - 56 * KMH) < 0, "F.1's c(v) extrapolates negative at 72 km/h");
    CHECK_NEAR(lpm_pwl_eval(&f2.sys72.lpm.elem[0].c, (cs_real)(72 * KMH), 1), 0, 0, "F.6 damping clamped at 0");
}

/* firmware/REFERENCE.md §7: the printed F.1 gives about 0.83 m at 56 km/h
 * (F.2: 0.75). */
static void f1_parameters_give_0_83m_at_56kmh(void)
{
    if (!table_f2()) return;
    CHECK_NEAR(f2.cm[2], 0.83, 0.015, "F.1 parameters at 56 km/h give ~0.83 m");
}

/* Table F.2's trend: about 10.8 cm more crush per 8 km/h, each step 7..15 cm. */
static void crush_grows_about_10_8cm_per_8kmh(void)
{
    if (!table_f2()) return;
    double mean = (f2.cm[4] - f2.cm[0]) / 4;
    CHECK_NEAR(mean, 0.108, 0.025, "Table F.2 trend: ~10.8 cm more crush per 8 km/h");
    for (int i = 1; i < 5; i++)
        CHECK(f2.cm[i] - f2.cm[i - 1] > 0.07 && f2.cm[i] - f2.cm[i - 1] < 0.15, "crush step %g->%g km/h: %.3f m",
              f2_kmh[i - 1], f2_kmh[i], f2.cm[i] - f2.cm[i - 1]);
}

/* The ASI rises with speed at every step of Table F.2. */
static void asi_rises_with_speed(void)
{
    if (!table_f2()) return;
    for (int i = 1; i < 5; i++) CHECK(f2.asi[i] > f2.asi[i - 1], "ASI rises with speed");
}

/* The time of maximum crush stays near Table F.2's 0.074 s (8 ms) at every speed. */
static void time_of_crush_near_table_f2_s_0_074s(void)
{
    if (!table_f2()) return;
    for (int i = 0; i < 5; i++) CHECK_NEAR(f2.tm[i], 0.074, 0.008, "t_m near Table F.2's 0.074 s");
}

/* ---- vtv: momentum and the effective-mass closed form ------------------- */
/* Two cars head on (2059.5 kg at 56.5 km/h, 1378 kg at -55.9 km/h) on one
 * linear spring of 1.2 MN/m, undamped; the effective mass Me = M1 M2 / (M1 + M2)
 * oscillates at we = sqrt(k / Me), and gamma1, gamma2 share the approach. */
static const double M1 = 2059.5, M2 = 1378, vb = 56.5, vt = -55.9, kv = 1.2e6;
static once_t vtv_run;

static const once_t *vtv(void)
{
    /* bullet target v0 target_kmh k1..k4 x1 x2 cm c1..c4 v1 v2 vcal */
    static const double p[] = {M1, M2, vb, vt, kv, kv, kv, kv, 0.1, 0.2, 0.8, 0, 0, 0, 0, 5, 10, 112.4, 0};
    return once(&vtv_run, "vtv", p, 0);
}

static double vtv_we(void) { return sqrt(kv / (M1 * M2 / (M1 + M2))); }

/* Vehicle to vehicle: the momentum of both cars is conserved (1e-9). */
static void vtv_conserves_momentum(void)
{
    const once_t *u = vtv();
    if (!u) return;
    double p0 = M1 * vb * KMH + M2 * vt * KMH, worst = 0;
    for (size_t i = 0; i < u->r.n; i++)
        worst = fmax(worst, fabs(M1 * u->r.v_ms[0][i] + M2 * u->r.v_ms[1][i] - p0));
    CHECK_NEAR(worst, 0, 1e-9 * M1 * vb, "momentum conserved (kg m/s)");
}

/* The crushes gamma v12 / we, maximum approach at pi/(2 we), separation
 * after half a period and, elastic, the bullet leaving the CM at -gamma1 v12. */
static void vtv_crushes_and_separates_as_the_effective_mass_oscillator(void)
{
    const once_t *u = vtv();
    if (!u) return;
    const sim_result_t *r = &u->r;
    double we = vtv_we(), v12 = (vb - vt) * KMH;
    double g1 = M2 / (M1 + M2), g2 = M1 / (M1 + M2);
    CHECK_NEAR(r->mass[0].max_crush_m, g1 * v12 / we, 2e-4, "bullet crush gamma1 v12/we");
    CHECK_NEAR(r->mass[1].max_crush_m, g2 * v12 / we, 2e-4, "target crush gamma2 v12/we");
    CHECK_NEAR(r->mass[0].t_max_crush_s, M_PI / (2 * we), 2e-4, "time of maximum approach pi/(2 we)");
    CHECK_NEAR(r->t_separation_s, M_PI / we, 2e-4, "separation after half a period");
    CHECK_NEAR(r->mass[0].rebound_kmh, -g1 * v12 * 3.6, 0.05, "elastic: bullet leaves the CM at -gamma1 v12");
}

/* The bullet's peak deceleration is gamma1 v12 we (E.14-E.15), within 1 %. */
static void vtv_bullet_peak_is_gamma1_v12_we(void)
{
    const once_t *u = vtv();
    if (!u) return;
    double we = vtv_we(), v12 = (vb - vt) * KMH, g1 = M2 / (M1 + M2), amax = 0;
    for (size_t i = 0; i < u->r.n; i++) amax = fmax(amax, fabs(u->r.a_g[0][i]));
    CHECK_NEAR(amax * CS_G, g1 * v12 * we, 0.01 * g1 * v12 * we, "bullet peak decel gamma1 v12 we (E.14-E.15)");
}

/* ---- occupant: slack and restraint ---------------------------------------- */
/* A 1200 kg car with a 75 kg occupant at 50 km/h, 8 cm of slack, run to 0.2 s once. */
static once_t occ_run;

static const once_t *occupant(void)
{
    /* mass occ v0 | k1..k4 x1 x2 cm c1..c4 v1 v2 vcal | slack | r-block rvmax | ex */
    static const double p[] = {1200, 75, 50,
                               6e5, 6e5, 6e5, 6e5, 0.1, 0.2, 0.6, 2e4, 2e4, 2e4, 2e4, 4, 8, 50,
                               0.08,
                               6e4, 6e4, 6e4, 6e4, 0.05, 0.1, 0.3, 1e3, 1e3, 1e3, 1e3, 2, 4, 8, 0};
    return once(&occ_run, "occupant", p, 0.2);
}

/* The occupant flies free until the slack (8 cm) is taken up (E.5), then
 * the restraint decelerates it. */
static void occupant_is_free_until_the_slack_then_restrained(void)
{
    const once_t *u = occupant();
    if (!u) return;
    const sim_result_t *r = &u->r;
    int quiet = 1, engaged = 0;
    for (size_t i = 0; i < r->n; i++) {
        double rel = r->x_m[1][i] - r->x_m[0][i];
        if (rel < 0.08 - 1e-6) quiet &= r->a_g[1][i] == 0;
        if (rel > 0.09) engaged |= r->a_g[1][i] < 0;
    }
    CHECK(quiet, "occupant free until the slack (8 cm) is taken up (E.5)");
    CHECK(engaged, "restraint decelerates the occupant beyond the slack");
}

/* The restraint's forces are internal: the barrier force is the only
 * external one, m_v a_v + m_o a_o = -F (1e-6). */
static void restraint_forces_cancel_inside_the_car(void)
{
    const once_t *u = occupant();
    if (!u) return;
    const sim_result_t *r = &u->r;
    int newton = 1;
    for (size_t i = 0; i < r->n; i++) {
        double sum = 1200 * r->a_g[0][i] * CS_G + 75 * r->a_g[1][i] * CS_G;
        newton &= fabs(sum + r->contact_n[i]) <= 1e-6 * (1 + fabs(r->contact_n[i]));
    }
    CHECK(newton, "internal restraint forces cancel: m_v a_v + m_o a_o = -F_barrier");
}

/* The occupant model's masses are the vehicle (the sensor's) and the occupant. */
static void occupant_model_senses_the_vehicle(void)
{
    const once_t *u = occupant();
    if (!u) return;
    CHECK(!strcmp(u->r.mass[1].name, "occupant") && u->sys.sensor == 0, "masses vehicle, occupant");
}

int main(void)
{
    pwlpm_parameters_sit_at_their_names_in_f5_order();
    pwlpm_k1_to_v2_is_one_piecewise_block();
    msd1_crush_and_its_time_match_the_damped_oscillator();
    msd1_gives_table_3_3_s_printed_crush_and_time();
    msd1_separates_at_half_a_period_and_flies_free();
    huang_s_route_reads_table_3_3_s_frequency_in_hz();
    modal_values_come_back_from_crush_and_its_time();
    no_kelvin_oscillator_reaches_the_record_s_crush_that_early();
    undamped_cubic_spring_keeps_its_energy();
    msd2_gives_table_a1_s_crushes_and_times();
    msd2_follows_the_matrix_exponential_while_in_contact();
    f1_damping_extrapolates_negative_and_is_clamped_at_zero();
    f1_parameters_give_0_83m_at_56kmh();
    crush_grows_about_10_8cm_per_8kmh();
    asi_rises_with_speed();
    time_of_crush_near_table_f2_s_0_074s();
    vtv_conserves_momentum();
    vtv_crushes_and_separates_as_the_effective_mass_oscillator();
    vtv_bullet_peak_is_gamma1_v12_we();
    occupant_is_free_until_the_slack_then_restrained();
    restraint_forces_cancel_inside_the_car();
    occupant_model_senses_the_vehicle();
    once_free(&t33);
    once_free(&a1_runs[0]);
    once_free(&a1_runs[1]);
    once_free(&vtv_run);
    once_free(&occ_run);
    return check_done("test_models");
}
