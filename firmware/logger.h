/* logger.h - the data-logger application: one sample per tick, events out.
 *
 * States (logger_t.state), one transition at most per tick:
 *   ARMED       filtering, waiting: kin.h's onset detector watches the x axis.
 *   IN_EVENT    from the trigger until the pulse is over: every active axis
 *               below quiet_g (filtered) for quiet_s.
 *   POST_EVENT  the tail: the pulse is over but the 50 ms ASI window still
 *               holds part of it; after post_s (>= the ASI window) without a
 *               loud sample -> REPORT. A loud sample goes back to IN_EVENT (a
 *               second hit belongs to the same event).
 *   REPORT      the figures are frozen, then the event record is completed
 *               and sealed, the next event's slot erased and the console
 *               summary written, a piece per tick (samples keep flowing
 *               through the filters meanwhile); then logger_t.report holds
 *               the event's figures.
 *   -> ARMED (cfg.rearm) or DONE. An event also closes at max_event_s, and
 *   whatever is open closes when the source ends (report.end_reason).
 *
 * Signal path, per axis: fault check -> causal CFC 180 (cfc.h, SAE J211:
 * CFC 180 for integration; EN 1317: CFC 180 into the ASI) -> ASI window
 * (asi.h, all axes) and, x axis only, kinematics with onset detection (kin.h:
 * trigger, delta-V, crush, peak, rebound). The one CFC 180 output feeds every
 * figure in the report. Its low-frequency group delay (cfc_delay_s, 1.2 ms at
 * CFC 180) is subtracted from every reported time, so times refer to the raw
 * signal's time axis; durations inside the event are unaffected.
 *
 * Times: report times are in the recording's time base, t0_s + i / rate
 * (cfg.t0_s = time of sample 0; 0 on a live logger, the file's t0 in replay),
 * so for a recording with t = 0 at first contact they read as time after it.
 *
 * First contact (report.origin): with a contact switch (hal.h; cfg.contact,
 * from src.contact) the switch's closing is t = 0, and velocity change and
 * crush count from it (kin.h, kin_contact): the closing flags one sample,
 * which the filtered stream shows delay_s later, so the origin is the
 * filtered sample delay_s * rate after it (whole samples) and the rest of
 * the delay, under a sample, is taken off the crush (v0 times it). Without a
 * switch, or when it did not close in time, the origin is the onset kin.h
 * detects on the filtered x axis: the last quiet sample before the pulse, a
 * few ms after contact where the pulse takes that long to reach the sensor,
 * so the crush misses v0 times those ms (NHTSA 10146: 3.4 ms, 5.4 cm).
 *
 * Faults: a sample whose HAL flags say MISSING or OVERLOAD, or an axis that is
 * NaN/inf or beyond +-range_g, is replaced by the last good value of that axis
 * (a hold is the least energy a substitute can inject into the integrals),
 * counted, and the logger runs on. report.faults counts faulty samples since
 * logger_init, report.event_faults those inside the event.
 *
 * Bounded work: each tick does one sample through the chain (O(1) in every
 * module) plus at most one record or REPORT step: the closing tick only
 * snapshots the results (copies); a step converts one or two times (the only
 * double arithmetic, no division), fills the report, writes one record frame
 * (16 bytes), erases one store unit, or writes one field of console text.
 * At most one store operation per tick; nothing loops over a buffer.
 *
 * Event record: one LOGGER_SLOT_BYTES slot of the store per event (slot =
 * (seq - 1) mod slots), a log of 16-byte checked frames (evrec.h) written as
 * the event goes, so that a power cut at any tick leaves a valid record of
 * everything written before it:
 *   the trigger tick     frame 0, ID: magic, LOGGER_REC_VERSION, seq
 *   the next pulse ticks the time of first contact, then the HEAD fields of
 *                        LOGGER_REC_FIELDS (3 per frame: rate, axes, v0,
 *                        onset and trigger samples, time of first contact,
 *                        ...), one step per pulse tick
 *   every 6 pulse samples a PULSE frame: int16 samples of the CFC 180 x axis
 *                        in units of LOGGER_PULSE_LSB_G, every pulse_decim-th
 *                        sample from the trigger on (at most 5 samples wait
 *                        in RAM for their frame)
 *   REPORT ticks         the last pulse frame, the SUMMARY fields (3 per
 *                        frame), then the SEAL frame
 * Fields are words in the encodings of fields.h, at their place in
 * LOGGER_REC_FIELDS (a WORDS frame names its first field): the writer
 * (lrec_frame in logger_rec.c) and the reader (logger_rec_decode) are both
 * generated from the one table. After a record is sealed the next event's
 * slot is erased, so the store keeps the latest slots - 1 events;
 * logger_init finds the newest record already in the store and continues
 * its sequence (a restart after a power cut does not overwrite it). A
 * record read back without its seal was cut: report.cut = 1, and it holds
 * the fields and the pulse written before the cut (the others read 0).
 *
 * Predictions (firmware/predict.h): see the PREDICT HOOK marks
 * in logger_t and logger.c; report.pred[] / n_pred carry the results.
 */
#ifndef LOGGER_H
#define LOGGER_H

#include <stdint.h>
#include "cs_real.h"
#include "cfc.h"
#include "asi.h"
#include "kin.h"
#include "hal.h"
#include "predict.h"
#include "fields.h"
#include "evrec.h"

enum {
    LOGGER_ARMED = 0,
    LOGGER_IN_EVENT,
    LOGGER_POST_EVENT,
    LOGGER_REPORT,
    LOGGER_DONE
};

/* Where t = 0, velocity change and crush count from (report.origin). */
enum {
    LOGGER_ORIGIN_ONSET = 0,            /* the detected onset: no contact switch */
    LOGGER_ORIGIN_CONTACT = 1,          /* the contact switch */
    LOGGER_ORIGIN_ONSET_NO_CONTACT = 2  /* the detected onset, though there is a switch: it
                                         * did not close in the max_pre_n (100 ms) before
                                         * the trigger (kin.h) */
};

/* Why an event closed. */
enum { LOGGER_END_QUIET = 0, LOGGER_END_MAX_LENGTH = 1, LOGGER_END_SOURCE = 2 };

/* Kinds of fault seen (report.fault_kinds bits). */
enum {
    LOGGER_FAULT_MISSING  = 1u << 0,  /* HAL_SAMPLE_MISSING */
    LOGGER_FAULT_OVERLOAD = 1u << 1,  /* HAL_SAMPLE_OVERLOAD */
    LOGGER_FAULT_NONFINITE = 1u << 2, /* NaN or inf */
    LOGGER_FAULT_RANGE    = 1u << 3   /* |a| > range_g */
};

#define LOGGER_REC_VERSION 4u  /* 4: checked frames, head at the trigger */
#define LOGGER_SLOT_BYTES  4096u
#define LOGGER_PULSE_HZ    1000         /* decimated pulse rate (target) */
#define LOGGER_PULSE_LSB_G 0.01         /* g per pulse count: +-327 g */

typedef struct {
    cs_real rate_hz;      /* fixed sampling rate */
    uint8_t axes;         /* 1 (x) or 3 (x, y, z) */
    cs_real v0_ms;        /* impact speed, m/s; 0 = unknown (no crush) */
    cs_real range_g;      /* channel full scale: beyond it a sample is faulty */
    int contact;          /* count from the contact switch (HAL_SAMPLE_CONTACT) */
    int cfc;              /* filter class for every figure (180) */
    cs_real quiet_g;      /* pulse over: all axes below this ... */
    cs_real quiet_s;      /* ... for this long */
    cs_real post_s;       /* tail after the pulse (>= ASI window) */
    cs_real max_event_s;  /* longest event */
    int rearm;            /* after REPORT: 1 = ARMED again, 0 = DONE */
    double t0_s;          /* time of sample 0 in the report's time base */
    kin_config_t kin;     /* onset / trigger levels (kin_config_default) */
    const lpm_model_t *model; /* PREDICT HOOK: vehicle model to predict with
                               * (predict.h), NULL = no prediction */
} logger_cfg_t;

typedef struct {
    uint32_t seq;            /* event number, 1 = first since init */
    int triggered;           /* 0: no event (report of an empty run) */
    uint32_t samples;        /* samples consumed when the event closed */
    uint32_t onset_index;    /* sample of first contact (0-based since init) */
    uint32_t trigger_index;  /* sample at which the trigger fired */
    uint32_t event_samples;  /* trigger .. close */
    uint32_t faults;         /* faulty samples since init */
    uint32_t event_faults;   /* faulty samples inside the event */
    uint32_t fault_kinds;    /* LOGGER_FAULT_* seen since init */
    uint8_t end_reason;      /* LOGGER_END_* */
    uint8_t axes;
    uint8_t origin;          /* LOGGER_ORIGIN_*: what trigger_time_s and the integrals count from */
    int crush_known;         /* 0 when v0 is unknown */
    int separated;           /* 1 when separation from the barrier was seen */
    int stored;              /* 1 when the event record was sealed in the store */
    uint8_t cut;             /* read back (logger_rec_decode): 1 = the record
                              * has no seal, power was cut while it was
                              * written; fields not written read 0 */
    cs_real rate_hz, v0_kmh;
    cs_real trigger_time_s;  /* first contact: the switch's, or the detected onset */
    cs_real asi;             /* EN 1317-1 ASI (max over the event) */
    cs_real asi_time_s;      /* start of its 50 ms window */
    char asi_class[8];       /* "A", "B", "C", "above C" (EN 1317-2) */
    cs_real delta_v_kmh;     /* velocity change, at separation or close */
    cs_real max_crush_m;     /* maximum dynamic crush */
    cs_real t_max_crush_s;   /* its time */
    cs_real peak_g;          /* peak x acceleration, signed (J211) */
    cs_real t_peak_s;
    cs_real rebound_kmh;     /* rebound speed (>= 0: moving away) */
    cs_real delay_s;         /* filter delay taken off the times */
    uint32_t pulse_n;        /* pulse samples in the event record */
    uint32_t pulse_decim;
    uint8_t n_pred;          /* reported predictions (predict.h: at 10, 20, 30 ms) */
    predict_result_t pred[PREDICT_MAX];
    uint32_t n_forecasts;    /* forecasts completed in the event (0: pred_latest unset) */
    predict_result_t pred_latest; /* the latest completed forecast */
} logger_report_t;

/* The event record's fields, in record order: X(member of logger_report_t,
 * FIELD_ encoding, part). HEAD fields are known at the trigger, SUMMARY
 * fields when the event closes. Not stored: triggered and stored (1 in any
 * record read back), asi_class (derived from asi). */
enum { LREC_HEAD = 0, LREC_SUMMARY = 1 };
#define LOGGER_REC_PRED(X, p)                 \
    X(p.at_s, FIELD_REAL, LREC_SUMMARY)         \
    X(p.max_crush_m, FIELD_REAL, LREC_SUMMARY)  \
    X(p.t_max_crush_s, FIELD_REAL, LREC_SUMMARY) \
    X(p.asi, FIELD_REAL, LREC_SUMMARY)
#define LOGGER_REC_FIELDS(X)                    \
    X(rate_hz, FIELD_REAL, LREC_HEAD)           \
    X(axes, FIELD_U8, LREC_HEAD)                \
    X(v0_kmh, FIELD_REAL, LREC_HEAD)            \
    X(delay_s, FIELD_REAL, LREC_HEAD)           \
    X(pulse_decim, FIELD_U32, LREC_HEAD)        \
    X(onset_index, FIELD_U32, LREC_HEAD)        \
    X(trigger_index, FIELD_U32, LREC_HEAD)      \
    X(trigger_time_s, FIELD_REAL, LREC_HEAD)    \
    X(origin, FIELD_U8, LREC_HEAD)              \
    X(samples, FIELD_U32, LREC_SUMMARY)         \
    X(event_samples, FIELD_U32, LREC_SUMMARY)   \
    X(faults, FIELD_U32, LREC_SUMMARY)          \
    X(event_faults, FIELD_U32, LREC_SUMMARY)    \
    X(fault_kinds, FIELD_U32, LREC_SUMMARY)     \
    X(end_reason, FIELD_U8, LREC_SUMMARY)       \
    X(crush_known, FIELD_INT, LREC_SUMMARY)     \
    X(separated, FIELD_INT, LREC_SUMMARY)       \
    X(asi, FIELD_REAL, LREC_SUMMARY)            \
    X(asi_time_s, FIELD_REAL, LREC_SUMMARY)     \
    X(delta_v_kmh, FIELD_REAL, LREC_SUMMARY)    \
    X(max_crush_m, FIELD_REAL, LREC_SUMMARY)    \
    X(t_max_crush_s, FIELD_REAL, LREC_SUMMARY)  \
    X(peak_g, FIELD_REAL, LREC_SUMMARY)         \
    X(t_peak_s, FIELD_REAL, LREC_SUMMARY)       \
    X(rebound_kmh, FIELD_REAL, LREC_SUMMARY)    \
    X(n_pred, FIELD_U8, LREC_SUMMARY)           \
    LOGGER_REC_PRED(X, pred[0])                 \
    LOGGER_REC_PRED(X, pred[1])                 \
    LOGGER_REC_PRED(X, pred[2])                 \
    X(n_forecasts, FIELD_U32, LREC_SUMMARY)     \
    LOGGER_REC_PRED(X, pred_latest)
#define LOGGER_REC_COUNT_(member, type, part) +1
#define LOGGER_REC_COUNT_HEAD_(member, type, part) +((part) == LREC_HEAD)
enum {
    LOGGER_REC_FIELDS_N = 0 LOGGER_REC_FIELDS(LOGGER_REC_COUNT_),
    LOGGER_REC_HEAD_N = 0 LOGGER_REC_FIELDS(LOGGER_REC_COUNT_HEAD_),
    LREC_HEAD_FRAMES = (LOGGER_REC_HEAD_N + EVREC_WORDS_PER - 1) / EVREC_WORDS_PER,
    LREC_SUMMARY_FRAMES = (LOGGER_REC_FIELDS_N - LOGGER_REC_HEAD_N + EVREC_WORDS_PER - 1) / EVREC_WORDS_PER
};
_Static_assert(PREDICT_MAX == 3, "LOGGER_REC_FIELDS lists pred[0..PREDICT_MAX-1]");

/* The table itself (logger.c), LOGGER_REC_FIELDS_N entries. */
extern const field_t logger_rec_fields[];

#define LOGGER_SLOT_FRAMES (LOGGER_SLOT_BYTES / EVREC_FRAME)
/* pulse samples a record holds: the frames left after ID, head, summary, seal */
#define LOGGER_PULSE_MAX (EVREC_SAMPLES_PER * (LOGGER_SLOT_FRAMES - 2u - LREC_HEAD_FRAMES - LREC_SUMMARY_FRAMES))

typedef struct {
    logger_cfg_t cfg;
    int state;
    int ended;                   /* the source has ended */
    uint32_t n;                  /* samples consumed */
    /* What every tick touches comes first (short offsets on the M4F); the
     * ASI window's slots (the end of asi_t) and the report state after. */
    cfc_coef_t coef;
    cfc_bank_t filt;             /* the axes' CFC filters */
    cs_real last_good[CS_AXES];
    cs_real delay_s;
    cs_real range_g;             /* full scale in use (FLT_MAX: none) */
    uint32_t faults, fault_kinds, event_faults;
    uint32_t quiet_n, quiet_need, post_n, post_need, max_event_n;
    uint32_t event_start;        /* sample index of the trigger */
    uint32_t seq;                /* the latest event's sequence number */
    uint32_t pulse_decim, pulse_left;  /* pulse_left: samples to the next pulse sample */
    uint32_t head_step;          /* record head steps done (LREC_HEAD_FRAMES + 2 in all) */
    uint32_t step;               /* REPORT progress */
    int predicting;              /* PREDICT HOOK: pred has a model (the flag near the hot fields) */
    kin_t kin;
    asi_t asi;
    predict_t pred;              /* PREDICT HOOK: the on-logger prediction */
    /* Snapshot taken in the tick that closes the event (copies only); the
     * report is built from it over the next REPORT ticks, while the filters
     * and windows keep running on new samples. */
    kin_result_t snap;
    cs_real snap_asi;
    uint64_t snap_asi_start;     /* first sample of the ASI window */
    uint8_t snap_reason;
    double t_base, inv_fs;       /* t0 - filter delay, 1 / rate: times = t_base + i * inv_fs */
    double onset_abs;            /* time of the origin sample in the report's base */
    cs_real origin_t;            /* the same in cs_real */
    double t0_n;                 /* t0_s * rate: sample 0's time in samples */
    uint32_t contact_delay_n;    /* the filter's delay: whole samples ... */
    cs_real contact_lag_s;       /* ... and the rest, s */
    uint32_t slots;              /* event slots in the store (0: no store) */
    uint32_t erase_units, erase_n;  /* store units per slot; to erase in this REPORT */
    evrec_writer_t rec_w;        /* the event's record in the store */
    logger_report_t rec;         /* the event's figures while it is recorded */
    char line[160];
    uint32_t line_n;
    uint32_t reports;            /* reports completed */
    logger_report_t report;      /* the latest event's figures */
} logger_t;

/* Defaults for a source: CFC 180, quiet 1 g for 10 ms, tail 60 ms, event at
 * most 1 s, rearm, t0 = 0, kin_config_default's levels. */
void logger_cfg_default(logger_cfg_t *c, const hal_source_t *src);

/* Arm: find the newest record in the store, erase the slot of the next.
 * Returns 0, or -1 for a configuration the core cannot run (rate above
 * CS_MAX_RATE_HZ or below 10 x CFC, axes not 1 or 3, bad levels). */
int logger_init(logger_t *lg, const logger_cfg_t *c);

/* One tick: read one sample from the HAL and advance. Returns the state
 * after the tick; LOGGER_DONE once the source ended and all is written. */
int logger_tick(logger_t *lg);

/* Name of a state, for consoles and tests. */
const char *logger_state_name(int state);

/* Read the event record in bytes[0..n) (a slot) into rep; pulse_out (may be
 * NULL) receives up to pulse_cap samples in g. Returns the pulse samples in
 * the record, or -1 when it has no valid ID frame of this version (an
 * erased slot, another program's bytes). A record without its seal decodes
 * with rep->cut = 1 and holds what was written before the cut. */
int logger_rec_decode(const uint8_t *bytes, uint32_t n, logger_report_t *rep,
                      cs_real *pulse_out, uint32_t pulse_cap);

#endif
