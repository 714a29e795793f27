/* opt.h - a command's options in one table: the parser and `--help` are
 * made from it, so the help lists exactly what the parser takes.
 *
 * A command declares its options as an array of cli_opt_t (ended by
 * CLI_END), each naming where its value goes, its unit and its default:
 *
 *     double v0 = 0;
 *     int json = 0;
 *     const cli_opt_t opts[] = {
 *         CLI_NUM("--v0", "KMH", &v0, 0.1, 400, "km/h", "the record's", "impact speed"),
 *         CLI_FLAG("--json", &json, "JSON on standard output instead of text"),
 *         CLI_END
 *     };
 *     const cli_cmd_t cmd = {"severity", "FILE [options]", "EN 1317 / MASH figures", opts, 1, 1, pos};
 *     int rc = cli_parse(&cmd, argc, argv);
 *     if (rc != CLI_RUN) return rc;      // --help printed (0) or a usage error (2)
 *
 * Options may come in any order, before or after the operands; `--name=value`
 * equals `--name value`; `--` ends the options; `-` alone is an operand
 * (standard input or output). `-h` and `--help` print the help on standard
 * output (exit 0); a usage error prints what is wrong and the usage line on
 * standard error (exit 2).
 */
#ifndef CLI_OPT_H
#define CLI_OPT_H

#include <stdio.h>

enum {
    CLI_FLAG_T,   /* no value: *(int *)dst = 1 */
    CLI_STR_T,    /* *(const char **)dst = value */
    CLI_NUM_T,    /* *(double *)dst = a finite number in [lo, hi] */
    CLI_INT_T,    /* *(int *)dst = a whole number in [lo, hi] */
    CLI_WORD_T,   /* *(int *)dst = index of the value in words ("a|b|c") */
    CLI_LIST_T,   /* repeatable: the value appended to (cli_list_t *)dst */
    CLI_CALL_T    /* parse(value, dst): 0, or -1 after printing why */
};

typedef struct {
    const char *name;       /* "--v0" */
    const char *alias;      /* "-o", or NULL */
    const char *arg;        /* the value's name in the help ("KMH"); NULL for a flag */
    int kind;               /* CLI_*_T */
    void *dst;
    double lo, hi;          /* CLI_NUM_T, CLI_INT_T bounds */
    const char *words;      /* CLI_WORD_T choices, "|"-separated */
    const char *unit;       /* "km/h", "s", "-" for none */
    const char *dflt;       /* the default in words; NULL: the value *dst holds */
    const char *help;       /* what it does */
    int (*parse)(const char *cmd, const char *opt, const char *val, void *dst);   /* CLI_CALL_T */
} cli_opt_t;

#define CLI_LIST_MAX 32
typedef struct {
    int n;
    const char *v[CLI_LIST_MAX];
} cli_list_t;

#define CLI_FLAG(name, dst, help) {name, NULL, NULL, CLI_FLAG_T, dst, 0, 0, NULL, "-", "off", help, NULL}
#define CLI_STR(name, alias, arg, dst, dflt, help) {name, alias, arg, CLI_STR_T, dst, 0, 0, NULL, "-", dflt, help, NULL}
#define CLI_PATH(name, alias, arg, dst, dflt, help) {name, alias, arg, CLI_STR_T, dst, 0, 0, NULL, "path", dflt, help, NULL}
#define CLI_NUM(name, arg, dst, lo, hi, unit, dflt, help) {name, NULL, arg, CLI_NUM_T, dst, lo, hi, NULL, unit, dflt, help, NULL}
#define CLI_INT(name, arg, dst, lo, hi, unit, dflt, help) {name, NULL, arg, CLI_INT_T, dst, lo, hi, NULL, unit, dflt, help, NULL}
#define CLI_WORD(name, words, dst, unit, help) {name, NULL, words, CLI_WORD_T, dst, 0, 0, words, unit, NULL, help, NULL}
#define CLI_LIST(name, arg, dst, help) {name, NULL, arg, CLI_LIST_T, dst, 0, 0, NULL, "-", "none", help, NULL}
#define CLI_CALL(name, arg, dst, fn, unit, dflt, help) {name, NULL, arg, CLI_CALL_T, dst, 0, 0, NULL, unit, dflt, help, fn}
#define CLI_STRINGIFY_(x) #x
#define CLI_STRINGIFY(x) CLI_STRINGIFY_(x)   /* a default from its macro: CLI_STRINGIFY(OCC_DEFAULT_KG) */
#define CLI_END {NULL, NULL, NULL, 0, NULL, 0, 0, NULL, NULL, NULL, NULL, NULL}

/* Options every command that writes files shares. */
#define CLI_REPORT(dst) CLI_PATH("--report", NULL, "DIR", dst, "none", \
        "write an HTML report with SVG plots into DIR (index.html; no script, font or network)")

typedef struct {
    const char *name;           /* "severity" */
    const char *synopsis;       /* "FILE [options]" */
    const char *summary;        /* one line: what the command does */
    const cli_opt_t *opt;       /* ended by CLI_END */
    int min_operands, max_operands;
    const char **operand;       /* room for max_operands; unset ones stay as they were */
    const char *more;           /* more help text after the options, or NULL */
    const cli_opt_t *opt2;      /* a second table (shared options), or NULL */
} cli_cmd_t;

#define CLI_RUN (-1)            /* cli_parse: go on with the work */

/* Parse argv[0..argc) (the words after the command's name). Returns CLI_RUN,
 * or the exit status when the command must stop: 0 after --help, 2 after a
 * usage error (printed). */
int cli_parse(const cli_cmd_t *c, int argc, char **argv);

/* The help of c on f: synopsis, summary, one line per option with its value,
 * unit and default, then c->more. */
void cli_help(const cli_cmd_t *c, FILE *f);

/* The usage line on stderr ("usage: crashsim CMD SYNOPSIS"); returns 2. */
int cli_usage(const cli_cmd_t *c);

#endif
