/* hal_cortexm.c - hal.h on the Cortex-M4F bench board (QEMU mps2-an386).
 *
 * Sample source: a tape (tape.h) read from the host by semihosting into a
 * staging buffer that stands for the ADC's DMA ring; refills happen inside
 * hal_sample_read, between ticks, like a DMA half-transfer. Contact input:
 * the contact switch's pin, latched by its edge interrupt and handed out
 * with the converter's sample and its tick counter (hal.h); on the bench board the tape carries it (its
 * header says whether the switch is wired, each sample's flags its
 * closing). The stated default, a board without the switch, is
 * src.contact = 0: the core counts from the onset it detects. Paced mode (the
 * bench image) waits for timer 1's sampling-rate interrupt before handing
 * out each sample, sleeping in WFI like the product; unpaced mode hands them
 * out at once (the comparison tests).
 * Work per tick: timer 0 is read when hal_sample_read returns a sample and
 * when the core asks for the next one; the difference is the core's whole
 * tick (filter, ASI, kinematics, logger, prediction, report output), in
 * timer counts (x40 = instructions under -icount shift=0).
 * Clock: timer 0 extended to 64 bits. Output: semihosting stdout.
 * Event store: the .evstore RAM region standing for the logger's flash
 * (16 KB, linker/cortexm4f.ld) with the geometry of hal.h: 1 KB erase units
 * (an erase fills the unit with 0xFF, a word at a time), 16-byte writes.
 * RAM takes them at once, so nothing runs in the background here.
 */
#include <string.h>
#include "hal.h"
#include "board.h"
#include "semihost.h"
#include "tape.h"
#include "bench_hal.h"

#define STAGE_SAMPLES 128   /* 2.5 KB staging ring */
_Static_assert(STAGE_SAMPLES * TAPE_SAMPLE_BYTES >= TAPE_MODEL_BYTES, "model block read through the ring");

extern uint8_t __evstore_start[], __evstore_size[];

static struct {
    int fd, out;
    hal_source_t src;
    uint32_t left;                 /* samples still on the tape */
    uint32_t pos, fill;            /* staging buffer read position / count */
    uint8_t stage[STAGE_SAMPLES * TAPE_SAMPLE_BYTES];
    int paced;
    volatile uint32_t tick_pending;
    uint32_t clk_last;             /* timer 0 value at the last clock read */
    uint64_t clk_ticks;
    uint32_t t_start;              /* timer 0 when the current tick began */
    uint32_t t_pause;              /* timer 0 at bench_pause */
    int in_tick;
    bench_stats_t st;
} hal;

#define rd32 tape_get_u32
#define rdf tape_get_f32

static int read_all(void *buf, size_t n) { return sh_read(hal.fd, buf, n) == (int)n ? 0 : -1; }

void Timer1_Handler(void)
{
    TIMER1->intstatus = 1;        /* write 1 clears */
    hal.tick_pending++;
}

int bench_open(const char *path, int paced, bench_config_t *cfg)
{
    uint8_t h[TAPE_HEADER_BYTES];
    memset(&hal.st, 0, sizeof hal.st);
    hal.out = sh_stderr();   /* stdout carries only the report */
    hal.fd = sh_open(path, SH_RDONLY_BIN);
    if (hal.fd < 0) return -1;
    if (read_all(h, sizeof h) || memcmp(h, TAPE_MAGIC, 8)) return -2;
    hal.left = rd32(h + 8);
    hal.src.rate_hz = rdf(h + 12);
    hal.src.axes = (uint8_t)rd32(h + 16);
    hal.src.v0_ms = rdf(h + 20);
    hal.src.range_g = rdf(h + 24);
    memcpy(&cfg->t0_s, h + 28, 8);
    uint32_t opts = rd32(h + 36);
    cfg->has_model = (opts & TAPE_MODEL) != 0;
    hal.src.contact = (opts & TAPE_CONTACT) != 0;   /* no switch wired: the core's own onset */
    memcpy(&cfg->mass_kg, h + 40, 8);
    memcpy(cfg->source, h + 48, sizeof cfg->source);
    cfg->source[sizeof cfg->source - 1] = '\0';
    if (cfg->has_model) {
        /* the staging ring is free before the run: read the model through it */
        if (read_all(hal.stage, TAPE_MODEL_BYTES) || tape_get_model(hal.stage, &cfg->model)) return -3;
    }
    hal.pos = hal.fill = 0;
    hal.paced = paced;
    TIMER0->ctrl = 0;
    TIMER0->reload = 0xFFFFFFFFu;
    TIMER0->value = 0xFFFFFFFFu;
    TIMER0->ctrl = TIMER_EN;
    hal.clk_last = TIMER0->value;
    if (paced) {
        TIMER1->ctrl = 0;
        TIMER1->reload = (uint32_t)((float)BOARD_CLOCK_HZ / hal.src.rate_hz + 0.5f) - 1u;
        TIMER1->value = TIMER1->reload;
        TIMER1->intstatus = 1;
        NVIC_ISER0 = 1u << TIMER1_IRQ;
        TIMER1->ctrl = TIMER_EN | TIMER_IRQEN;
    }
    return 0;
}

const bench_stats_t *bench_stats(void) { return &hal.st; }

int hal_source(hal_source_t *src)
{
    if (hal.fd <= 0) return -1;
    *src = hal.src;
    return 0;
}

static void tick_end(uint32_t now)
{
    uint32_t d = hal.t_start - now;   /* down-counter */
    hal.st.sum += d;
    hal.st.last = d;
    if (d > hal.st.worst) { hal.st.worst = d; hal.st.worst_index = hal.st.ticks; }
    hal.st.ticks++;
}

int hal_sample_read(hal_sample_t *s)
{
    uint32_t now = TIMER0->value;
    if (hal.in_tick) tick_end(now);
    hal.in_tick = 0;
    if (hal.pos == hal.fill) {
        uint32_t want = hal.left < STAGE_SAMPLES ? hal.left : STAGE_SAMPLES;
        if (want == 0) return 0;
        if (read_all(hal.stage, want * TAPE_SAMPLE_BYTES)) {
            hal.st.truncated = 1;   /* the tape ended before its header said */
            hal.left = 0;
            return 0;
        }
        hal.left -= want;
        hal.pos = 0;
        hal.fill = want;
    }
    if (hal.paced) {
        while (hal.tick_pending == 0) __asm__ volatile("wfi");
        __asm__ volatile("cpsid i" ::: "memory");
        if (hal.tick_pending > 1) hal.st.overruns++;
        hal.tick_pending = 0;
        __asm__ volatile("cpsie i" ::: "memory");
    }
    const uint8_t *p = hal.stage + hal.pos++ * TAPE_SAMPLE_BYTES;
    for (int i = 0; i < 3; i++) s->accel_g[i] = rdf(p + 4 * i);
    s->flags = rd32(p + 12);
    s->tick = rd32(p + 16);
    hal.in_tick = 1;
    hal.t_start = TIMER0->value;
    return 1;
}

void bench_pause(void)
{
    hal.t_pause = TIMER0->value;
}

void bench_resume(void)
{
    /* the tick's start moves by the pause (down-counter) */
    if (hal.in_tick) hal.t_start -= hal.t_pause - TIMER0->value;
}

void bench_tick_close(void)
{
    if (hal.in_tick) tick_end(TIMER0->value);
    hal.in_tick = 0;
}

uint32_t hal_clock_us(void)
{
    uint32_t now = TIMER0->value;
    hal.clk_ticks += hal.clk_last - now;
    hal.clk_last = now;
    return (uint32_t)(hal.clk_ticks / (BOARD_CLOCK_HZ / 1000000u));
}

void hal_out_write(const char *text, size_t n)
{
    if (n) sh_write(hal.out, text, n);   /* the logger's console: host stderr */
}

#define STORE_ERASE 1024u

uint32_t hal_store_size(void) { return (uint32_t)(uintptr_t)__evstore_size; }

uint32_t hal_store_erase_size(void) { return STORE_ERASE; }

int hal_store_erase(uint32_t offset)
{
    if (offset % STORE_ERASE || offset > hal_store_size() || STORE_ERASE > hal_store_size() - offset) return -1;
    uint32_t *p = (uint32_t *)(void *)(__evstore_start + offset);
    for (uint32_t i = 0; i < STORE_ERASE / 4u; i += 4) p[i] = p[i + 1] = p[i + 2] = p[i + 3] = 0xFFFFFFFFu;
    return 0;
}

int hal_store_write(uint32_t offset, const void *data, size_t n)
{
    if (offset > hal_store_size() || n > hal_store_size() - offset) return -1;
    if (n == 16 && !(((uintptr_t)data | offset) & 3u)) {   /* the core's frames: four words */
        const uint32_t *s = data;
        uint32_t *d = (uint32_t *)(void *)(__evstore_start + offset);
        d[0] = s[0]; d[1] = s[1]; d[2] = s[2]; d[3] = s[3];
        return 0;
    }
    memcpy(__evstore_start + offset, data, n);
    return 0;
}

int hal_store_read(uint32_t offset, void *data, size_t n)
{
    if (offset > hal_store_size() || n > hal_store_size() - offset) return -1;
    memcpy(data, __evstore_start + offset, n);
    return 0;
}
