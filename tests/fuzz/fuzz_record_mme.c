/* fuzz_record_mme.c - record_read() on an ISO-MME test folder (record_mme.c).
 *
 * Input: a mode byte, then parts separated by FZ_SEP: T/T.mme,
 * T/Channel/T.chn, T/Channel/T.001 .. T.003 (a missing part = no such file).
 * Mode 'D' opens the folder T, 'S' reads every channel of it as a set,
 * anything else the file T/T.mme.
 */
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1) return 0;
    const uint8_t mode = data[0];
    const uint8_t *part[5] = {0};
    size_t len[5] = {0};
    int n = fz_split(data + 1, size - 1, part, len, 5);
    char top[512], chdir_[600], path[5][700], err[1024];
    snprintf(top, sizeof top, "%s/T", fz_folder());
    snprintf(chdir_, sizeof chdir_, "%s/Channel", top);
    fz_mkdir(top);
    fz_mkdir(chdir_);
    snprintf(path[0], sizeof path[0], "%s/T.mme", top);
    snprintf(path[1], sizeof path[1], "%s/T.chn", chdir_);
    for (int i = 2; i < 5; i++) snprintf(path[i], sizeof path[i], "%s/T.%03d", chdir_, i - 1);
    for (int i = 0; i < 5; i++) fz_file(path[i], i < n ? part[i] : NULL, len[i]);
    if (mode == 'S') {   /* every channel as a set, failed ones left out */
        static const char *const all[] = {"*"};
        static const rec_opts_t skip = {.skip_failed = 1};
        rec_set_t s;
        int rc = record_read_set(&s, top, all, 1, &skip, err, sizeof err);
        fz_check_set(rc, &s, err);
        if (rc == 0) rec_set_free(&s);
        return 0;
    }
    record_t r;
    int rc = record_read(&r, mode == 'D' ? top : path[0], err, sizeof err);
    fz_check_record(rc, &r, err);
    record_free(&r);
    return 0;
}
