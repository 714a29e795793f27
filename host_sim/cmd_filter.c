/* placeholder until the filter command lands */
#include <stdio.h>
#include "cmd.h"
int cmd_filter(int argc, char **argv) { (void)argc; (void)argv; fprintf(stderr, "crashsim filter: not built yet\n"); return 1; }
