#!/bin/sh
# validate_test - the model checked against what it did not see, and the
# records outside the models' world, end to end.
#  - NHTSA 10146 (tests/data/nhtsa-10146-loads): the barrier's total Fx as
#    summed by make.sh has an independent sum's raw figure (731 kN at 35.6 ms, read
#    here with awk); front_load_path fitted to the crossmembers and the
#    engine (95), the barrier withheld, predicts the barrier's CFC 60 peak
#    within 10 ms and 15% of the measured; the base pwlpm's comes 20 ms late
#    or more; the JSON's validation[] carries both;
#  - a glancing pulse and a pulse that pushes the car forward, built here:
#    fit says they are outside the models' world;
#  - a vehicle-to-vehicle record simulated from a vtv model: diagnosed as a
#    barrier test it keeps moving (outside the world, no effect named);
#    with its set-up (--test vehicle --other-mass) the base is the
#    effective-mass model and fits it to its noise;
#  - --set holds an extension's parameter fixed through the staged fit;
#  - refusals: nothing on stdout, the exit status.
. tests/cli_lib.sh
CS=${CS:-build/crashsim}
EV5=tests/data/nhtsa-10146-loads/v10146.EV5
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
# jget FILE EXPR: a value from a JSON file (python's json, not crashsim)
jget() { python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"; }
within() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { exit !(a - b <= t && b - a <= t) }'; }

# --- the data: the barrier's sum as an independent sum gives it (raw) --------------
awk '$2 < m { m = $2; t = $1 } END { exit !(m < -730000 && m > -732000 && t > 0.0355 && t < 0.0357) }' \
    tests/data/nhtsa-10146-loads/v10146.900 && pass || flunk "v10146.900 raw peak is not -731 kN at 35.6 ms"

# --- fitted to the vehicle's channels, the barrier withheld -----------------
$CS fit --model front_load_path $EV5 --channel 93,94 --engine 95 --validate barrier --json >"$d/f.json" 2>"$d/f.err" \
    && pass || flunk "fit front_load_path --engine: $(cat "$d/f.err")"
mp=$(jget "$d/f.json" 'd["validation"][0]["peak"]'); mt=$(jget "$d/f.json" 'd["validation"][0]["t_peak_s"]')
pp=$(jget "$d/f.json" 'd["validation"][0]["predicted_peak"]'); pt=$(jget "$d/f.json" 'd["validation"][0]["predicted_t_peak_s"]')
bt=$(jget "$d/f.json" 'd["validation"][0]["base"]["predicted_t_peak_s"]')
# the measured CFC 60 peak: an independent CFC 60 sum gives about 660 kN at 34.6 ms
awk -v p="$mp" -v t="$mt" 'BEGIN { exit !(p < -640 && p > -700 && t > 0.0336 && t < 0.0356) }' && pass \
    || flunk "measured barrier peak $mp kN at $mt s, an independent sum's about -660 kN at 34.6 ms"
within "$pt" "$mt" 0.010 && pass || flunk "predicted barrier peak at $pt s, measured $mt s: more than 10 ms apart"
awk -v p="$pp" -v m="$mp" 'BEGIN { exit !(p / m > 0.85 && p / m < 1.15) }' && pass \
    || flunk "predicted barrier peak $pp kN, measured $mp kN: more than 15% apart"
awk -v b="$bt" -v m="$mt" 'BEGIN { exit !(b - m > 0.020) }' && pass || flunk "the base's barrier peak at $bt s is not 20 ms late"
for k in sg_m sg_p sg_c correlation; do
    jget "$d/f.json" "d['validation'][0]['$k'] is not None and d['validation'][0]['base']['$k'] is not None" | grep -q True \
        && pass || flunk "validation[0] lacks $k"
done
jget "$d/f.json" 'd["metrics_engine"]["rmse_accel_g"] > 0' | grep -q True && pass || flunk "the engine channel's fit is reported"
jget "$d/f.json" 'd["outside"] is None' | grep -q True && pass || flunk "10146 is inside the models' world"

# --set fixes an extension's own parameter through every stage of the fit
# (the starts used to overwrite it): the model's values are the given ones
$CS fit --model front_load_path $EV5 --channel 93 --set front_gap_m=0.3 --set block_k=2e6 --json >"$d/s.json" 2>"$d/s.err" \
    && jget "$d/s.json" 'd["params"]["front_gap_m"] == 0.3 and d["params"]["block_k"] == 2e6' | grep -q True \
    && pass || flunk "--set front_gap_m=0.3 block_k=2e6: $(cat "$d/s.err") $(jget "$d/s.json" '(d["params"]["front_gap_m"], d["params"]["block_k"])')"

# --- outside the world: built pulses ----------------------------------------
# pulse FILE PEAK_G DUR_S: a half-sine after 20 ms of rest, 0.2 s in all
pulse() {
    awk -v g="$2" -v T="$3" 'BEGIN { print "time_s,accel_g"; for (i = -200; i < 2000; i++) { t = i * 1e-4;
        printf "%.4f,%.6f\n", t, (t >= 0 && t < T) ? g * sin(3.14159265358979 * t / T) : 0 } }' >"$1"
}
pulse "$d/glance.csv" -8 0.06
$CS fit --model pwlpm "$d/glance.csv" --mass 1500 --v0 56 >"$d/g.txt" 2>&1 && grep -q "outside the model's world: the vehicle keeps moving" "$d/g.txt" \
    && pass || flunk "a glance: $(grep -i outside "$d/g.txt")"
pulse "$d/rear.csv" 10 0.1
$CS fit --model pwlpm "$d/rear.csv" --mass 1500 --v0 20 --json >"$d/r.json" 2>/dev/null
jget "$d/r.json" 'd["outside"]' | grep -q "rear impact" && pass || flunk "pushed forward: $(jget "$d/r.json" 'd["outside"]')"

# --- vehicle to vehicle: the effective-mass model as the base ----------------
cat >"$d/vtv.model" <<'M'
model = vtv
bullet_kg = 1500
target_kg = 1200
v0_kmh = 50
target_kmh = 0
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
v2_ms = 11
vcal_kmh = 50
M
$CS simulate "$d/vtv.model" --t-end 0.2 -o "$d/vtv.sim.csv" >/dev/null
awk -F, 'BEGIN { srand(7); print "time_s,accel_g"; for (i = -200; i < 0; i++) printf "%.4f,%.5f\n", i * 1e-4, 0.3 * g() }
    function g() { return sqrt(-2 * log(1 - rand())) * cos(6.283185307 * rand()) }
    NR > 1 { printf "%.4f,%.5f\n", $1, $4 + 0.3 * g() }' "$d/vtv.sim.csv" >"$d/bul.csv"
$CS diagnose "$d/bul.csv" --mass 1500 --v0 50 --json >"$d/b.json" 2>/dev/null
jget "$d/b.json" 'd["outside"]' | grep -q "keeps moving" && pass || flunk "a vtv record as a barrier test: $(jget "$d/b.json" 'd["outside"]')"
jget "$d/b.json" 'd["finding"] in ("none", "unexplained")' | grep -q True && pass \
    || flunk "outside the world an effect was named: $(jget "$d/b.json" 'd["finding"]')"
$CS diagnose "$d/bul.csv" --mass 1500 --v0 50 --test vehicle --other-mass 1200 --json >"$d/v.json" 2>/dev/null
jget "$d/v.json" 'd["explanation"]' | grep -q "effective-mass model" && pass || flunk "vtv: the explanation names the effective mass"
jget "$d/v.json" 'd["outside"] is None' | grep -q True && pass || flunk "vtv with its set-up is inside the world"
# the approach's deceleration is 2.25 times the bullet's, its noise 0.3 g white
# times 2.25 through CFC 60 (0.1 g): the effective-mass base fits to a few times that
jget "$d/v.json" 'd["fit_before"]["rmse_accel_g"] < 0.3 and d["fit_before"]["rmse_accel_g"] < 0.5 * 2.25 * 0.3' \
    | grep -q True && pass || flunk "vtv: the base misfits its own model: $(jget "$d/v.json" 'd["fit_before"]["rmse_accel_g"]') g"

# --- refusals ----------------------------------------------------------------
$CS fit --model pwlpm $EV5 --channel 93 --engine 95 >"$d/o" 2>"$d/e"; rc=$?
[ $rc -eq 2 ] && [ ! -s "$d/o" ] && grep -q "no engine mass" "$d/e" && pass || flunk "--engine on pwlpm: exit $rc, $(cat "$d/e")"
$CS fit --model pwlpm $EV5 --channel 93 --validate 555 >"$d/o" 2>"$d/e"; rc=$?
[ $rc -eq 1 ] && [ ! -s "$d/o" ] && grep -q "validate 555" "$d/e" && pass || flunk "--validate of no channel: exit $rc, $(cat "$d/e")"
$CS fit --model pwlpm tests/data/nhtsa-10146-full/v10146.EV5 --channel 93,13 >"$d/o" 2>"$d/e"; rc=$?
[ $rc -eq 1 ] && [ ! -s "$d/o" ] && grep -q "occupant" "$d/e" && pass || flunk "a chest channel in the mean: exit $rc, $(cat "$d/e")"
done_checks validate_test
