/* hal_host.c - host port of hal/hal.h (see hal_host.h). */
#define _POSIX_C_SOURCE 200809L
#include <string.h>
#include <time.h>
#include "hal_host.h"

static struct {
    const record_t *rec;
    hal_host_opts_t opt;
    size_t pos;
    struct timespec start;
    size_t out_n, out_dropped;
    char out[HAL_HOST_OUT + 1];
    uint8_t store[HAL_HOST_STORE];
} H;

static double seconds_since(const struct timespec *t0)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)(now.tv_sec - t0->tv_sec) + 1e-9 * (double)(now.tv_nsec - t0->tv_nsec);
}

int hal_host_open(const record_t *r, const hal_host_opts_t *o)
{
    if (!r || r->n == 0 || !(r->dt_s > 0) || !r->ch[REC_AX]) return -1;
    H.rec = r;
    memset(&H.opt, 0, sizeof H.opt);
    if (o) H.opt = *o;
    if (!(H.opt.range_g > 0)) H.opt.range_g = HAL_HOST_RANGE_G;
    H.pos = 0;
    H.out_n = H.out_dropped = 0;
    H.out[0] = 0;
    memset(H.store, 0xFF, sizeof H.store);
    clock_gettime(CLOCK_MONOTONIC, &H.start);
    return 0;
}

void hal_host_close(void)
{
    H.rec = NULL;
}

size_t hal_host_position(void) { return H.pos; }

const char *hal_host_console(size_t *dropped)
{
    if (dropped) *dropped = H.out_dropped;
    return H.out;
}

const uint8_t *hal_host_store(void) { return H.store; }

int hal_source(hal_source_t *src)
{
    if (!H.rec) return -1;
    src->rate_hz = (cs_real)(1.0 / H.rec->dt_s);
    src->axes = (uint8_t)(H.rec->axes == 3 ? 3 : 1);
    src->v0_ms = (cs_real)H.opt.v0_ms;
    src->range_g = (cs_real)H.opt.range_g;
    return 0;
}

int hal_sample_read(hal_sample_t *s)
{
    if (!H.rec || H.pos >= H.rec->n) return 0;
    if (H.opt.realtime) {
        /* Sleep only when more than a millisecond ahead: nanosleep's own
         * latency is tens of microseconds, longer than a 10 kHz tick. */
        double due = (double)H.pos * H.rec->dt_s, ahead = due - seconds_since(&H.start);
        if (ahead > 1e-3) {
            struct timespec ts = {(time_t)ahead, (long)((ahead - (double)(time_t)ahead) * 1e9)};
            nanosleep(&ts, NULL);
        }
    }
    for (int a = 0; a < 3; a++) {
        const double *c = H.rec->ch[REC_AX + a];
        s->accel_g[a] = c ? (cs_real)c[H.pos] : (cs_real)0;
    }
    s->flags = H.opt.flags ? H.opt.flags[H.pos] : HAL_SAMPLE_OK;
    H.pos++;
    return 1;
}

uint32_t hal_clock_us(void)
{
    return (uint32_t)(unsigned long long)(seconds_since(&H.start) * 1e6);
}

void hal_out_write(const char *text, size_t n)
{
    size_t room = HAL_HOST_OUT - H.out_n;
    size_t k = n < room ? n : room;
    memcpy(H.out + H.out_n, text, k);
    H.out_n += k;
    H.out[H.out_n] = 0;
    H.out_dropped += n - k;
}

uint32_t hal_store_size(void) { return HAL_HOST_STORE; }

int hal_store_write(uint32_t offset, const void *data, size_t n)
{
    if (offset > HAL_HOST_STORE || n > HAL_HOST_STORE - offset) return -1;
    memcpy(H.store + offset, data, n);
    return 0;
}

int hal_store_read(uint32_t offset, void *data, size_t n)
{
    if (offset > HAL_HOST_STORE || n > HAL_HOST_STORE - offset) return -1;
    memcpy(data, H.store + offset, n);
    return 0;
}
