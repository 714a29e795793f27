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
# a bad start model: its file and line named, nothing on stdout, exit 1; a
# kind the vehicle channel's fits cannot start from is refused by name
build/crashsynth 17 "$tmp/c17.csv" >/dev/null
val() { grep "^$1 = " "$2" | cut -d' ' -f3; }
m17=$(val mass_kg "$tmp/c17.csv.truth"); v17=$(val v0_kmh "$tmp/c17.csv.truth")
printf 'model = pwlpm\nmass_kg = 1500\nk1 = soft\n' > "$tmp/bad.model"
out=$($bin diagnose "$tmp/c17.csv" --mass "$m17" --v0 "$v17" --start "$tmp/bad.model" 2>"$tmp/err"); rc=$?
[ $rc -eq 1 ] && [ -z "$out" ] && grep -q "bad.model:3" "$tmp/err" && pass || flunk "bad start model: rc $rc $(cat "$tmp/err")"
printf 'model = restraint_slack\n' > "$tmp/occ.model"
sed -e '/^#/d' -e '/^model =/d' -e '/^offset_g =/d' "$tmp/c17.csv.model" >> "$tmp/occ.model"   # the case's base
printf 'occupant_kg = 78\nrestraint_frequency_hz = 10\nrestraint_zeta = 0.2\nslack_m = 0.02\n' >> "$tmp/occ.model"
out=$($bin diagnose "$tmp/c17.csv" --mass "$m17" --v0 "$v17" --start "$tmp/occ.model" 2>"$tmp/err"); rc=$?
[ $rc -eq 1 ] && [ -z "$out" ] && grep -q "restraint_slack" "$tmp/err" && pass || flunk "occupant start model: rc $rc $(cat "$tmp/err")"

# the fixed set's clear sensor offset (case 17): JSON keys, the finding, outputs
$bin diagnose "$tmp/c17.csv" --mass "$m17" --v0 "$v17" --json --out "$tmp/out" --report "$tmp/rep" >"$tmp/j" 2>"$tmp/err"
rc=$?; [ $rc -eq 0 ] && pass || flunk "diagnose case 17: rc $rc $(cat "$tmp/err")"
for k in finding complete explanation mismatch candidates params fit_before fit_after rmse_accel_g rmse_vel_kmh \
         rmse_disp_cm sg_m sg_p sg_c delta_ic effect sensor_mount_c_s2; do
    grep -q "\"$k\":" "$tmp/j" && pass || flunk "JSON key $k missing"
done
grep -q '"finding": "sensor_offset"' "$tmp/j" && pass || flunk "case 17 (offset 18.0% of peak): $(grep finding "$tmp/j")"
[ -s "$tmp/out/base.model" ] && [ -s "$tmp/out/augmented.model" ] && pass || flunk "model files"
[ -s "$tmp/rep/index.html" ] && grep -q "Residual of acceleration" "$tmp/rep/index.html" && pass || flunk "report page"
grep -q "sensor mount term c = " "$tmp/rep/index.html" && pass || flunk "index.html lacks the sensor mount's term"
if $bin simulate "$tmp/out/augmented.model" >/dev/null 2>"$tmp/err"; then pass; else flunk "simulate augmented.model: $(cat "$tmp/err")"; fi

# the core against the generator's independent truth (RK4 at 5 us, own force
# laws): noise-free control 3 refits to the quantisation floor (16 bits over
# +-100 g: 0.003 g steps) and is called none; noise-free hysteresis case 8
# (moderate, 8.4% of the peak) is found and refitted within 0.5% of its peak
# (the generator clamps the unloading spring at zero before adding damping,
# the core after)
for c in 3 8; do
    line=$(build/crashsynth --clean $c "$tmp/clean$c.csv")
    m=$(grep '^mass_kg' "$tmp/clean$c.csv.truth" | cut -d' ' -f3); v=$(grep '^v0_kmh' "$tmp/clean$c.csv.truth" | cut -d' ' -f3)
    $bin diagnose "$tmp/clean$c.csv" --mass "$m" --v0 "$v" --json > "$tmp/jc" 2>/dev/null
    r=$(sed -n 's/.*"fit_before": {"rmse_accel_g": \([0-9.e-]*\).*/\1/p' "$tmp/jc")
    if [ $c -eq 3 ]; then
        awk -v r="$r" 'BEGIN { exit !(r != "" && r < 0.005) }' && pass || flunk "clean control: base rmse $r g, want < 0.005"
        grep -q '"finding": "none"' "$tmp/jc" && pass || flunk "clean control: $(grep '"finding"' "$tmp/jc")"
    else
        grep -q '"finding": "unloading_hysteresis"' "$tmp/jc" && pass || flunk "clean hysteresis: $(grep '"finding"' "$tmp/jc")"
        a=$(sed -n 's/.*"fit_after": {"rmse_accel_g": \([0-9.e-]*\).*/\1/p' "$tmp/jc")
        pk=$(grep '^peak_g' "$tmp/clean$c.csv.truth" | cut -d' ' -f3)
        awk -v r="$a" -v p="$pk" 'BEGIN { exit !(r != "" && r < 0.005 * p) }' && pass || flunk "clean hysteresis: augmented rmse $a g, want < 0.5% of $pk g"
    fi
done

# controls whose noise once alarmed: control 3's pulse-driven ringing left a
# low-band misfit 5 times the white noise there (`unexplained` before the
# noise was also read from the 40-100 Hz band), control 1's zero error was
# taken for braking friction; and held-out controls of seed base 2000 (case
# 1) of the pwlpm configuration ("p1") and of the rebound one ("r1": damping
# on the speed in rebound, sticky separation, coloured noise), conventions
# the base must fit rather than name; the truth has no effect, so all are
# `none`
for c in 1 3 p1 r1; do
    case $c in p*) build/crashsynth --seed-base 2000 ${c#p} "$tmp/ctl$c.csv" >/dev/null ;;
               r*) build/crashsynth --config rebound --seed-base 2000 ${c#r} "$tmp/ctl$c.csv" >/dev/null ;;
               *) build/crashsynth $c "$tmp/ctl$c.csv" >/dev/null ;; esac
    m=$(grep '^mass_kg' "$tmp/ctl$c.csv.truth" | cut -d' ' -f3); v=$(grep '^v0_kmh' "$tmp/ctl$c.csv.truth" | cut -d' ' -f3)
    $bin diagnose "$tmp/ctl$c.csv" --mass "$m" --v0 "$v" --json > "$tmp/jk" 2>/dev/null
    grep -q '"finding": "none"' "$tmp/jk" && pass || flunk "control $c: $(grep '"finding"' "$tmp/jk")"
done

# the proof's scorer on a subset of the fixed pwlpm set (a control, a clear
# hysteresis, an edge offset, an edge barrier, a moderate friction), each
# effect case also from the generator's truth (--oracle): runs, prints every
# figure of the summary
build/prove --config pwlpm --sets 0 --oracle $bin "$tmp" 0 9 14 18 26 >"$tmp/p" 2>&1
for s in "confusion matrix" "correct attribution" "passes every check a finding must" "false alarms on controls" \
         "mismatch windows on target" "improving the RMSE of acceleration, velocity and crush" "parameter recovery"; do
    grep -q "$s" "$tmp/p" && pass || flunk "prove output lacks '$s'"
done
# a named barrier: fixed-seed barrier case 19 (a 585 kg face on a 71 Hz
# support, 5.8% of the peak) is named with its face's mass within 10% and
# its support's frequency within 5% of the generator's truth
build/crashsynth 19 "$tmp/c19.csv" >/dev/null
m19=$(val mass_kg "$tmp/c19.csv.truth"); v19=$(val v0_kmh "$tmp/c19.csv.truth")
$bin diagnose "$tmp/c19.csv" --mass "$m19" --v0 "$v19" --json >"$tmp/j19" 2>"$tmp/err" && pass \
    || flunk "diagnose case 19"
python3 - "$tmp/j19" "$tmp/c19.csv.truth" <<'PY' && pass || flunk "case 19: the barrier's estimate"
import json, sys
d = json.load(open(sys.argv[1]))
t = dict(l.split(' = ', 1) for l in open(sys.argv[2]).read().splitlines() if ' = ' in l)
c = d['candidates'][0]
ok = (d['finding'] == 'barrier_compliance' and c['effect'] == 'barrier_compliance'
      and abs(c['params']['barrier_mass_kg'] / float(t['barrier_mass_kg']) - 1) < 0.1
      and abs(c['params']['barrier_frequency_hz'] / float(t['barrier_frequency_hz']) - 1) < 0.05)
if not ok: print(d['finding'], c['delta_ic'], c['params'], t['barrier_mass_kg'], t['barrier_frequency_hz'])
sys.exit(0 if ok else 1)
PY
# the named barrier's fit is searched further (diagnose.h step 7) where the
# like searches missed: on fixed-seed case 20 (a 781 kg face on 28 Hz, 5.1%
# of the peak) the refined fit beats the compared one by more than 1 in
# delta BIC, is kept, and the report's candidate table says so
build/crashsynth 20 "$tmp/c20.csv" >/dev/null
m20=$(val mass_kg "$tmp/c20.csv.truth"); v20=$(val v0_kmh "$tmp/c20.csv.truth")
$bin diagnose "$tmp/c20.csv" --mass "$m20" --v0 "$v20" --json --report "$tmp/rep20" >"$tmp/j20" 2>"$tmp/err" && pass \
    || flunk "diagnose case 20"
python3 - "$tmp/j20" <<'PY' && pass || flunk "case 20: the barrier's fit searched further"
import json, sys
d = json.load(open(sys.argv[1]))
c = d['candidates'][0]
ok = d['finding'] == 'barrier_compliance' and c['effect'] == 'barrier_compliance' and c['delta_ic'] < c['delta_ic_compared'] - 1
if not ok: print(d['finding'], c['effect'], c['delta_ic'], c['delta_ic_compared'])
sys.exit(0 if ok else 1)
PY
grep -q "then its fit searched further" "$tmp/rep20/index.html" && pass \
    || flunk "case 20: the report does not say the fit was searched further"

# The test's set-up as a prior: NHTSA 10146's header says BARRIER R|LCB (a
# rigid load-cell wall), so the barrier's own compliance is not tried, the
# explanation says so, and the four crossmember channels of the one car
# (left, right and their twins) give one finding. The same samples as a CSV
# (no set-up) with --barrier rigid: the prior is the option's too.
full=tests/data/nhtsa-10146-full/v10146.EV5
for c in 93 94 99 100; do
    $bin diagnose $full --channel $c --json >"$tmp/n$c.json" 2>"$tmp/n$c.err" && pass || flunk "diagnose curve $c: $(cat "$tmp/n$c.err")"
done
python3 - "$tmp" <<'PY' && pass || flunk "NHTSA 10146 crossmembers on a rigid wall"
import json, sys
d = {c: json.load(open("%s/n%d.json" % (sys.argv[1], c))) for c in (93, 94, 99, 100)}
f = {c: d[c]["finding"] for c in d}
bad = [c for c in d if f[c] == "barrier_compliance" or "the barrier is rigid" not in d[c]["explanation"]]
if bad or len(set(f.values())) != 1:
    print("findings %s; no rigid-wall prior on %s" % (f, bad)); sys.exit(1)
PY
awk -F'\t' 'BEGIN { print "time_s,accel_g" } { print $1 "," $2 }' tests/data/nhtsa-10146-full/v10146.094 >"$tmp/c94.csv"
$bin diagnose "$tmp/c94.csv" --mass 1719 --v0 57.09 --barrier rigid --json >"$tmp/c94.json" 2>"$tmp/c94.err"
grep -q '"finding": "barrier_compliance"' "$tmp/c94.json" && flunk "CSV of curve 94 with --barrier rigid: barrier_compliance" || pass
grep -q "the barrier is rigid" "$tmp/c94.json" && pass || flunk "CSV of curve 94 with --barrier rigid: $(cat "$tmp/c94.err")"

done_checks diagnose_test
