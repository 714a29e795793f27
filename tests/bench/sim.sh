#!/bin/sh
# sim.sh - wall-clock cost of one model evaluation (tests/bench/sim_bench.c),
# the unit the calibration's time budget is spent in.
set -e
cd "$(dirname "$0")/../.."
make -s build/bench/sim_bench >/dev/null
echo "model evaluation ($(uname -m), one core, CFLAGS ${CFLAGS:--O2 -g}):"
build/bench/sim_bench
