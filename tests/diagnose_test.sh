#!/bin/sh
# diagnose_test.sh - crashsim diagnose on the command line, and the proof's
# logic on a small subset (make prove runs the whole set).
. tests/cli_lib.sh
bin=build/crashsim
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# bad input: non-zero exit, the file named, nothing on stdout
out=$($bin diagnose "$tmp/missing.csv" --mass 1500 --v0 50 2>"$tmp/err"); rc=$?
[ $rc -ne 0 ] && [ -z "$out" ] && grep -q "missing.csv" "$tmp/err" && pass || flunk "missing file: rc $rc"
printf 'time_s,accel_g\n0,1\nx,2\n' > "$tmp/bad.csv"
out=$($bin diagnose "$tmp/bad.csv" --mass 1500 --v0 50 2>"$tmp/err"); rc=$?
[ $rc -ne 0 ] && [ -z "$out" ] && grep -q "bad.csv:3" "$tmp/err" && pass || flunk "bad line: rc $rc $(cat "$tmp/err")"
expect_status 2 $bin diagnose
expect_status 2 $bin diagnose x.csv --mass -3

# a synthetic clear sensor offset (case 35): JSON keys, the finding, outputs
build/crashsynth 35 "$tmp/c35.csv" >/dev/null
$bin diagnose "$tmp/c35.csv" --mass 2001.2 --v0 63.2 --json --out "$tmp/out" --report "$tmp/rep" >"$tmp/j" 2>"$tmp/err"
rc=$?; [ $rc -eq 0 ] && pass || flunk "diagnose case 35: rc $rc $(cat "$tmp/err")"
for k in finding complete explanation mismatch candidates params fit_before fit_after rmse_accel_g rmse_vel_kmh \
         rmse_disp_cm sg_m sg_p sg_c delta_ic effect; do
    grep -q "\"$k\":" "$tmp/j" && pass || flunk "JSON key $k missing"
done
grep -q '"finding": "sensor_offset"' "$tmp/j" && pass || flunk "case 35 (offset 18.8% of peak): $(grep finding "$tmp/j")"
[ -s "$tmp/out/base.model" ] && [ -s "$tmp/out/augmented.model" ] && pass || flunk "model files"
[ -s "$tmp/rep/index.html" ] && [ -s "$tmp/rep/residual.svg" ] && pass || flunk "report files"
if $bin simulate "$tmp/out/augmented.model" >/dev/null 2>"$tmp/err"; then pass; else flunk "simulate augmented.model: $(cat "$tmp/err")"; fi

# the proof's scorer on a subset: runs, prints every section
build/prove $bin "$tmp" 0 21 31 39 56 >"$tmp/p" 2>&1
for s in "confusion matrix" "correct attribution" "false alarms on controls" "mismatch windows on target" \
         "improving the acceleration RMSE" "parameter recovery"; do
    grep -q "$s" "$tmp/p" && pass || flunk "prove output lacks '$s'"
done
done_checks diagnose_test
