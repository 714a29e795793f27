#!/bin/sh
# severity_test.sh - CLI of `crashsim filter`, `crashsim severity` and
# `crashsim replay --vs-standard`: refusals, atomic output, file:line
# errors, exit codes, the JSON keys, and figures on the shipped recording.
. tests/cli_lib.sh
cs=build/crashsim
rec=tests/data/nhtsa-10146/v10146.EV5
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# synthetic CSVs: a 30 g x 80 ms half-sine from t = 0, 20 ms of zeros before
pulse() { # rate_hz file [3]
    awk -v fs="$1" -v three="$3" 'BEGIN {
        pi = 3.14159265358979; n = int(0.32 * fs + 0.5)
        if (three) print "time_s,accel_g,ay_g,az_g"; else print "time_s,accel_g"
        for (i = 0; i <= n; i++) {
            t = -0.02 + i / fs; a = (t >= 0 && t <= 0.08) ? -30 * sin(pi * t / 0.08) : 0
            if (three) printf "%.6f,%.6f,%.6f,%.6f\n", t, a, a / 4, 0; else printf "%.6f,%.6f\n", t, a
        }}' > "$2"
}
# the first number under KEY in a one-line JSON file
json_num() { grep -o "\"$1\": [-0-9.e]*" "$2" | head -n 1 | sed 's/.*: //'; }
pulse 10000 "$tmp/p.csv"
pulse 10000 "$tmp/p3.csv" 3
pulse 1000 "$tmp/slow.csv"

# --- filter: refusals and exit codes
expect_status 2 $cs filter "$tmp/p.csv"
expect_status 2 $cs filter --cfc 100 "$tmp/p.csv"
expect_status 2 $cs filter --cfc 60 "$tmp/p.csv" --bogus
expect_status 1 $cs filter --cfc 60 "$tmp/missing.csv"
expect_status 1 $cs filter --cfc 180 "$tmp/slow.csv"
$cs filter --cfc 180 "$tmp/slow.csv" >"$tmp/out" 2>"$tmp/err"
grep -q "1000 Hz is too low for CFC 180" "$tmp/err" && grep -q "1800 Hz" "$tmp/err" && pass || flunk "rate message: $(cat "$tmp/err")"
[ ! -s "$tmp/out" ] && pass || flunk "refused filter wrote to stdout"
expect_status 0 $cs filter --cfc 60 "$tmp/slow.csv"   # 1000 Hz >= 10 x 60

# --- filter -o: atomic, nothing left behind on error, an old file survives
echo "old content" > "$tmp/keep.csv"
expect_status 1 $cs filter --cfc 180 "$tmp/slow.csv" -o "$tmp/keep.csv"
[ "$(cat "$tmp/keep.csv")" = "old content" ] && pass || flunk "failed filter touched the existing -o file"
expect_status 3 $cs filter --cfc 60 "$tmp/p.csv" -o "$tmp/nodir/x.csv"
[ -z "$(ls "$tmp" | grep '\.tmp\.')" ] && pass || flunk "temporary file left behind"
expect_status 0 $cs filter --cfc 60 "$tmp/p.csv" -o "$tmp/f.csv"
[ "$(wc -l < "$tmp/f.csv")" -eq "$(wc -l < "$tmp/p.csv")" ] && pass || flunk "filter lost samples"
# the renamed temporary file gets the usual mode, not mkstemp's 0600
want=$(printf '%o' $((0666 & ~$(umask))))
[ "$(stat -c %a "$tmp/f.csv")" = "$want" ] && pass || flunk "-o mode $(stat -c %a "$tmp/f.csv"), want $want"
[ "$(head -n 1 "$tmp/f.csv")" = "time_s,accel_g" ] && pass || flunk "filter header: $(head -n 1 "$tmp/f.csv")"
# the same time base, row by row
cut -d, -f1 "$tmp/p.csv" | tail -n +2 | awk '{printf "%.6f\n", $1}' > "$tmp/t1"
cut -d, -f1 "$tmp/f.csv" | tail -n +2 | awk '{printf "%.6f\n", $1}' > "$tmp/t2"
cmp -s "$tmp/t1" "$tmp/t2" && pass || flunk "filter changed the time base"
# stdout and -o carry the same bytes
$cs filter --cfc 60 "$tmp/p.csv" > "$tmp/f2.csv" && cmp -s "$tmp/f.csv" "$tmp/f2.csv" && pass || flunk "-o differs from stdout"
# CFC 60 barely touches an 80 ms half-sine: peak within 0.5 %
awk -F, 'NR > 1 && $2 < m {m = $2} END {exit !(m < -29.85 && m > -30.15)}' "$tmp/f.csv" && pass || flunk "CFC 60 peak of the half-sine"
# three axes in, three out
expect_status 0 $cs filter --cfc 180 "$tmp/p3.csv" -o "$tmp/f3.csv"
[ "$(head -n 1 "$tmp/f3.csv")" = "time_s,accel_g,ay_g,az_g" ] && pass || flunk "3-axis header: $(head -n 1 "$tmp/f3.csv")"
# ISO variant: runs and differs from SAE in the last digits
expect_status 0 $cs filter --cfc 60 --iso6487 "$tmp/p.csv" -o "$tmp/iso.csv"
cmp -s "$tmp/iso.csv" "$tmp/f.csv" && flunk "--iso6487 gave the SAE result" || pass

# --- errors name the file and line, print nothing on stdout
sed '6s/.*/0.1,abc/' "$tmp/p.csv" > "$tmp/bad.csv"
$cs filter --cfc 60 "$tmp/bad.csv" -o "$tmp/bad_out.csv" >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc -eq 1 ] && grep -q "bad.csv:6" "$tmp/err" && pass || flunk "filter bad line: rc $rc, $(cat "$tmp/err")"
[ ! -e "$tmp/bad_out.csv" ] && [ ! -s "$tmp/out" ] && pass || flunk "filter of a bad file wrote output"
$cs severity "$tmp/bad.csv" >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc -eq 1 ] && grep -q "bad.csv:6" "$tmp/err" && [ ! -s "$tmp/out" ] && pass || flunk "severity bad line: rc $rc, $(cat "$tmp/err")"

# --- severity: options and refusals
expect_status 2 $cs severity
expect_status 2 $cs severity "$tmp/p.csv" --asi-method 2012
expect_status 2 $cs severity "$tmp/p.csv" --v0 -3
expect_status 1 $cs severity "$tmp/slow.csv"
$cs severity "$tmp/slow.csv" >"$tmp/out" 2>"$tmp/err"
grep -q "1800 Hz" "$tmp/err" && [ ! -s "$tmp/out" ] && pass || flunk "severity rate message: $(cat "$tmp/err")"

# --- severity --json: the keys, nulls with reasons
$cs severity "$tmp/p.csv" --json > "$tmp/s.json" || flunk "severity --json failed"
for k in asi asi_time_s asi_class thiv_kmh phd_g oiv_ms ora_g delta_v_kmh max_crush_m t_max_crush_s \
         rebound_kmh residual_crush_m peak_g cfc null_reasons; do
    grep -q "\"$k\": " "$tmp/s.json" && pass || flunk "severity JSON lacks $k"
done
grep -q '"max_crush_m": null' "$tmp/s.json" && grep -q '"max_crush_m": "needs the impact speed' "$tmp/s.json" \
    && pass || flunk "no v0: crush null with its reason"
$cs severity "$tmp/p.csv" --json --v0 40 > "$tmp/s40.json"
grep -q '"max_crush_m": [0-9]' "$tmp/s40.json" && pass || flunk "--v0 gives a crush"
# ASI of the half-sine: 30 g x (2D/(pi w)) sin(pi w/(2D)) / 12 = 2.1173 (D = 80 ms, w = 50 ms)
asi=$(json_num asi "$tmp/s.json")
awk -v s="$asi" 'BEGIN {exit !(s > 2.1168 && s < 2.1178)}' && pass || flunk "half-sine ASI: $asi"
$cs severity "$tmp/p.csv" --json --asi-method 2010 | grep -q '"asi_method": 2010' && pass || flunk "2010 method"
# a JSON parser that is not ours must accept the output (.ci/run installs python3)
python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$tmp/s40.json" && pass || flunk "invalid JSON (python3's json)"

# the ASI clamp count: a 5000 g block of 5 ms saturates the 50 ms window (4194 g at 10 kHz, firmware/asi.h)
awk 'BEGIN { print "time_s,accel_g"; for (i = -200; i <= 3000; i++) printf "%.4f,%d\n", i / 10000, (i >= 100 && i < 150) ? -5000 : 0 }' >"$tmp/clip.csv"
$cs severity "$tmp/clip.csv" --json >"$tmp/clip.json"
n=$(json_num asi_clamped "$tmp/clip.json")
[ "${n:-0}" -gt 0 ] && pass || flunk "5000 g block: asi_clamped $n"
[ "$(json_num asi_clamped "$tmp/s.json")" = 0 ] && pass || flunk "half-sine: asi_clamped not 0"
$cs severity "$tmp/clip.csv" | grep -q "asi_clamped .* samples saturated" && pass || flunk "text names the clamped samples"

# --- the shipped NHTSA recording
$cs severity $rec --json > "$tmp/n.json" || flunk "severity of the NHTSA recording"
asi=$(json_num asi "$tmp/n.json")
awk -v a="$asi" 'BEGIN {exit !(a > 2 && a < 3)}' && pass || flunk "NHTSA ASI $asi outside 2-3"
grep -q '"asi_class": "above C"' "$tmp/n.json" && pass || flunk "NHTSA class"
grep -q '"residual_crush_m": [0-9]' "$tmp/n.json" && pass || flunk "NHTSA residual crush known"

# --- replay --vs-standard
$cs replay --vs-standard $rec > "$tmp/vs.txt" || flunk "vs-standard failed"
grep -q "(limit 2 %): within" "$tmp/vs.txt" && pass || flunk "vs-standard ASI not within 2 %"
grep -q "cfc_delay_s = 0.001198" "$tmp/vs.txt" && pass || flunk "vs-standard lag line"
$cs replay --vs-standard --json $rec | grep -q '"asi_ok": true' && pass || flunk "vs-standard JSON"
$cs replay --vs-standard "$tmp/p.csv" --v0 40 | grep -q "within" && pass || flunk "vs-standard on a synthetic pulse"
expect_status 1 $cs replay --vs-standard "$tmp/missing.csv"

done_checks severity_test
