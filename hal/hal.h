/* hal.h - the one boundary between the firmware core and the world.
 *
 * The core (firmware/) calls only these functions; each port implements all of
 * them: hal/host/ (replays a recording, as fast as possible or paced in real
 * time) and hal/cortexm/ (the Cortex-M4F data logger, run under QEMU).
 * Nothing target-specific lives above this header.
 */
#ifndef HAL_H
#define HAL_H

#include <stddef.h>
#include <stdint.h>
#include "cs_real.h"

/* ---- Sample source: fixed rate, 1 axis (x) or 3 (x, y, z) ---------------- */

enum {
    HAL_SAMPLE_OK       = 0,
    HAL_SAMPLE_MISSING  = 1u << 0, /* no value arrived for this tick */
    HAL_SAMPLE_OVERLOAD = 1u << 1  /* the channel reported saturation */
};

typedef struct {
    cs_real accel_g[3];  /* x, y, z in g, SAE J211 signs (frontal decel < 0) */
    uint32_t flags;      /* HAL_SAMPLE_* as reported by the channel */
} hal_sample_t;

typedef struct {
    cs_real rate_hz;     /* fixed sampling rate */
    uint8_t axes;        /* 1 (x only) or 3 (x, y, z) */
    cs_real v0_ms;       /* configured impact speed, m/s; 0 = unknown */
    cs_real range_g;     /* channel full scale, g; |a| above it is a fault */
} hal_source_t;

/* Describe the source. Returns 0, or < 0 when there is none. */
int hal_source(hal_source_t *src);

/* Wait for the next tick's sample (paced at rate_hz where the port paces).
 * Returns 1 with a sample, 0 when the source has ended. */
int hal_sample_read(hal_sample_t *s);

/* ---- Monotonic clock ------------------------------------------------------ */

/* Microseconds since start; wraps at 2^32. */
uint32_t hal_clock_us(void);

/* ---- Output sink ---------------------------------------------------------- */

/* Write n bytes of text to the operator's console / log. */
void hal_out_write(const char *text, size_t n);

/* ---- Non-volatile event store -------------------------------------------- */

/* Bytes the store holds. */
uint32_t hal_store_size(void);

/* Write n bytes at offset; returns 0, or < 0 past the end or on failure. */
int hal_store_write(uint32_t offset, const void *data, size_t n);

/* Read n bytes from offset; returns 0, or < 0 past the end. */
int hal_store_read(uint32_t offset, void *data, size_t n);

#endif
