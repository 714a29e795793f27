#!/bin/sh
# simulate_test - `crashsim simulate` and `crashsim predict` end to end:
# output formats, consistency between CSV and JSON, closed-form scaling,
# and clean failures (exit status, stderr with file:line, nothing on stdout,
# no file written).
. tests/cli_lib.sh
CS=build/crashsim
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT

cat >"$d/t33.model" <<'M'
# Table 3.3, constant LPM (Huang's route)
model = msd1
mass_kg = 873
k = 321540
c = 33.5
v0_kmh = 35
M
cat >"$d/a1.model" <<'M'
model = msd2   # Table A.1 case 4
m1_kg = 654.75
m2_kg = 218.25
k1 = 74681
c1 = 18176
k2 = 45821
c2 = 11196
v0_kmh = 35
M
cat >"$d/f1.model" <<'M'
model = pwlpm  # Table F.1, calibrated to the FSCT
mass_kg = 1739
v0_kmh = 56
k1 = 7195
k2 = 7210
k3 = 25386
k4 = 711060
x1_m = 0.0526
x2_m = 0.1023
cm_m = 0.7551
c1 = 59444
c2 = 51590
c3 = 4997
c4 = 1382
v1_ms = 7.0585
v2_ms = 8.9272
vcal_kmh = 56
M

# readable summary
out=$($CS simulate "$d/t33.model")
echo "$out" | grep -q "vehicle *max crush 0\.50[0-9]* m at 0\.08" && pass || flunk "summary: $out"

# JSON keys
j=$($CS simulate "$d/a1.model" --json)
for k in '"masses": \[' '"name": "chassis"' '"name": "compartment"' '"max_crush_m": ' '"t_max_crush_s": ' '"rebound_kmh": ' '"asi": '; do
    echo "$j" | grep -q "$k" && pass || flunk "json lacks $k: $j"
done

# CSV: header, first row, and its maximum against the JSON summary
$CS simulate "$d/t33.model" -o "$d/t33.csv" >"$d/stdout" && pass || flunk "simulate -o"
[ ! -s "$d/stdout" ] && pass || flunk "-o alone prints nothing"
[ "$(head -n 1 "$d/t33.csv")" = "time_s,x_m,v_ms,a_g,contact_force_n" ] && pass || flunk "single-mass header: $(head -n 1 "$d/t33.csv")"
awk -F, 'NR==2 { exit !($1 == 0 && $2 == 0 && ($3 - 35/3.6)^2 < 1e-12) }' "$d/t33.csv" && pass || flunk "first row: $(sed -n 2p "$d/t33.csv")"
xmax=$(awk -F, 'NR > 1 && $2 > m { m = $2 } END { printf "%.6f", m }' "$d/t33.csv")
jmax=$($CS simulate "$d/t33.model" --json | sed 's/.*"max_crush_m": \([0-9.e-]*\).*/\1/')
awk -v a="$xmax" -v b="$jmax" 'BEGIN { exit !((a - b)^2 < 1e-12) }' && pass || flunk "CSV max x $xmax vs JSON $jmax"
$CS simulate "$d/a1.model" -o "$d/a1.csv" --dt 0.001 --t-end 0.2 >/dev/null && pass || flunk "msd2 csv"
[ "$(head -n 1 "$d/a1.csv")" = "time_s,chassis_x_m,chassis_v_ms,chassis_a_g,compartment_x_m,compartment_v_ms,compartment_a_g,contact_force_n" ] && pass || flunk "msd2 header: $(head -n 1 "$d/a1.csv")"
[ "$(wc -l <"$d/a1.csv")" -eq 202 ] && pass || flunk "--t-end 0.2 at --dt 0.001 gives 201 rows: $(wc -l <"$d/a1.csv")"

# linear Kelvin model: crush scales with v0 (closed form x_max = v0 e^.. / wd)
c35=$($CS simulate "$d/t33.model" --json | sed 's/.*"max_crush_m": \([0-9.e-]*\).*/\1/')
c70=$($CS simulate "$d/t33.model" --v0 70 --json | sed 's/.*"max_crush_m": \([0-9.e-]*\).*/\1/')
awk -v a="$c35" -v b="$c70" 'BEGIN { r = b / a; exit !(r > 1.998 && r < 2.002) }' && pass || flunk "--v0 70 doubles the crush: $c35 -> $c70"

# predict: one row per speed, crush rising
p=$($CS predict "$d/f1.model" --v0 40,48,56,64,72)
[ "$(echo "$p" | grep -c '^ *[0-9][0-9]\.0 ')" -eq 5 ] && pass || flunk "predict rows: $p"
echo "$p" | awk '/^ *[0-9][0-9]\.0 / { if (n && $2 <= last) bad = 1; last = $2; n++ } END { exit bad || n != 5 }' && pass || flunk "crush rises with speed: $p"
pj=$($CS predict "$d/f1.model" --v0 40,56 --json)
echo "$pj" | grep -q '"predictions": \[{"v0_kmh": 40, "max_crush_m": ' && pass || flunk "predict json: $pj"
echo "$pj" | grep -q '"extrapolate": true' && pass || flunk "predict uses F.6 by default: $pj"

# failures: status, stderr, nothing on stdout, no file
bad() { # WANT_STATUS STDERR_PATTERN CMD...
    want=$1; pat=$2; shift 2
    "$@" >"$d/o" 2>"$d/e"; got=$?
    [ "$got" -eq "$want" ] && pass || flunk "exit $got, want $want: $*"
    [ ! -s "$d/o" ] && pass || flunk "stdout not empty: $*"
    grep -q -- "$pat" "$d/e" && pass || flunk "stderr lacks '$pat': $(cat "$d/e")"
}
sed 's/^x2_m = .*/x2_m = 0.04/' "$d/f1.model" >"$d/bad.model"
bad 1 "bad.model:9: x2_m: knots out of order" $CS simulate "$d/bad.model" -o "$d/never.csv"
[ ! -e "$d/never.csv" ] && [ ! -e "$d/never.csv.tmp" ] && pass || flunk "no CSV after an error"
sed 's/^k3 = .*/k3 = 2x5/' "$d/f1.model" >"$d/bad2.model"
bad 1 "bad2.model:6: value of k3 is not a finite number" $CS simulate "$d/bad2.model"
bad 1 "no-such.model: cannot open" $CS simulate "$d/no-such.model"
bad 2 "usage" $CS simulate "$d/t33.model" --bogus
bad 2 "--v0" $CS simulate "$d/t33.model" --v0 fast
bad 2 "bad speed list" $CS predict "$d/f1.model" --v0 40,,56
bad 2 "usage" $CS predict "$d/f1.model"
bad 3 "out.csv: cannot create: .*no/such/dir: No such file" $CS simulate "$d/t33.model" -o "$d/no/such/dir/out.csv"
done_checks simulate_test
