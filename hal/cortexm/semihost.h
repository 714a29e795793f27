/* semihost.h - ARM semihosting calls (the bench board's debug channel).
 *
 * On the emulated logger (QEMU -semihosting-config enable=on,target=native)
 * these reach the host: the recording is read from a host file, the report
 * goes to the host's stdout, and the exit status becomes QEMU's exit status.
 * A product build has no debugger attached: there the sample source is the
 * ADC/SPI driver and the output a UART, behind the same hal.h.
 *
 * No newlib stdio is used (its buffers come from malloc): these are the raw
 * SYS_* operations, one BKPT 0xAB each.
 */
#ifndef SEMIHOST_H
#define SEMIHOST_H

#include <stddef.h>
#include <stdint.h>

enum { SH_RDONLY_BIN = 1, SH_WRITE_BIN = 5 };

/* Open a host file (mode SH_*); returns a handle >= 0, or -1. */
int sh_open(const char *path, int mode);
/* Read n bytes; returns the number read (0 at end of file), -1 on error. */
int sh_read(int fd, void *buf, size_t n);
/* Write n bytes; returns 0 when all were written. */
int sh_write(int fd, const void *buf, size_t n);
int sh_close(int fd);
/* The host's stdout and stderr (":tt" opened for writing / appending). */
int sh_stdout(void);
int sh_stderr(void);
/* The command line given to QEMU with -append, NUL-terminated in buf.
 * Returns its length, or -1. */
int sh_cmdline(char *buf, size_t size);
/* End the run: QEMU exits with `status` (SYS_EXIT_EXTENDED). */
void sh_exit(int status) __attribute__((noreturn));

#endif
