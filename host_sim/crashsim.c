/* crashsim - crash-pulse tool: replay, standard filtering and severity,
 * lumped-parameter models, calibration, diagnosis and test series.
 * Exit statuses: cli/cmd.h. */
#include <stdio.h>
#include <string.h>
#include "cli/cmd.h"
#include "cli/version.h"
#include "cs_real.h"
#include "io/out.h"

static const struct {
    const char *name;
    int (*run)(int, char **);
    const char *help;
} commands[] = {
    {"replay",   cmd_replay,   "FILE      run the logger core on a recording"},
    {"filter",   cmd_filter,   "FILE      phaseless SAE J211 filter (CSV or an ISO-MME folder)"},
    {"severity", cmd_severity, "FILE      EN 1317 / MASH / J211 figures, OLC, HIC"},
    {"simulate", cmd_simulate, "MODEL     integrate a model file"},
    {"fit",      cmd_fit,      "FILE      calibrate a model to a recording"},
    {"predict",  cmd_predict,  "MODEL     crush, its time and ASI per impact speed"},
    {"diagnose", cmd_diagnose, "FILE      find the physics a fitted model left out"},
    {"batch",    cmd_batch,    "DIR|FILE...  a test series: one summary row per record"},
    
};

static int usage(FILE *f)
{
    fprintf(f, "usage: crashsim COMMAND [ARGS]   (crashsim %s, core in %s)\n", CRASHSIM_VERSION, CS_REAL_NAME);
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(f, "  crashsim %-8s %s\n", commands[i].name, commands[i].help);
    fprintf(f, "crashsim COMMAND --help: its options, their units and defaults; crashsim --version\n"
               "Exit status: " CS_EXIT_TEXT ".\n");
    return f == stdout ? CS_EXIT_OK : CS_EXIT_USAGE;
}

/* Every command's standard output is checked here, once, as it closes. */
static int finish(const char *name, int rc)
{
    char err[256];
    if (out_stdout_close(err, sizeof err) != 0) {
        fprintf(stderr, "crashsim%s%s: %s\n", name ? " " : "", name ? name : "", err);
        if (rc == CS_EXIT_OK) rc = CS_EXIT_OUTPUT;
    }
    return rc;
}

int main(int argc, char **argv)
{
    if (argc < 2) return usage(stderr);
    if (!strcmp(argv[1], "-h") || !strcmp(argv[1], "--help")) return finish(NULL, usage(stdout));
    if (!strcmp(argv[1], "--version")) {
        printf("crashsim %s (core in %s)\n", CRASHSIM_VERSION, CS_REAL_NAME);
        return finish(NULL, CS_EXIT_OK);
    }
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (!strcmp(argv[1], commands[i].name))
            return finish(commands[i].name, commands[i].run(argc - 2, argv + 2));
    fprintf(stderr, "crashsim: unknown command '%s'\n", argv[1]);
    return usage(stderr);
}
