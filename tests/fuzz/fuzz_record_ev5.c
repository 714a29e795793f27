/* fuzz_record_ev5.c - record_read() on an NHTSA EV5 pair (record_ev5.c).
 *
 * Input: a mode byte, then parts separated by FZ_SEP: the header v.EV5 and
 * the curves v.001, v.002, v.003 (a missing part = no such file). Mode
 * '1'..'3' opens the curve v.00N, 'S' reads every channel as a set, anything
 * else the header.
 */
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1) return 0;
    const uint8_t mode = data[0];
    const uint8_t *part[4] = {0};
    size_t len[4] = {0};
    int n = fz_split(data + 1, size - 1, part, len, 4);
    char path[5][512], err[512];
    const char *dir = fz_folder();
    snprintf(path[0], sizeof path[0], "%s/v.EV5", dir);
    for (int i = 1; i < 4; i++) snprintf(path[i], sizeof path[i], "%s/v.%03d", dir, i);
    for (int i = 0; i < 4; i++) fz_file(path[i], i < n ? part[i] : NULL, len[i]);
    const char *open = mode >= '1' && mode <= '3' ? path[mode - '0'] : path[0];
    if (mode == 'S') {   /* every channel as a set, failed ones left out */
        static const char *const all[] = {"*"};
        static const rec_opts_t skip = {.skip_failed = 1};
        rec_set_t s;
        int rc = record_read_set(&s, path[0], all, 1, &skip, err, sizeof err);
        fz_check_set(rc, &s, err);
        if (rc == 0) rec_set_free(&s);
        return 0;
    }
    record_t r;
    int rc = record_read(&r, open, err, sizeof err);
    fz_check_record(rc, &r, err);
    record_free(&r);
    return 0;
}
