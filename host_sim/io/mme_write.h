/* mme_write.h - an ISO-MME (ISO/TS 13499, data format 1.6) test folder.
 *
 * mme_write(DIR, test) writes
 *     DIR/TEST.mme              the test: title, laboratory, test object 1's
 *                               velocity (m/s) and mass (kg)
 *     DIR/Channel/TEST.chn      the channel list: Number of channels, Name of
 *                               channel NNN :CODE / description
 *     DIR/Channel/TEST.NNN      each channel: its header (Channel code, Unit,
 *                               Channel frequency class, Sampling interval,
 *                               Time of first sample, Number of samples, ...)
 *                               and one sample per line
 * with the field names other ISO-MME readers (pyisomme, DIAdem) look for: a
 * key padded to 28 characters, a colon, the value; NOVALUE when unknown.
 * The 16-character channel code ends with the filter class letter: 0
 * unfiltered, A CFC 1000, B CFC 600, C CFC 180, D CFC 60 (S any other).
 * Samples print with %.9g (a double read back from the text is the value
 * printed). Every file is written whole or not at all (io/out.h); the
 * folder and Channel/ are made when missing.
 */
#ifndef MME_WRITE_H
#define MME_WRITE_H

#include <stddef.h>

typedef struct {
    char code[17];            /* 16 characters */
    const char *name;         /* "Name of the channel" */
    const char *unit;         /* "g", "deg/s" */
    const double *y;          /* the test's n samples */
    int cfc;                  /* 0: unfiltered */
} mme_channel_t;

typedef struct {
    const char *test;         /* the test number: file names TEST.mme, TEST.NNN */
    const char *title;
    double mass_kg, v0_kmh;   /* of test object 1; 0 = unknown */
    size_t n;                 /* samples per channel */
    double dt_s, t0_s;
    const mme_channel_t *ch;
    int nch;
} mme_test_t;

/* The filter class letter of a CFC (0 for unfiltered). */
char mme_filter_letter(int cfc);

/* Write test t into folder dir. 0, or -1 with err (the file and the reason). */
int mme_write(const char *dir, const mme_test_t *t, char *err, size_t errlen);

#endif
