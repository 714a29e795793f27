/* test_logger_nhtsa - the logger core end to end on NHTSA test 10146 (2018
 * Camry, 1719 kg, 57.09 km/h into a rigid barrier), through the host HAL.
 * We do not know the true figures of this test; the bounds come from physics:
 *  - delta-V: the car stops from 57.09 km/h and rebounds elastically a
 *    little (a rigid barrier returns some of the structure's elastic energy;
 *    NCAP rebounds are a few km/h, coefficient of restitution ~0.1), so
 *    57.09 < dv < 70 km/h and rebound 1..12 km/h.
 *  - crush: a mid-size car absorbs 216 kJ over 0.5-0.9 m of front structure
 *    (mean force 240-430 kN, the NCAP range), the car stopping at 50-90 ms
 *    (a mean deceleration of 18-32 g over the crush).
 *  - first contact: t = 0 in the file is first contact at the bumper (the
 *    lab's contact switch), which the host HAL feeds to the logger's contact
 *    input, so t = 0 exactly; the pulse reaches the rear seat crossmember
 *    after the first few centimetres of crush, a few ms later (awk: the raw
 *    channel first passes -1 g at 4.1 ms), and the logger's own onset,
 *    without the switch, lies in 0..6 ms.
 *  - crush from contact: the offline integration of the same channel
 *    (crashsim severity: zero-phase CFC 180, from t = 0, a second algorithm)
 *    within 1%; from the detected onset the crush misses the free travel
 *    before it, v0 times the onset's time, within 10%.
 *  - peak (CFC 180): more than the mean deceleration v0^2/(2 crush) = 18 g for
 *    0.7 m, below the 168 g raw spike; NCAP compartment pulses peak 30-70 g.
 *  - ASI: its 50 ms mean is at least the mean deceleration over the ~100 ms
 *    crush-and-rebound pulse (dv / 100 ms = 18 g -> ASI >= 1.5) and at most
 *    the peak's 70 g / 12: 1.5 < ASI < 5, class "above C" (a full frontal at
 *    57 km/h is no roadside-barrier impact).
 */
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "logger.h"
#include "replay/replay.h"
#include "standards/severity.h"

static record_t rec;
static replay_result_t res, onset;
static sev_result_t sev;

/* The shipped recording, read once (no record: the test fails at once). */
static const record_t *recording(void)
{
    static int read;
    char err[512];
    if (!read) {
        read = 1;
        if (record_read(&rec, "tests/data/nhtsa-10146/v10146.EV5", err, sizeof err) != 0) {
            printf("FAIL %s\n", err);
            exit(check_done("test_logger_nhtsa") | 1);
        }
    }
    return &rec;
}

/* The logger's report on the recording with its contact switch, replayed once. */
static const logger_report_t *with_switch(void)
{
    static int run;
    char err[512];
    if (!run) {
        run = 1;
        CHECK(replay_run(recording(), NULL, &res, err, sizeof err) == 0, "replay: %s", err);
    }
    return &res.report;
}

/* One event, every sample consumed, triggered with v0 from the header, a
 * clean channel, the event record stored and read back. */
static void one_event_every_sample_clean_record(void)
{
    const logger_report_t *p = with_switch();
    CHECK(res.events == 1, "one event in the recording, got %u", res.events);
    CHECK(res.samples == rec.n, "every sample consumed: %u of %zu", res.samples, rec.n);
    CHECK(p->triggered && p->crush_known, "triggered, v0 known from the header");
    CHECK(p->faults == 0, "clean channel: %u faults", p->faults);
    CHECK(res.record_ok, "event record stored and read back");
}

/* First contact from the lab's switch: t = 0 exactly. */
static void contact_switch_gives_t0_exactly(void)
{
    const logger_report_t *p = with_switch();
    CHECK(p->origin == LOGGER_ORIGIN_CONTACT && p->trigger_time_s == 0, "first contact from the switch: t = %g",
          (double)p->trigger_time_s);
}

/* Delta-V: the stop from 57.09 km/h plus a small elastic rebound (1..12 km/h),
 * and dv - rebound = v0 (the kinematic identity at separation). */
static void delta_v_is_the_stop_plus_a_small_rebound(void)
{
    const logger_report_t *p = with_switch();
    CHECK(p->delta_v_kmh > 57.09 && p->delta_v_kmh < 70, "delta-V %.2f km/h, want 57.09..70", (double)p->delta_v_kmh);
    CHECK(p->separated && p->rebound_kmh > 1 && p->rebound_kmh < 12, "rebound %.2f km/h, want 1..12",
          (double)p->rebound_kmh);
    CHECK_NEAR(p->delta_v_kmh - p->rebound_kmh, 57.09, 0.01, "dv - rebound = v0 (kinematic identity at separation)");
}

/* Crush 0.5..0.9 m reached at 50..90 ms (216 kJ at the NCAP range of mean force). */
static void crush_within_a_mid_size_car_s_front(void)
{
    const logger_report_t *p = with_switch();
    CHECK(p->max_crush_m > 0.5 && p->max_crush_m < 0.9, "crush %.3f m, want 0.5..0.9", (double)p->max_crush_m);
    CHECK(p->t_max_crush_s > 0.05 && p->t_max_crush_s < 0.09, "t crush %.4f s, want 0.05..0.09",
          (double)p->t_max_crush_s);
}

/* Peak between the mean deceleration (18 g) and 90 g; ASI between the
 * pulse's mean (1.5) and the peak's 70 g / 12, class "above C", its window
 * inside the pulse. */
static void peak_and_asi_within_the_pulse_s_bounds(void)
{
    const logger_report_t *p = with_switch();
    CHECK(p->peak_g < -18 && p->peak_g > -90, "peak %.1f g, want -90..-18", (double)p->peak_g);
    CHECK(p->asi > 1.5 && p->asi < 5, "ASI %.3f, want 1.5..5", (double)p->asi);
    CHECK(strcmp(p->asi_class, "above C") == 0, "class %s", p->asi_class);
    CHECK(p->asi_time_s > p->trigger_time_s && p->asi_time_s < 0.1, "ASI window starts inside the pulse: %.4f s",
          (double)p->asi_time_s);
}

/* Crush from contact within 1 % (its time within 1 ms) of the offline
 * integration of the same channel (crashsim severity, a second algorithm). */
static void crush_within_1pct_of_the_offline_integration(void)
{
    const logger_report_t *p = with_switch();
    char err[512];
    sev_opts_t so;
    sev_opts_default(&so);
    CHECK(sev_compute(&sev, recording(), &so, err, sizeof err) == 0, "severity: %s", err);
    CHECK_REL(p->max_crush_m, sev.max_crush_m.v, 0.01, "crush from contact vs the offline integration (severity)");
    CHECK_NEAR(p->t_max_crush_s, sev.t_max_crush_s.v, 0.001, "time of maximum crush vs severity");
}

static void ignore_switch(logger_cfg_t *c, void *ctx)
{
    (void)ctx;
    c->contact = 0;
}

/* Without the switch the logger's own onset lies in 0..6 ms, and its crush
 * misses the free travel before it, v0 times the onset's time, within 10 %. */
static void onset_without_the_switch_misses_the_free_travel(void)
{
    const logger_report_t *p = with_switch();
    char err[512];
    replay_opts_t ignore = {.customize = ignore_switch};
    CHECK(replay_run(recording(), &ignore, &onset, err, sizeof err) == 0, "replay without the switch: %s", err);
    const logger_report_t *q = &onset.report;
    CHECK(q->origin == LOGGER_ORIGIN_ONSET && q->trigger_time_s >= 0.0 && q->trigger_time_s <= 0.006,
          "without the switch: the detected onset %.4f s, want 0..6 ms", (double)q->trigger_time_s);
    double missed = 57.09 / 3.6 * (double)q->trigger_time_s;
    CHECK_NEAR(p->max_crush_m - q->max_crush_m, missed, 0.1 * missed,
               "the onset's crush misses the free travel v0 * t_onset");
    /* the summary line; sev is the offline integration of the case above */
    printf("  NHTSA 10146: crush %.4f m from contact, %.4f m from the onset at %.4f s; severity %.4f m (%+.2f%%)\n",
           (double)p->max_crush_m, (double)q->max_crush_m, (double)q->trigger_time_s, sev.max_crush_m.v,
           100.0 * ((double)p->max_crush_m - sev.max_crush_m.v) / sev.max_crush_m.v);
}

int main(void)
{
    one_event_every_sample_clean_record();
    contact_switch_gives_t0_exactly();
    delta_v_is_the_stop_plus_a_small_rebound();
    crush_within_a_mid_size_car_s_front();
    peak_and_asi_within_the_pulse_s_bounds();
    crush_within_1pct_of_the_offline_integration();
    onset_without_the_switch_misses_the_free_travel();
    record_free(&rec);
    return check_done("test_logger_nhtsa");
}
