/* placeholder until the diagnose command lands */
#include <stdio.h>
#include "cmd.h"
int cmd_diagnose(int argc, char **argv) { (void)argc; (void)argv; fprintf(stderr, "crashsim diagnose: not built yet\n"); return 1; }
