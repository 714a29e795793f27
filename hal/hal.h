/* hal.h - the one boundary between the firmware core and the world.
 *
 * The core (firmware/) calls only these functions; each port implements all
 * of them: hal/host/ (replays a recording, as fast as possible or paced in
 * real time) and hal/cortexm/ (the Cortex-M4F data logger, run under QEMU).
 * Nothing target-specific lives above this header. How to write a port:
 * hal/README.md.
 *
 * ---- The contract ----------------------------------------------------------
 *
 * Initialisation, in this order:
 *   1. The port brings up its board (clocks, FPU, timers, converter, store)
 *      before the application runs: startup code on a target, the port's
 *      open call on the host (hal_host_open). The core never initialises
 *      hardware.
 *   2. The application calls hal_source() and configures the core from it
 *      (logger_cfg_default, logger_init). logger_init reads the store (the
 *      newest record's identity in each slot) and erases one slot for the
 *      next event: the only time the core does several store operations in
 *      a row.
 *   3. The application calls logger_tick() in a loop. Each tick calls
 *      hal_sample_read() exactly once, first, then at most one store
 *      operation and one console write (see "within one tick").
 *
 * Context: every hal_* function is called from the application's thread
 * (the main loop), never from an interrupt, and never re-entered; the core
 * holds no lock and is not re-entrant. A port's interrupt handlers (the
 * converter's DMA, a sampling timer) may fill the buffer hal_sample_read
 * drains, but must not call into the core. hal_clock_us may also be called
 * by the application and benches at any time in thread context; the core
 * itself keeps time by counting samples.
 *
 * Within one tick (one sampling period, 1 / rate_hz; 100 us at 10 kHz) the
 * core spends at most its worst tick (<= 2,000 instructions on the M4F,
 * tests/bench/target.sh) and the port must finish everything else the tick
 * asks of it: return the sample from hal_sample_read (waiting for it is
 * allowed: that is the pacing), and accept the tick's store operation (one
 * 16-byte write, or one erase) and console write (at most 160 bytes)
 * without blocking on slow hardware (queue console text; an erase that
 * takes longer than the rest of the period is started here and finished in
 * the background, see the store).
 * A sample that is late is a fault the port reports (HAL_SAMPLE_MISSING),
 * not a reason to stall.
 *
 * Tick counter: every sample carries hal_sample_t.tick, the sampling period
 * it was taken in, counted by the converter's own clock from the first
 * sample the port delivers (tick 0), modulo 2^32. Consecutive samples
 * differ by 1. A sample the converter took but the port lost (a DMA
 * overrun, a dropped packet) is not delivered, and the next one's tick
 * jumps by more than 1: the core sees the gap, fills it and keeps its time
 * base (logger.h). A sample delivered twice carries the same tick twice: the
 * core drops the repeat. A port that knows the slot but has no value
 * delivers it with its tick and HAL_SAMPLE_MISSING. A port without a
 * hardware counter counts the samples it delivers (then it can show
 * repeats, not losses).
 *
 * Contact input: the contact switch a test logger has (a tape switch on the
 * bumper or the barrier face, closing at first contact: t = 0 of every
 * NHTSA and ISO-MME record). A port that has one says so (src.contact) and
 * flags the first sample taken after each closure with HAL_SAMPLE_CONTACT,
 * sampled with the channels (on a board: the switch's pin latched by an
 * edge interrupt and read with the converter's sample). The host port feeds
 * it from the record's time axis, the bench board from its tape. Without a
 * switch (src.contact = 0, the default of a port that has no such pin) the
 * core counts time, velocity and crush from the onset it detects itself.
 *
 * Event store: hal_store_size() bytes that keep their contents without
 * power, with the semantics of NOR flash, which is what a logger has:
 *   - Erase unit: hal_store_erase_size() bytes, a power of two from 16 that
 *     divides LOGGER_SLOT_BYTES (4096; firmware/logger.h). Erasing a unit
 *     sets every byte to 0xFF. The core erases the next event's slot unit by
 *     unit, first unit first, one unit per tick in the REPORT ticks after a
 *     record is sealed (and in logger_init), never during an event. A port
 *     whose erase takes longer than a tick starts it and returns; it must
 *     have finished before the core's first write into that unit, which
 *     comes no sooner than the next trigger.
 *   - Write granularity: the core writes 16-byte frames (EVREC_FRAME,
 *     firmware/evrec.h) at offsets that are multiples of 16, each byte once
 *     between erases, in increasing offsets within a slot. Any program unit
 *     that divides 16 bytes (byte, half-word, word, double-word, quad-word
 *     flash) takes them as they come; no read-modify-write is needed.
 *   - What survives a power cut: every write and erase that completed
 *     before it. A write cut part way may leave its 16 bytes in any state
 *     between erased and written, an erase cut part way its unit in any
 *     state. The event record is built for exactly this (logger.h, evrec.h):
 *     a slot read after a cut holds a valid record of every frame written
 *     before the cut, and says that it was cut.
 * The two ports here keep the store in RAM and emulate this geometry
 * (1 KB erase units); the host port refuses writes that break it (not
 * erased, not 16-aligned), so the tests catch a core that would.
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
    HAL_SAMPLE_OVERLOAD = 1u << 1, /* the channel reported saturation */
    HAL_SAMPLE_CONTACT  = 1u << 2  /* the contact switch closed: set on the first
                                    * sample taken with it closed, once per closure */
};

typedef struct {
    cs_real accel_g[3];  /* x, y, z in g, SAE J211 signs (frontal decel < 0) */
    uint32_t flags;      /* HAL_SAMPLE_* as reported by the channel */
    uint32_t tick;       /* sampling period of this sample (the tick counter above) */
} hal_sample_t;

typedef struct {
    cs_real rate_hz;     /* fixed sampling rate */
    uint8_t axes;        /* 1 (x only) or 3 (x, y, z) */
    cs_real v0_ms;       /* configured impact speed, m/s; 0 = unknown */
    cs_real range_g;     /* channel full scale, g; |a| above it is a fault */
    uint8_t contact;     /* 1: the source has a contact switch (HAL_SAMPLE_CONTACT) */
} hal_source_t;

/* Describe the source (application, before logger_init). Returns 0, or < 0
 * when there is none. */
int hal_source(hal_source_t *src);

/* Wait for the next tick's sample (paced at rate_hz where the port paces).
 * Returns 1 with a sample, 0 when the source has ended (and stays ended). */
int hal_sample_read(hal_sample_t *s);

/* ---- Monotonic clock ------------------------------------------------------ */

/* Microseconds since start; wraps at 2^32. */
uint32_t hal_clock_us(void);

/* ---- Output sink ---------------------------------------------------------- */

/* Write n bytes of text to the operator's console / log (never blocks). */
void hal_out_write(const char *text, size_t n);

/* ---- Non-volatile event store -------------------------------------------- */

/* Bytes the store holds (a multiple of the erase unit). */
uint32_t hal_store_size(void);

/* The erase unit in bytes (see the store's semantics above). */
uint32_t hal_store_erase_size(void);

/* Erase the unit at offset (a multiple of the unit): every byte reads 0xFF.
 * Returns 0, or < 0 past the end or on failure. */
int hal_store_erase(uint32_t offset);

/* Program n bytes at offset (erased bytes; the core: n = 16, offset a
 * multiple of 16). Returns 0, or < 0 past the end or on failure. */
int hal_store_write(uint32_t offset, const void *data, size_t n);

/* Read n bytes from offset; returns 0, or < 0 past the end. */
int hal_store_read(uint32_t offset, void *data, size_t n);

#endif
