/* logger_rec.h - the logger's event record in the store: what logger.c
 * calls (the layout is documented in logger.h, the frames in evrec.h).
 * Each function does at most one store operation. */
#ifndef LOGGER_REC_H
#define LOGGER_REC_H

#include "logger.h"

/* logger_init: the store's geometry, the newest record in it (lg->seq), and
 * the next event's slot erased. */
void lrec_init(logger_t *lg);

/* The trigger tick (lg->seq already counts the event): open its record in
 * its slot, writing the ID frame. */
void lrec_open(logger_t *lg);

/* Buffer one pulse sample fx (g); returns 1 when a frame's worth waits.
 * Beyond the record's capacity, or without a store, samples are dropped. */
int lrec_pulse(logger_t *lg, cs_real fx);

/* Write the waiting pulse samples as a frame; lg->rec.pulse_n follows. */
void lrec_pulse_flush(logger_t *lg);

/* Frame k of a part (LREC_HEAD or LREC_SUMMARY) of lg->rec's fields. */
void lrec_frame(logger_t *lg, int part, uint32_t k);

/* The seal; lg->rec.stored = 1 when the whole record went to the store. */
void lrec_seal(logger_t *lg);

/* Erase unit k of the next event's slot. */
void lrec_erase(logger_t *lg, uint32_t k);

/* r->asi_class from r->asi. */
void lrec_class(logger_report_t *r);

#endif
