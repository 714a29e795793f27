/* placeholder until the replay command lands */
#include <stdio.h>
#include "cmd.h"
int cmd_replay(int argc, char **argv) { (void)argc; (void)argv; fprintf(stderr, "crashsim replay: not built yet\n"); return 1; }
