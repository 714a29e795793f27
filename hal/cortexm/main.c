/* main.c - the bench image: smoke version */
#include "semihost.h"
#include "hal.h"
#include "bench_hal.h"
int main(void)
{
    static const char msg[] = "{\"hello\": 1}\n";
    char cmd[256];
    int n = sh_cmdline(cmd, sizeof cmd);
    sh_write(sh_stdout(), msg, sizeof msg - 1);
    sh_write(sh_stderr(), "stderr line\n", 12);
    if (n > 0) { sh_write(sh_stderr(), cmd, (size_t)n); sh_write(sh_stderr(), "\n", 1); }
    volatile float x = 2.0f; x = x * 1.5f;
    return x == 3.0f ? 7 : 3;
}
