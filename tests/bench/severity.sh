#!/bin/sh
# severity.sh - CPU time of `crashsim severity`'s computation (phaseless J211
# filters, EN 1317 ASI, THIV/PHD, OIV/ORA, kinematics) on a 0.3 s, 10 kHz,
# 3-axis record, in-process with clock() over repeated runs
# (tests/bench/severity_bench.c). Goal: well under 1 ms per record.
set -e
cd "$(dirname "$0")/../.."
make -s build/bench/severity_bench >/dev/null
echo "standard severity pipeline ($(uname -m), one core, CFLAGS ${CFLAGS:--O2 -g}):"
build/bench/severity_bench "${1:-2000}"
# instructions, independent of the machine's load: one run of each method,
# counted inside sev_compute only
if command -v valgrind >/dev/null 2>&1; then
    out=$(mktemp); trap 'rm -f "$out"' EXIT
    for m in 1998 2010; do
        valgrind --tool=callgrind --toggle-collect=sev_compute --callgrind-out-file="$out" \
            build/bench/severity_bench 1 $m >/dev/null 2>&1
        ir=$(callgrind_annotate "$out" 2>/dev/null | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1; exit }')
        echo "  callgrind, ASI $m: $ir instructions per record in sev_compute ($((ir / 3000)) per sample)"
    done
else
    echo "  (valgrind not installed: no instruction counts)"
fi
