/* fuzz_record_csv.c - record_read() on an arbitrary CSV file (record_csv.c). */
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[512], err[512];
    snprintf(path, sizeof path, "%s/r.csv", fz_folder());
    fz_file(path, data, size);
    record_t r;
    int rc = record_read(&r, path, err, sizeof err);
    fz_check_record(rc, &r, err);
    record_free(&r);
    return 0;
}
