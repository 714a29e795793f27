/* out.h - output files that appear whole or not at all, every write checked.
 *
 * out_open writes to a temporary file beside the target (NAME.tmp.XXXXXX,
 * same directory, so the rename cannot cross a file system); out_close
 * flushes, checks the stream's error flag, syncs, closes and renames it into
 * place. Any failure on the way removes the temporary, leaves an older file
 * of that name untouched, and says which path failed and why ("out.csv:
 * cannot write: No space left on device"). The path "-" is standard output:
 * out_close then only flushes it; it is checked once, as the program closes
 * it at exit (out_stdout_close, called by main for every command). A path that names a device or a pipe (/dev/null) is
 * written in place: there is nothing to rename.
 *
 * Directories (--out DIR, --report DIR, --format mme -o DIR) are checked
 * with out_dir_ready before any work starts, so that a missing parent
 * fails at once and not after a long fit.
 */
#ifndef OUT_H
#define OUT_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
    FILE *f;
    const char *path;      /* as given; "-" = standard output */
    char *tmp;             /* the temporary (NULL for standard output, a device, a pipe) */
} out_t;

/* Open path for writing. 0, or -1 with err "PATH: cannot create: REASON". */
int out_open(out_t *o, const char *path, char *err, size_t errlen);

/* Finish: flush, check, close, rename. 0, or -1 with err "PATH: cannot
 * write: REASON" (nothing left behind). o->f is closed either way. */
int out_close(out_t *o, char *err, size_t errlen);

/* Give up: close and remove the temporary (standard output: nothing). */
void out_abort(out_t *o);

/* Write the n bytes of buf to path whole (out_open, fwrite, out_close). */
int out_write_all(const char *path, const char *buf, size_t n, char *err, size_t errlen);

/* dir is a directory we can write into, or can be made (its parent is one).
 * 0, or -1 with err "DIR: REASON". out_dir_make creates it when missing. */
int out_dir_ready(const char *dir, char *err, size_t errlen);
int out_dir_make(const char *dir, char *err, size_t errlen);

/* The directory that path would be written into is ready (out_dir_ready on
 * its parent); "-" always is. */
int out_path_ready(const char *path, char *err, size_t errlen);

/* Flush and close standard output at the end of the program: 0, or -1 with
 * err "standard output: REASON" (a full disk behind `> file`, a closed pipe). */
int out_stdout_close(char *err, size_t errlen);

#endif
