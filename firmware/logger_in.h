/* logger_in.h - the logger's input stage (logger.h "Faults"): what logger.c
 * calls, and what it offers the stage. The common path (one combined test
 * per sample) is inline in logger.c; everything else is here. */
#ifndef LOGGER_IN_H
#define LOGGER_IN_H

#include "logger.h"

/* lg->in_hot: the slew weight, the rails, then per axis the latest good
 * sample (P) and its block's summed change (V). */
#define LIN_W 0
#define LIN_RAILS 1
#define LIN_P(lg, i) ((lg)->in_hot[2 + (i)])
#define LIN_V(lg, i) ((lg)->in_hot[2 + (lg)->cfg.axes + (i)])

/* logger_init: the stage empty, the first samples to come. */
void lin_init(logger_t *lg);

/* A sample the common test refused (or the first): the rest of its tick. */
void lin_tick(logger_t *lg, const hal_sample_t *s);

/* The source has ended: process what is left, up to two samples a tick.
 * Returns 1 when it processed something (the tick is used), 0 when empty. */
int lin_flush(logger_t *lg);

/* Every LOGGER_BLOCK processed samples: the stuck check and the slew limit. */
void lin_block(logger_t *lg);

/* The trigger tick: the faults since the origin into the event's counts,
 * the zero levels (offsets). */
void lin_trigger(logger_t *lg);

/* The closing tick: the fault counts and what they make unreliable into r. */
void lin_report(const logger_t *lg, logger_report_t *r);

/* ---- logger.c, for the stage --------------------------------------------- */

/* One sample x (what goes into the filters) with its HAL flags through the
 * chain and the event's state machine. */
void lg_process(logger_t *lg, const cs_real x[CS_AXES], uint32_t flags);

/* m samples that will never come: the time base moves on over them. */
void lg_skip(logger_t *lg, uint32_t m);

#endif
