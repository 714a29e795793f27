#!/bin/sh
# target.sh - the logger on its target: instructions per sample and the worst
# single tick of the Cortex-M4F image, flash and RAM, CPU share at 72 MHz.
#
# Counting: QEMU -icount shift=0 (one instruction = 1 ns of virtual time), so
# the CMSDK timer 0 at 25 MHz moves once per 40 instructions; the Cortex-M
# HAL reads it when it hands out a sample and when the core asks for the
# next, so a tick is all the core does for one sample (filters, ASI,
# kinematics, logger, prediction, report output), the HAL's own tape
# decoding and the bench's own bookkeeping excluded. Resolution 40
# instructions per tick (averages are unbiased). Ticks are also split by what
# the logger did in them: armed, the trigger tick, in event, the tick that
# closes the event, the report ticks. Cross-check and profile: a TCG plugin
# (tests/target/insn_plugin.c) counts every executed instruction per
# function. Input: the 3-axis synthetic crash (tests/target/pulse.c three,
# 10 kHz, 0.42 s, one event at 40 km/h), and the same with the prediction on (Table F.1
# model). The host figure for the same 3-axis step is tests/bench/core.sh's
# (callgrind), run here. CPU share assumes one instruction per cycle at
# 72 MHz (the M4 issues most integer and single-precision FPU instructions
# in one cycle; loads, divides and branches take more, so this is a lower
# bound on the real share).
set -e
cd "$(dirname "$0")/../.."
T=build/target
make -s firmware $T/mktape $T/pulse $T/insn_plugin.so >/dev/null
command -v qemu-system-arm >/dev/null || { echo "target.sh: qemu-system-arm not installed (.ci/run installs it)" >&2; exit 1; }
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT

$T/pulse three "$W/three.csv"
$T/mktape "$W/three.csv" "$W/three.tape" --v0 40
$T/mktape "$W/three.csv" "$W/three_p.tape" --v0 40 --model tests/target/f1.model
$T/mktape tests/data/nhtsa-10146/v10146.EV5 "$W/nhtsa.tape"

# run NAME TAPE: timer figures -> "ticks avg worst worst_at" (instructions)
run() {
    sh tests/target/run.sh "$2" -plugin "$T/insn_plugin.so,out=$W/$1.prof" -d plugin >"$W/$1.json" 2>"$W/$1.err"
    sed -n 's/^target: ticks \([0-9]*\) counts \([0-9]*\) worst \([0-9]*\) at \([0-9]*\) .*/\1 \2 \3 \4/p' "$W/$1.err" |
        awk '{ printf "%d %.1f %d %d\n", $1, 40 * $2 / $1, 40 * $3, $4 }'
}
set -- $(run three "$W/three.tape"); n3=$1; avg3=$2; worst3=$3; at3=$4
set -- $(run three_p "$W/three_p.tape"); avgp=$2; worstp=$3; atp=$4
set -- $(run nhtsa "$W/nhtsa.tape"); avg1=$2; worst1=$3
total=$(awk '$1 == "total" { print $2 }' "$W/three.prof")
sh tests/target/run.sh "$W/three.tape" --paced >/dev/null 2>"$W/paced.err"
over=$(sed -n 's/.* overruns \([0-9]*\) .*/\1/p' "$W/paced.err")

echo "target: Cortex-M4F image (arm-none-eabi-gcc -O2, hard float, -ffp-contract=off) on qemu-system-arm mps2-an386 -icount shift=0"
echo "  3-axis pipeline at 10 kHz, $n3 samples, one crash (40 km/h: stops and rebounds):"
echo "    instructions per sample (average, timer 0):   $avg3"
echo "    worst single tick:                            $worst3 (sample $at3, +-40)"
echo "    with prediction (Table F.1 model): average    $avgp, worst tick $worstp (sample $atp)"
echo "    forecasts made (one every 5 ms from the trigger): $(sed -n 's/.*"predictions_made":\([0-9]*\).*/\1/p' "$W/three_p.json")"
echo "    by kind of tick (instructions: ticks, average, worst):"
for f in three three_p; do
    sed -n 's/^target-ticks: //p' "$W/$f.err" | awk -v f="$f" '{
        printf "      %-14s", (f == "three" ? "no prediction" : "prediction");
        for (i = 1; i <= NF; i += 4) printf " %s %d/%.0f/%d", $i, $(i+1), ($(i+1) ? 40 * $(i+2) / $(i+1) : 0), 40 * $(i+3);
        printf "\n" }'
done
echo "  paced at 10 kHz by timer 1 (WFI between samples): ${over:-?} overruns in $n3 ticks"
echo "  1-axis NHTSA 10146 recording: average $avg1, worst tick $worst1"
echo "  whole run by the instruction-count plugin: $total instructions (startup, design, tape reading and report included)"
echo "  where the 3-axis run's instructions go (per sample, plugin):"
arm-none-eabi-nm -n $T/firmware.elf | awk -f tests/target/profile.awk -v per="$n3" -v top=10 - "$W/three.prof" | sed 's/^/    /'
sh tests/target/size.sh $T/firmware.elf brief | sed 's/^/  /'
awk -v a="$avg3" -v w="$worst3" -v p="$avgp" 'BEGIN {
    printf "  CPU share at 72 MHz (1 instruction/cycle): %.1f%% average, %.1f%% with prediction; worst tick %.1f us of the 100 us period\n",
           100 * a * 10000 / 72e6, 100 * p * 10000 / 72e6, w / 72 }'
echo "  goals: <= 250 instructions/sample, worst tick <= 2000, core <= 64 KB flash, <= 16 KB RAM"
if command -v valgrind >/dev/null; then
    echo "host (tests/bench/core.sh, callgrind, the same 3-axis core step without the logger):"
    sh tests/bench/core.sh | grep -E "crash record|single ticks" | sed 's/^ */  /'
fi
