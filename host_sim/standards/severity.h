/* severity.h - the standard (offline) crash-severity figures of a recording.
 *
 * What feeds what (firmware/REFERENCE.md §4-§5):
 *   zero level   the mean of the pre-impact samples (t < 0, >= 10 ms of them)
 *                is taken off every channel: the J211 data zero; the vehicle
 *                coasts before contact, so that mean is the transducer offset
 *   ASI          CFC 180 (EN 1317-1), then the 50 ms moving mean of
 *                firmware/asi.h (EN 1317-1:1998, thesis F.8-F.9; default) or
 *                the 4-pole phaseless 13 Hz Butterworth (EN 1317-1:2010)
 *   THIV, PHD    CFC 180 ax, ay and yaw rate (EN 1317-1), head model flail.h
 *   OIV, ORA     CFC 180 ax, ay, yaw neglected (NCHRP 350 / MASH)
 *   delta-V,     CFC 180 ax (J211-1: CFC 180 for integration), trapezoid
 *   crush, rebound  integrals from t = 0
 *   peak, separation  CFC 60 ax (J211-1: CFC 60 for structural acceleration)
 *   OLC          the vehicle's speed from CFC 180 ax (Euro NCAP MPDB; criteria.h)
 *   HIC15, HIC36 the resultant of the record's axes at CFC 1000 (a head channel)
 *   3 ms clip    the resultant at CFC 180 (a chest channel), cumulative and continuous
 *
 * Every figure is a sev_fig_t: a value, or NaN with the reason it is not
 * known (no impact speed, head never reached the surface, record too short).
 */
#ifndef SEVERITY_H
#define SEVERITY_H

#include <stddef.h>
#include "io/record.h"

#define SEV_SEP_G 0.5        /* separation: contact deceleration below this ... */
#define SEV_SEP_HOLD_S 0.010 /* ... for this long (CFC 60) */
#define SEV_ZERO_MIN_S 0.010 /* pre-impact record needed to set the zero level */

typedef struct {
    double v;           /* the value; NaN when unknown */
    const char *why;    /* NULL when known, else why not (static text or sev_result_t.note) */
} sev_fig_t;

typedef struct {
    int asi_method;     /* 1998 (default) or 2010 */
    double v0_kmh;      /* > 0: impact speed override; else the record's */
    int no_zero;        /* 1: keep the channels' zero as recorded */
} sev_opts_t;

typedef struct {
    int asi_method;
    sev_fig_t asi, asi_time_s;      /* ASI and its time: 1998 the window's start (EN 1317 names
                                     * ASI(t) by it), 2010 the sample of the maximum */
    sev_fig_t asi_end_s;            /* 1998: the end of that window */
    unsigned asi_clamped;           /* 1998: samples the 50 ms window saturated (firmware/asi.h) */
    const char *asi_class;          /* "A", "B", "C", "above C"; NULL when ASI unknown */
    sev_fig_t thiv_kmh, thiv_time_s, phd_g;
    sev_fig_t oiv_ms, oiv_x_ms, oiv_y_ms, oiv_time_s, ora_g, ora_x_g, ora_y_g;
    sev_fig_t delta_v_kmh;          /* largest |velocity change| along x from t = 0 */
    sev_fig_t max_crush_m, t_max_crush_s;
    sev_fig_t rebound_kmh;          /* speed away from the barrier at separation (as the logger's) */
    sev_fig_t t_sep_s, residual_crush_m;
    sev_fig_t peak_g, t_peak_s;     /* largest |ax| after t = 0, J211 sign (CFC 60) */
    sev_fig_t peak180_g, t_peak180_s; /* the same at CFC 180 (the logger's class) */
    sev_fig_t olc_g, olc_t1_s, olc_t2_s;  /* Occupant Load Criterion and its phases (criteria.h, CFC 180) */
    sev_fig_t hic15, hic15_t1_s, hic15_t2_s, hic36, hic36_t1_s, hic36_t2_s;   /* of the axes' resultant, CFC 1000 */
    sev_fig_t clip3ms_g, clip3ms_cont_g;  /* 3 ms clip of the resultant, CFC 180: cumulative, continuous */
    double v0_kmh;                  /* impact speed used (0: unknown) */
    double offset[REC_CHANNELS];    /* zero level taken off (g, deg/s) */
    int pol;                        /* pulse direction along x: -1 (frontal) or +1 */
    int cfc_asi, cfc_flail, cfc_kin, cfc_peak, cfc_hic;   /* filter classes used */
    double asi_filter_hz;           /* 2010: the Butterworth frequency; 0 for 1998 */
    char note[3][160];              /* room for composed reasons */
} sev_result_t;

/* The curves behind the figures, per sample of the record (for plots). */
typedef struct {
    size_t n;
    double *block;
    double *raw_g;       /* x as recorded, zero level removed */
    double *a180_g;      /* x at CFC 180 */
    double *a60_g;       /* x at CFC 60 */
    double *v_kmh;       /* closing speed v0 - |dv| (v0 unknown: the velocity change dv) */
    double *crush_m;     /* crush from t = 0 (NaN before it, or when v0 is unknown) */
    double *asi;         /* ASI(t): 1998 the window ending at the sample, 2010 the sample's */
    int v_known;         /* v_kmh is the closing speed */
} sev_curves_t;

/* One figure as the outputs list it: JSON key (with its unit), the figure,
 * the unit, the filter class it was computed at. */
typedef struct {
    const char *key;
    const sev_fig_t *fig;
    const char *unit;
    int cfc;
} sev_row_t;
#define SEV_MAX_ROWS 40

/* The figures of s in their order of report into out[SEV_MAX_ROWS]; returns
 * their number. */
int sev_rows(const sev_result_t *s, sev_row_t *out);

void sev_opts_default(sev_opts_t *o);

/* Compute every figure of record r. Returns 0, or -1 with err set (file
 * name from r->name) when the record cannot give any (sampling rate below
 * 10 x CFC 180, no sample at t >= 0, out of memory). */
int sev_compute(sev_result_t *s, const record_t *r, const sev_opts_t *o, char *err, size_t errlen);

/* The same, and the curves into cv (sev_curves_free releases them). */
int sev_compute_curves(sev_result_t *s, sev_curves_t *cv, const record_t *r, const sev_opts_t *o, char *err,
                       size_t errlen);
void sev_curves_free(sev_curves_t *cv);

#endif
