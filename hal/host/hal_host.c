/* hal_host.c - host port of hal/hal.h (see hal_host.h). */
#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <math.h>
#include <string.h>
#include <time.h>
#include "hal_host.h"

static struct {
    const hal_host_feed_t *feed;
    int ended;
    hal_host_opts_t opt;
    size_t pos;
    struct timespec start;
    double start_s;                 /* the pacing clock at open */
    hal_host_pacing_t pacing;
    hal_faults_t faults;
    size_t fed;                     /* feed samples taken (the next one's tick) */
    int copies;                     /* hand-outs left of the current sample */
    double cur[3];                  /* the current sample, faults applied */
    uint32_t cur_flags;
    size_t cur_index;               /* its index in the feed (the tick, before wrapping) */
    int cur_first;                  /* the next hand-out is its first */
    double ahead[3];                /* the feed's next sample (jitter) */
    uint32_t ahead_flags;
    int have_ahead;
    size_t cut_fault;               /* feed index of an injected power cut */
    size_t out_n, out_dropped;
    char out[HAL_HOST_OUT + 1];
    uint8_t store[HAL_HOST_STORE];
    size_t contact_at;              /* sample flagged HAL_SAMPLE_CONTACT; SIZE_MAX: no switch */
    size_t ops;                     /* store operations attempted */
    int off;                        /* the power has failed */
    size_t cut_at, cut_op, cut_torn;   /* SIZE_MAX: no cut planned */
} H;

static double seconds_since(const struct timespec *t0)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)(now.tv_sec - t0->tv_sec) + 1e-9 * (double)(now.tv_nsec - t0->tv_nsec);
}

static double pace_clock(void)
{
    return H.opt.clock_s ? H.opt.clock_s(H.opt.clock_ctx) : seconds_since(&H.start);
}

static void pace_sleep(double s)
{
    if (H.opt.sleep_s) {
        H.opt.sleep_s(H.opt.clock_ctx, s);
        return;
    }
    struct timespec ts = {(time_t)s, (long)((s - (double)(time_t)s) * 1e9)};
    nanosleep(&ts, NULL);
}

static int arrays_next(void *ctx, double accel_g[3], uint32_t *flags)
{
    hal_host_arrays_t *a = ctx;
    if (a->pos >= a->n) return 0;
    for (int k = 0; k < 3; k++) accel_g[k] = a->accel_g[k] ? a->accel_g[k][a->pos] : 0.0;
    *flags = a->flags ? a->flags[a->pos] : HAL_SAMPLE_OK;
    a->pos++;
    return 1;
}

void hal_host_feed_arrays(hal_host_feed_t *feed, hal_host_arrays_t *a)
{
    a->pos = 0;
    feed->rate_hz = a->rate_hz;
    feed->axes = a->accel_g[1] && a->accel_g[2] ? 3 : 1;
    feed->next = arrays_next;
    feed->ctx = a;
    feed->t0_s = a->t0_s;
    feed->contact = a->contact;
}

/* The first sample at or after t = 0 (to a millionth of a sample: sample
 * 0 when t = 0 falls in the interval before it), or SIZE_MAX when the feed
 * has no contact or starts an interval or more after it. */
static size_t contact_sample(const hal_host_feed_t *f)
{
    if (!f->contact) return SIZE_MAX;
    double c = ceil(-f->t0_s * f->rate_hz - 1e-6);
    return c >= 0 && c < 9e15 ? (size_t)c : SIZE_MAX;
}

static int open_feed(const hal_host_feed_t *feed, const hal_host_opts_t *o, int keep_store)
{
    if (!feed || !feed->next || !(feed->rate_hz > 0) || (feed->axes != 1 && feed->axes != 3)) return -1;
    H.feed = feed;
    H.ended = 0;
    H.contact_at = contact_sample(feed);
    memset(&H.opt, 0, sizeof H.opt);
    if (o) H.opt = *o;
    if (!(H.opt.range_g > 0)) H.opt.range_g = HAL_HOST_RANGE_G;
    H.pos = 0;
    H.out_n = H.out_dropped = 0;
    H.out[0] = 0;
    if (!keep_store) memset(H.store, 0xFF, sizeof H.store);
    H.ops = 0;
    H.off = 0;
    H.cut_at = H.cut_op = SIZE_MAX;
    hal_faults_setup(&H.faults, H.opt.faults, H.opt.faults ? H.opt.n_faults : 0, feed->t0_s, feed->rate_hz,
                     H.opt.range_g);
    H.cut_fault = hal_faults_cut(&H.faults);
    H.fed = 0;
    H.copies = 0;
    H.have_ahead = 0;
    memset(&H.pacing, 0, sizeof H.pacing);
    clock_gettime(CLOCK_MONOTONIC, &H.start);
    H.start_s = pace_clock();
    return 0;
}

int hal_host_open(const hal_host_feed_t *feed, const hal_host_opts_t *o) { return open_feed(feed, o, 0); }

int hal_host_reopen(const hal_host_feed_t *feed, const hal_host_opts_t *o) { return open_feed(feed, o, 1); }

void hal_host_close(void)
{
    H.feed = NULL;
}

size_t hal_host_position(void) { return H.pos; }

double hal_host_range_g(void) { return H.faults.range_g; }

void hal_host_pacing(hal_host_pacing_t *p) { *p = H.pacing; }

const char *hal_host_console(size_t *dropped)
{
    if (dropped) *dropped = H.out_dropped;
    return H.out;
}

const uint8_t *hal_host_store(void) { return H.store; }

void hal_host_power_cut(size_t at)
{
    H.cut_at = at;
    if (H.pos >= at) H.off = 1;
}

void hal_host_power_cut_op(size_t op, size_t torn)
{
    H.cut_op = op;
    H.cut_torn = torn;
}

int hal_host_powered(void) { return !H.off; }

size_t hal_host_store_ops(void) { return H.ops; }

int hal_source(hal_source_t *src)
{
    if (!H.feed) return -1;
    src->rate_hz = (cs_real)H.feed->rate_hz;
    src->axes = (uint8_t)H.feed->axes;
    src->v0_ms = (cs_real)H.opt.v0_ms;
    src->range_g = (cs_real)H.faults.range_g;
    src->contact = H.contact_at != SIZE_MAX;
    return 0;
}

/* The feed's next sample into a[], *flags; 0 at its end. */
static int feed_next(double a[3], uint32_t *flags)
{
    a[0] = a[1] = a[2] = 0;
    *flags = HAL_SAMPLE_OK;
    return H.feed->next(H.feed->ctx, a, flags);
}

/* Take the next sample from the feed, faults applied: 0 at the end (or at
 * an injected power cut). */
static int take(void)
{
    if (H.fed >= H.cut_fault) {
        H.off = 1;
        return 0;
    }
    if (H.have_ahead) {
        memcpy(H.cur, H.ahead, sizeof H.cur);
        H.cur_flags = H.ahead_flags;
        H.have_ahead = 0;
    } else if (!feed_next(H.cur, &H.cur_flags)) {
        return 0;
    }
    const double *next = NULL;
    if (hal_faults_lookahead(&H.faults) && (H.have_ahead = feed_next(H.ahead, &H.ahead_flags)))
        next = H.ahead;
    size_t i = H.fed++;
    hal_faults_apply(&H.faults, i, H.cur, next, &H.cur_flags);
    H.copies = hal_faults_copies(&H.faults, i);
    H.cur_index = i;
    H.cur_first = 1;
    return 1;
}

/* Realtime: wait until the sample is due (less the slack) on the clock. */
static void pace(void)
{
    double due = (double)H.pos / H.feed->rate_hz, ahead = due - (pace_clock() - H.start_s);
    if (ahead > HAL_HOST_SLACK_S) {
        pace_sleep(ahead);
        H.pacing.sleeps++;
        H.pacing.slept_s += ahead;
        ahead = due - (pace_clock() - H.start_s);
    }
    if (ahead > H.pacing.ahead_max_s) H.pacing.ahead_max_s = ahead;
    if (-ahead > H.pacing.late_max_s) H.pacing.late_max_s = -ahead;
    H.pacing.samples++;
}

int hal_sample_read(hal_sample_t *s)
{
    if (H.pos >= H.cut_at) H.off = 1;
    if (!H.feed || H.ended || H.off) return 0;
    while (H.copies == 0) {
        if (!take()) {
            if (!H.off) H.ended = 1;
            return 0;
        }
    }
    if (H.opt.realtime) pace();
    H.copies--;
    for (int k = 0; k < 3; k++) s->accel_g[k] = (cs_real)H.cur[k];
    s->flags = H.cur_flags | (H.cur_first && H.cur_index == H.contact_at ? HAL_SAMPLE_CONTACT : 0);
    s->tick = (uint32_t)H.cur_index;
    H.cur_first = 0;
    H.pos++;
    return 1;
}

uint32_t hal_clock_us(void)
{
    return (uint32_t)(unsigned long long)(seconds_since(&H.start) * 1e6);
}

void hal_out_write(const char *text, size_t n)
{
    if (H.off) return;
    size_t room = HAL_HOST_OUT - H.out_n;
    size_t k = n < room ? n : room;
    memcpy(H.out + H.out_n, text, k);
    H.out_n += k;
    H.out[H.out_n] = 0;
    H.out_dropped += n - k;
}

uint32_t hal_store_size(void) { return HAL_HOST_STORE; }

uint32_t hal_store_erase_size(void) { return HAL_HOST_ERASE; }

static int in_store(uint32_t offset, size_t n) { return offset <= HAL_HOST_STORE && n <= HAL_HOST_STORE - offset; }

/* One store operation: 0 to go ahead, -1 when the power is (or goes) off;
 * *part = the bytes that land when this is the operation the power fails in. */
static int op_begin(size_t n, size_t *part)
{
    *part = n;
    if (H.off) return -1;
    if (H.ops++ == H.cut_op) {
        H.off = 1;
        *part = H.cut_torn < n ? H.cut_torn : n;
    }
    return 0;
}

int hal_store_erase(uint32_t offset)
{
    size_t part;
    if (offset % HAL_HOST_ERASE || !in_store(offset, HAL_HOST_ERASE) || op_begin(HAL_HOST_ERASE, &part)) return -1;
    memset(H.store + offset, 0xFF, part);
    return H.off ? -1 : 0;
}

int hal_store_write(uint32_t offset, const void *data, size_t n)
{
    size_t part;
    if (offset % 16u || n % 16u || !in_store(offset, n)) return -1;
    for (size_t i = 0; i < n; i++)
        if (H.store[offset + i] != 0xFF) return -1;   /* flash: each byte once between erases */
    if (op_begin(n, &part)) return -1;
    memcpy(H.store + offset, data, part);
    return H.off ? -1 : 0;
}

int hal_store_read(uint32_t offset, void *data, size_t n)
{
    if (!in_store(offset, n)) return -1;
    memcpy(data, H.store + offset, n);
    return 0;
}
