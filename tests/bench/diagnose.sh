#!/bin/sh
# diagnose.sh - crashsim diagnose, whole catalogue, on a 0.15 s recording at
# 10 kHz (synthetic case 0 trimmed to 0.15 s after impact) and on the shipped
# NHTSA recording; prints the CPU seconds of each (goal: under 10 s).
set -e
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
build/crashsynth 0 "$tmp/full.csv" >/dev/null
awk -F, 'NR == 1 || $1 <= 0.15' "$tmp/full.csv" > "$tmp/c.csv"
n=$(($(wc -l < "$tmp/c.csv") - 1))
t=$( { /usr/bin/time -f %U build/crashsim diagnose "$tmp/c.csv" --mass $(grep "^mass_kg" "$tmp/full.csv.truth" | cut -d" " -f3) --v0 $(grep "^v0_kmh" "$tmp/full.csv.truth" | cut -d" " -f3) >/dev/null; } 2>&1 )
echo "diagnose: 0.15 s at 10 kHz ($n samples), 6 extensions: $t s CPU"
t=$( { /usr/bin/time -f %U build/crashsim diagnose tests/data/nhtsa-10146/v10146.EV5 >/dev/null; } 2>&1 )
echo "diagnose: NHTSA 10146 (0.3 s record, window capped at 0.25 s): $t s CPU"
