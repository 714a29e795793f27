/* report_util.h - pieces the reports share (not a public interface: the
 * reports are reached through report.h). */
#ifndef REPORT_UTIL_H
#define REPORT_UTIL_H

#include <stdint.h>
#include "models/model.h"
#include "report/page.h"
#include "report/report.h"

#define RPT_TIME_MS "time after impact (ms)"

/* The table of the test's identity (file, test, samples, mass, speed). */
void rpt_identity(page_t *pg, const rpt_id_t *id);

/* A figure as a cell: "2.366 km/h", or "-" when unknown. */
void rpt_fig_cell(char *buf, size_t n, const sev_fig_t *f, const char *unit);

/* The parameters of m: value, bounds lo[i]..hi[i] (NULL: the kind's), and
 * a note: input, fixed, or on its lower / upper bound (within 0.1% of the
 * range, in log10 for a stiffness or damping); a warning names those on a
 * bound. free_mask bit i: parameter i was fitted (0: every non-input one). */
void rpt_params(page_t *pg, const char *heading, const model_t *m, const double *lo, const double *hi,
                uint64_t free_mask);

/* Is v on a bound of [lo, hi] (as above)? -1 lower, +1 upper, 0 neither. */
int rpt_on_bound(double v, double lo, double hi, int log_scale);

#endif
