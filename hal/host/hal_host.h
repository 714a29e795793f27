/* hal_host.h - the host port of hal/hal.h: replays a recording.
 *
 * hal_host_open() binds a record_t; hal_sample_read() then hands out one
 * sample per call, as fast as the caller asks, or paced at the record's rate
 * on the monotonic clock when realtime is set (a bench demonstration of the
 * logger's real-time behaviour). The event store is RAM (HAL_HOST_STORE
 * bytes, erased to 0xFF like flash at open); the output sink collects the
 * core's text in a buffer that the host tool prints or tests inspect.
 *
 * A host process has one HAL, as a logger has one board: the port's state is
 * file-scope in hal_host.c (the firmware core above it keeps none).
 */
#ifndef HAL_HOST_H
#define HAL_HOST_H

#include <stddef.h>
#include <stdint.h>
#include "hal.h"
#include "record.h"

#define HAL_HOST_STORE (64u * 1024u)  /* bytes of event store */
#define HAL_HOST_OUT   (16u * 1024u)  /* bytes of console kept */

typedef struct {
    double v0_ms;            /* impact speed handed to the core; 0 = unknown */
    double range_g;          /* channel full scale; 0 = HAL_HOST_RANGE_G */
    int realtime;            /* pace samples at the record's rate */
    const uint32_t *flags;   /* optional HAL_SAMPLE_* per sample (fault injection) */
} hal_host_opts_t;

#define HAL_HOST_RANGE_G 2000.0  /* a typical crash accelerometer's full scale */

/* Bind record r (kept by the caller until hal_host_close). Returns 0, or -1
 * when r has no samples or no positive interval. */
int hal_host_open(const record_t *r, const hal_host_opts_t *o);
void hal_host_close(void);

/* Samples handed out so far. */
size_t hal_host_position(void);

/* What the core wrote through hal_out_write (NUL-terminated; the oldest text
 * is kept, and *dropped counts bytes that did not fit). */
const char *hal_host_console(size_t *dropped);

/* The event store's bytes (HAL_HOST_STORE of them). */
const uint8_t *hal_host_store(void);

#endif
