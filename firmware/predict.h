/* predict.h - on-logger severity prediction with the LPM integrator.
 *
 * Given a calibrated vehicle model and the impact speed, the logger predicts
 * the final maximum crush, its time and the ASI while the crash is going on:
 * at fixed times after contact (PREDICT_AT_S) it starts the model from the
 * measured state (time since contact, velocity, crush so far) and integrates
 * forward, a bounded number of steps per tick, until the model's maximum crush
 * and the end of its pulse are reached. Work per tick is bounded.
 * (Implemented with the target issue; see README.)
 */
#ifndef PREDICT_H
#define PREDICT_H

#include <stdint.h>
#include "cs_real.h"
#include "lpm.h"

#define PREDICT_MAX 3   /* predictions at 10, 20, 30 ms after contact */

typedef struct {
    cs_real at_s;          /* time after contact the prediction was made */
    cs_real max_crush_m;
    cs_real t_max_crush_s;
    cs_real asi;
} predict_result_t;

#endif
