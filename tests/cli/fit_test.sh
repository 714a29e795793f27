#!/bin/sh
# fit_test - `crashsim fit` end to end on the shipped NHTSA 10146 record:
# the JSON contract, the anchor of firmware/REFERENCE.md §9 (SciPy DE +
# Nelder-Mead reached 3.45 g on the same window), a written model that
# `crashsim simulate` reads and whose crush matches the record's own
# (integrated here with awk, independently of crashsim), determinism per
# seed, and clean failures (exit status, nothing on stdout, no file).
. tests/cli_lib.sh
CS=${CS:-build/crashsim}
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
for m in nm lm; do # local methods alone start from the box centre with the knots spread
    $CS fit --model pwlpm $REC --optimizer $m --evals 1500 --json >"$d/l.json" 2>/dev/null \
        && grep -q "\"optimizer\": \"$m\"" "$d/l.json" && pass || flunk "--optimizer $m runs from no seed"
done
# --set fixes a fitted parameter
$CS fit --model pwlpm $REC --set x1_m=0.2 --json >"$d/x.json" 2>/dev/null && grep -q '"x1_m": 0.2,' "$d/x.json" \
    && grep -q '"free": 11' "$d/x.json" && pass || flunk "--set x1_m=0.2 fixes x1_m"

# --- two channels: occupant and vtv, recordings simulated from known models -
# record FILE.sim.csv COLUMN SIGN SEED > FILE.csv: a channel with 20 ms of
# pre-impact and 2 g of white noise (awk's seeded rand).
record() {
    awk -F, -v col=$2 -v sg=$3 -v seed=$4 'BEGIN { srand(seed); print "time_s,accel_g";
        for (i = -200; i < 0; i++) printf "%.4f,%.5f\n", i * 1e-4, 2 * g() }
        function g() { return sqrt(-2 * log(1 - rand())) * cos(6.283185307 * rand()) }
        NR > 1 { printf "%.4f,%.5f\n", $1, sg * $col + 2 * g() }' "$1"
}
field() { # field JSON MASS KEY: a value of mass number MASS (1-based) in simulate's JSON
    sed -E 's/.*"masses": \[([^]]*)\].*/\1/; s/\}, \{/\n/g' "$1" | sed -n "$2p" | sed -E "s/.*\"$3\": ([-0-9.eE+]+).*/\1/"
}
near() { [ -n "$1" ] && [ -n "$2" ] && awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { exit !(a - b <= t && b - a <= t) }'; }
cat >"$d/occ.model" <<'M'
model = occupant
mass_kg = 1500
occupant_kg = 75
v0_kmh = 56
k1 = 1.5e5
k2 = 4e5
k3 = 6e5
k4 = 1e6
x1_m = 0.12
x2_m = 0.30
cm_m = 0.45
c1 = 9e4
c2 = 5e4
c3 = 3e4
c4 = 1.5e4
v1_ms = 4
v2_ms = 10
vcal_kmh = 56
slack_m = 0.05
rk1 = 2e4
rk2 = 4e4
rk3 = 6e4
rk4 = 8e4
rx1_m = 0.05
rx2_m = 0.15
rcm_m = 0.3
rc1 = 500
rc2 = 800
rc3 = 1000
rc4 = 1200
rv1_ms = 2
rv2_ms = 5
rvmax_ms = 10
M
$CS simulate "$d/occ.model" --t-end 0.2 -o "$d/occ.sim.csv" --json >"$d/occ.truth.json"
record "$d/occ.sim.csv" 4 1 5 >"$d/veh.csv"
record "$d/occ.sim.csv" 7 1 6 >"$d/occ.csv"
$CS fit --model occupant "$d/veh.csv" --occupant "$d/occ.csv" --mass 1500 --v0 56 --set occupant_kg=75 \
    --json -o "$d/occ.fit" >"$d/occ.fit.json" 2>/dev/null && grep -q '"metrics_occupant": {' "$d/occ.fit.json" \
    && pass || flunk "occupant fit to two channels"
$CS simulate "$d/occ.fit" --json >"$d/occ.fitsim.json" 2>/dev/null
for m in 1 2; do
    near "$(field "$d/occ.fitsim.json" $m max_crush_m)" "$(field "$d/occ.truth.json" $m max_crush_m)" 0.01 && pass \
        || flunk "occupant: mass $m crush $(field "$d/occ.fitsim.json" $m max_crush_m) vs truth $(field "$d/occ.truth.json" $m max_crush_m)"
    near "$(field "$d/occ.fitsim.json" $m t_max_crush_s)" "$(field "$d/occ.truth.json" $m t_max_crush_s)" 0.002 && pass \
        || flunk "occupant: mass $m time of crush"
done
cat >"$d/vtv.model" <<'M'
model = vtv
bullet_kg = 1500
target_kg = 1200
v0_kmh = 50
target_kmh = -50
k1 = 3e5
k2 = 8e5
k3 = 1.2e6
k4 = 2e6
x1_m = 0.15
x2_m = 0.4
cm_m = 0.8
c1 = 9e4
c2 = 5e4
c3 = 3e4
c4 = 1.5e4
v1_ms = 8
v2_ms = 20
vcal_kmh = 100
M
$CS simulate "$d/vtv.model" --t-end 0.2 -o "$d/vtv.sim.csv" --json >"$d/vtv.truth.json"
record "$d/vtv.sim.csv" 4 1 7 >"$d/bul.csv"
record "$d/vtv.sim.csv" 7 -1 8 >"$d/tgt.csv"   # the target's own frame: head-on
$CS fit --model vtv "$d/bul.csv" --target "$d/tgt.csv" --mass 1500 --v0 50 --target-mass 1200 --target-v0 50 \
    --json -o "$d/vtv.fit" >"$d/vtv.fit.json" 2>/dev/null && grep -q '"metrics_target": {' "$d/vtv.fit.json" \
    && pass || flunk "vtv fit to bullet and target"
$CS simulate "$d/vtv.fit" --json >"$d/vtv.fitsim.json" 2>/dev/null
for m in 1 2; do
    near "$(field "$d/vtv.fitsim.json" $m max_crush_m)" "$(field "$d/vtv.truth.json" $m max_crush_m)" 0.01 && pass \
        || flunk "vtv: mass $m crush $(field "$d/vtv.fitsim.json" $m max_crush_m) vs truth $(field "$d/vtv.truth.json" $m max_crush_m)"
    near "$(field "$d/vtv.fitsim.json" $m rebound_kmh)" "$(field "$d/vtv.truth.json" $m rebound_kmh)" 1.0 && pass \
        || flunk "vtv: mass $m rebound"
done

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
# a directory as -o target cannot be written: exit 3 at once (before the fit), nothing on stdout
$CS fit --model pwlpm $REC -o "$d" >"$d/out" 2>"$d/err"; got=$?
[ "$got" -eq 3 ] && [ ! -s "$d/out" ] && pass || flunk "unwritable -o: exit $got, stdout $(wc -c <"$d/out")"

done_checks fit_test
