#!/bin/sh
# stream.sh - `crashsim replay` over long records that stream
# (tests/long_record.h: armed noise at 10 kHz, then the shipped crash):
# 1 h as an NHTSA EV5 pair and as CSV on disk (read + replay rate, peak
# resident memory), then STREAM_HOURS (default 24) as EV5 through a named
# pipe, so that a day needs no 16 GB file. Each replay's trigger sample and
# figures are printed beside the crash alone's. Wall and CPU times depend on
# the machine's load; the memory does not.
set -e
cd "$(dirname "$0")/../.."
make -s build/crashsim build/bench/stream_bench >/dev/null
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
hours=${STREAM_HOURS:-24}
figures() { # the report's count, trigger time, ASI, delta-V, crush
    sed 's/.*"samples":\([0-9]*\).*"events":\([0-9]*\).*"trigger_time_s":\([^,]*\).*"asi":\([^,]*\).*"delta_v_kmh":\([^,]*\).*"max_crush_m":\([^,]*\).*/\1 samples, \2 event(s), trigger at t = \3 s, ASI \4, delta-V \5 km\/h, crush \6 m/' "$1"
}
replay() { # NAME FILE SAMPLES [options]: time, memory, figures
    name=$1; f=$2; n=$3; shift 3
    /usr/bin/time -f "%e %U %M" -o "$tmp/time" build/crashsim replay "$f" --json "$@" >"$tmp/out.json"
    read -r wall user rss <"$tmp/time"
    echo "$name: $n samples in $wall s wall, $user s CPU ($(awk -v n="$n" -v u="$user" 'BEGIN { if (u > 0) printf "%.3g samples/s CPU", n / u; else printf "too short to time" }')), peak resident $rss KB"
    echo "  $(figures "$tmp/out.json")"
}
[ -x /usr/bin/time ] || { echo "stream.sh: /usr/bin/time is needed (GNU time)"; exit 0; }
echo "streaming replay (load average $(cut -d' ' -f1-3 /proc/loadavg)):"
replay "the crash alone (v10146.EV5)" tests/data/nhtsa-10146/v10146.EV5 3500 | head -n 1
figures_alone=$(build/crashsim replay tests/data/nhtsa-10146/v10146.EV5 --json >"$tmp/out.json" && figures "$tmp/out.json")
echo "  $figures_alone"
hour=36000000
build/bench/stream_bench "$tmp/h" $hour csv
replay "1 h + crash, EV5" "$tmp/h.EV5" $((hour + 3500))
replay "1 h + crash, CSV (two passes)" "$tmp/h.csv" $((hour + 3500)) --v0 57.09 --mass 1719
rm -f "$tmp"/h.*
n=$(awk -v h="$hours" 'BEGIN { printf "%.0f", h * 36000000 }')
mkfifo "$tmp/d.093"
build/bench/stream_bench "$tmp/d" "$n" &
replay "$hours h + crash, EV5 through a pipe (the writer shares the cores)" "$tmp/d.EV5" $((n + 3500))
wait
