#!/bin/sh
# diagnose_occupant_test.sh - restraint_slack: `crashsim diagnose --occupant`
# on the generator's two-channel cases (tests/proof: its own RK4 truth and
# belt law, not the code under test). The references are the generator's
# truth files: the slack it was built with, and zero slack for a control.
. tests/cli_lib.sh
bin=build/crashsim
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
val() { grep "^$1 = " "$2" | cut -d' ' -f3; }
run() { # case [options]: write it, diagnose both channels into $tmp/jN
    c=$1; shift
    build/crashsynth "$c" "$tmp/c$c.csv" >/dev/null
    t="$tmp/c$c.csv.truth"
    $bin diagnose "$tmp/c$c.csv" --mass "$(val mass_kg "$t")" --v0 "$(val v0_kmh "$t")" \
        --occupant "$tmp/c$c.csv.occ.csv" --occupant-kg "$(val occupant_kg "$t")" --json "$@" >"$tmp/j$c" 2>"$tmp/e$c"
}

# case 33, the occupant block's clear slack (4.9 mm, 15% of the occupant
# pulse's peak): found, slack_m within 10% and the belt frequency within 10%
# of the truth, the occupant channel's RMSE at least halved
run 33 --out "$tmp/out" && pass || flunk "diagnose case 33: $(cat "$tmp/e33")"
grep -q '"finding": "restraint_slack"' "$tmp/j33" && pass || flunk "case 33: $(grep '"finding"' "$tmp/j33")"
got=$(sed -n 's/.*"params": {"slack_m": \([0-9.e-]*\).*/\1/p' "$tmp/j33" | tail -1)
awk -v g="$got" -v w="$(val slack_m "$tmp/c33.csv.truth")" 'BEGIN { exit !(g != "" && (g - w) / w < 0.1 && (w - g) / w < 0.1) }' \
    && pass || flunk "case 33: slack_m $got, truth $(val slack_m "$tmp/c33.csv.truth")"
got=$(sed -n 's/.*"restraint_frequency_hz": \([0-9.e-]*\).*/\1/p' "$tmp/j33" | tail -1)
awk -v g="$got" -v w="$(val restraint_frequency_hz "$tmp/c33.csv.truth")" 'BEGIN { exit !(g != "" && (g - w) / w < 0.1 && (w - g) / w < 0.1) }' \
    && pass || flunk "case 33: restraint_frequency_hz $got, truth $(val restraint_frequency_hz "$tmp/c33.csv.truth")"
b=$(sed -n 's/.*"fit_occupant": {"rmse_before_g": \([0-9.e-]*\), "rmse_after_g": \([0-9.e-]*\).*/\1 \2/p' "$tmp/j33")
echo "$b" | awk '{ exit !(NF == 2 && $2 < 0.5 * $1) }' && pass || flunk "case 33: occupant rmse before/after $b"
# the augmented model file is a restraint_slack model that simulate runs, occupant included
grep -q '^model = restraint_slack' "$tmp/out/augmented.model" && pass || flunk "augmented.model kind"
$bin simulate "$tmp/out/augmented.model" >"$tmp/sim" 2>&1 && grep -q occupant "$tmp/sim" && pass || flunk "simulate augmented.model: $(cat "$tmp/sim")"

# occupant control 34: an occupant on a belt without slack gives no restraint_slack finding
run 34 && pass || flunk "diagnose case 34: $(cat "$tmp/e34")"
grep -q '"finding": "restraint_slack"' "$tmp/j34" && flunk "control 34: restraint_slack found" || pass
grep -q '"occupant_channel": true' "$tmp/j34" && pass || flunk "control 34: occupant channel not used"

# occupant control 35 (99 kg on a 2001 kg car, no slack): the belt's pull
# on the body is a load no crush law holds, and before the vehicle models
# carried the occupant's measured load it was taken for a zero shift. The
# truth has none
run 35 --out "$tmp/o35" --report "$tmp/r35" && pass || flunk "diagnose case 35: $(cat "$tmp/e35")"
grep -q '"finding": "none"' "$tmp/j35" && pass || flunk "control 35: $(grep '"finding"' "$tmp/j35")"
got=$(sed -n 's/.*"vehicle_models_carry_load_kg": \([0-9.e-]*\).*/\1/p' "$tmp/j35")
awk -v g="$got" -v w="$(val occupant_kg "$tmp/c35.csv.truth")" 'BEGIN { exit !(g != "" && g - w < 1e-3 && w - g < 1e-3) }' \
    && pass || flunk "control 35: the load carried is $got kg, the occupant $(val occupant_kg "$tmp/c35.csv.truth") kg"
# the outputs say so: both model files (which cannot hold the load) and the report
for f in o35/base.model o35/augmented.model r35/index.html; do
    grep -q "measured belt load" "$tmp/$f" && pass || flunk "control 35: $f does not name the occupant's load"
done

# without --occupant the extension is not offered
m=$(val mass_kg "$tmp/c33.csv.truth"); v=$(val v0_kmh "$tmp/c33.csv.truth")
$bin diagnose "$tmp/c33.csv" --mass "$m" --v0 "$v" --json >"$tmp/jn" 2>/dev/null
grep -q '"occupant_channel": false' "$tmp/jn" && pass || flunk "no occupant: occupant_channel not false"
grep -q 'restraint_slack' "$tmp/jn" && flunk "no occupant: restraint_slack offered" || pass

# bad occupant input: the file named on stderr, nothing on stdout, exit 1
out=$($bin diagnose "$tmp/c33.csv" --mass "$m" --v0 "$v" --occupant "$tmp/none.csv" 2>"$tmp/err"); rc=$?
[ $rc -eq 1 ] && [ -z "$out" ] && grep -q "none.csv" "$tmp/err" && pass || flunk "missing occupant file: rc $rc"
awk -F, 'NR == 1 || NR % 2 == 0' "$tmp/c33.csv.occ.csv" >"$tmp/half.csv"   # half the rate
out=$($bin diagnose "$tmp/c33.csv" --mass "$m" --v0 "$v" --occupant "$tmp/half.csv" 2>"$tmp/err"); rc=$?
[ $rc -eq 1 ] && [ -z "$out" ] && grep -q "same rate" "$tmp/err" && pass || flunk "occupant at another rate: rc $rc $(cat "$tmp/err")"
expect_status 2 $bin diagnose "$tmp/c33.csv" --occupant "$tmp/c33.csv.occ.csv" --occupant-kg -5
done_checks diagnose_occupant_test
