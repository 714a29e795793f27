#!/bin/sh
# replay_test - `crashsim replay` from the outside: report keys, overrides,
# and bad input (exit != 0, "FILE:LINE: what" on stderr, nothing on stdout).
. tests/cli_lib.sh
CS=build/crashsim-f32
EV5=tests/data/nhtsa-10146/v10146.EV5
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# JSON: one line, the keys every report carries, plus the ones we promise
$CS replay $EV5 --json >"$tmp/out.json" 2>"$tmp/err"; rc=$?
[ $rc -eq 0 ] && pass || flunk "replay --json exit $rc: $(cat "$tmp/err")"
[ "$(wc -l <"$tmp/out.json")" -eq 1 ] && pass || flunk "JSON is not one line"
for k in trigger_time_s asi asi_time_s delta_v_kmh max_crush_m t_max_crush_s peak_g asi_class \
         rebound_kmh faults samples events v0_kmh mass_kg predictions; do
    grep -q "\"$k\":" "$tmp/out.json" && pass || flunk "JSON key $k missing"
done
grep -q '"v0_kmh":57.09' "$tmp/out.json" && pass || flunk "v0 from the EV5 header (57.0900002 in float)"
# first contact from the record's time axis (t = 0, the lab's contact switch), and crush counted
# from it: within 1% of the offline integration of `crashsim severity` (zero-phase CFC 180 from t = 0)
grep -q '"trigger_time_s":0,"origin":"contact","contact_input":true' "$tmp/out.json" && pass ||
    flunk "first contact not from the contact input: $(grep -o '"trigger_time_s":[^,]*,"origin":[^,]*' "$tmp/out.json")"
$CS severity $EV5 --json >"$tmp/sev.json" 2>/dev/null
c_rep=$(sed -n 's/.*"max_crush_m":\([0-9.e+-]*\).*/\1/p' "$tmp/out.json")
c_sev=$(sed -n 's/.*"max_crush_m": *\([0-9.e+-]*\).*/\1/p' "$tmp/sev.json")
awk -v a="$c_rep" -v b="$c_sev" 'BEGIN { d = (a - b) / b; if (d < 0) d = -d; exit !(b > 0 && d <= 0.01) }' && pass ||
    flunk "replay crush $c_rep m vs severity $c_sev m: beyond 1%"
echo "  NHTSA 10146: replay crush $c_rep m from contact, severity $c_sev m"
grep -q '"mass_kg":1719,' "$tmp/out.json" && pass || flunk "mass from the EV5 header"
# a JSON parser that is not ours must accept the output (.ci/run installs python3)
python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$tmp/out.json" && pass || flunk "JSON does not parse (python3's json)"
# the curve file names the same test: same report
$CS replay tests/data/nhtsa-10146/v10146.093 --json >"$tmp/out2.json" 2>/dev/null
cmp -s "$tmp/out.json" "$tmp/out2.json" && pass || flunk "replay of .093 differs from .EV5"

# text report for the engineer
$CS replay $EV5 >"$tmp/out.txt" 2>&1
for w in "ASI" "delta-V" "max crush" "rebound" "peak" "faults" "Logger console"; do
    grep -q "$w" "$tmp/out.txt" && pass || flunk "text report lacks '$w'"
done

# overrides
$CS replay $EV5 --json --v0 50 --mass 1500 >"$tmp/o.json" 2>/dev/null
grep -q '"v0_kmh":50,' "$tmp/o.json" && pass || flunk "--v0 50 not applied"
grep -q '"mass_kg":1500,' "$tmp/o.json" && pass || flunk "--mass 1500 not applied"
expect_status 2 $CS replay $EV5 --v0 fast
expect_status 2 $CS replay $EV5 --bogus
expect_status 2 $CS replay

# CSV without impact speed: crush unknown (null) with a note; with --v0 known
awk -F'\t' 'BEGIN{print "time_s,accel_g"} {print $1 "," $2}' tests/data/nhtsa-10146/v10146.093 >"$tmp/t.csv"
$CS replay "$tmp/t.csv" --json >"$tmp/c.json" 2>/dev/null
grep -q '"max_crush_m":null' "$tmp/c.json" && pass || flunk "crush not null without v0"
grep -q '"t_max_crush_s":null' "$tmp/c.json" && pass || flunk "crush time not null without v0"
grep -q '"note":"impact speed unknown' "$tmp/c.json" && pass || flunk "no note without v0"
$CS replay "$tmp/t.csv" >"$tmp/c.txt" 2>/dev/null
grep -q "max crush      unknown" "$tmp/c.txt" && pass || flunk "text: crush not marked unknown"
$CS replay "$tmp/t.csv" --json --v0 57.09 --mass 1719 >"$tmp/c2.json" 2>/dev/null
cmp -s "$tmp/c2.json" "$tmp/out.json" || {
    # only the source name may differ
    sed 's/"source":"[^"]*"//' "$tmp/c2.json" >"$tmp/a"; sed 's/"source":"[^"]*"//' "$tmp/out.json" >"$tmp/b"
    cmp -s "$tmp/a" "$tmp/b"
} && pass || flunk "CSV copy with --v0/--mass differs from the EV5 replay"

# the same samples as an ISO-MME test folder: the same report
m="$tmp/T10146"; mkdir -p "$m/Channel"
printf 'Data format edition number  :1.6\nMass test object 1          :1719\nVelocity test object 1      :57.09 km/h\n' >"$m/T10146.mme"
printf 'Number of channels          :1\nName of channel 001         :10VEHC0000LEACXP / crossmember\n' >"$m/Channel/T10146.chn"
{ printf 'Name of the channel         :crossmember\nUnit                        :g\n'
  printf 'Sampling interval           :0.0001\nTime of first sample        :-0.05\nNumber of samples           :3500\n'
  awk -F'\t' '{print $2}' tests/data/nhtsa-10146/v10146.093; } >"$m/Channel/T10146.001"
$CS replay "$m" --json >"$tmp/m.json" 2>"$tmp/m.err" && pass || flunk "ISO-MME replay: $(cat "$tmp/m.err")"
sed 's/"source":"[^"]*"//' "$tmp/m.json" >"$tmp/a"; sed 's/"source":"[^"]*"//' "$tmp/out.json" >"$tmp/b"
cmp -s "$tmp/a" "$tmp/b" && pass || flunk "ISO-MME replay differs from the EV5 replay"

# a record that starts after first contact has no contact input: the detected onset, said so
awk -F, 'NR == 1 { print; next } { printf "%.6f,%s\n", $1 + 0.0501, $2 }' "$tmp/t.csv" >"$tmp/late.csv"
$CS replay "$tmp/late.csv" --json --v0 57.09 >"$tmp/late.json" 2>/dev/null
grep -q '"origin":"onset","contact_input":false' "$tmp/late.json" && pass || flunk "record after contact: origin not the onset"
$CS replay "$tmp/late.csv" --v0 57.09 2>/dev/null | grep -q "(detected onset, no contact switch; trigger fired" && pass ||
    flunk "text report does not name the detected onset"
$CS replay $EV5 2>/dev/null | grep -q "first contact at t = +0.0000 s (contact switch; trigger fired" && pass ||
    flunk "text report does not name the contact switch"

# realtime pacing gives the same report
head -n 501 "$tmp/t.csv" >"$tmp/short.csv"
$CS replay "$tmp/short.csv" --json >"$tmp/s1" 2>/dev/null
$CS replay "$tmp/short.csv" --json --realtime >"$tmp/s2" 2>/dev/null
cmp -s "$tmp/s1" "$tmp/s2" && pass || flunk "--realtime changes the report"

# bad input: exit != 0, FILE:LINE on stderr, empty stdout
bad() { # NAME FILE LINE WHAT
    $CS replay "$2" --json >"$tmp/bo" 2>"$tmp/be"; rc=$?
    [ $rc -ne 0 ] && pass || flunk "$1: exit 0"
    [ ! -s "$tmp/bo" ] && pass || flunk "$1: stdout not empty"
    grep -q "$2:$3: .*$4" "$tmp/be" && pass || flunk "$1: stderr '$(cat "$tmp/be")' lacks '$2:$3: ...$4'"
}
printf 'time_s,accel_g\n0,0\n0.0001,0\n0.0002,x\n' >"$tmp/bad1.csv"
bad "malformed line" "$tmp/bad1.csv" 4 "not a finite number"
printf 'time_s,accel_g\n0.000,0\n0.001,0\n0.002,0\n0.003,0\n0.005,0\n0.006,0\n' >"$tmp/bad2.csv"
bad "irregular step" "$tmp/bad2.csv" 6 "irregular time step"
printf '0,0\n0.001,0\n' >"$tmp/bad3.csv"
bad "no header" "$tmp/bad3.csv" 1 "missing header"
$CS replay "$tmp/missing.csv" >"$tmp/bo" 2>"$tmp/be"; rc=$?
[ $rc -ne 0 ] && [ ! -s "$tmp/bo" ] && grep -q "$tmp/missing.csv" "$tmp/be" && pass || flunk "missing file"

# a CSV file and an EV5 curve stream (constant memory): report and stderr
# byte for byte as with the whole record read first (--whole)
for f in $EV5 tests/data/nhtsa-10146/v10146.093 "$tmp/t.csv"; do
    for j in "" --json; do
        $CS replay "$f" $j >"$tmp/st" 2>"$tmp/ste"; a=$?
        $CS replay "$f" $j --whole >"$tmp/wh" 2>"$tmp/whe"; b=$?
        [ $a -eq $b ] && cmp -s "$tmp/st" "$tmp/wh" && cmp -s "$tmp/ste" "$tmp/whe" && pass ||
            flunk "replay $f $j: streamed and whole differ"
    done
done
# a bad row the stream meets while the logger runs (line 3000 of 3500): exit 1,
# FILE:LINE on stderr, no partial report
cp $EV5 "$tmp/b.EV5"
awk 'NR == 3000 { print "0.2499\tzz"; next } { print }' tests/data/nhtsa-10146/v10146.093 >"$tmp/b.093"
$CS replay "$tmp/b.EV5" >"$tmp/bo" 2>"$tmp/be"; rc=$?
[ $rc -eq 1 ] && [ ! -s "$tmp/bo" ] && grep -q "$tmp/b.093:3000: time .* or value .zz. is not a finite number" "$tmp/be" &&
    pass || flunk "bad row mid-stream: exit $rc, stdout $(wc -c <"$tmp/bo") bytes, stderr $(cat "$tmp/be")"

# --inject from the command line: the faults the host HAL injects are the
# report's (counted, and in the JSON); every sample missing is exit 4 with
# the report written ("No impact detected" would be a lie: all_faulty)
$CS replay $EV5 --json --inject spike=-1999@0.2 --inject clip=40 >"$tmp/f.json" 2>"$tmp/fe" && pass || flunk "replay --inject: $(cat "$tmp/fe")"
grep -q '"all_faulty":false' "$tmp/f.json" && ! cmp -s "$tmp/f.json" "$tmp/out.json" && pass || flunk "--inject changed nothing"
$CS replay $EV5 --json --inject missing=100000000 >"$tmp/m4.json" 2>/dev/null; rc=$?
[ $rc -eq 4 ] && grep -q '"all_faulty":true' "$tmp/m4.json" && pass || flunk "every sample missing: exit $rc, $(head -c 200 "$tmp/m4.json")"
expect_status 2 $CS replay $EV5 --inject warp=3
expect_status 2 $CS replay $EV5 --inject

done_checks replay_test
