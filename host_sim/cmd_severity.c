/* placeholder until the severity command lands */
#include <stdio.h>
#include "cmd.h"
int cmd_severity(int argc, char **argv) { (void)argc; (void)argv; fprintf(stderr, "crashsim severity: not built yet\n"); return 1; }
