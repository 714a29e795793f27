#!/bin/sh
# core.sh - instructions per sample of the 3-axis per-sample core step
# (causal CFC 180 per axis, ASI window, kinematics with onset detection),
# counted by valgrind --tool=callgrind inside core_step() only
# (--toggle-collect), on a synthetic 10 kHz 3-axis crash record; and the
# static RAM of the core state built for 10 kHz, 3 axes, float.
# Per-sample figures difference two run lengths (N and 2N), so nothing
# outside the step counts; single ticks use core_probe().
set -e
cd "$(dirname "$0")/../.."
make -s build/bench/core_bench >/dev/null
B=build/bench/core_bench
command -v valgrind >/dev/null || { echo "core.sh: valgrind not installed" >&2; exit 1; }
out=$(mktemp); trap 'rm -f "$out"' EXIT

# instructions collected in FUNC for: core_bench ARGS...
ir() {
    f=$1; shift
    valgrind --tool=callgrind --toggle-collect="$f" --callgrind-out-file="$out" "$B" "$@" >/dev/null 2>&1
    callgrind_annotate "$out" 2>/dev/null | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1; exit }'
}
per_sample() {   # MODE N RATE
    a=$(ir core_step "$1" "$2" "$3"); b=$(ir core_step "$1" $(($2 * 2)) "$3")
    echo "$a $b $2" | awk '{ printf "%.1f", ($2 - $1) / $3 }'
}

echo "core step, instructions per sample (callgrind, $(uname -m), CFLAGS ${CFLAGS:--O2 -g}):"
mix=$(per_sample mix 100000 10000)
echo "  10 kHz crash record (a crash per second, 50% in event): $mix"
echo "  10 kHz armed only (the logger's usual state):           $(per_sample armed 100000 10000)"
echo "  10 kHz one crash, then in event:                         $(per_sample event 100000 10000)"
t=$($B --trigger mix 10000 | cut -d" " -f1)
echo "  single ticks: trigger tick $(ir core_probe mix 2000 10000 "$t"), compressing tick (+20 ms) $(ir core_probe mix 2000 10000 $((t + 200)))," \
     "armed tick $(ir core_probe mix 2000 10000 100)"
set -- $($B --trigger ramp 10000); r=$1
echo "  trigger tick after a long pre-trigger (onset $(($1 - $2)) samples back): $(ir core_probe ramp $((r + 10)) 10000 "$r")"
echo "  O(1) in the window length: 2 kHz (ASI window 100) $(per_sample mix 20000 2000), 10 kHz (window 500) $mix"
echo "static RAM of the core state: $($B --sizes)"
echo "goals: <= 250 instructions per sample, <= 16384 B static RAM"
