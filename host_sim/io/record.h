/* record.h - a crash recording in memory, and the readers that fill it.
 *
 * Formats (exact reference: host_sim/io/README.md):
 *   CSV      a header naming the columns (`time_s,accel_g`, `Time (s);ACXD (g)`),
 *            one row per sample, fixed interval; `-` reads standard input.
 *   NHTSA    EV5 ASCII: FILE.EV5 header plus FILE.NNN curves (either path).
 *   ISO-MME  (ISO/TS 13499) test folder or its .mme file.
 * A record is one channel of a test (with its y and z axes when the test has
 * them at the same place), the test's set-up and the channel's description.
 * Any error (file, line, what is wrong) is written to `err` and the reader
 * returns -1 leaving the record empty: no partial data.
 */
#ifndef RECORD_H
#define RECORD_H

#include <stddef.h>
#include <stdint.h>

enum { REC_AX, REC_AY, REC_AZ, REC_YAW, REC_CHANNELS };

/* Bounds of what a reader takes in (each refusal says which): */
#define REC_MAX_CHANNELS 65536        /* channels a test's header lists */
#define REC_MAX_SAMPLES 50000000u     /* samples per channel read whole (400 MB as doubles) */
#define REC_LINE_MAX 4096             /* bytes per text line, newline included */

/* What a channel measures, and the unit its samples are held in. */
enum {
    REC_Q_ACCEL,      /* g (SAE J211 signs) */
    REC_Q_FORCE,      /* N */
    REC_Q_MOMENT,     /* N m */
    REC_Q_LENGTH,     /* m */
    REC_Q_VELOCITY,   /* m/s */
    REC_Q_ANGVEL,     /* deg/s */
    REC_Q_TIME,       /* s */
    REC_Q_OTHER       /* as the file gives it */
};

/* The test's configuration. */
enum { REC_TEST_UNKNOWN, REC_TEST_BARRIER, REC_TEST_VEHICLE, REC_TEST_OTHER };
/* The barrier of a vehicle-into-barrier test; a load-cell wall is rigid. */
enum { REC_BARRIER_UNKNOWN, REC_BARRIER_RIGID, REC_BARRIER_LOADCELL, REC_BARRIER_DEFORMABLE };

typedef struct {
    int test;                 /* REC_TEST_* */
    int barrier;              /* REC_BARRIER_* */
    double other_kg;          /* the other vehicle's (or moving barrier's) mass; 0 unknown */
    double other_kmh;         /* its speed; 0 unknown or at rest */
    char text[128];           /* the header's own words (EV5 TSTCFN and BARRIER row) */
    unsigned given;           /* REC_GIVEN_* bits: fields set on the command line */
} rec_setup_t;

enum { REC_GIVEN_MASS = 1, REC_GIVEN_V0 = 2, REC_GIVEN_TEST = 4, REC_GIVEN_BARRIER = 8, REC_GIVEN_OTHER = 16 };

/* One channel as the test's header describes it. */
typedef struct {
    int number;               /* EV5 curve number (CURNO); ISO-MME channel number */
    char code[24];            /* EV5 `SENATT:AXIS` (`FLRR:XG`); ISO-MME channel code */
    char what[80];            /* the header's description */
    int object;               /* vehicle 1..9; 0 the barrier or another object */
    int seat;                 /* occupant seat of a dummy channel; 0 structure */
    char axis;                /* 'X', 'Y', 'Z', or '?' */
    int quantity;             /* REC_Q_*, from the channel's unit */
    char unit[16];            /* unit of the samples held: "g", "N", "N m", "m", ... */
    int vehicle_x;            /* vehicle structure, x axis: fit for vehicle figures */
    int primary;              /* 0 for a redundant sensor (EV5 CHSTAT R) */
    int present;              /* its samples exist (the curve or channel file) */
    int failed;               /* the header marks it failed or not recorded */
    char status[96];          /* the status and its comment when not as measured; "" */
    double valid_to_s;        /* end of the valid data; INFINITY when the whole record */
    char place[40];           /* the same sensor's other axes share it */
} rec_chan_t;

typedef struct {
    size_t n;                    /* samples */
    double dt_s;                 /* fixed sampling interval */
    double t0_s;                 /* time of sample 0 (t = 0: first contact) */
    double *ch[REC_CHANNELS];    /* ch[REC_AX]: the channel, in chan.unit (g for an
                                    accelerometer); ay, az in g, yaw in deg/s; NULL if absent */
    int axes;                    /* 1 or 3 acceleration axes present */
    double mass_kg;              /* of the vehicle carrying the sensor; 0 = unknown */
    double v0_kmh;               /* its impact speed; 0 = unknown */
    char name[128];              /* test / channel description */
    char path[256];              /* the file or folder read */
    rec_chan_t chan;             /* what ch[REC_AX] is */
    rec_setup_t setup;
    uint32_t *flags;             /* per sample: HAL_SAMPLE_MISSING where the file had no
                                    value (filled in ch[] by linear interpolation); NULL */
    size_t missing;              /* samples so flagged */
    char warn[512];              /* what the user should know ("" when nothing) */
} record_t;

/* How to read: all zero = the test's vehicle x channel, as the header says. */
typedef struct {
    const char *channel;         /* curve number, `LOC:AXIS`, ISO-MME code or a glob on it */
    int force;                   /* take a channel that is not vehicle structure x, or failed */
    int skip_failed;             /* sets: leave out failed channels (named in the warning) */
    const char *time_col, *accel_col;   /* CSV: column name or 1-based number */
    const char *time_unit, *accel_unit; /* CSV: units when the header names none */
    double mass_kg, v0_kmh;      /* > 0: overrides of the header */
    int test, barrier;           /* REC_TEST_*, REC_BARRIER_*: overrides when not UNKNOWN */
    double other_kg;             /* > 0: the other vehicle's mass */
} rec_opts_t;

/* Read FILE by its format (by extension and content): its vehicle x channel.
 * Returns 0 or -1. */
int record_read(record_t *r, const char *path, char *err, size_t errlen);

/* The same with a channel choice and overrides (o may be NULL). The channel
 * must be an acceleration; it must be vehicle structure x unless o->force. */
int record_read_opts(record_t *r, const char *path, const rec_opts_t *o, char *err, size_t errlen);

/* Several channels of one test: every channel that one of sel[0..nsel) names
 * (a glob may name many), in the header's order, each as its own record (one
 * axis, any quantity: check rec.chan). Failed channels are refused (or left
 * out with o->skip_failed) unless o->force. At most REC_MAX_CHANNELS. */
typedef struct {
    int n;
    record_t *rec;
    char warn[512];
} rec_set_t;
int record_read_set(rec_set_t *s, const char *path, const char *const *sel, int nsel, const rec_opts_t *o,
                    char *err, size_t errlen);
void rec_set_free(rec_set_t *s);

/* Release the samples. */
void record_free(record_t *r);

/* The set-up in words: "vehicle into rigid barrier (load cells), 1719 kg at
 * 57.09 km/h (header)". Returns buf. */
const char *record_setup_text(const record_t *r, char *buf, size_t n);
/* The names of the enums, for options and JSON: "barrier", "vehicle",
 * "rigid", "loadcell", "deformable", "unknown". */
const char *rec_test_name(int test);
const char *rec_barrier_name(int barrier);

/* ---- a record read as it goes -------------------------------------------- */

/* Samples a stream takes: the logger's 32-bit tick count (4.6 days at 10 kHz). */
#define REC_STREAM_MAX_SAMPLES 4000000000u

/* A record read sample by sample, for a replay in memory constant in the
 * record's length: the readers' line buffers (about 13 KB per open file,
 * up to three EV5 curves) besides the header's index, never the samples.
 * What streams: our CSV from a regular file (two passes: the first checks
 * every row and fixes the interval from the first time to the last, the
 * second yields them) and NHTSA EV5 curves (one pass: the header gives the
 * count and the interval). ISO-MME does not (a NOVALUE sample is filled
 * from the next valid one), nor standard input (read once): read them whole.
 */
typedef struct rec_stream rec_stream_t;

/* Open path as record_read_opts reads it: *r holds all that record gives
 * (set-up, overrides, channel, n, dt_s, t0_s, axes, warn) but the samples
 * (ch[] NULL), with the same errors. Returns 1 with *s open, 0 when the
 * path does not stream (*s NULL, r untouched: read it whole), -1 with err. */
int record_stream_open(rec_stream_t **s, record_t *r, const char *path, const rec_opts_t *o, char *err,
                       size_t errlen);
/* The next sample's accelerations, accel_g[0..r->axes), g: 1; 0 at the end
 * of the record once the rest of the file is checked too (past a valid-time
 * cut); -1 with err ("FILE:LINE: what is wrong") for a bad row. */
int record_stream_next(rec_stream_t *s, double accel_g[3], char *err, size_t errlen);
void record_stream_close(rec_stream_t *s);

/* Time of sample i. */
static inline double record_time(const record_t *r, size_t i) { return r->t0_s + (double)i * r->dt_s; }

/* Index of the first sample at or after time t (clamped to [0, n]). */
size_t record_index(const record_t *r, double t_s);

#endif
