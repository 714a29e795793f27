/* stream_bench - writes the long record of tests/long_record.h for
 * tests/bench/stream.sh: `stream_bench STEM SAMPLES [csv]` gives STEM.EV5
 * and STEM.093 (SAMPLES of armed noise at 10 kHz, then the shipped crash),
 * and STEM.csv with csv. STEM.093 may be a named pipe: the record is then
 * never on disk. Run from the repository's top (it reads the shipped pair). */
#include <stdio.h>
#include <stdlib.h>
#include "long_record.h"

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: stream_bench STEM SAMPLES [csv]\n");
        return 2;
    }
    if (long_record_write(argv[1], atoll(argv[2]), argc > 3) != 0) {
        fprintf(stderr, "stream_bench: cannot write %s.*\n", argv[1]);
        return 1;
    }
    return 0;
}
