/* placeholder until the predict command lands */
#include <stdio.h>
#include "cmd.h"
int cmd_predict(int argc, char **argv) { (void)argc; (void)argv; fprintf(stderr, "crashsim predict: not built yet\n"); return 1; }
