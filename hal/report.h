/* report.h - the logger's report as JSON and as a text summary.
 *
 * Shared by the host tool (crashsim replay) and the Cortex-M bench image so
 * that both print the same bytes for the same logger_report_t. Uses snprintf
 * (libc / newlib), so it lives beside the HAL, not in the freestanding core.
 * Every number is printed with %.9g: a float round-trips exactly, so the
 * target's output can be compared with build/crashsim-f32 bit for bit.
 *
 * JSON keys (one object, one line): source, samples, rate_hz, axes, events,
 * triggered, trigger_time_s (first contact), origin ("contact": the contact
 * switch, "onset": the detected onset), contact_input (the source has a
 * contact switch), asi, asi_time_s, asi_class, delta_v_kmh,
 * max_crush_m, t_max_crush_s, rebound_kmh, separated, peak_g, t_peak_s,
 * v0_kmh, mass_kg, faults, event_faults, fault_counts and
 * event_fault_counts (every kind of firmware/logger.h "Faults" by name),
 * unreliable (the figures a fault in the event touched: "asi", "delta_v"),
 * all_faulty, zero_g (the zero levels at the trigger, x y z), cut (a record
 * read back after a power cut), end, filter, filter_delay_s, stored,
 * predictions, note. Crush, its time, rebound, v0 and mass are null when
 * unknown; with no event every event figure is null.
 */
#ifndef REPORT_H
#define REPORT_H

#include <stddef.h>
#include <stdint.h>
#include "logger.h"

typedef struct {
    const char *source;   /* recording / test description ("" = none) */
    double t0_s;          /* time of the first sample */
    double mass_kg;       /* 0 = unknown */
    uint32_t samples;     /* samples the logger consumed in the run */
    uint32_t events;      /* events the logger reported in the run */
} report_meta_t;

/* Format into buf[n]. Return the length, or -1 when buf is too small. */
int report_json(char *buf, size_t n, const logger_report_t *r, const report_meta_t *m);
int report_text(char *buf, size_t n, const logger_report_t *r, const report_meta_t *m);

#endif
