/* tape.h - the bench recording format the emulated logger reads.
 *
 * A "tape" is what the logger's front end would deliver, prepared on the host
 * by build/target/mktape (tests/target/mktape.c) from any recording crashsim
 * reads, through the same host HAL that `crashsim-f32 replay` uses, so the
 * emulated core sees exactly the float samples and configuration the host
 * float build sees. Little-endian, 4-byte fields unless noted:
 *
 *   header  (TAPE_HEADER_BYTES) magic "CSTAPE03", u32 n_samples,
 *           f32 rate_hz, u32 axes, f32 v0_ms, f32 range_g,
 *           f64 t0_s (time of sample 0 in the recording), u32 options
 *           (TAPE_MODEL: a model block follows; TAPE_CONTACT: the board's
 *           contact switch is wired), f64 mass_kg (0 = unknown),
 *           char[128] source name (NUL-padded)
 *   model   (TAPE_MODEL_BYTES, only when has_model) the vehicle model for
 *           the prediction, lpm_model_t field by field (tape_put_model)
 *   samples n_samples x { f32 ax, f32 ay, f32 az, u32 flags, u32 tick }:
 *           flags are HAL_SAMPLE_*, the contact switch's closing included
 *           (the level of its pin as the converter's interrupt latched it);
 *           tick is the converter's sample counter (hal.h), so a tape made
 *           with lost or repeated samples shows them as the board would
 *
 * The model on a product logger sits in its configuration flash page; the
 * bench board loads it from the tape into RAM before the run starts.
 */
#ifndef TAPE_H
#define TAPE_H

#include <stdint.h>
#include "lpm.h"

#define TAPE_MAGIC "CSTAPE03"
enum { TAPE_MODEL = 1u << 0, TAPE_CONTACT = 1u << 1 };   /* header options */
#define TAPE_NAME_BYTES 128u
#define TAPE_HEADER_BYTES (48u + TAPE_NAME_BYTES)
#define TAPE_SAMPLE_BYTES 20u
#define TAPE_ELEM_BYTES (4u + 4u + 32u + 32u + 4u + 4u)
#define TAPE_MODEL_BYTES (4u + 4u * LPM_MAX_MASS + TAPE_ELEM_BYTES * LPM_MAX_ELEM)

/* Serialise / read back a float model (the tape's model block). The reader
 * returns -1 when the counts exceed LPM_MAX_MASS / LPM_MAX_ELEM. */
void tape_put_model(uint8_t out[TAPE_MODEL_BYTES], const lpm_model_t *m);
int tape_get_model(const uint8_t in[TAPE_MODEL_BYTES], lpm_model_t *m);

void tape_put_u32(uint8_t *p, uint32_t v);
uint32_t tape_get_u32(const uint8_t *p);
void tape_put_f32(uint8_t *p, float v);
float tape_get_f32(const uint8_t *p);

#endif
