/* semihost.c - ARM semihosting: SYS_* operation numbers from the ARM
 * "Semihosting for AArch32 and AArch64" specification. */
#include "semihost.h"

enum {
    SYS_OPEN = 0x01, SYS_CLOSE = 0x02, SYS_WRITE = 0x05, SYS_READ = 0x06,
    SYS_GET_CMDLINE = 0x15, SYS_EXIT = 0x18, SYS_EXIT_EXTENDED = 0x20
};
#define ADP_STOPPED_APPLICATION_EXIT 0x20026u

static int sh_call(int op, void *arg)
{
    register int r0 __asm__("r0") = op;
    register void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static size_t sh_strlen(const char *s)
{
    size_t n = 0;
    while (s[n]) n++;
    return n;
}

int sh_open(const char *path, int mode)
{
    uint32_t a[3] = { (uint32_t)path, (uint32_t)mode, (uint32_t)sh_strlen(path) };
    return sh_call(SYS_OPEN, a);
}

int sh_read(int fd, void *buf, size_t n)
{
    uint32_t a[3] = { (uint32_t)fd, (uint32_t)buf, (uint32_t)n };
    int left = sh_call(SYS_READ, a);   /* bytes NOT read */
    if (left < 0 || (size_t)left > n) return -1;
    return (int)(n - (size_t)left);
}

int sh_write(int fd, const void *buf, size_t n)
{
    uint32_t a[3] = { (uint32_t)fd, (uint32_t)buf, (uint32_t)n };
    return sh_call(SYS_WRITE, a) == 0 ? 0 : -1;
}

int sh_close(int fd)
{
    uint32_t a[1] = { (uint32_t)fd };
    return sh_call(SYS_CLOSE, a);
}

int sh_stdout(void) { return sh_open(":tt", 4); }
int sh_stderr(void) { return sh_open(":tt", 8); }

int sh_cmdline(char *buf, size_t size)
{
    uint32_t a[2] = { (uint32_t)buf, (uint32_t)size };
    if (size == 0 || sh_call(SYS_GET_CMDLINE, a) != 0) return -1;
    buf[size - 1] = '\0';
    return (int)a[1];
}

void sh_exit(int status)
{
    uint32_t a[2] = { ADP_STOPPED_APPLICATION_EXIT, (uint32_t)status };
    sh_call(SYS_EXIT_EXTENDED, a);
    /* a host without the extended call: plain exit (status 0 or 1) */
    sh_call(SYS_EXIT, (void *)(uintptr_t)(status == 0 ? ADP_STOPPED_APPLICATION_EXIT : 0x20024u));
    for (;;) __asm__ volatile("wfi");
}
