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
 * Faults (the input stage, logger_in.c; firmware/README.md "Faults"). Every
 * sample passes one combined test on the common path, and only a sample
 * that fails it gets the detail: the HAL flags and the tick counter (hal.h)
 * as expected, every axis within the channel's full scale range_g short of
 * its last 1/512 (the rails), and the change from the previous sample
 * within the slew limit L (below). The input stage holds one sample back
 * (the core runs one sample behind the HAL), so a suspect sample is judged
 * with both neighbours before it enters the filters. Kinds (LOGGER_FK_*),
 * what is done, and report.fault_count[kind]:
 *   missing   HAL_SAMPLE_MISSING: no value          } a run of unusable
 *   overload  HAL_SAMPLE_OVERLOAD: saturated        } samples is filled by
 *   nonfinite NaN or inf on an axis (a bit pattern  } interpolating between
 *             that is no number)                    } the samples around it
 *   range     an axis beyond +-range_g              } (held when it is longer
 *   gap       lost: the tick counter jumped by n+1  } than LOGGER_FILL_MAX or
 *             (n samples filled, the time base kept) } nothing follows)
 *   repeat    the same tick again: dropped (not a sample of the record)
 *   spike     one sample that leaves its neighbours by more than L while
 *             they agree (the next one returns within L/4 of the one
 *             before): replaced by their mean
 *   bitflip   a spike that is one bit of a 16-bit converter of range_g
 *             (its excursion within 1/8 of 2^k counts, k >= 6): counted
 *             as a spike too
 *   clip      two or more consecutive samples on the rails (an axis within
 *             1/512 of range_g): flagged, kept
 *   stuck     an axis without any change for a block (LOGGER_BLOCK samples)
 *             though it showed a sensor's noise at rest (it moved in two
 *             blocks in a row, armed and quiet), or, never live, sat beyond
 *             1 g while a live axis moved: the block's samples, flagged
 *   offset    the zero level beyond cfg.offset_g before the trigger (x:
 *             kin.h's learnt level, removed from every figure; the first
 *             sample seeds it when it lies beyond learn_g; y, z: the ASI
 *             window's mean, flagged): counted per axis
 * The slew limit L = max(range_g / 64, 8 x the mean change per sample of
 * the last block, all axes summed) follows the signal's own activity (a
 * crash's ringing moves tens of g per sample; quiet data a fraction of a g);
 * on the 102 accelerometer channels of NHTSA test 10146 it marks no sample
 * and finds bit flips from bit 9 up (firmware/README.md). A fault counts in
 * report.faults (samples) and, from the origin (first contact or onset) to
 * the close, in report.event_faults and event_fault_count[]: faults before
 * the trigger are kept in a short list of runs (LOGGER_FAULT_RUNS) and
 * those after the origin added at the trigger. Any fault in the event other
 * than a repeat or a removed x offset makes the figures unreliable
 * (report.unreliable: LOGGER_UNREL_ASI, LOGGER_UNREL_DV for delta-V, crush
 * and rebound); a run whose every sample was faulty says so
 * (report.all_faulty).
 *
 * Catching up: a filled run (lost or unusable samples) is processed two
 * samples per tick, the samples that arrive meanwhile waiting in a queue of
 * LOGGER_QUEUE (the longest fill, LOGGER_FILL_MAX, empties it in time); a
 * gap longer than that is filled up to LOGGER_FILL_MAX and the rest skipped
 * (the time base still counts it). A tick of two never holds the trigger
 * (kin_trigger_near: one sample a tick while it is near) and ends at a
 * change of state; in a tick of the input stage a forecast (predict.h)
 * does not advance (the stage's work takes its share); and every tick still
 * does at most one store operation (a REPORT step waits for the next).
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

/* Kinds of fault (see "Faults" above): report.fault_count[] by index,
 * report.fault_kinds bits (LOGGER_FAULT_*). */
enum {
    LOGGER_FK_MISSING = 0,
    LOGGER_FK_OVERLOAD,
    LOGGER_FK_NONFINITE,
    LOGGER_FK_RANGE,
    LOGGER_FK_GAP,
    LOGGER_FK_REPEAT,
    LOGGER_FK_SPIKE,
    LOGGER_FK_BITFLIP,
    LOGGER_FK_CLIP,
    LOGGER_FK_STUCK,
    LOGGER_FK_OFFSET,
    LOGGER_FK_KINDS
};
#define LOGGER_FAULT_BIT(k) (1u << (k))
enum {
    LOGGER_FAULT_MISSING = 1u << LOGGER_FK_MISSING,
    LOGGER_FAULT_OVERLOAD = 1u << LOGGER_FK_OVERLOAD,
    LOGGER_FAULT_NONFINITE = 1u << LOGGER_FK_NONFINITE,
    LOGGER_FAULT_RANGE = 1u << LOGGER_FK_RANGE,
    LOGGER_FAULT_GAP = 1u << LOGGER_FK_GAP,
    LOGGER_FAULT_REPEAT = 1u << LOGGER_FK_REPEAT,
    LOGGER_FAULT_SPIKE = 1u << LOGGER_FK_SPIKE,
    LOGGER_FAULT_BITFLIP = 1u << LOGGER_FK_BITFLIP,
    LOGGER_FAULT_CLIP = 1u << LOGGER_FK_CLIP,
    LOGGER_FAULT_STUCK = 1u << LOGGER_FK_STUCK,
    LOGGER_FAULT_OFFSET = 1u << LOGGER_FK_OFFSET
};

/* Figures a fault in the event makes unreliable (report.unreliable bits). */
enum { LOGGER_UNREL_ASI = 1u << 0, LOGGER_UNREL_DV = 1u << 1 };

/* Name of a fault kind ("missing", ...), for consoles, reports and tests. */
const char *logger_fault_name(int kind);

#define LOGGER_BLOCK 32u        /* samples per block of the stuck and slew checks (a power of two) */
#define LOGGER_QUEUE 128u       /* samples waiting while a fill is caught up */
#define LOGGER_FILL_MAX (2u * (LOGGER_QUEUE - 4u))   /* longest run filled (250: 25 ms at 10 kHz) */
#define LOGGER_FAULT_RUNS 8u    /* runs of faults before the trigger kept for the event's count */

#define LOGGER_REC_VERSION 5u  /* 5: faults by kind; 4: checked frames, head at the trigger */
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
    cs_real offset_g;     /* a zero level beyond this is an offset fault (1 g) */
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
    uint32_t event_faults;   /* faulty samples from the origin to the close */
    uint32_t fault_kinds;    /* LOGGER_FAULT_* seen since init */
    uint32_t event_fault_kinds;            /* ... and in the event */
    uint32_t fault_count[LOGGER_FK_KINDS]; /* by kind since init (see "Faults") */
    uint32_t event_fault_count[LOGGER_FK_KINDS];
    uint8_t unreliable;      /* LOGGER_UNREL_*: figures a fault in the event touched */
    uint8_t all_faulty;      /* every sample of the run was faulty */
    cs_real offset_g[CS_AXES]; /* zero levels at the trigger (x: removed), g */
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
#define LOGGER_REC_KIND_(X, k) X(event_fault_count[k], FIELD_U32, LREC_SUMMARY)
#define LOGGER_REC_COUNTS(X)                                                                             \
    LOGGER_REC_KIND_(X, 0) LOGGER_REC_KIND_(X, 1) LOGGER_REC_KIND_(X, 2) LOGGER_REC_KIND_(X, 3)       \
    LOGGER_REC_KIND_(X, 4) LOGGER_REC_KIND_(X, 5) LOGGER_REC_KIND_(X, 6) LOGGER_REC_KIND_(X, 7)       \
    LOGGER_REC_KIND_(X, 8) LOGGER_REC_KIND_(X, 9) LOGGER_REC_KIND_(X, 10)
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
    X(event_fault_kinds, FIELD_U32, LREC_SUMMARY) \
    X(unreliable, FIELD_U8, LREC_SUMMARY)       \
    LOGGER_REC_COUNTS(X)                        \
    X(offset_g[0], FIELD_REAL, LREC_SUMMARY)    \
    X(offset_g[1], FIELD_REAL, LREC_SUMMARY)    \
    X(offset_g[2], FIELD_REAL, LREC_SUMMARY)    \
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
_Static_assert(LOGGER_FK_KINDS == 11, "LOGGER_REC_COUNTS lists event_fault_count[0..LOGGER_FK_KINDS-1]");

/* The table itself (logger.c), LOGGER_REC_FIELDS_N entries. */
extern const field_t logger_rec_fields[];

#define LOGGER_SLOT_FRAMES (LOGGER_SLOT_BYTES / EVREC_FRAME)
/* pulse samples a record holds: the frames left after ID, head, summary, seal */
#define LOGGER_PULSE_MAX (EVREC_SAMPLES_PER * (LOGGER_SLOT_FRAMES - 2u - LREC_HEAD_FRAMES - LREC_SUMMARY_FRAMES))

/* One entry of the input stage's queue: a sample, or a hole (a run of
 * samples lost or unusable, filled when it is processed). */
typedef struct {
    cs_real a[CS_AXES];      /* the sample's values (a hole: unused) */
    uint32_t run;            /* 0: a sample; else the hole's samples still to fill */
    uint32_t skip;           /* a hole: samples skipped after it (beyond LOGGER_FILL_MAX) */
    uint16_t kinds;          /* LOGGER_FAULT_* found on arrival */
    uint16_t flags;          /* HAL_SAMPLE_CONTACT */
} lin_entry_t;

/* A run of faulty samples before the trigger: samples [first, first + n). */
typedef struct {
    uint32_t first, n, kinds;
} lin_run_t;

/* The input stage's state but for its hot words and its queue (logger_in.c). */
typedef struct {
    uint32_t head, count;        /* the queue, logger_t.in_q (in the common path: empty) */
    int fast;                    /* the common path's state: one plain sample waits, in in_hot */
    int started;                 /* a sample has arrived */
    uint32_t tick;               /* the latest arrival's tick */
    cs_real held[CS_AXES];       /* the latest sample into the filters */
    cs_real slew, w;             /* slew limit L (g, axes summed) and rails / L */
    cs_real slew_min;            /* range_g / 64 */
    cs_real range, rails, lsb;   /* range_g, the rails (1/512 short of it), a 16-bit converter's step */
    uint32_t clip_tick[CS_AXES], clip_n[CS_AXES];   /* each axis's run on the rails */
    uint32_t queued;             /* samples the queue stands for (holes count their run) */
    uint32_t arrived;            /* samples arrived, up to the first block */
    uint8_t priming;             /* the first block waits: its zero levels decide the seeds */
    uint8_t live;                /* axes with a sensor's noise (moved in two blocks at rest) */
    uint8_t moved;               /* axes that moved in the last block at rest */
    uint8_t block_bad;           /* an unusable sample or a spike in this block: no live or stuck verdict */
    uint32_t block_faulty;       /* samples of this block counted faulty already */
    uint8_t processed;           /* samples processed in this tick */
    uint8_t two;                 /* this tick processes two (the forecast holds) */
    uint8_t event_ran;           /* an event step ran in this tick (its store operation) */
    uint8_t off_y_z;             /* a y or z offset in this event (the ASI keeps it) */
    lin_run_t runs[LOGGER_FAULT_RUNS];
    uint32_t runs_n;             /* runs kept (a ring: the latest LOGGER_FAULT_RUNS) */
    int32_t asi_off_q;           /* x offset taken off the ASI window, counts */
} lin_t;

typedef struct {
    logger_cfg_t cfg;
    int state;
    int ended;                   /* the source has ended */
    /* What every tick touches comes first (short offsets on the M4F). The
     * input stage's hot words: the slew weight w (+inf while the queue is
     * busy: every sample takes the detail), the rails, then per axis the
     * latest good sample and its block's summed change (1 axis: p0 v0;
     * 3 axes: p0 p1 p2 v0 v1 v2), moved by one VLDM / VSTM. */
    cs_real in_hot[2 + 2 * CS_AXES];
    cfc_coef_t coef;
    cfc_bank_t filt;             /* the axes' CFC filters */
    cs_real delay_s;
    cs_real range_g;             /* full scale in use (FLT_MAX: none) */
    uint32_t faults, fault_kinds, event_faults, event_fault_kinds;
    uint32_t fault_count[LOGGER_FK_KINDS], event_fault_count[LOGGER_FK_KINDS];
    uint32_t quiet_n, quiet_need, post_n, post_need, max_event_n;
    uint32_t event_start;        /* sample index of the trigger */
    uint32_t seq;                /* the latest event's sequence number */
    uint32_t pulse_decim, pulse_left;  /* pulse_left: samples to the next pulse sample */
    uint32_t head_step;          /* record head steps done (LREC_HEAD_FRAMES + 2 in all) */
    uint32_t step;               /* REPORT progress */
    int predicting;              /* PREDICT HOOK: pred has a model (the flag near the hot fields) */
    lin_t in;                    /* the input stage */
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
    lin_entry_t in_q[LOGGER_QUEUE];   /* the input stage's queue */
} logger_t;

/* Defaults for a source: CFC 180, quiet 1 g for 10 ms, tail 60 ms, event at
 * most 1 s, rearm, t0 = 0, offsets beyond 1 g, kin_config_default's levels. */
void logger_cfg_default(logger_cfg_t *c, const hal_source_t *src);

/* Arm: find the newest record in the store, erase the slot of the next.
 * Returns 0, or -1 for a configuration the core cannot run (rate above
 * CS_MAX_RATE_HZ or below 10 x CFC, axes not 1 or 3, bad levels). */
int logger_init(logger_t *lg, const logger_cfg_t *c);

/* One tick: read one sample from the HAL and advance. Returns the state
 * after the tick; LOGGER_DONE once the source ended and all is written. */
int logger_tick(logger_t *lg);

/* Samples processed since logger_init (the input stage holds one more back):
 * the kinematics' count, which is the logger's. */
static inline uint32_t logger_samples(const logger_t *lg) { return lg->kin.n; }

/* Samples the input stage holds back (the waiting one, a queue, holes). */
static inline uint32_t logger_pending(const logger_t *lg) { return lg->in.fast ? 1u : lg->in.queued; }

/* Name of a state, for consoles and tests. */
const char *logger_state_name(int state);

/* The report of a run without an event (triggered = 0): the source's
 * description and the faults seen. */
void logger_report_idle(const logger_t *lg, logger_report_t *r);

/* Read the event record in bytes[0..n) (a slot) into rep; pulse_out (may be
 * NULL) receives up to pulse_cap samples in g. Returns the pulse samples in
 * the record, or -1 when it has no valid ID frame of this version (an
 * erased slot, another program's bytes). A record without its seal decodes
 * with rep->cut = 1 and holds what was written before the cut. */
int logger_rec_decode(const uint8_t *bytes, uint32_t n, logger_report_t *rep,
                      cs_real *pulse_out, uint32_t pulse_cap);

#endif
