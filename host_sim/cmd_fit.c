/* placeholder until the fit command lands */
#include <stdio.h>
#include "cmd.h"
int cmd_fit(int argc, char **argv) { (void)argc; (void)argv; fprintf(stderr, "crashsim fit: not built yet\n"); return 1; }
