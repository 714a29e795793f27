/* main.c - the bench image: the logger core on the emulated Cortex-M4F.
 *
 *   qemu-system-arm -M mps2-an386 ... -kernel firmware.elf -append "firmware [--paced] [--text] TAPE"
 *
 * Runs the logger over the tape (tape.h) exactly as `crashsim replay` runs
 * it over a recording on the host (host_sim/replay.c: same configuration,
 * first event's report, events counted over the whole tape), then prints
 * the same report (hal/report.c; JSON by default, --text for the summary)
 * on stdout. The logger's own console lines go to stderr, and so does one
 * "target:" line with the bench figures: ticks, timer-0 counts, the worst
 * tick and its sample, pacing overruns, stack high-water mark; and one
 * "target-ticks:" line: for each kind of tick (armed, trigger, event, close,
 * report) its count, total and worst in timer-0 counts.
 * Exit status (QEMU's): 0 = the run completed and the report was written,
 * 2 = bad command line or tape, 3 = the logger refused the configuration,
 * 4 = the report did not fit, 5 = the tape ended early (no report),
 * 128+n = fault n (startup.c; --fault executes
 * an undefined instruction to show it: HardFault, 131).
 */
#include <stdio.h>
#include <string.h>
#include "hal.h"
#include "logger.h"
#include "report.h"
#include "semihost.h"
#include "bench_hal.h"
#include "board.h"

extern uint32_t __stack_limit[], __stack_top[];

static logger_t logger;           /* all of the core's state and buffers */
static bench_config_t bench;
static char text[4096];

static void err(const char *s) { sh_write(sh_stderr(), s, strlen(s)); }

/* Ticks by what the logger did in them (the tick that fires the trigger and
 * the one that closes the event are the expensive candidates). */
enum { K_ARMED, K_TRIGGER, K_EVENT, K_CLOSE, K_REPORT, K_KINDS };
static const char *const kind_name[K_KINDS] = { "armed", "trigger", "event", "close", "report" };
static struct { uint32_t n, worst; uint64_t sum; } kinds[K_KINDS];

static int kind_of(int before, int after)
{
    int ev_b = before == LOGGER_IN_EVENT || before == LOGGER_POST_EVENT;
    if (before == LOGGER_ARMED) return after == LOGGER_ARMED || after == LOGGER_DONE ? K_ARMED : K_TRIGGER;
    if (ev_b) return after == LOGGER_REPORT || after == LOGGER_DONE ? K_CLOSE : K_EVENT;
    return K_REPORT;
}

static void account(int k, uint32_t counts)
{
    kinds[k].n++;
    kinds[k].sum += counts;
    if (counts > kinds[k].worst) kinds[k].worst = counts;
}

static uint32_t stack_used(void)
{
    const uint32_t *p = __stack_limit;
    while (p < __stack_top && *p == STACK_PAINT) p++;
    return (uint32_t)((uintptr_t)__stack_top - (uintptr_t)p);
}

int main(void)
{
    static char cmd[512];
    char *argv[8], *tape = NULL;
    int argc = 0, paced = 0, json = 1;
    if (sh_cmdline(cmd, sizeof cmd) < 0) { err("firmware: no command line\n"); return 2; }
    for (char *p = cmd; *p && argc < 8;) {
        while (*p == ' ') *p++ = '\0';
        if (*p) argv[argc++] = p;
        while (*p && *p != ' ') p++;
    }
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--paced")) paced = 1;
        else if (!strcmp(argv[i], "--text")) json = 0;
        else if (!strcmp(argv[i], "--fault")) __asm__ volatile("udf #0");  /* test: faults end the run */
        else tape = argv[i];
    }
    if (!tape) { err("usage: firmware [--paced] [--text] [--fault] TAPE\n"); return 2; }
    if (bench_open(tape, paced, &bench) != 0) { err("firmware: cannot read the tape\n"); return 2; }

    hal_source_t src;
    logger_cfg_t cfg;
    hal_source(&src);
    logger_cfg_default(&cfg, &src);
    cfg.t0_s = bench.t0_s;
    cfg.model = bench.has_model ? &bench.model : NULL;
    if (logger_init(&logger, &cfg) != 0) { err("firmware: the logger cannot run this source\n"); return 3; }

    static logger_report_t first;
    uint32_t seen = 0, closed = 0;
    int kind = K_ARMED, state;
    const bench_stats_t *st = bench_stats();
    do {
        int before = logger.state;
        bench_resume();
        state = logger_tick(&logger);
        bench_pause();
        if (st->ticks != closed) { account(kind, st->last); closed = st->ticks; }  /* the previous tick */
        kind = kind_of(before, state);
        if (logger.reports != seen && seen++ == 0) first = logger.report;
    } while (state != LOGGER_DONE);
    bench_tick_close();
    if (st->ticks != closed) account(kind, st->last);
    if (bench_stats()->truncated) { err("firmware: the tape ended early (truncated file)\n"); return 5; }
    if (!seen) logger_report_idle(&logger, &first);   /* as replay_run reports a run without an event */
    report_meta_t meta = { bench.source, bench.t0_s, bench.mass_kg, logger_samples(&logger), seen };
    int n = json ? report_json(text, sizeof text, &first, &meta) : report_text(text, sizeof text, &first, &meta);
    if (n < 0) { err("firmware: report too long\n"); return 4; }
    sh_write(sh_stdout(), text, (size_t)n);

    n = snprintf(text, sizeof text,
                 "target: ticks %lu counts %lu worst %lu at %lu overruns %lu stack %lu of %lu logger_bytes %lu\n",
                 (unsigned long)st->ticks, (unsigned long)st->sum,
                 (unsigned long)st->worst, (unsigned long)st->worst_index, (unsigned long)st->overruns,
                 (unsigned long)stack_used(), (unsigned long)((uintptr_t)__stack_top - (uintptr_t)__stack_limit),
                 (unsigned long)sizeof logger);
    sh_write(sh_stderr(), text, (size_t)n);
    n = snprintf(text, sizeof text, "target-ticks:");
    for (int k = 0; k < K_KINDS; k++)
        n += snprintf(text + n, sizeof text - (size_t)n, " %s %lu %lu %lu", kind_name[k], (unsigned long)kinds[k].n,
                      (unsigned long)kinds[k].sum, (unsigned long)kinds[k].worst);
    n += snprintf(text + n, sizeof text - (size_t)n, "\n");
    sh_write(sh_stderr(), text, (size_t)n);
    return 0;
}
