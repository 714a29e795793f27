/* record_io.h - what the record readers share (host_sim/io/record*.c).
 *
 * Not a public interface: the readers are reached through record.h.
 * Every helper that fails writes "FILE:LINE: what is wrong" into err.
 *
 * A test format (EV5, ISO-MME) opens as an index, rec_test_t: the test's
 * set-up, the mass and speed of each vehicle, and the channels its header
 * lists (rec_chan_t). record.c chooses channels in it by selector and asks
 * the format for their samples; the format knows nothing of choosing.
 */
#ifndef RECORD_IO_H
#define RECORD_IO_H

#include <stdarg.h>
#include <stdio.h>
#include "io/record.h"

#define REC_MIN_SAMPLES 10   /* fewer cannot hold a pulse or fix an interval */
#define REC_MAX_OBJECT 9     /* vehicles 1..9 (ISO-MME test objects, EV5 VEHNO) */

/* ---- text ---------------------------------------------------------------- */

/* A line-oriented text file (or standard input, path "-"): the current line
 * without its newline / CR, a UTF-8 byte order mark dropped from line 1.
 * Refused: a NUL byte, a line of REC_LINE_MAX bytes or more. */
typedef struct {
    FILE *f;
    const char *path;
    long line;                 /* number of the line in buf (1-based) */
    size_t pos, len;           /* read-ahead in in[] */
    int eof;
    char buf[REC_LINE_MAX];
    char in[8192];
} rec_text_t;

/* Format "path:line: message" into err; always returns -1. line 0 = no line. */
int rec_fail(char *err, size_t errlen, const char *path, long line, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;
/* Append "; message" (or the message) to a warning buffer. */
void rec_warn(char *w, size_t n, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

int rec_open(rec_text_t *t, const char *path, char *err, size_t errlen);
void rec_close(rec_text_t *t);
/* Next line into t->buf: 1, 0 at end of file, -1 (err set). */
int rec_next(rec_text_t *t, char *err, size_t errlen);
/* A fresh rec_text_t opened on path (freed by rec_text_free), or NULL with err. */
rec_text_t *rec_text_new(const char *path, char *err, size_t errlen);
void rec_text_free(rec_text_t *t);

/* Parse a whole field (surrounding blanks allowed) as a finite number;
 * subnormal numbers are numbers. */
int rec_number(const char *s, double *v);
/* A number followed by an optional unit word: the number, *unit at the rest
 * (trimmed). -1 when it does not start with a number. */
int rec_number_unit(char *s, double *v, char **unit);
/* Trim leading and trailing blanks in place; returns s. */
char *rec_trim(char *s);
/* Case-insensitive equality of two strings. */
int rec_same(const char *a, const char *b);
/* Case-insensitive glob match: `*` any run, `?` any one character. */
int rec_glob(const char *pat, const char *s);
/* Copy src into dst[n] (truncated, always terminated). */
void rec_copy(char *dst, size_t n, const char *src);

/* Unit name to its quantity (REC_Q_*) and the factor to the unit the record
 * holds (g, N, N m, m, m/s, deg/s, s). -1 when unknown. */
int rec_unit(const char *unit, int *quantity, double *factor);
/* The unit a record holds for a quantity ("g", "N", ...). */
const char *rec_unit_of(int quantity);

/* ---- samples --------------------------------------------------------------- */

/* A growing array of samples per column while a reader collects them. */
typedef struct {
    double *ch[REC_CHANNELS + 1];
    size_t n, cap;
    int nch;                   /* columns per row */
} rec_buf_t;

int rec_buf_push(rec_buf_t *b, const double *row);  /* 0 or -1 (out of memory) */
void rec_buf_free(rec_buf_t *b);

/* One channel's samples as a format reads them. miss[i] != 0: no value. */
typedef struct {
    double *v;
    unsigned char *miss;       /* NULL when no sample is missing */
    size_t n, missing;
    double dt_s, t0_s;
} rec_samples_t;

void rec_samples_free(rec_samples_t *s);
/* Append one sample (missing: no value); -1 beyond REC_MAX_SAMPLES or out of memory. */
int rec_samples_push(rec_samples_t *s, double v, int missing, size_t *cap);

/* A channel read sample by sample, as the file goes (what a whole-record
 * reader and a stream share): n samples at dt_s from t0_s, known when it
 * opens; each next() yields `width` values (a CSV row: x, and y and z with
 * three axes), 1, or 0 at the end once the whole file has been checked (the
 * count against n), or -1 with err ("FILE:LINE: ..."). */
typedef struct rec_cursor rec_cursor_t;
struct rec_cursor {
    size_t n;
    double dt_s, t0_s;
    int width;
    long line;                 /* the line of the last value (messages) */
    int (*next)(rec_cursor_t *c, double *v, char *err, size_t errlen);
    void (*close)(rec_cursor_t *c);
};

/* ---- a test's index ---------------------------------------------------------- */

typedef struct rec_test rec_test_t;
struct rec_test {
    const char *path;          /* the header file */
    const char *word;          /* what a channel is called: "curve", "channel" */
    const char *selectors;     /* the selectors it takes, for messages */
    char title[128];
    rec_setup_t setup;         /* test type and barrier (other_* per channel) */
    double mass_kg[REC_MAX_OBJECT + 1], v_kmh[REC_MAX_OBJECT + 1]; /* by vehicle; 0 unknown */
    double closing_kmh;        /* the test's impact speed; 0 unknown */
    char warn[256];            /* what the header left unknown */
    int n, cap;
    rec_chan_t *chan;          /* the channels the header lists */
    int preset;                /* the channel the path named (EV5 curve file), or -1 */
    void *fmt;                 /* the format's own data */
    /* samples of channel i (it may complete chan[i]: unit, status) */
    int (*samples)(rec_test_t *t, int i, rec_samples_t *s, char *err, size_t errlen);
    /* or a cursor on them, at most max samples (NULL: the format cannot stream;
     * the cursor needs nothing of t once open) */
    int (*cursor)(rec_test_t *t, int i, size_t max, rec_cursor_t **c, char *err, size_t errlen);
    void (*release)(rec_test_t *t);
};

/* A new channel slot in t (zeroed, valid_to_s = INFINITY, primary), or NULL
 * with err set beyond REC_MAX_CHANNELS or out of memory. */
rec_chan_t *rec_test_add(rec_test_t *t, long line, char *err, size_t errlen);
void rec_test_free(rec_test_t *t);

int rec_ev5_open(rec_test_t *t, const char *path, char *err, size_t errlen);
int rec_mme_open(rec_test_t *t, const char *path, char *err, size_t errlen);
int record_read_csv(record_t *r, const char *path, const rec_opts_t *o, char *err, size_t errlen);
/* The CSV as a cursor (a regular file: two passes, the interval from the
 * first): r as record_read_csv fills it, without samples. */
int record_cursor_csv(record_t *r, const char *path, const rec_opts_t *o, rec_cursor_t **c, char *err,
                      size_t errlen);

/* A stated end of valid data in a comment ("No valid data after 67ms"), in
 * seconds; INFINITY when there is none. */
double rec_valid_until(const char *comment);

#endif
