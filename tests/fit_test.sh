#!/bin/sh
# fit_test - `crashsim fit` end to end on the shipped NHTSA 10146 record:
# the JSON contract, the anchor of REFERENCE.md section 6 (SciPy DE +
# Nelder-Mead reached 3.45 g on the same window), a written model that
# `crashsim simulate` reads and whose crush matches the record's own
# (integrated here with awk, independently of crashsim), determinism per
# seed, and clean failures (exit status, nothing on stdout, no file).
. tests/cli_lib.sh
CS=build/crashsim
REC=tests/data/nhtsa-10146/v10146.EV5
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT

# --- the JSON contract, and the anchor -------------------------------------
$CS fit --model pwlpm $REC --t-end 0.12 --json -o "$d/f.model" >"$d/f.json" 2>"$d/f.err" && pass || flunk "fit exits 0"
[ -s "$d/f.err" ] && flunk "stderr is not a terminal: no progress expected, got $(cat "$d/f.err")" || pass
for k in '"model": "pwlpm"' '"params": {' '"seconds":' '"evaluations":' '"metrics": {' \
         '"rmse_accel_g":' '"rmse_vel_kmh":' '"rmse_disp_cm":' '"mae_accel_g":' \
         '"sg_m":' '"sg_p":' '"sg_c":' '"anova_mean":' '"anova_std":' '"k1":' '"v2_ms":'; do
    grep -q "$k" "$d/f.json" && pass || flunk "JSON lacks $k"
done
num() { sed -E "s/.*\"$1\": ([-0-9.eE+]+).*/\1/" "$2"; }
rmse=$(num rmse_accel_g "$d/f.json")
awk -v r="$rmse" 'BEGIN { exit !(r > 0 && r <= 3.45 * 1.01) }' && pass \
    || flunk "RMSE $rmse g, the SciPy anchor reached 3.45 g on this window"
# SG and ANOVA are consistent with a fit of that quality (acceptance: |M|, P <= 40%)
for k in sg_m sg_p; do
    v=$(num $k "$d/f.json"); awk -v v="$v" 'BEGIN { exit !(v > -40 && v < 40) }' && pass || flunk "$k = $v %"
done

# --- the model file: simulate reads it; crush against the record -----------
grep -q '^model = pwlpm' "$d/f.model" && pass || flunk "model file starts with model = pwlpm"
$CS simulate "$d/f.model" --json >"$d/s.json" 2>/dev/null && pass || flunk "simulate reads the fitted model"
crush=$(sed -E 's/.*"max_crush_m": ([-0-9.eE+]+).*/\1/' "$d/s.json")
# The record's maximum crush: pre-impact mean removed, trapezoid integration from 57.09 km/h.
rec=$(awk '
    $1 < 0 { s += $2; n++; next }
    { a = ($2 - s / n) * 9.80665; if (started) { v += 0.5e-4 * (a + pa); x += 0.5e-4 * (v + pv) } else v = 57.09 / 3.6;
      started = 1; pa = a; pv = v; if (x > xm) xm = x }
    END { printf "%.4f", xm }' tests/data/nhtsa-10146/v10146.093)
awk -v c="$crush" -v r="$rec" 'BEGIN { exit !(c > r - 0.03 && c < r + 0.03) }' && pass \
    || flunk "model crush $crush m vs the record's $rec m (3 cm)"

# --- determinism ------------------------------------------------------------
params() { sed -E 's/.*"params": \{([^}]*)\}.*/\1/' "$1"; }
$CS fit --model pwlpm $REC --seed 7 --json >"$d/a.json" 2>/dev/null
$CS fit --model pwlpm $REC --seed 7 --json >"$d/b.json" 2>/dev/null
[ -n "$(params "$d/a.json")" ] && [ "$(params "$d/a.json")" = "$(params "$d/b.json")" ] && pass \
    || flunk "same seed, same parameters"
$CS fit --model pwlpm $REC --optimizer cmaes --evals 3000 --json >"$d/c.json" 2>/dev/null && grep -q '"optimizer": "cmaes"' "$d/c.json" \
    && pass || flunk "--optimizer cmaes runs"
$CS fit --model pwlpm $REC --optimizer ga --evals 2000 --json >"$d/g.json" 2>/dev/null && grep -q '"optimizer": "ga"' "$d/g.json" \
    && pass || flunk "--optimizer ga runs"
# --set fixes a fitted parameter
$CS fit --model pwlpm $REC --set x1_m=0.2 --json >"$d/x.json" 2>/dev/null && grep -q '"x1_m": 0.2,' "$d/x.json" \
    && grep -q '"free": 11' "$d/x.json" && pass || flunk "--set x1_m=0.2 fixes x1_m"

# --- failures: status, nothing on stdout, no file ---------------------------
fails() { # fails STATUS ARGS...: exit STATUS, empty stdout, no output file
    want=$1; shift
    rm -f "$d/bad.model"
    $CS fit "$@" -o "$d/bad.model" >"$d/out" 2>"$d/err"; got=$?
    [ "$got" -eq "$want" ] && [ ! -s "$d/out" ] && [ -s "$d/err" ] && [ ! -e "$d/bad.model" ] && pass \
        || flunk "fit $*: exit $got (want $want), stdout $(wc -c <"$d/out") bytes, stderr '$(cat "$d/err")'"
}
fails 2 --model nosuch $REC
fails 2 --model pwlpm
fails 1 --model pwlpm "$d/missing.csv"
fails 2 --model pwlpm $REC --optimizer simplex
fails 2 --model pwlpm $REC --v0 abc
fails 2 --model pwlpm $REC --set nosuch=1
fails 2 --model occupant $REC
fails 2 --model pwlpm $REC --occupant $REC
printf 'time_s,accel_g\n0,0\n0.0001,-1\n' >"$d/short.csv"
fails 1 --model pwlpm "$d/short.csv" --v0 50 --mass 1000
awk 'BEGIN { print "time_s,accel_g"; for (i = 0; i < 500; i++) printf "%.4f,%.3f\n", i * 1e-4, -10 }' >"$d/nov0.csv"
fails 1 --model pwlpm "$d/nov0.csv" --mass 1000
grep -q "impact speed" "$d/err" && pass || flunk "says the impact speed is missing: $(cat "$d/err")"
fails 1 --model pwlpm "$d/nov0.csv" --v0 50
grep -q "mass" "$d/err" && pass || flunk "says the mass is missing: $(cat "$d/err")"
# a directory as -o target cannot be written: error, nothing on stdout
$CS fit --model pwlpm $REC -o "$d" >"$d/out" 2>"$d/err"; got=$?
[ "$got" -eq 1 ] && [ ! -s "$d/out" ] && pass || flunk "unwritable -o: exit $got, stdout $(wc -c <"$d/out")"

done_checks fit_test
