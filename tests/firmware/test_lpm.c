/* test_lpm - the fixed-step LPM integrator against closed forms. */
#include <math.h>
#include "check.h"
#include "lpm.h"

#define KMH (1.0 / 3.6)

/* A single mass on a Kelvin contact with the rigid barrier. */
static lpm_model_t kelvin(double m, double k, double c, unsigned flags)
{
    lpm_model_t md = {0};
    md.n_mass = 1;
    md.n_elem = 1;
    md.mass_kg[0] = m;
    md.elem[0].a = 0;
    md.elem[0].b = LPM_GROUND;
    md.elem[0].flags = (uint8_t)flags;
    lpm_pwl_const(&md.elem[0].k, k);
    lpm_pwl_const(&md.elem[0].c, c);
    return md;
}

/* Run until the mass is back at rest or the clock passes t_end; record the
 * deepest x, its time, the time the contact force first vanishes after
 * loading, and the velocity then. */
typedef struct { double xmax, tmax, t_sep, v_sep, v_end; } run_t;

static run_t run(const lpm_model_t *md, double v0, double dt, int sub, double t_end)
{
    lpm_state_t s;
    cs_real v0s[LPM_MAX_MASS] = {v0};
    run_t r = {0, 0, -1, 0, 0};
    int loaded = 0;
    lpm_init(&s, md, v0s);
    for (long n = 1; n * dt <= t_end + 1e-12; n++) {
        lpm_step(&s, md, dt, sub);
        if (s.x[0] > r.xmax) { r.xmax = s.x[0]; r.tmax = n * dt; }
        if (s.force[0] > 0) loaded = 1;
        if (loaded && r.t_sep < 0 && s.force[0] <= 0) { r.t_sep = n * dt; r.v_sep = s.v[0]; }
    }
    r.v_end = s.v[0];
    return r;
}

static const lpm_pwl_t pwl = {{0, 0.1, 0.3, 0.5}, {10, 20, 0, 40}};

/* A piecewise-linear law interpolates between its knots and takes the
 * knot's value at a knot. */
static void pwl_interpolates_between_its_knots(void)
{
    CHECK_NEAR(lpm_pwl_eval(&pwl, 0.05, 0), 15, 1e-12, "interior segment 1");
    CHECK_NEAR(lpm_pwl_eval(&pwl, 0.2, 0), 10, 1e-12, "interior segment 2");
    CHECK_NEAR(lpm_pwl_eval(&pwl, 0.4, 0), 20, 1e-12, "interior segment 3");
    CHECK_NEAR(lpm_pwl_eval(&pwl, 0.3, 0), 0, 1e-12, "at a knot");
}

/* F.5 holds the end values below the first knot and above the last. */
static void f5_holds_the_end_values_beyond_the_knots(void)
{
    CHECK_NEAR(lpm_pwl_eval(&pwl, -1, 0), 10, 1e-12, "F.5 holds below the first knot");
    CHECK_NEAR(lpm_pwl_eval(&pwl, 0.9, 0), 40, 1e-12, "F.5 holds above the last knot");
}

/* F.6 extrapolates the end segments and clamps at zero. */
static void f6_extrapolates_the_end_segments_and_clamps_at_zero(void)
{
    CHECK_NEAR(lpm_pwl_eval(&pwl, 0.6, 1), 60, 1e-12, "F.6 extrapolates the last segment");
    CHECK_NEAR(lpm_pwl_eval(&pwl, -0.05, 1), 5, 1e-12, "F.6 extrapolates the first segment");
    CHECK_NEAR(lpm_pwl_eval(&pwl, -1, 1), 0, 0, "F.6 clamps at zero");
}

/* Thesis Table 3.3, constant LPM (873 kg, k 321540 N/m, c 33.5 Ns/m at
 * 35 km/h), against the underdamped closed form x = v0/wd e^(-z w t) sin(wd t)
 * (while in contact). */
static const double m33 = 873, k33 = 321540, c33 = 33.5, v33 = 35 * KMH;
static double w33(void) { return sqrt(k33 / m33); }
static double z33(void) { return c33 / (2 * sqrt(k33 * m33)); }
static double wd33(void) { return w33() * sqrt(1 - z33() * z33()); }

/* Table 3.3 run at 0.1 ms, one step each, to 0.3 s, once. */
static const run_t *table_3_3(void)
{
    static run_t r;
    static int made;
    if (!made) {
        made = 1;
        lpm_model_t md = kelvin(m33, k33, c33, LPM_COMPRESSIVE);
        r = run(&md, v33, 1e-4, 1, 0.3);
    }
    return &r;
}

/* Table 3.3's maximum crush (0.02 %) and its time (0.1 ms) are the closed form's. */
static void table_3_3_crush_and_its_time_match_the_closed_form(void)
{
    double w = w33(), z = z33(), wd = wd33();
    double tm = atan2(wd, z * w) / wd;
    double xm = v33 / wd * exp(-z * w * tm) * sin(wd * tm);
    const run_t *r = table_3_3();
    CHECK_REL(r->xmax, xm, 2e-4, "Table 3.3: max crush vs closed form");
    CHECK_NEAR(r->tmax, tm, 1e-4, "Table 3.3: time of max crush vs closed form");
}

/* Table 3.3's printed values: 50.51 cm (0.5 %) at 0.081 s (1 ms). */
static void table_3_3_gives_its_printed_crush_and_time(void)
{
    const run_t *r = table_3_3();
    CHECK_REL(r->xmax, 0.5051, 0.005, "Table 3.3: printed 50.51 cm");
    CHECK_NEAR(r->tmax, 0.081, 0.001, "Table 3.3: printed 0.081 s");
}

/* With 4 sub-steps the whole trajectory stays within 0.2 mm of the closed
 * form over 150 ms. */
static void sub_stepped_trajectory_follows_the_closed_form(void)
{
    double w = w33(), z = z33(), wd = wd33();
    lpm_model_t md = kelvin(m33, k33, c33, LPM_COMPRESSIVE);
    lpm_state_t s;
    cs_real v0s[1] = {v33};
    double worst = 0;
    lpm_init(&s, &md, v0s);
    for (int n = 1; n <= 1500; n++) {
        lpm_step(&s, &md, 1e-4, 4);
        double t = n * 1e-4, x = v33 / wd * exp(-z * w * t) * sin(wd * t);
        if (fabs(s.x[0] - x) > worst) worst = fabs(s.x[0] - x);
    }
    CHECK(worst < 2e-4, "trajectory within 0.2 mm of the closed form, got %.3g m", worst);
}

/* A Kelvin contact of 1000 kg, k 400000 N/m, c 6000 Ns/m from 10 m/s, run
 * at 10 us to 0.4 s, once. */
static const double m_sep = 1000, k_sep = 400000, c_sep = 6000, v0_sep = 10;
static lpm_model_t separating(void) { return kelvin(m_sep, k_sep, c_sep, LPM_COMPRESSIVE); }
static const run_t *separation_run(void)
{
    static run_t r;
    static int made;
    if (!made) {
        made = 1;
        lpm_model_t md = separating();
        r = run(&md, v0_sep, 1e-5, 1, 0.4);
    }
    return &r;
}

/* Separation: the contact force k x + c xdot reaches zero while x > 0, at
 * the closed form's time (20 us) and rebound velocity (0.2 %), backwards. */
static void contact_separates_when_its_force_vanishes(void)
{
    double m = m_sep, k = k_sep, c = c_sep, v0 = v0_sep;
    double w = sqrt(k / m), z = c / (2 * sqrt(k * m)), wd = w * sqrt(1 - z * z);
    /* closed-form separation: bisection on f(t) = k x + c xdot over (T/4, T) */
    double lo = M_PI / (2 * wd), hi = 2 * M_PI / wd;
    for (int i = 0; i < 200; i++) {
        double t = 0.5 * (lo + hi);
        double e = exp(-z * w * t);
        double x = v0 / wd * e * sin(wd * t);
        double xd = v0 * e * (cos(wd * t) - z * w / wd * sin(wd * t));
        if (k * x + c * xd > 0) lo = t; else hi = t;
    }
    double ts = lo, e = exp(-z * w * ts);
    double vs = v0 * e * (cos(wd * ts) - z * w / wd * sin(wd * ts));
    const run_t *r = separation_run();
    CHECK_NEAR(r->t_sep, ts, 2e-5, "separation time vs closed form");
    CHECK_REL(r->v_sep, vs, 2e-3, "rebound velocity at separation vs closed form");
    CHECK(r->v_sep < 0, "rebound is backwards: %g", r->v_sep);
}

/* After separation the mass flies free at its rebound velocity: its
 * acceleration and the contact force are exactly zero. */
static void free_flight_keeps_the_rebound_velocity_with_zero_force(void)
{
    const run_t *r = separation_run();
    CHECK_NEAR(r->v_end, r->v_sep, 1e-9, "free flight keeps the rebound velocity");
    lpm_model_t md = separating();
    lpm_state_t s;
    cs_real v0s[1] = {v0_sep};
    lpm_init(&s, &md, v0s);
    for (int n = 0; n < 40000; n++) lpm_step(&s, &md, 1e-5, 1);
    CHECK(s.acc[0] == 0 && s.force[0] == 0, "free flight: acc %g force %g", s.acc[0], s.force[0]);
}

/* Energy balance, bilateral Kelvin: initial kinetic = kinetic + spring +
 * dissipated, within 0.2 % over 0.2 s. */
static void kinetic_energy_goes_to_the_spring_and_the_damper(void)
{
    double m = 1200, k = 500000, c = 8000, v0 = 15;
    lpm_model_t md = kelvin(m, k, c, 0);
    lpm_state_t s;
    cs_real v0s[1] = {v0};
    double e0 = 0.5 * m * v0 * v0, diss = 0, dt = 1e-5, worst = 0;
    lpm_init(&s, &md, v0s);
    for (int n = 0; n < 20000; n++) {
        double p0 = c * s.v[0] * s.v[0];
        lpm_step(&s, &md, dt, 1);
        diss += 0.5 * (p0 + c * s.v[0] * s.v[0]) * dt;
        double e = 0.5 * m * s.v[0] * s.v[0] + 0.5 * k * s.x[0] * s.x[0] + diss;
        if (fabs(e - e0) > worst) worst = fabs(e - e0);
    }
    CHECK(worst < 2e-3 * e0, "energy balance within 0.2%%: worst %.3g J of %.3g J", worst, e0);
}

/* Elastic-plastic unloading on a linear undamped spring (1000 kg, 400000 N/m,
 * 12 m/s, unloading ratio 5): dmax = v0/w, the permanent set dmax (1 - 1/r).
 * One contact through the cases below, in order: 0.3 s, then 50 ms more. */
static const double mh = 1000, kh = 400000, vh = 12, rh = 5;
static struct {
    lpm_model_t md;
    lpm_state_t s;
} hy;

/* The recovered energy is 1/r of the stored one, so the rebound speed is
 * v0 / sqrt(r) (0.2 %), after the crush v0 / w (0.1 %). */
static void unloading_returns_1_over_r_of_the_stored_energy(void)
{
    hy.md = kelvin(mh, kh, 0, LPM_COMPRESSIVE);
    hy.md.elem[0].unload_ratio = rh;
    cs_real v0s[1] = {vh};
    lpm_init(&hy.s, &hy.md, v0s);
    for (int n = 0; n < 30000; n++) lpm_step(&hy.s, &hy.md, 1e-5, 1);
    double dmax = vh / sqrt(kh / mh);
    CHECK_REL(hy.s.dmax[0], dmax, 1e-3, "hysteresis: max crush");
    CHECK_REL(hy.s.v[0], -vh / sqrt(rh), 2e-3, "hysteresis: rebound v0/sqrt(r)");
}

/* The mass left the contact at the permanent set and flies free: x(t) = x_sep + v t. */
static void mass_flies_free_after_leaving_the_permanent_set(void)
{
    double t_fly = 0.05, x_before = hy.s.x[0];
    for (int n = 0; n < 5000; n++) lpm_step(&hy.s, &hy.md, 1e-5, 1);
    CHECK_NEAR(hy.s.x[0] - x_before, hy.s.v[0] * t_fly, 1e-9, "hysteresis: free flight after separation");
}

/* The unloading force vanishes at the permanent set and never pulls below
 * it (the law probed directly). */
static void unloading_force_vanishes_at_the_permanent_set(void)
{
    double dmax = vh / sqrt(kh / mh);
    cs_real dp = dmax * (1 - 1 / rh);
    CHECK_NEAR(lpm_elem_force(&hy.md.elem[0], dp, 0, dmax), 0, 1e-6 * kh * dmax, "zero force at permanent set");
    CHECK(lpm_elem_force(&hy.md.elem[0], dp * 0.99, 0, dmax) == 0, "no pull below the permanent set");
}

/* A gap: nothing until the mass has travelled it, then the spring response:
 * maximum travel gap + v0/w (0.1 %) at gap/v0 + pi/(2 w) (20 us). */
static void a_gap_delays_the_spring_response(void)
{
    double m = 500, k = 200000, v0 = 8, gap = 0.1;
    lpm_model_t md = kelvin(m, k, 0, LPM_COMPRESSIVE);
    md.elem[0].gap = gap;
    run_t r = run(&md, v0, 1e-5, 1, 0.2);
    double w = sqrt(k / m);
    CHECK_REL(r.xmax, gap + v0 / w, 1e-3, "gap: max travel = gap + v0/w");
    CHECK_NEAR(r.tmax, gap / v0 + M_PI / (2 * w), 2e-5, "gap: time of max");
}

/* Coulomb friction (regularised): dv/dt = -F/m v/(v + e), so
 * t(v) = m/F [ (v0 - v) + e ln(v0/v) ] (20 us at 0.2 s). */
static void coulomb_friction_slows_as_its_closed_form(void)
{
    double m = 1500, F = 0.3 * 1500 * 9.80665, v0 = 10, e = LPM_FRICTION_V0;
    lpm_model_t md = kelvin(m, 0, 0, 0);
    md.elem[0].friction_n = F;
    lpm_state_t s;
    cs_real v0s[1] = {v0};
    lpm_init(&s, &md, v0s);
    for (int n = 0; n < 20000; n++) lpm_step(&s, &md, 1e-5, 1);
    double v = s.v[0], t = m / F * ((v0 - v) + e * log(v0 / v));
    CHECK_NEAR(t, 0.2, 2e-5, "friction: time to reach v vs closed form");
}

/* Two free masses (1200 kg at 15 m/s, 800 kg at rest) joined by a spring
 * (300000 N/m) and damper (5000 Ns/m), 0.2 s at 10 us, once; the worst
 * momentum error along the way. */
static struct {
    lpm_state_t s;
    double p0, worst;
} two;

static void two_masses(void)
{
    static int made;
    if (made) return;
    made = 1;
    lpm_model_t md = {0};
    md.n_mass = 2;
    md.n_elem = 1;
    md.mass_kg[0] = 1200;
    md.mass_kg[1] = 800;
    md.elem[0].a = 0;
    md.elem[0].b = 1;
    lpm_pwl_const(&md.elem[0].k, 300000);
    lpm_pwl_const(&md.elem[0].c, 5000);
    cs_real v0s[2] = {15, 0};
    lpm_init(&two.s, &md, v0s);
    two.p0 = 1200 * 15.0;
    for (int n = 0; n < 20000; n++) {
        lpm_step(&two.s, &md, 1e-5, 1);
        double p = 1200 * two.s.v[0] + 800 * two.s.v[1];
        if (fabs(p - two.p0) > two.worst) two.worst = fabs(p - two.p0);
    }
}

/* Two free masses conserve their momentum (1e-9). */
static void two_free_masses_conserve_momentum(void)
{
    two_masses();
    CHECK(two.worst < 1e-9 * two.p0, "momentum conserved: worst %.3g", two.worst);
}

/* Their relative motion is the effective-mass oscillator, w = sqrt(k/Me) (0.1 mm). */
static void relative_motion_is_the_effective_mass_oscillator(void)
{
    two_masses();
    double me = 1200.0 * 800 / 2000, w = sqrt(300000 / me), z = 5000 / (2 * sqrt(300000 * me));
    double wd = w * sqrt(1 - z * z), t = two.s.t;
    double rel = 15 / wd * exp(-z * w * t) * sin(wd * t);
    CHECK_NEAR(two.s.x[0] - two.s.x[1], rel, 1e-4, "relative motion: effective-mass closed form");
}

/* Cubic spring (eq 2.25), undamped, keeps its energy: 1/2 m v0^2 = 1/2 k x^2
 * + 1/4 k3 x^4 at the maximum (0.1 %), and rebounds at -v0 (0.2 %). */
static void cubic_spring_keeps_its_energy(void)
{
    double m = 900, k = 100000, k3 = 2e6, v0 = 10;
    lpm_model_t md = kelvin(m, 0, 0, LPM_COMPRESSIVE);
    md.elem[0].law = LPM_POLY;
    md.elem[0].k.val[0] = k;
    md.elem[0].k.val[1] = k3;
    md.elem[0].c.val[0] = 0;
    md.elem[0].c.val[1] = 0;
    run_t r = run(&md, v0, 1e-5, 1, 0.3);
    /* k3/4 y^2 + k/2 y - m v0^2/2 = 0 with y = x^2 */
    double y = (-k / 2 + sqrt(k * k / 4 + k3 * m * v0 * v0 / 2)) / (k3 / 2);
    CHECK_REL(r.xmax, sqrt(y), 1e-3, "cubic spring: max deflection from energy");
    CHECK_REL(r.v_sep, -v0, 2e-3, "cubic spring: elastic rebound");
}

/* A known external load (lpm_set_load) on a 100 kg mass at rest on a linear
 * spring to ground (4e5 N/m): a step of 2000 N from t = 0. One state through
 * the two cases below, in order. */
static const double ml = 100, kl = 4e5, fl = 2000, dtl = 1e-5;
static struct {
    lpm_model_t md;
    lpm_state_t s;
} ld;

/* The load is 0 from lpm_init; acc[] after lpm_set_load equals lpm_eval's,
 * F/m at rest. */
static void set_load_updates_acc_as_lpm_eval_does(void)
{
    ld.md = kelvin(ml, kl, 0, 0);
    cs_real v0[LPM_MAX_MASS] = {0};
    lpm_init(&ld.s, &ld.md, v0);
    CHECK_NEAR(ld.s.load_n[0], 0, 0, "load: 0 from lpm_init");
    lpm_set_load(&ld.s, &ld.md, 0, (cs_real)fl);
    double acc = ld.s.acc[0];
    lpm_eval(&ld.s, &ld.md);
    CHECK_NEAR(acc, ld.s.acc[0], 1e-12, "load: lpm_set_load updates acc as lpm_eval does");
    CHECK_NEAR(acc, fl / ml, 1e-12, "load: acc = F/m at rest");
}

/* The step on the spring moves the mass as x = F/k (1 - cos wt), within
 * 0.1 % of F/k over 50 ms. */
static void a_step_load_on_a_spring_gives_f_over_k_one_minus_cos(void)
{
    double w = sqrt(kl / ml), err = 0;
    for (long n = 1; n * dtl <= 0.05; n++) {
        lpm_step(&ld.s, &ld.md, dtl, 1);
        err = fmax(err, fabs(ld.s.x[0] - fl / kl * (1 - cos(w * n * dtl))));
    }
    CHECK(err < 1e-3 * fl / kl, "load: step on a spring follows F/k (1 - cos wt)");
}

/* A half-sine load F0 sin(pi t/T) on a free mass, set sample by sample,
 * gives it the impulse 2 F0 T / pi. */
static void a_half_sine_load_gives_its_impulse(void)
{
    lpm_model_t fr = {0};
    fr.n_mass = 1;
    fr.mass_kg[0] = ml;
    double f0 = 5000, tl = 0.02;
    lpm_state_t s;
    cs_real v1[LPM_MAX_MASS] = {10};
    lpm_init(&s, &fr, v1);
    for (long n = 0; n * dtl < tl; n++) {
        lpm_set_load(&s, &fr, 0, (cs_real)(f0 * sin(M_PI * (n + 0.5) * dtl / tl)));
        lpm_step(&s, &fr, dtl, 1);
    }
    CHECK_NEAR(s.v[0], 10 + 2 * f0 * tl / M_PI / ml, 1e-4, "load: half-sine impulse 2 F0 T / pi");
}

int main(void)
{
    pwl_interpolates_between_its_knots();
    f5_holds_the_end_values_beyond_the_knots();
    f6_extrapolates_the_end_segments_and_clamps_at_zero();
    table_3_3_crush_and_its_time_match_the_closed_form();
    table_3_3_gives_its_printed_crush_and_time();
    sub_stepped_trajectory_follows_the_closed_form();
    contact_separates_when_its_force_vanishes();
    free_flight_keeps_the_rebound_velocity_with_zero_force();
    kinetic_energy_goes_to_the_spring_and_the_damper();
    unloading_returns_1_over_r_of_the_stored_energy();
    mass_flies_free_after_leaving_the_permanent_set();
    unloading_force_vanishes_at_the_permanent_set();
    a_gap_delays_the_spring_response();
    coulomb_friction_slows_as_its_closed_form();
    two_free_masses_conserve_momentum();
    relative_motion_is_the_effective_mass_oscillator();
    cubic_spring_keeps_its_energy();
    set_load_updates_acc_as_lpm_eval_does();
    a_step_load_on_a_spring_gives_f_over_k_one_minus_cos();
    a_half_sine_load_gives_its_impulse();
    return check_done("test_lpm");
}
