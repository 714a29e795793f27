/* hal_host.h - the host port of hal/hal.h: replays recorded samples.
 *
 * hal_host_open() binds a feed, the source of the samples: a callback that
 * yields one sample per call (a file read as it goes, a generator), or
 * arrays in memory through hal_host_feed_arrays(). hal_sample_read() then
 * hands out one sample per call, as fast as the caller asks, or paced at the
 * feed's rate on the monotonic clock when realtime is set (a bench
 * demonstration of the logger's real-time behaviour). The event store is RAM
 * with the flash semantics of hal.h (HAL_HOST_STORE bytes in HAL_HOST_ERASE
 * units, erased to 0xFF at open unless kept): a write that is not 16-byte
 * aligned or falls on bytes not erased is refused, so a core that breaks
 * the contract fails its tests. The output sink collects the core's text in
 * a buffer that the host tool prints or tests inspect.
 *
 * Power cuts: hal_host_power_cut() fails the power before a given sample
 * (tick), hal_host_power_cut_op() in the middle of a given store operation
 * (a torn write or erase). From then on the store keeps its bytes and
 * refuses every operation, hal_sample_read() returns 0 and the console
 * takes no text: the logger has stopped, and what it left in the store is
 * what a restart finds (hal_host_reopen).
 *
 * Tick counter (hal.h): a sample's tick is its index in the feed, the
 * converter's sampling period; the injected faults (hal_fault.h: lost,
 * repeated, missing samples, a stuck or clipped sensor, offsets, spikes,
 * bit flips, jitter, a power cut) are applied between the feed and the core.
 *
 * Pacing (realtime): sample i is handed out no earlier than i / rate after
 * open, less a millisecond of slack (the port sleeps only when it is more
 * than that ahead: a sleep's own latency is longer than a 10 kHz tick). The
 * clock and the sleep are the port's (CLOCK_MONOTONIC, nanosleep) unless
 * the options give others (a test's simulated clock); hal_host_pacing()
 * reports the schedule kept.
 *
 * This port knows nothing of file formats: host_sim/ builds the feed.
 * A host process has one HAL, as a logger has one board: the port's state is
 * file-scope in hal_host.c (the firmware core above it keeps none).
 */
#ifndef HAL_HOST_H
#define HAL_HOST_H

#include <stddef.h>
#include <stdint.h>
#include "hal.h"
#include "hal_fault.h"

#define HAL_HOST_STORE (64u * 1024u)  /* bytes of event store */
#define HAL_HOST_ERASE 1024u          /* its erase unit (the bench board's) */
#define HAL_HOST_OUT   (16u * 1024u)  /* bytes of console kept */
#define HAL_HOST_RANGE_G 2000.0       /* a typical crash accelerometer's full scale */

/* The samples to replay. next() fills accel_g[0..axes) in g (J211 signs) and
 * *flags (HAL_SAMPLE_*) for the next sample and returns 1, or returns 0 when
 * the feed has ended. With contact set, the port is a logger with a contact
 * switch that closes at t = 0 of the feed's time axis (first contact in
 * every NHTSA, ISO-MME and crashsim CSV record): it flags the first sample
 * at or after t = 0 with HAL_SAMPLE_CONTACT. A feed whose first sample lies
 * a whole interval or more after t = 0 (contact before the record) has no
 * contact input. */
typedef struct {
    double rate_hz;          /* fixed sampling rate, > 0 */
    int axes;                /* 1 (x) or 3 (x, y, z) */
    int (*next)(void *ctx, double accel_g[3], uint32_t *flags);
    void *ctx;
    double t0_s;             /* time of the first sample */
    int contact;             /* 1: t = 0 is first contact (drive the contact input) */
} hal_host_feed_t;

/* Samples in memory: n per axis (y and z NULL for one axis), and optional
 * HAL_SAMPLE_* flags per sample (fault injection). */
typedef struct {
    size_t n;
    double rate_hz;
    const double *accel_g[3];
    const uint32_t *flags;
    size_t pos;              /* the cursor; hal_host_feed_arrays sets it to 0 */
    double t0_s;             /* time of the first sample ... */
    int contact;             /* ... and whether t = 0 is first contact (the feed's) */
} hal_host_arrays_t;

/* Make *feed read the arrays *a (kept by the caller while the feed is used). */
void hal_host_feed_arrays(hal_host_feed_t *feed, hal_host_arrays_t *a);

typedef struct {
    double v0_ms;            /* impact speed handed to the core; 0 = unknown */
    double range_g;          /* channel full scale; 0 = HAL_HOST_RANGE_G */
    int realtime;            /* pace samples at the feed's rate */
    const hal_host_fault_t *faults;   /* faults to inject (hal_fault.h), n_faults of them */
    int n_faults;
    double (*clock_s)(void *ctx);          /* pacing clock, s (NULL: CLOCK_MONOTONIC) */
    void (*sleep_s)(void *ctx, double s);  /* pacing sleep (NULL: nanosleep) */
    void *clock_ctx;
} hal_host_opts_t;

#define HAL_HOST_SLACK_S 1e-3    /* pacing: sleep only when this far ahead */

/* The schedule realtime pacing kept since open: samples handed out, sleeps
 * taken and their total, and the latest a sample came after its due time
 * i / rate (s; what the port could not keep up with). */
typedef struct {
    size_t samples, sleeps;
    double slept_s, late_max_s, ahead_max_s;
} hal_host_pacing_t;
void hal_host_pacing(hal_host_pacing_t *p);

/* Bind the feed (kept by the caller until hal_host_close); power on, erase
 * the store and the console. Returns 0, or -1 when the feed has no
 * callback, no positive rate, or neither 1 nor 3 axes. */
int hal_host_open(const hal_host_feed_t *feed, const hal_host_opts_t *o);

/* As hal_host_open, but the store keeps its bytes: the power returns after
 * a cut (or a restart), with a new feed. */
int hal_host_reopen(const hal_host_feed_t *feed, const hal_host_opts_t *o);
void hal_host_close(void);

/* Samples handed out so far. */
size_t hal_host_position(void);

/* The stated full scale after the faults (clip sets it), g. */
double hal_host_range_g(void);

/* What the core wrote through hal_out_write (NUL-terminated; the oldest text
 * is kept, and *dropped counts bytes that did not fit). */
const char *hal_host_console(size_t *dropped);

/* The event store's bytes (HAL_HOST_STORE of them). */
const uint8_t *hal_host_store(void);

/* The power fails before sample at (0-based: ticks 0..at-1 ran). */
void hal_host_power_cut(size_t at);

/* The power fails during store operation op (0-based count of
 * hal_store_write and hal_store_erase calls since open), after its first
 * `torn` bytes were programmed (a write) or erased (an erase). */
void hal_host_power_cut_op(size_t op, size_t torn);

/* 1 while the power is on. */
int hal_host_powered(void);

/* Store operations (writes and erases) attempted since open. */
size_t hal_host_store_ops(void);

#endif
