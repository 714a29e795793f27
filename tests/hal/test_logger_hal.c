/* test_logger_hal - the host HAL the logger replays through (hal/host):
 * samples handed out in order with their flags, end of source, the store
 * (erased to 0xFF, bounds, flash semantics: one write per byte between
 * erases, 16-byte grid, 1 KB erase units), a power cut (a torn write, then
 * nothing: no store operation, sample or text), the console buffer, and
 * real-time pacing (the replay of a 50 ms record cannot finish before 45 ms
 * of wall time). */
#define _POSIX_C_SOURCE 200809L
#include <string.h>
#include <time.h>
#include "check.h"
#include "host/hal_host.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double x[500], y[500], z[500];

/* Before any open there is no source. */
static void no_source_before_open(void)
{
    hal_source_t none;
    CHECK(hal_source(&none) < 0, "no source before open");
}

/* Three axes x = -i, y = 2i, z = i/2 at 10 kHz, an overload on sample 7 and
 * t = 0 on sample 123: the source describes them, the samples come out in
 * order with their flags (the contact on sample 123 only), then the source
 * stays ended. */
static void samples_come_in_order_with_their_flags(void)
{
    static uint32_t flags[500];
    static hal_host_arrays_t r = {500, 1e4, {x, y, z}, flags, 0, -0.0123, 1};   /* t = 0 at sample 123 */
    static hal_host_feed_t feed;
    for (int i = 0; i < 500; i++) { x[i] = -i; y[i] = 2 * i; z[i] = 0.5 * i; }
    flags[7] = HAL_SAMPLE_OVERLOAD;
    hal_host_feed_arrays(&feed, &r);
    hal_host_opts_t o = {.v0_ms = 15.0};
    CHECK(hal_host_open(&feed, &o) == 0, "open");
    hal_source_t src;
    CHECK(hal_source(&src) == 0, "source");
    CHECK_NEAR(src.rate_hz, 10000, 1e-3, "rate from the interval");
    CHECK(src.axes == 3, "three axes");
    CHECK_NEAR(src.v0_ms, 15.0, 0, "v0 handed over");
    CHECK_NEAR(src.range_g, HAL_HOST_RANGE_G, 0, "default full scale");
    CHECK(src.contact == 1, "a contact input (t = 0 on the feed's axis)");
    hal_sample_t s;
    int ok = 1, n = 0;
    while (hal_sample_read(&s)) {
        if (s.accel_g[0] != (cs_real)-n || s.accel_g[1] != (cs_real)(2 * n) || s.accel_g[2] != (cs_real)(0.5 * n))
            ok = 0;
        if (s.flags != (n == 7 ? HAL_SAMPLE_OVERLOAD : n == 123 ? HAL_SAMPLE_CONTACT : HAL_SAMPLE_OK)) ok = 0;
        n++;
    }
    CHECK(ok && n == 500, "500 samples in order with their flags, the contact on sample 123 (t = 0) only (%d)", n);
    CHECK(hal_sample_read(&s) == 0, "the source stays ended");
    CHECK(hal_host_position() == 500, "position");
}

/* The console keeps the text written, and counts what overflows its HAL_HOST_OUT bytes. */
static void console_keeps_text_and_counts_overflow(void)
{
    hal_out_write("abc", 3);
    hal_out_write("de\n", 3);
    size_t dropped;
    CHECK(strcmp(hal_host_console(&dropped), "abcde\n") == 0 && dropped == 0, "console keeps the text");
    static char big[HAL_HOST_OUT];
    memset(big, 'x', sizeof big);
    hal_out_write(big, sizeof big);
    hal_host_console(&dropped);
    CHECK(dropped == 6, "console overflow counted: %zu", dropped);
}

static const uint8_t b[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};

/* The store has the flash semantics of hal.h: erased to 0xFF, one write per
 * byte between erases, 16-byte grid, 1 KB erase units, bounds; operations counted. */
static void store_has_flash_semantics(void)
{
    uint8_t c[16];
    CHECK(hal_store_size() == HAL_HOST_STORE && hal_store_erase_size() == HAL_HOST_ERASE, "store size, erase unit");
    CHECK(hal_host_store()[0] == 0xFF && hal_host_store()[HAL_HOST_STORE - 1] == 0xFF, "store erased to 0xFF");
    CHECK(hal_store_write(96, b, 16) == 0 && hal_store_read(96, c, 16) == 0 && !memcmp(b, c, 16), "store round trip");
    CHECK(hal_store_write(96, b, 16) < 0, "a second write before an erase refused (flash)");
    CHECK(hal_store_write(200, b, 16) < 0 && hal_store_write(208, b, 8) < 0, "writes off the 16-byte grid refused");
    CHECK(hal_store_write(HAL_HOST_STORE - 8, b, 16) < 0, "write past the end refused");
    CHECK(hal_store_read(HAL_HOST_STORE + 1, c, 1) < 0, "read past the end refused");
    CHECK(hal_store_write(HAL_HOST_STORE - 16, b, 16) == 0, "write up to the end");
    CHECK(hal_store_erase(100) < 0 && hal_store_erase(HAL_HOST_STORE) < 0,
          "erase off a unit boundary or past the end refused");
    CHECK(hal_store_erase(0) == 0 && hal_host_store()[96] == 0xFF && hal_store_write(96, b, 16) == 0,
          "erase: the unit reads 0xFF and takes a write again");
    CHECK(hal_store_write(1024, b, 16) == 0, "a write in the second unit");
    size_t ops = hal_host_store_ops();
    CHECK(ops == 5, "operations counted: %zu (4 writes, 1 erase; refusals not)", ops);
}

/* A power cut: the write it falls on tears after 5 bytes, then nothing: no
 * store operation, no sample, no console text. */
static void power_cut_tears_a_write_then_stops_everything(void)
{
    size_t ops = hal_host_store_ops();
    hal_host_power_cut_op(ops + 1, 5);   /* the second write from now tears after 5 bytes */
    CHECK(hal_store_write(112, b, 16) == 0 && hal_host_powered(), "the write before the cut completes");
    CHECK(hal_store_write(128, b, 16) < 0 && !hal_host_powered(), "the cut write fails, the power is off");
    CHECK(!memcmp(hal_host_store() + 128, b, 5) && hal_host_store()[128 + 5] == 0xFF && hal_host_store()[143] == 0xFF,
          "torn write: its first 5 bytes landed, the rest erased");
    CHECK(hal_store_write(144, b, 16) < 0 && hal_store_erase(1024) < 0 && hal_host_store()[144] == 0xFF &&
              hal_host_store()[1024] == 1,
          "after the cut the store refuses every operation (a write, an erase)");
    hal_sample_t s;
    CHECK(hal_sample_read(&s) == 0, "after the cut no sample");
    size_t before, after;   /* the console is full here: text it took would count as dropped */
    hal_host_console(&before);
    hal_out_write("x", 1);
    hal_host_console(&after);
    CHECK(after == before, "after the cut the console takes no text");
}

/* Real-time pacing: the replay of a 50 ms record at 10 kHz cannot finish
 * before 45 ms of wall time; the open erased the store, the close ends the samples. */
static void realtime_replay_takes_the_record_s_time(void)
{
    static hal_host_arrays_t one = {500, 1e4, {x, NULL, NULL}, NULL, 0, 0, 0};   /* 50 ms */
    static hal_host_feed_t feed;
    hal_host_opts_t rt = {.realtime = 1};
    hal_sample_t s;
    hal_host_feed_arrays(&feed, &one);
    CHECK(hal_host_open(&feed, &rt) == 0, "open realtime");
    double t0 = now();
    while (hal_sample_read(&s)) {}
    double took = now() - t0;
    CHECK(took >= 0.045, "realtime replay of 50 ms took %.4f s", took);
    CHECK(hal_host_store()[100] == 0xFF, "store erased again at open");
    hal_host_close();
    CHECK(hal_sample_read(&s) == 0, "closed: no samples");
}

int main(void)
{
    no_source_before_open();
    samples_come_in_order_with_their_flags();
    console_keeps_text_and_counts_overflow();
    store_has_flash_semantics();
    power_cut_tears_a_write_then_stops_everything();
    realtime_replay_takes_the_record_s_time();
    return check_done("test_logger_hal");
}
