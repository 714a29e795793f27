/* replay.h - run the firmware logger over a recording through the host HAL.
 *
 * The library form of `crashsim replay`: other commands and tests call it to
 * get exactly what the logger core reports for a record_t (the target bench
 * image is compared against it). Impact speed is r->v0_kmh (0 = unknown);
 * set r->v0_kmh / r->mass_kg before the call to override the file's header.
 * Faults (replay_opts_t.faults) are injected by the host HAL between the
 * record and the core, as a faulty channel would deliver them.
 */
#ifndef REPLAY_H
#define REPLAY_H

#include <stddef.h>
#include <stdint.h>
#include "logger.h"
#include "io/record.h"
#include "report.h"
#include "host/hal_host.h"

typedef struct {
    int realtime;            /* pace at the record's rate */
    double range_g;          /* channel full scale; 0 = the host HAL's default */
    const uint32_t *flags;   /* optional HAL_SAMPLE_* per sample (fault injection) */
    const hal_host_fault_t *faults;   /* faults the host HAL injects (hal/host/hal_fault.h) */
    int n_faults;
    void (*customize)(logger_cfg_t *cfg, void *ctx);  /* optional: adjust the config */
    void *ctx;
} replay_opts_t;

typedef struct {
    logger_report_t report;  /* the first event's report (triggered = 0: none) */
    uint32_t events;         /* events reported in the whole record */
    uint32_t samples;        /* samples the logger consumed */
    uint32_t ticks;          /* logger ticks run (samples + report ticks) */
    int record_ok;           /* the first event's record decoded from the store
                              * and agrees with report (pulse included) */
    int power_cut;           /* an injected power cut stopped the logger: report is
                              * the record read back from the store (report.cut),
                              * triggered = 0 when it held none */
    report_meta_t meta;      /* for report_json / report_text (points into r) */
} replay_result_t;

/* The host HAL's view of r's acceleration channels, with optional
 * HAL_SAMPLE_* flags per sample (fault injection). */
void replay_arrays(hal_host_arrays_t *a, const record_t *r, const uint32_t *flags);

/* Returns 0, or -1 with err set when the record cannot be replayed (rate
 * beyond the core's capacity, no samples). */
int replay_run(const record_t *r, const replay_opts_t *o, replay_result_t *out, char *err, size_t errlen);

/* The same over a stream (io/record.h: r from record_stream_open), in
 * memory constant in the record's length; the report is replay_run's on the
 * same record, byte for byte. A bad row anywhere in the file (the logger's
 * run ends at it; the rest after the logger stops is read to the end too)
 * returns -1 with err "FILE:LINE: ...". o->flags, if given, is indexed by
 * sample as in replay_run. */
int replay_stream(const record_t *r, rec_stream_t *s, const replay_opts_t *o, replay_result_t *out, char *err,
                  size_t errlen);

#endif
