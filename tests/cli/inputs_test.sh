#!/bin/sh
# inputs_test - input edges from the outside: `-` as standard input, CSV
# columns and separators, the one limits table (io/limits.h) applied to file
# and command-line values alike, NUL bytes, byte order marks, endless input.
. tests/cli_lib.sh
CS=build/crashsim
EV5=tests/data/nhtsa-10146/v10146.EV5
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
strip() { sed 's/"source":"[^"]*"//; s/"file": "[^"]*"//; s/"text": "[^"]*"//'; }

# standard input: the same figures as the file
awk -F'\t' 'BEGIN{print "time_s,accel_g"} {print $1 "," $2}' tests/data/nhtsa-10146/v10146.093 >"$tmp/t.csv"
for cmd in replay severity; do
    $CS $cmd "$tmp/t.csv" --json --v0 57.09 --mass 1719 | strip >"$tmp/a"
    $CS $cmd - --json --v0 57.09 --mass 1719 <"$tmp/t.csv" | strip >"$tmp/b"
    [ -s "$tmp/a" ] && cmp -s "$tmp/a" "$tmp/b" && pass || flunk "$cmd - (standard input) differs from the file"
done
$CS filter --cfc 60 - <"$tmp/t.csv" >"$tmp/f1" && $CS filter --cfc 60 "$tmp/t.csv" >"$tmp/f2" && cmp -s "$tmp/f1" "$tmp/f2" &&
    pass || flunk "filter - differs from the file"
$CS severity - --json <"$tmp/t.csv" | grep -q '"file": "standard input"' && pass || flunk "standard input named so"

# a lab's CSV: named columns with units, `;` and decimal commas, tabs, units given
awk -F'\t' 'BEGIN{print "# exported\nTime (s),ACXD (g)"} {print $1 "," $2}' tests/data/nhtsa-10146/v10146.093 >"$tmp/lab.csv"
awk -F'\t' 'BEGIN{print "Zeit [ms];Temp [C];ACXD [m/s^2]"} {t=$1*1000; a=$2*9.80665; s=sprintf("%.4f;20;%.10g", t, a); gsub(/\./, ",", s); print s}' \
    tests/data/nhtsa-10146/v10146.093 >"$tmp/semi.csv"
awk -F'\t' 'BEGIN{print "t\tx"} {print $1 "\t" $2}' tests/data/nhtsa-10146/v10146.093 >"$tmp/tab.csv"
$CS severity "$tmp/t.csv" --json --v0 57.09 | strip >"$tmp/ref"
$CS severity "$tmp/lab.csv" --json --v0 57.09 | strip >"$tmp/a"
cmp -s "$tmp/ref" "$tmp/a" && pass || flunk "Time (s),ACXD (g) differs from time_s,accel_g"
$CS severity "$tmp/semi.csv" --json --v0 57.09 --accel-col 3 >"$tmp/a" 2>"$tmp/e"
grep -q '"max_crush_m": 0.750' "$tmp/a" && pass || flunk "; with decimal commas, ms, m/s^2, --accel-col 3: $(cat "$tmp/e")"
$CS severity "$tmp/semi.csv" --json --v0 57.09 --accel-col ACXD | strip >"$tmp/b"
strip <"$tmp/a" | cmp -s - "$tmp/b" && pass || flunk "--accel-col by name and by number differ"
expect_status 1 $CS severity "$tmp/tab.csv"
$CS severity "$tmp/tab.csv" 2>&1 | grep -q "tab.csv:1: column 1 \`t\` names no unit" && pass || flunk "a column without a unit is named"
$CS severity "$tmp/tab.csv" --json --v0 57.09 --time-unit s --accel-unit g --accel-col x | strip >"$tmp/a"
cmp -s "$tmp/ref" "$tmp/a" && pass || flunk "tabs with --time-unit s --accel-unit g differ"

# the limits table, for files and options alike: file, line, field, limit
sed 's/|OTH|OTH|57.09|/|OTH|OTH|1e30|/' $EV5 >"$tmp/v.EV5"; cp tests/data/nhtsa-10146/v10146.093 "$tmp/v.093"
$CS replay "$tmp/v.EV5" >"$tmp/o" 2>"$tmp/e"; rc=$?
[ $rc -eq 1 ] && [ ! -s "$tmp/o" ] && grep -q "v.EV5:5: CLSSPD = 1e+30 km/h is outside the plausible speed 0.1..300 km/h" "$tmp/e" &&
    pass || flunk "CLSSPD 1e30: exit $rc $(cat "$tmp/e")"
$CS replay "$tmp/v.EV5" --v0 57.09 >/dev/null 2>"$tmp/e" && grep -q "ignored" "$tmp/e" && pass ||
    flunk "--v0 over CLSSPD 1e30 reads, saying the header's value is ignored: $(cat "$tmp/e")"
sed 's/|AF|1719|/|AF|1e30|/' $EV5 >"$tmp/v.EV5"
$CS severity "$tmp/v.EV5" 2>&1 | grep -q "v.EV5:7: VEHTWT = 1e+30 kg is outside the plausible mass" && pass || flunk "VEHTWT 1e30"
for opt in "--mass 1e30" "--mass 0" "--mass -5" "--v0 1e30" "--v0 0"; do
    $CS replay $EV5 $opt >"$tmp/o" 2>"$tmp/e"; rc=$?
    [ $rc -eq 2 ] && grep -q "is outside the plausible\|is not a number" "$tmp/e" && pass || flunk "replay $opt: exit $rc $(cat "$tmp/e")"
done
expect_status 2 $CS fit --model pwlpm $EV5 --mass 1e30
expect_status 2 $CS diagnose $EV5 --v0 1e30
sed 's/^k1 = .*/k1 = 1e30/' tests/target/f1.model >"$tmp/k.model"   # Table F.1 with k1 = 1e30 (line 8)
for cmd in "simulate $tmp/k.model" "replay $EV5 --model $tmp/k.model"; do
    $CS $cmd >"$tmp/o" 2>"$tmp/e"; rc=$?
    [ $rc -eq 1 ] && grep -q "k.model:8: k1 = 1e+30 is outside its range 10..1e+08 N/m, the plausible stiffness" "$tmp/e" &&
        pass || flunk "$cmd: k1 = 1e30: exit $rc $(cat "$tmp/e")"
done
printf '\357\273\277' | cat - "$tmp/k.model" | sed 's/^k1 = 1e30/k1 = 7195/' >"$tmp/bom.model"
$CS simulate "$tmp/bom.model" >/dev/null 2>"$tmp/e" && pass || flunk "a model file with a byte order mark: $(cat "$tmp/e")"

# a rate the logger cannot run at: the error names the file, not the test's title
awk 'BEGIN { print "time_s,accel_g"; for (i = 0; i < 500; i++) printf "%.3f,0\n", i * 1e-3 }' >"$tmp/slow.csv"
$CS replay "$tmp/slow.csv" 2>&1 | grep -q "^crashsim replay: $tmp/slow.csv: the logger cannot run at 1000 Hz" && pass ||
    flunk "rate error names the file: $($CS replay "$tmp/slow.csv" 2>&1)"
$CS replay $EV5 | grep -A1 "^Test set-up" | grep -q "vehicle into a rigid load-cell barrier; 1719 kg, 57.09 km/h" && pass ||
    flunk "replay's text report shows the set-up"

# NUL bytes and endless input
printf 'time_s,accel_g\n0,0\n0.0001,1\000junk\n' >"$tmp/nul.csv"
$CS replay "$tmp/nul.csv" 2>&1 | grep -q "nul.csv:3: NUL byte at column 9" && pass || flunk "NUL byte named with its line"
timeout 20 $CS replay /dev/zero >"$tmp/o" 2>"$tmp/e"; rc=$?
[ $rc -eq 1 ] && grep -q "/dev/zero:1: NUL byte" "$tmp/e" && pass || flunk "replay /dev/zero: exit $rc $(cat "$tmp/e")"
timeout 20 sh -c "tr '\\000' 1 </dev/zero | $CS replay -" >"$tmp/o" 2>"$tmp/e"; rc=$?
[ $rc -eq 1 ] && grep -q "standard input\|-:1: line longer than 4094 bytes" "$tmp/e" && pass ||
    flunk "an endless line on standard input: exit $rc $(cat "$tmp/e")"
done_checks inputs_test
