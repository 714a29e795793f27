/* fuzz_util.h - shared by the libFuzzer harnesses (tests/fuzz/fuzz_*.c).
 *
 * A harness gets arbitrary bytes. Readers that take a path get them as files
 * in a private folder (made once per process, removed at exit); an input
 * made of several files is split at FZ_SEP ("\n--8<--\n"), part i going to
 * the i-th name. FZ_CHECK states an invariant: when it does not hold the
 * harness aborts, which libFuzzer reports as a crash and saves the input.
 * FZ_VERBOSE=1 in the environment makes the harnesses say what each input
 * did (accepted or the error).
 */
#ifndef FUZZ_UTIL_H
#define FUZZ_UTIL_H

#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "io/record.h"

#define FZ_SEP "\n--8<--\n"
#define FZ_MAX_FILES 8

#define FZ_CHECK(cond, ...)                                                  \
    do {                                                                     \
        if (!(cond)) {                                                       \
            fprintf(stderr, "invariant failed %s:%d: %s: ", __FILE__,        \
                    __LINE__, #cond);                                        \
            fprintf(stderr, __VA_ARGS__);                                    \
            fprintf(stderr, "\n");                                           \
            abort();                                                         \
        }                                                                    \
    } while (0)

static char fz_dir[256];
static char fz_made[FZ_MAX_FILES * 2][4096];   /* files and folders made, in order */
static int fz_nmade;

static inline void fz_cleanup(void)
{
    for (int i = fz_nmade - 1; i >= 0; i--) remove(fz_made[i]);
    if (fz_dir[0]) rmdir(fz_dir);
}

/* The private folder (under TMPDIR, /dev/shm when there is one). */
static inline const char *fz_folder(void)
{
    if (fz_dir[0]) return fz_dir;
    const char *base = getenv("TMPDIR");
    if (!base || !*base) base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    snprintf(fz_dir, sizeof fz_dir, "%s/csfuzz.XXXXXX", base);
    if (!mkdtemp(fz_dir)) { perror("mkdtemp"); abort(); }
    atexit(fz_cleanup);
    return fz_dir;
}

static inline void fz_remember(const char *path)
{
    for (int i = 0; i < fz_nmade; i++)
        if (!strcmp(fz_made[i], path)) return;
    if (fz_nmade == (int)(sizeof fz_made / sizeof *fz_made)) abort();
    snprintf(fz_made[fz_nmade++], sizeof fz_made[0], "%s", path);
}

static inline void fz_mkdir(const char *path)
{
    if (mkdir(path, 0700) != 0 && access(path, F_OK) != 0) { perror(path); abort(); }
    fz_remember(path);
}

/* Write n bytes to path, or remove path when data is NULL (an absent file). */
static inline void fz_file(const char *path, const uint8_t *data, size_t n)
{
    fz_remember(path);
    if (!data) { remove(path); return; }
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(data, 1, n, f) != n || fclose(f) != 0) { perror(path); abort(); }
}

/* Split data at FZ_SEP into at most max parts; returns the count. */
static inline int fz_split(const uint8_t *data, size_t size, const uint8_t **part, size_t *len, int max)
{
    const size_t k = sizeof FZ_SEP - 1;
    int n = 0;
    while (n < max) {
        const uint8_t *e = NULL;
        for (size_t i = 0; i + k <= size; i++)
            if (!memcmp(data + i, FZ_SEP, k)) { e = data + i; break; }
        part[n] = data;
        len[n++] = e ? (size_t)(e - data) : size;
        if (!e) break;
        size -= (size_t)(e - data) + k;
        data = e + k;
    }
    return n;
}

/* What record_read promises: on success a consistent record with finite
 * samples; on failure an empty record and an error naming the file. */
static inline void fz_check_record(int rc, const record_t *r, const char *err)
{
    if (getenv("FZ_VERBOSE")) {   /* what the seeds do: FZ_VERBOSE=1 build/fuzz-replay/fuzz_NAME DIR */
        if (rc) fprintf(stderr, "refused: %s\n", err);
        else fprintf(stderr, "read: %zu samples, %d axes, %g kg, %g km/h\n", r->n, r->axes, r->mass_kg, r->v0_kmh);
    }
    if (rc != 0) {
        FZ_CHECK(rc == -1, "rc %d", rc);
        FZ_CHECK(r->n == 0, "failed read left %zu samples", r->n);
        for (int c = 0; c < REC_CHANNELS; c++) FZ_CHECK(!r->ch[c], "failed read left channel %d", c);
        FZ_CHECK(!strncmp(err, fz_dir, strlen(fz_dir)), "error does not start with the file: `%s`", err);
        FZ_CHECK(strlen(err) > strlen(fz_dir) + 3, "error says nothing: `%s`", err);
        return;
    }
    FZ_CHECK(r->n >= 10, "%zu samples", r->n);
    FZ_CHECK(isfinite(r->dt_s) && r->dt_s > 0, "dt %g", r->dt_s);
    FZ_CHECK(isfinite(r->t0_s), "t0 %g", r->t0_s);
    FZ_CHECK(r->axes == 1 || r->axes == 3, "axes %d", r->axes);
    FZ_CHECK(r->ch[REC_AX], "no x channel");
    FZ_CHECK(!r->ch[REC_AY] == (r->axes == 1) && !r->ch[REC_AZ] == (r->axes == 1), "y/z channels vs axes %d", r->axes);
    FZ_CHECK(isfinite(r->mass_kg) && r->mass_kg >= 0, "mass %g", r->mass_kg);
    FZ_CHECK(isfinite(r->v0_kmh) && r->v0_kmh >= 0, "v0 %g", r->v0_kmh);
    FZ_CHECK(memchr(r->name, 0, sizeof r->name), "name not terminated");
    for (int c = 0; c < REC_CHANNELS; c++)
        for (size_t i = 0; r->ch[c] && i < r->n; i++)
            FZ_CHECK(isfinite(r->ch[c][i]), "channel %d sample %zu = %g", c, i, r->ch[c][i]);
    /* record_index: clamped to [0, n], the first sample at or after t */
    FZ_CHECK(record_index(r, r->t0_s - 1.0) == 0, "index before the start");
    FZ_CHECK(record_index(r, r->t0_s + 2.0 * (double)r->n * r->dt_s) == r->n, "index after the end");
}

/* What record_read_set promises: on success every record consistent (one
 * axis, any quantity); on failure an empty set and an error naming a file. */
static inline void fz_check_set(int rc, const rec_set_t *s, const char *err)
{
    if (getenv("FZ_VERBOSE")) {
        if (rc) fprintf(stderr, "set refused: %s\n", err);
        else fprintf(stderr, "set: %d records\n", s->n);
    }
    if (rc != 0) {
        FZ_CHECK(rc == -1 && s->n == 0 && !s->rec, "failed set left %d records", s->n);
        FZ_CHECK(!strncmp(err, fz_dir, strlen(fz_dir)), "error does not start with the file: `%s`", err);
        return;
    }
    for (int i = 0; i < s->n; i++) {
        FZ_CHECK(s->rec[i].axes == 1, "a set's record has %d axes", s->rec[i].axes);
        fz_check_record(0, &s->rec[i], "");
    }
}

#endif
