/* cmd.h - the crashsim subcommands (one in each cli/cmd_NAME.c) and the
 * contract they share.
 *
 * A command gets argv after its own name, prints its result on standard
 * output and errors on standard error ("crashsim CMD: FILE:LINE: what is
 * wrong"), and returns the process exit status. Every command uses the same
 * statuses, and this is the one place they are defined (README and the man
 * page, crashsim.1, list them):
 */
#ifndef CMD_H
#define CMD_H

enum {
    CS_EXIT_OK = 0,      /* done (diagnose: also when it finds nothing) */
    CS_EXIT_INPUT = 1,   /* bad input or the work failed: nothing on stdout, no file written
                          * (batch: at least one record failed, its row says why) */
    CS_EXIT_USAGE = 2,   /* bad command line (what is wrong and the usage line on stderr) */
    CS_EXIT_OUTPUT = 3,  /* an output could not be written (its path and the reason on stderr);
                          * a file is either whole or absent, never half-written */
    CS_EXIT_NO_DATA = 4  /* replay: the report is written, but every sample was faulty (no usable data) */
};
#define CS_EXIT_TEXT "0 done, 1 bad input or failure, 2 usage, 3 an output could not be written, " \
                     "4 every sample faulty (replay)"

int cmd_replay(int argc, char **argv);
int cmd_filter(int argc, char **argv);
int cmd_severity(int argc, char **argv);
int cmd_simulate(int argc, char **argv);
int cmd_fit(int argc, char **argv);
int cmd_predict(int argc, char **argv);
int cmd_diagnose(int argc, char **argv);
int cmd_batch(int argc, char **argv);

#endif
