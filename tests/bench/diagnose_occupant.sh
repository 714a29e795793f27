#!/bin/sh
# diagnose_occupant.sh - crashsim diagnose with an occupant channel (the
# whole catalogue plus restraint_slack's two-channel fits) on synthetic
# occupant case 32 (moderate slack, 10 kHz) trimmed to 0.15 s after impact, against the same
# record without --occupant; prints the CPU seconds of each (goal: under 10 s).
set -e
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
build/crashsynth 32 "$tmp/full.csv" >/dev/null
awk -F, 'NR == 1 || $1 <= 0.15' "$tmp/full.csv" > "$tmp/c.csv"
awk -F, 'NR == 1 || $1 <= 0.15' "$tmp/full.csv.occ.csv" > "$tmp/o.csv"
val() { grep "^$1 = " "$tmp/full.csv.truth" | cut -d' ' -f3; }
n=$(($(wc -l < "$tmp/c.csv") - 1))
set -- --mass "$(val mass_kg)" --v0 "$(val v0_kmh)"
t=$( { /usr/bin/time -f %U build/crashsim diagnose "$tmp/c.csv" "$@" --occupant "$tmp/o.csv" --occupant-kg "$(val occupant_kg)" >/dev/null; } 2>&1 )
echo "diagnose --occupant: 0.15 s at 10 kHz ($n samples per channel), 6 extensions + restraint_slack: $t s CPU"
t=$( { /usr/bin/time -f %U build/crashsim diagnose "$tmp/c.csv" "$@" >/dev/null; } 2>&1 )
echo "diagnose without --occupant, same record: $t s CPU"
