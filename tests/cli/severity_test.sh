#!/bin/sh
# severity_test.sh - CLI of `crashsim filter`, `crashsim severity` and
# `crashsim replay --vs-standard`: refusals, atomic output, file:line
# errors, exit codes, the JSON keys, and figures on the shipped recording.
. tests/cli_lib.sh
cs=${CS:-build/crashsim}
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

# OLC by a second algorithm: the occupant simulated forward (free flight to 65 mm, then a constant
# deceleration D until it moves with the car) and D found by bisection so that its relative travel
# ends at 300 mm; on the CFC 180 channel of filter (zero level: the mean before t = 0), from 57.09 km/h
$cs filter --cfc 180 $rec -o "$tmp/n180.csv"
olc_awk=$(awk -F, 'BEGIN { n = 0 } NR > 1 { t[n] = $1; a[n] = $2; n++ }
    function rel(D,   i, s, u, v, vo, free, du) {   # the relative travel where the occupant stops closing
        v = v0; vo = v0; s = 0; free = 1
        for (i = i0 + 1; i < n; i++) {
            v += 9.80665 * dt * 0.5 * (a[i - 1] + a[i] - 2 * z)
            if (!free) vo -= D * dt
            u = vo - v
            if (!free && u <= 0) return s
            s += u * dt
            if (free && s >= 0.065) free = 0
        }
        return 1e9
    }
    END { dt = t[1] - t[0]; v0 = 57.09 / 3.6
          for (i = 0; t[i] < 0; i++) { z += a[i]; m++ }; z /= m; i0 = i
          lo = 50; hi = 2000
          for (k = 0; k < 60; k++) { D = (lo + hi) / 2; if (rel(D) > 0.3) lo = D; else hi = D }
          printf "%.4f", D / 9.80665 }' "$tmp/n180.csv")
olc=$(json_num olc_g "$tmp/n.json")
awk -v a="$olc" -v b="$olc_awk" 'BEGIN { exit !(a > 0 && (a - b) / b < 0.005 && (b - a) / b < 0.005) }' && pass \
    || flunk "OLC $olc g, a forward simulation of the occupant gives $olc_awk g"
for k in hic15 hic36 clip3ms_g clip3ms_continuous_g olc_t1_s olc_t2_s asi_clamped; do
    grep -q "\"$k\": [0-9]" "$tmp/n.json" && pass || flunk "NHTSA JSON: $k not a number"
done
# HIC of a 10 kHz half-sine record (80 g x 10 ms) against the closed form (firmware/REFERENCE.md §12):
# w = 0.6702 x 10 ms, HIC = w (2 A T sin(x) / (pi w))^2.5 with x = 1.0528 -> 1148.6 (HIC15 = HIC36)
awk 'BEGIN { print "time_s,accel_g"; for (i = -200; i <= 2000; i++) { t = i / 10000;
             printf "%.4f,%.9f\n", t, (t >= 0 && t <= 0.01) ? 80 * sin(3.14159265358979 * t / 0.01) : 0 } }' >"$tmp/head.csv"
$cs severity "$tmp/head.csv" --json >"$tmp/h.json"
for k in hic15 hic36; do
    h=$(json_num $k "$tmp/h.json")
    awk -v h="$h" 'BEGIN { x = 1.052803; w = 2 * 0.01 * x / 3.14159265358979
        want = w * (2 * 80 * 0.01 * sin(x) / (3.14159265358979 * w)) ^ 2.5
        exit !(h > want * 0.995 && h < want * 1.005) }' && pass || flunk "$k of the half-sine: $h"
done
# below 10 kHz there is no CFC 1000: HIC unknown with the reason
$cs severity "$tmp/slow.csv" --json >/dev/null 2>&1   # 1000 Hz is refused outright (CFC 180)
awk 'BEGIN { print "time_s,accel_g"; for (i = -100; i <= 1500; i++) printf "%.5f,%.6f\n", i / 5000, (i >= 0 && i <= 400) ? -30 * sin(3.14159265 * i / 400) : 0 }' >"$tmp/p5k.csv"
$cs severity "$tmp/p5k.csv" --json >"$tmp/p5k.json"
grep -q '"hic15": null' "$tmp/p5k.json" && grep -q '"hic15": "needs CFC 1000, which needs at least 10000 Hz' "$tmp/p5k.json" \
    && pass || flunk "5 kHz: HIC15 null with its reason"

# --- filter --format mme: an ISO-MME folder; its samples are the CSV's, as printed
expect_status 2 $cs filter --cfc 180 $rec --format mme
expect_status 3 $cs filter --cfc 180 $rec --format mme -o "$tmp/no/T1"
$cs filter --cfc 180 "$tmp/p3.csv" --format mme -o "$tmp/T3" >"$tmp/o" && [ ! -s "$tmp/o" ] && pass || flunk "filter --format mme"
for f in T3.mme Channel/T3.chn Channel/T3.001 Channel/T3.002 Channel/T3.003; do
    [ -s "$tmp/T3/$f" ] && pass || flunk "ISO-MME folder lacks $f"
done
[ "$(grep -c '^Name of channel 00[123] *:10VEHC000000AC[XYZ]C / ' "$tmp/T3/Channel/T3.chn")" -eq 3 ] && pass \
    || flunk "three channels, class C last: $(cat "$tmp/T3/Channel/T3.chn")"
grep -q '^Channel frequency class *:180$' "$tmp/T3/Channel/T3.002" && pass || flunk "Channel frequency class 180"
$cs filter --cfc 180 "$tmp/p3.csv" -o "$tmp/f3b.csv"
for k in 1 2 3; do
    tail -n +2 "$tmp/f3b.csv" | cut -d, -f$((k + 1)) >"$tmp/col"
    grep -v ':' "$tmp/T3/Channel/T3.00$k" | cmp -s - "$tmp/col" && pass || flunk "channel $k: samples differ from the CSV's"
done
$cs severity "$tmp/T3" --json >"$tmp/t3.json" && grep -q '"asi": [0-9]' "$tmp/t3.json" && pass || flunk "the folder reads back"

# --- replay --vs-standard
$cs replay --vs-standard $rec > "$tmp/vs.txt" || flunk "vs-standard failed"
grep -q "(limit 2 %): within" "$tmp/vs.txt" && pass || flunk "vs-standard ASI not within 2 %"
grep -q "cfc_delay_s = 0.001198" "$tmp/vs.txt" && pass || flunk "vs-standard lag line"
$cs replay --vs-standard --json $rec | grep -q '"asi_ok": true' && pass || flunk "vs-standard JSON"
$cs replay --vs-standard "$tmp/p.csv" --v0 40 | grep -q "within" && pass || flunk "vs-standard on a synthetic pulse"
expect_status 1 $cs replay --vs-standard "$tmp/missing.csv"

done_checks severity_test
