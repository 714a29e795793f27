/* test_sim_drive - the host's one simulation loop and its sub-step policy
 * (host_sim/models/sim_drive.h): the policies against hand-worked counts
 * and against each other, the loop against a loop written here with the
 * firmware's own calls, and against closed forms (an undamped spring, a
 * constant load). */
#include <math.h>
#include <string.h>
#include "check.h"
#include "models/sim_drive.h"

enum { N = 300 };

/* Histories of mass 0, and the sample at which to stop (or N). */
typedef struct {
    double x[N], v[N];
    size_t seen, stop_at;
    double load_n;  /* set on mass 0 at every sample (0: none) */
    const model_sys_t *sys;
} rec_t;

static int keep(void *ctx, size_t i, lpm_state_t *s)
{
    rec_t *r = ctx;
    if (r->load_n != 0) lpm_set_load(s, &r->sys->lpm, 0, (cs_real)r->load_n);
    r->x[i] = s->x[0];
    r->v[i] = s->v[0];
    r->seen++;
    return i == r->stop_at;
}

/* One mass m (kg) at v0 (m/s) on a linear spring k (N/m, no damping) to
 * the ground; k = 0: a free mass. */
static model_sys_t spring(double m, double k, double v0)
{
    model_sys_t sys;
    memset(&sys, 0, sizeof sys);
    sys.lpm.n_mass = 1;
    sys.lpm.mass_kg[0] = (cs_real)m;
    sys.v0_ms[0] = v0;
    if (k > 0) {
        model_kelvin_elem(&sys.lpm.elem[0], 0, LPM_GROUND, k, 0, 0);
        sys.lpm.n_elem = 1;
    }
    return sys;
}

static void pace_counts(void)
{
    CHECK(sim_substeps(sim_pace_count(4), 1e-4) == 4, "count 4: 4 sub-steps");
    CHECK(sim_substeps(sim_pace_count(0), 1e-4) == 1 && sim_substeps(sim_pace_count(-3), 1e-4) == 1,
          "a count below 1 is 1 (fit --substeps 0)");
    /* the diagnosis's 20 us: 100 us / 20 = 5; 125 us / 20 = 6.25 -> 7;
     * 50 us / 20 = 2.5 -> 3; 10 us -> 1 */
    CHECK(sim_substeps(sim_pace_max_h(2e-5, 0), 1e-4) == 5, "100 us at most 20 us: 5");
    CHECK(sim_substeps(sim_pace_max_h(2e-5, 0), 1.0 / 8000) == 7, "125 us at most 20 us: 7");
    CHECK(sim_substeps(sim_pace_max_h(2e-5, 0), 5e-5) == 3, "50 us at most 20 us: 3");
    CHECK(sim_substeps(sim_pace_max_h(2e-5, 0), 1e-5) == 1, "10 us at most 20 us: 1");
    /* simulate --dt's 10 us with its tolerance: a step a hair over 100 us
     * (ratio 10.00000000001) is 10 sub-steps with the tolerance, 11 without */
    double dt = 1e-4 * (1 + 1e-12);
    CHECK(sim_substeps(sim_pace_max_h(1e-5, 1e-9), dt) == 10, "a hair over 100 us, tolerance 1e-9: 10");
    CHECK(sim_substeps(sim_pace_max_h(1e-5, 0), dt) == 11, "a hair over 100 us, no tolerance: 11");
    CHECK(sim_substeps(sim_pace_max_h(1e-5, 1e-9), 2.5e-5) == 3, "25 us at most 10 us: 3");
}

/* sim_drive is lpm_init, then lpm_step before every sample after the
 * first: the same histories, bit for bit, as that loop written here */
static void same_as_the_firmware_loop(void)
{
    static rec_t r;
    model_sys_t sys = spring(1000, 1e5, 10);
    memset(&r, 0, sizeof r);
    r.stop_at = N;
    CHECK(sim_drive(&sys, 1e-3, sim_pace_count(3), N, keep, &r) == N && r.seen == N, "all %d samples visited", N);
    lpm_state_t s;
    cs_real v0[LPM_MAX_MASS] = {10};
    lpm_init(&s, &sys.lpm, v0);
    int same = 1;
    for (size_t i = 0; i < N; i++) {
        if (i) lpm_step(&s, &sys.lpm, (cs_real)1e-3, 3);
        same &= r.x[i] == s.x[0] && r.v[i] == s.v[0];
    }
    CHECK(same, "sim_drive = lpm_init + lpm_step(dt, 3), bit for bit");
}

/* the two policies agree where they give the same count */
static void policies_agree(void)
{
    static rec_t a, b;
    model_sys_t sys = spring(1000, 1e5, 10);
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    a.stop_at = b.stop_at = N;
    sim_drive(&sys, 1e-3, sim_pace_count(10), N, keep, &a);
    sim_drive(&sys, 1e-3, sim_pace_max_h(1e-4, 1e-9), N, keep, &b);
    CHECK(!memcmp(a.x, b.x, sizeof a.x) && !memcmp(a.v, b.v, sizeof a.v),
          "count 10 = at most 100 us on 1 ms samples, bit for bit");
}

/* an undamped spring. Semi-implicit Euler at h (v first, then x) has the
 * discrete solution x_n = v0 h sin(n th) / sin(th), cos(th) = 1 - (w h)^2 / 2
 * (x_n+1 - 2 x_n + x_n-1 = -(w h)^2 x_n, x_0 = 0, x_1 = v0 h): sample i
 * after i * sub steps of h = dt / sub. It tends to x = v0/w sin(w t) with
 * an error in h^2 (the phase), so ten sub-steps cut it about 100-fold */
static void spring_closed_form(void)
{
    static rec_t r[2];
    const double m = 1000, k = 1e5, v0 = 10, w = sqrt(k / m), dt = 1e-3, amp = v0 / w;
    const int sub[2] = {1, 10};
    model_sys_t sys = spring(m, k, v0);
    double e[2] = {0, 0}, ed[2] = {0, 0};
    for (int j = 0; j < 2; j++) {
        memset(&r[j], 0, sizeof r[j]);
        r[j].stop_at = N;
        sim_drive(&sys, dt, sim_pace_count(sub[j]), N, keep, &r[j]);
        double h = dt / sub[j], th = acos(1 - w * w * h * h / 2);
        for (int i = 0; i < N; i++) {
            ed[j] = fmax(ed[j], fabs(r[j].x[i] - v0 * h * sin(i * sub[j] * th) / sin(th)));
            e[j] = fmax(e[j], fabs(r[j].x[i] - amp * sin(w * i * dt)));
        }
        CHECK(ed[j] < 1e-9 * amp, "%d sub-step(s): the integrator's discrete solution (%.2g m off)", sub[j], ed[j]);
    }
    CHECK(e[1] < 1e-4 * amp, "10 sub-steps: within 0.01%% of the amplitude (%.2g m)", e[1]);
    CHECK(e[1] < e[0] / 50 && e[1] > e[0] / 200, "second order in x: 10 sub-steps cut the error %.0f-fold",
          e[0] / e[1]);
}

/* the visitor's load acts on the step that follows: a free 500 kg mass
 * pushed back by 1000 N slows at 2 m/s^2 exactly, v = v0 - 2 t */
static void load_for_the_next_step(void)
{
    static rec_t r;
    model_sys_t sys = spring(500, 0, 10);
    memset(&r, 0, sizeof r);
    r.stop_at = N;
    r.load_n = -1000;
    r.sys = &sys;
    sim_drive(&sys, 1e-3, sim_pace_count(4), N, keep, &r);
    double e = 0;
    for (int i = 0; i < N; i++) e = fmax(e, fabs(r.v[i] - (10 - 2 * i * 1e-3)));
    CHECK(e < 1e-12, "constant load: v = v0 - F/m t (%.2g m/s off)", e);
}

/* a non-zero visit stops the run after that sample */
static void visitor_stops(void)
{
    static rec_t r;
    model_sys_t sys = spring(1000, 1e5, 10);
    memset(&r, 0, sizeof r);
    r.stop_at = 7;
    CHECK(sim_drive(&sys, 1e-3, sim_pace_count(1), N, keep, &r) == 8 && r.seen == 8,
          "stopped at sample 7: 8 samples visited (%zu)", r.seen);
}

int main(void)
{
    pace_counts();
    same_as_the_firmware_loop();
    policies_agree();
    spring_closed_form();
    load_for_the_next_step();
    visitor_stops();
    return check_done("test_sim_drive");
}
