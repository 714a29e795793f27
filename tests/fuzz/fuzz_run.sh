#!/bin/sh
# fuzz_run.sh - one libFuzzer pass of `make fuzz`: BIN to RUNS executions
# (at most SECONDS), on its kept corpus build/fuzz/corpus/NAME and the seed
# corpus tests/fuzz/corpus/CORPUS; the log in build/fuzz/NAME[.TAG].log,
# crashes as build/fuzz/NAME-*. Prints one line (runs, seconds, edges,
# corpus) and exits non-zero on a finding or a pass cut short of its runs.
# Usage: fuzz_run.sh BIN RUNS SECONDS [TAG [VAR=VALUE...]]
bin=$1 want=$2 secs=$3 tag=${4:-}
shift 3; [ $# -gt 0 ] && shift
n=$(basename "$bin"); c=$(echo "$n" | sed 's/^fuzz_//; s/_f32$//')
d=$(dirname "$bin")
log=$d/$n${tag:+.$tag}.log
mkdir -p "$d/corpus/$n"
t0=$(date +%s)
env "$@" "$bin" -runs="$want" -max_total_time="$secs" -max_len=16384 -rss_limit_mb=1024 -malloc_limit_mb=512 \
    -print_final_stats=1 -artifact_prefix="$d/$n-" "$d/corpus/$n" "tests/fuzz/corpus/$c" >"$log" 2>&1
rc=$?
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
[ "${runs:-0}" -ge "$want" ] || { echo "$n${tag:+ ($tag)}: cut short at ${runs:-0} of $want runs"; rc=1; }
echo "$n${tag:+ ($tag)}: $runs runs in $(( $(date +%s) - t0 )) s, $(grep -o 'cov: [0-9]*' "$log" | tail -1) edges, corpus $(ls "$d/corpus/$n" | wc -l)"
[ $rc -eq 0 ] || grep -E "ERROR|runtime error|invariant failed|Test unit written" "$log" | head -5
exit $rc
