/* placeholder until the simulate command lands */
#include <stdio.h>
#include "cmd.h"
int cmd_simulate(int argc, char **argv) { (void)argc; (void)argv; fprintf(stderr, "crashsim simulate: not built yet\n"); return 1; }
