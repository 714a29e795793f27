/* test_predict.c - on-logger prediction (firmware/predict.c) against the
 * truth of a known model.
 *
 * Truth: the same vehicle model integrated from contact at a fine step
 * (1 us: 100 sub-steps per 10 kHz sample), maximum crush and its time from
 * the sampled trajectory (zero crossing of v interpolated), and the ASI by
 * brute force: for every sample k the 50 ms mean of the acceleration,
 * |v[k] - v[k-500]| / 0.05 s, with v = v0 before contact, maximised over k.
 * The predictor is fed the truth's exact state at each sample (what a
 * perfect kinematics module would measure; the measured ASI so far comes
 * from the firmware ASI window fed the truth's acceleration) and must land on the truth to
 * within its own discretisation error: 1 ms grid, 2 semi-implicit Euler
 * steps (h = 0.5 ms) per grid interval. The method is first order, its
 * trajectory lags by about h/2 = 0.25 ms, which on a 60 ms rise to maximum
 * crush is 0.4 % of the crush; hence 0.5 % in crush, 0.5 ms in time, and 1 %
 * in ASI (which also samples its windows only on the 1 ms grid). Measured:
 * about 0.2 % in each. Then: bounded work per
 * tick, ring arithmetic across many grid intervals, a late trigger, and the
 * switch-off cases.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "check.h"
#include "predict.h"

#define FS 10000.0
#define N 4000
#define V0 (56.0 / 3.6)

static double xs[N], vs[N], acc[N];
#define FC_MAX 64

/* One prediction run: the model the logger holds, the truth of the car it
 * crashed, and every forecast of the run in order (predict_latest after each). */
typedef struct { double cm, tm, asi; } outcome_t;
typedef struct {
    lpm_model_t m;
    predict_t p;
    outcome_t tr;
    int n;              /* reported predictions */
    double steps;       /* the most lpm model steps in one tick */
    predict_result_t fc[FC_MAX];
    int n_fc;
} run_t;

static void model_pwl(lpm_model_t *m, double mass)
{
    memset(m, 0, sizeof *m);
    m->n_mass = 1;
    m->n_elem = 1;
    m->mass_kg[0] = (cs_real)mass;
    lpm_elem_t *e = &m->elem[0];
    e->a = 0;
    e->b = LPM_GROUND;
    e->law = LPM_PWL;
    e->flags = LPM_COMPRESSIVE;
    static const double kat[4] = { 0, 0.15, 0.40, 0.80 }, kv[4] = { 1.6e6, 0.9e6, 0.7e6, 1.2e6 };
    static const double cat[4] = { 0, 3, 8, 15.6 }, cv[4] = { 9e3, 6e3, 4e3, 3e3 };
    for (int i = 0; i < 4; i++) {
        e->k.at[i] = (cs_real)kat[i]; e->k.val[i] = (cs_real)kv[i];
        e->c.at[i] = (cs_real)cat[i]; e->c.val[i] = (cs_real)cv[i];
    }
}

/* Integrate from contact, sampled at FS, with `sub` steps per sample. */
static void truth(const lpm_model_t *m, int sub)
{
    lpm_state_t s;
    cs_real v0[LPM_MAX_MASS] = { (cs_real)V0 };
    lpm_init(&s, m, v0);
    for (int k = 0; k < N; k++) {
        xs[k] = s.x[0]; vs[k] = s.v[0]; acc[k] = s.acc[0];
        lpm_step(&s, m, (cs_real)(1.0 / FS), sub);
    }
}

static outcome_t outcome(void)
{
    outcome_t o = { 0, 0, 0 };
    int kp = 0;
    for (int k = 0; k < N; k++) if (xs[k] > o.cm) { o.cm = xs[k]; kp = k; }
    for (int k = 1; k < N; k++)
        if (vs[k] <= 0) { o.tm = (k - 1 + vs[k - 1] / (vs[k - 1] - vs[k])) / FS; break; }
    (void)kp;
    for (int k = 0; k < N; k++) {
        double old = k >= 500 ? vs[k - 500] : V0;
        double a = fabs(vs[k] - old) / 0.05 / (12.0 * CS_G);
        if (a > o.asi) o.asi = a;
    }
    return o;
}

/* Feed the predictor the truth's state from sample k_trig on; records its
 * forecasts and the worst number of lpm model steps it took in one tick
 * (from the state's t). */
static void feed(run_t *u, int k_trig)
{
    predict_t *p = &u->p;
    kin_result_t r;
    static asi_t w;   /* the logger's ASI window, fed the truth's acceleration */
    double best = 0, tmax = 0;
    int done = 0;
    asi_init(&w, FS);
    memset(&r, 0, sizeof r);
    r.triggered = 1; r.crush_known = 1; r.pol = -1;
    u->steps = 0;
    u->n_fc = 0;
    for (int k = 0; k < N; k++) {
        cs_real a3[CS_AXES] = {(cs_real)(acc[k] / CS_G), 0, 0};
        asi_step(&w, a3);
        if (xs[k] > best) best = xs[k];
        if (!done && k > 0 && vs[k] <= 0) { done = 1; tmax = (k - 1 + vs[k - 1] / (vs[k - 1] - vs[k])) / FS; }
        if (k < k_trig) continue;
        r.t_s = (cs_real)(k / FS);
        r.dv_ms = (cs_real)(vs[k] - V0);
        r.crush_m = (cs_real)xs[k];
        r.max_crush_m = (cs_real)best;
        r.crush_done = done;
        r.t_max_crush_s = (cs_real)tmax;
        double t_before = p->busy ? (double)p->s.t : -1;
        predict_step(p, &r, &w);
        if ((int)predict_made(p) > u->n_fc && u->n_fc < FC_MAX) {
            CHECK((int)predict_made(p) == u->n_fc + 1, "one forecast completes at a time");
            CHECK(!p->busy, "a finished forecast's tick starts no other");
            u->fc[u->n_fc++] = *predict_latest(p);
        }
        if (t_before >= 0 && p->busy) {
            double steps = ((double)p->s.t - t_before) / (double)p->grid_dt * PREDICT_SUBSTEPS;
            if (steps > u->steps) u->steps = steps;
        }
    }
    u->n = predict_count(p);
}

/* u->m predicted from trigger sample k_trig on the truth of the car `car`. */
static void run(run_t *u, const lpm_model_t *car, int k_trig)
{
    truth(car, 100);
    u->tr = outcome();
    predict_init(&u->p, &u->m, (cs_real)V0, FS);
    feed(u, k_trig);
}

/* The 1500 kg car, its own model, triggered at sample 15 (2 ms); run once. */
static const run_t *car_1500(void)
{
    static run_t u;
    static int made;
    if (!made) {
        made = 1;
        model_pwl(&u.m, 1500);
        run(&u, &u.m, 15);
        printf("truth: max crush %.4f m at %.4f s, ASI %.4f\n", u.tr.cm, u.tr.tm, u.tr.asi);
    }
    return &u;
}

static const double at_want[PREDICT_MAX] = { 0.010, 0.020, 0.030 };

/* The truth itself is a frontal crash of a car (against ordinary crush and stop times). */
static void truth_is_a_plausible_crash(void)
{
    const outcome_t tr = car_1500()->tr;
    CHECK(tr.cm > 0.3 && tr.cm < 1.2, "truth crush plausible (%g m)", tr.cm);
    CHECK(tr.tm > 0.03 && tr.tm < 0.2, "truth time plausible (%g s)", tr.tm);
}

/* At 10 kHz the predictor works on a 1 ms grid of 50 intervals (the ASI's 50 ms window). */
static void grid_is_1ms_and_window_50_intervals(void)
{
    lpm_model_t m;
    predict_t p;
    model_pwl(&m, 1500);
    CHECK(predict_init(&p, &m, (cs_real)V0, FS) == 0, "init");
    CHECK(p.grid_n == 10 && p.win == 50, "10 kHz: 1 ms grid, 50 intervals (%u, %u)", p.grid_n, p.win);
}

/* The predictions at 10, 20, 30 ms land on the fine truth within the step's
 * own discretisation error: 0.5 % crush, 0.5 ms time, 1 % ASI. */
static void reported_within_step_error_of_truth(void)
{
    const run_t *u = car_1500();
    const outcome_t tr = u->tr;
    CHECK(u->n == PREDICT_MAX, "three predictions (%d)", u->n);
    for (int i = 0; i < u->n; i++) {
        const predict_result_t *o = predict_get(&u->p, i);
        printf("  at %.4f s: crush %.4f m at %.4f s, ASI %.4f\n", (double)o->at_s,
               (double)o->max_crush_m, (double)o->t_max_crush_s, (double)o->asi);
        CHECK(fabs(o->at_s - at_want[i]) < 0.5e-4, "prediction %d at %g s (want %g)", i, (double)o->at_s, at_want[i]);
        CHECK(fabs(o->max_crush_m - tr.cm) < 0.005 * tr.cm, "prediction %d crush %g vs truth %g (0.5%%)", i,
              (double)o->max_crush_m, tr.cm);
        CHECK(fabs(o->t_max_crush_s - tr.tm) < 0.0005, "prediction %d time %g vs truth %g (0.5 ms)", i,
              (double)o->t_max_crush_s, tr.tm);
        CHECK(fabs(o->asi - tr.asi) < 0.01 * tr.asi, "prediction %d ASI %g vs truth %g (1%%)", i,
              (double)o->asi, tr.asi);
    }
}

/* The schedule: the first forecast at the first grid point after the trigger
 * (sample 15: 2 ms), then every 5 ms after contact unless one is still
 * running; each reported one is a forecast, the first at or after its time
 * (against the schedule's arithmetic by hand). */
static void forecasts_every_5ms_from_the_trigger(void)
{
    const run_t *u = car_1500();
    const predict_result_t *fc = u->fc;
    int n_fc = u->n_fc;
    CHECK(n_fc >= 4 && fabs(fc[0].at_s - 0.002) < 0.5e-4, "first forecast at the trigger's grid point (%g s, %d made)",
          n_fc ? (double)fc[0].at_s : -1.0, n_fc);
    CHECK(predict_made(&u->p) == (uint32_t)n_fc, "forecast count %u", (unsigned)predict_made(&u->p));
    for (int i = 1; i < n_fc; i++) {
        double t = (double)fc[i].at_s, due = (floor((double)fc[i - 1].at_s * 200 + 1e-3) + 1) / 200;
        CHECK(t >= due - 0.5e-4, "forecast %d at %g s: not before its due time %g s", i, t, due);
    }
    for (int i = 0; i < u->n; i++) {
        int f = 0;
        while (f < n_fc && fc[f].at_s + 0.5e-4 < at_want[i]) f++;
        CHECK(f < n_fc && memcmp(&fc[f], predict_get(&u->p, i), sizeof fc[f]) == 0,
              "reported %d is the first forecast at or after %g s", i, at_want[i]);
    }
    CHECK(memcmp(predict_latest(&u->p), &fc[n_fc - 1], sizeof fc[0]) == 0, "latest = the last forecast");
    CHECK(fc[n_fc - 1].at_s < u->tr.tm + 0.0055, "no forecast long after the measured peak (last at %g s)",
          (double)fc[n_fc - 1].at_s);
}

/* Every forecast, not only the reported ones, is within the step error of the truth. */
static void every_forecast_within_step_error_of_truth(void)
{
    const run_t *u = car_1500();
    const predict_result_t *fc = u->fc;
    const outcome_t tr = u->tr;
    for (int i = 0; i < u->n_fc; i++) {
        printf("  forecast %2d at %.4f s: crush %.4f m at %.4f s, ASI %.4f\n", i, (double)fc[i].at_s,
               (double)fc[i].max_crush_m, (double)fc[i].t_max_crush_s, (double)fc[i].asi);
        CHECK(fabs(fc[i].max_crush_m - tr.cm) < 0.005 * tr.cm && fabs(fc[i].asi - tr.asi) < 0.01 * tr.asi,
              "forecast %d at %g s: crush %g, ASI %g (truth %g, %g)", i, (double)fc[i].at_s,
              (double)fc[i].max_crush_m, (double)fc[i].asi, tr.cm, tr.asi);
    }
}

/* Bounded work: one element costs PREDICT_WORK model steps per tick, never more
 * (measured from the forecast state's own clock). */
static void one_element_at_most_4_steps_per_tick(void)
{
    const run_t *u = car_1500();
    CHECK(u->p.spt == 4, "one element: %d model steps per tick (PREDICT_WORK / 1)", (int)u->p.spt);
    CHECK(u->steps <= u->p.spt + 1e-2, "at most %d model steps per tick (%g)", (int)u->p.spt, u->steps);
}

/* A trigger after the first due time: the first prediction starts at the
 * first grid point after it (13 ms), the rest on schedule, on the truth. */
static void late_trigger_starts_at_its_grid_point(void)
{
    static run_t u;
    model_pwl(&u.m, 1500);
    run(&u, &u.m, 123);
    const outcome_t tr = u.tr;
    CHECK(u.n == PREDICT_MAX, "late trigger: three predictions (%d)", u.n);
    if (u.n > 0) CHECK(fabs(predict_get(&u.p, 0)->at_s - 0.013) < 0.5e-4, "late trigger: first at 13 ms (%g)",
                       (double)predict_get(&u.p, 0)->at_s);
    if (u.n > 0) CHECK(fabs(predict_get(&u.p, 0)->max_crush_m - tr.cm) < 0.005 * tr.cm, "late trigger: crush");
}

/* A softer (heavier) car: the window ring wraps many times before the pulse
 * ends, and the predictions stay on the truth. */
static void ring_wraps_on_a_long_pulse(void)
{
    static run_t u;
    model_pwl(&u.m, 4000);
    run(&u, &u.m, 15);
    const outcome_t tr = u.tr;
    CHECK(u.n == PREDICT_MAX && tr.tm > 0.08, "heavy car: three predictions, late peak (%g s)", tr.tm);
    for (int i = 0; i < u.n; i++) {
        const predict_result_t *o = predict_get(&u.p, i);
        CHECK(fabs(o->max_crush_m - tr.cm) < 0.005 * tr.cm, "heavy %d crush %g vs %g", i,
              (double)o->max_crush_m, tr.cm);
        CHECK(fabs(o->asi - tr.asi) < 0.01 * tr.asi, "heavy %d ASI %g vs %g", i, (double)o->asi, tr.asi);
    }
}

/* Convergence with a wrong model (a logger's model is never the car):
 * the pulse of the 1500 kg car predicted with the same front on an
 * 1800 kg mass (+20 % energy). The measured state takes over as the
 * crash unfolds: the error must shrink from the forecast at the trigger
 * (measured 8.5 %; sqrt(1.2) - 1 = 9.5 % for a linear front) to the last one,
 * started just before the measured peak (within the 0.5 % step error),
 * and the reported ones must be ordered the same way. */
static void wrong_model_converges_on_the_measured_state(void)
{
    static run_t u;
    lpm_model_t car;
    model_pwl(&car, 1500);
    model_pwl(&u.m, 1800);
    run(&u, &car, 15);
    const predict_result_t *fc = u.fc;
    const outcome_t tr = u.tr;
    int n_fc = u.n_fc;
    CHECK(u.n == PREDICT_MAX && n_fc >= 4, "wrong model: %d reported, %d forecasts", u.n, n_fc);
    if (n_fc < 4) return;
    double e0 = fabs(fc[0].max_crush_m - tr.cm) / tr.cm, el = fabs(fc[n_fc - 1].max_crush_m - tr.cm) / tr.cm;
    for (int i = 0; i < n_fc; i++)
        printf("  wrong model: forecast %2d at %.4f s: crush %.4f m (truth %.4f, %+.2f %%), "
               "ASI %.4f (truth %.4f)\n", i,
               (double)fc[i].at_s, (double)fc[i].max_crush_m, tr.cm, 100 * ((double)fc[i].max_crush_m - tr.cm) / tr.cm,
               (double)fc[i].asi, tr.asi);
    CHECK(fabs(fc[0].at_s - 0.002) < 0.5e-4 && e0 > 0.05, "wrong model: the forecast at the trigger is off (%.3f)",
          e0);
    CHECK(el < 0.005, "wrong model: the last forecast (at %g s) converged: %.4f", (double)fc[n_fc - 1].at_s, el);
    for (int i = 1; i < n_fc; i++) {
        double e = fabs(fc[i].max_crush_m - tr.cm) / tr.cm, ep = fabs(fc[i - 1].max_crush_m - tr.cm) / tr.cm;
        CHECK(e < ep || e < 0.005, "wrong model: forecast %d error %.4f not above the previous %.4f", i, e, ep);
    }
    double er[PREDICT_MAX];
    for (int i = 0; i < u.n; i++) er[i] = fabs(predict_get(&u.p, i)->max_crush_m - tr.cm) / tr.cm;
    CHECK(er[0] < e0 && er[1] < er[0] && er[2] < er[1], "wrong model: reported errors shrink (%.4f %.4f %.4f %.4f)",
          e0, er[0], er[1], er[2]);
}

/* The 1300 kg car with an engine mass of 200 kg on a stiff mount behind it. */
static void model_engine_on_mount(lpm_model_t *m)
{
    model_pwl(m, 1300);
    m->n_mass = 2; m->n_elem = 2; m->mass_kg[1] = 200;
    lpm_elem_t *mount = &m->elem[1];
    memset(mount, 0, sizeof *mount);
    mount->a = 1; mount->b = 0; mount->law = LPM_PWL;
    lpm_pwl_const(&mount->k, (cs_real)2e6);
    lpm_pwl_const(&mount->c, (cs_real)4e3);
}

/* Two elements (the engine on its mount): half the steps per tick, and the
 * forecast still completes. The vehicle's state is measured, the mount's
 * deflection and the engine's own velocity are not (they start equal to the
 * vehicle's): the 16 Hz mount oscillation is then missed, its phase at the
 * start decides the sign: measured +12 % at the trigger to -11 % at 27 ms,
 * so 13 %; a forecast started at the measured peak has it exactly (0.5 %). */
static void two_elements_half_the_steps_and_last_forecast_exact(void)
{
    static run_t u;
    model_engine_on_mount(&u.m);
    truth(&u.m, 100);
    u.tr = outcome();
    predict_init(&u.p, &u.m, (cs_real)V0, FS);
    CHECK(u.p.spt == 2, "two elements: %d model steps per tick (PREDICT_WORK / 2)", (int)u.p.spt);
    feed(&u, 15);
    const predict_result_t *fc = u.fc;
    const outcome_t tr = u.tr;
    int n_fc = u.n_fc;
    CHECK(u.n == PREDICT_MAX, "two elements: three predictions (%d)", u.n);
    CHECK(u.steps <= u.p.spt + 1e-2, "two elements: at most %d model steps per tick (%g)", (int)u.p.spt, u.steps);
    for (int i = 0; i < n_fc; i++)
        printf("  two elements: forecast %2d at %.4f s: crush %.4f m (truth %.4f) at %.4f s, "
               "ASI %.4f (truth %.4f)\n", i,
               (double)fc[i].at_s, (double)fc[i].max_crush_m, tr.cm, (double)fc[i].t_max_crush_s, (double)fc[i].asi,
               tr.asi);
    for (int i = 0; i < n_fc; i++)
        CHECK(fabs(fc[i].max_crush_m - tr.cm) < 0.13 * tr.cm, "two elements, forecast %d: crush %g vs %g (13%%)",
              i, (double)fc[i].max_crush_m, tr.cm);
    CHECK(n_fc > 0 && fabs(fc[n_fc - 1].max_crush_m - tr.cm) < 0.005 * tr.cm,
          "two elements: the last forecast has the crush");
}

/* At 1 kHz the grid is one sample: a forecast must advance at least one
 * grid interval per tick to outrun the history it reads (PREDICT_SUBSTEPS). */
static void slow_rate_keeps_ahead_of_its_history(void)
{
    lpm_model_t m;
    predict_t p;
    model_engine_on_mount(&m);
    m.n_elem = 8;
    predict_init(&p, &m, (cs_real)V0, 10000.0);
    CHECK(p.spt == 1, "eight elements at 10 kHz: 1 step per tick (%d)", (int)p.spt);
    predict_init(&p, &m, (cs_real)V0, 1000.0);
    CHECK(p.spt == PREDICT_SUBSTEPS, "eight elements at 1 kHz: %d steps per tick (%d)", PREDICT_SUBSTEPS, (int)p.spt);
}

/* Off: no model, unknown speed, a rate beyond the window ring (PREDICT_WIN_MAX). */
static void off_without_model_speed_or_ring(void)
{
    lpm_model_t m;
    predict_t p;
    model_engine_on_mount(&m);
    CHECK(predict_init(&p, NULL, (cs_real)V0, FS) == 0 && p.m == NULL, "no model: off");
    CHECK(predict_init(&p, &m, 0, FS) == -1 && p.m == NULL, "v0 unknown: off");
    CHECK(predict_init(&p, &m, (cs_real)V0, 1400.0) == -1 && p.m == NULL,
          "1.4 kHz: 70 one-sample intervals > ring: off");
}

int main(void)
{
    truth_is_a_plausible_crash();
    grid_is_1ms_and_window_50_intervals();
    reported_within_step_error_of_truth();
    forecasts_every_5ms_from_the_trigger();
    every_forecast_within_step_error_of_truth();
    one_element_at_most_4_steps_per_tick();
    late_trigger_starts_at_its_grid_point();
    ring_wraps_on_a_long_pulse();
    wrong_model_converges_on_the_measured_state();
    two_elements_half_the_steps_and_last_forecast_exact();
    slow_rate_keeps_ahead_of_its_history();
    off_without_model_speed_or_ring();
    return check_done("test_predict");
}
