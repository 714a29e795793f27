/* out.c - whole-or-nothing output files (out.h). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "io/out.h"

static int is_stdout(const char *path) { return !strcmp(path, "-"); }

static int fail(char *err, size_t errlen, const char *path, const char *what, int e)
{
    snprintf(err, errlen, "%s: %s: %s", path, what, e ? strerror(e) : "write error");
    return -1;
}

int out_open(out_t *o, const char *path, char *err, size_t errlen)
{
    o->path = path;
    o->tmp = NULL;
    o->f = NULL;
    if (is_stdout(path)) {
        o->f = stdout;
        return 0;
    }
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {   /* a device or a pipe: written in place */
        if (S_ISDIR(st.st_mode)) return fail(err, errlen, path, "cannot create", EISDIR);
        o->f = fopen(path, "w");
        return o->f ? 0 : fail(err, errlen, path, "cannot open", errno);
    }
    size_t len = strlen(path);
    if (!(o->tmp = malloc(len + 16))) return fail(err, errlen, path, "cannot create", ENOMEM);
    memcpy(o->tmp, path, len);
    memcpy(o->tmp + len, ".tmp.XXXXXX", 12);
    int fd = mkstemp(o->tmp);
    if (fd < 0) {
        int e = errno;
        free(o->tmp);
        o->tmp = NULL;
        return fail(err, errlen, path, "cannot create", e);
    }
    mode_t mask = umask(0);   /* mkstemp makes 0600: give the file the usual 0666 & ~umask */
    umask(mask);
    if (fchmod(fd, 0666 & ~mask) != 0 || !(o->f = fdopen(fd, "w"))) {
        int e = errno;
        close(fd);
        unlink(o->tmp);
        free(o->tmp);
        o->tmp = NULL;
        return fail(err, errlen, path, "cannot create", e);
    }
    return 0;
}

void out_abort(out_t *o)
{
    if (o->f && o->f != stdout) fclose(o->f);
    if (o->tmp) {
        unlink(o->tmp);
        free(o->tmp);
    }
    o->tmp = NULL;
    o->f = NULL;
}

int out_close(out_t *o, char *err, size_t errlen)
{
    if (!o->f) return fail(err, errlen, o->path, "cannot write", EBADF);
    errno = 0;
    int bad = fflush(o->f) != 0 || ferror(o->f);
    int e = errno;
    if (o->f == stdout) {   /* checked once, as it closes at exit (out_stdout_close) */
        o->f = NULL;
        return 0;
    }
    if (!o->tmp) {   /* a device or a pipe */
        if (fclose(o->f) != 0 && !bad) bad = 1, e = errno;
        o->f = NULL;
        return bad ? fail(err, errlen, o->path, "cannot write", e) : 0;
    }
    if (!bad && fsync(fileno(o->f)) != 0 && errno != EINVAL && errno != EROFS) bad = 1, e = errno;
    if (fclose(o->f) != 0 && !bad) bad = 1, e = errno;
    o->f = NULL;
    if (!bad && rename(o->tmp, o->path) != 0) bad = 1, e = errno;
    if (bad) unlink(o->tmp);
    free(o->tmp);
    o->tmp = NULL;
    return bad ? fail(err, errlen, o->path, "cannot write", e) : 0;
}

int out_write_all(const char *path, const char *buf, size_t n, char *err, size_t errlen)
{
    out_t o;
    if (out_open(&o, path, err, errlen)) return -1;
    fwrite(buf, 1, n, o.f);
    return out_close(&o, err, errlen);
}

static int writable_dir(const char *dir, char *err, size_t errlen)
{
    struct stat st;
    int e = 0;
    if (stat(dir, &st) != 0) e = errno;
    else if (!S_ISDIR(st.st_mode)) e = ENOTDIR;
    else if (access(dir, W_OK | X_OK) != 0) e = errno;
    if (e) snprintf(err, errlen, "%s: %s", dir, strerror(e));
    return e ? -1 : 0;
}

/* The parent of path ("." when it has no slash) into buf. */
static const char *parent(const char *path, char *buf, size_t n)
{
    const char *s = strrchr(path, '/');
    while (s && s > path && s[1] == 0) { /* "dir/": the slash ends the name */
        const char *t = s - 1;
        while (t > path && *t != '/') t--;
        s = *t == '/' ? t : NULL;
    }
    if (!s) return ".";
    if (s == path) return "/";
    snprintf(buf, n, "%.*s", (int)(s - path), path);
    return buf;
}

int out_dir_ready(const char *dir, char *err, size_t errlen)
{
    struct stat st;
    char buf[4096];
    if (stat(dir, &st) == 0) return writable_dir(dir, err, errlen);
    if (errno != ENOENT) return fail(err, errlen, dir, "cannot use", errno);
    char why[600];
    if (writable_dir(parent(dir, buf, sizeof buf), why, sizeof why) == 0) return 0;
    snprintf(err, errlen, "%s: cannot create: %s", dir, why);
    return -1;
}

int out_dir_make(const char *dir, char *err, size_t errlen)
{
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) return fail(err, errlen, dir, "cannot create directory", errno);
    return writable_dir(dir, err, errlen);
}

int out_path_ready(const char *path, char *err, size_t errlen)
{
    char buf[4096];
    struct stat st;
    if (is_stdout(path)) return 0;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) return fail(err, errlen, path, "cannot create", EISDIR);
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) return 0;   /* a device or a pipe */
    char why[600];
    if (writable_dir(parent(path, buf, sizeof buf), why, sizeof why) == 0) return 0;
    snprintf(err, errlen, "%s: cannot create: %s", path, why);
    return -1;
}

int out_stdout_close(char *err, size_t errlen)
{
    int bad = fflush(stdout) != 0 || ferror(stdout);
    int e = errno;
    if (fclose(stdout) != 0 && !bad) bad = 1, e = errno;
    return bad ? fail(err, errlen, "standard output", "cannot write", e) : 0;
}
