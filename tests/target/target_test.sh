#!/bin/sh
# target_test.sh - the firmware image on its emulated target.
#
# The Cortex-M4F image (make firmware) runs under qemu-system-arm (board
# mps2-an386) on the shipped NHTSA recording and on synthetic pulses (one
# axis, three axes, the pulse of a known vehicle model), and is compared with
#   - the host float build (build/crashsim-f32 replay --json, same input):
#     the whole JSON report must be the same bytes. Every number in it is
#     printed with %.9g, which round-trips a float, so equal bytes = trigger,
#     class, ASI, delta-V, crush (and everything else) equal bit for bit.
#   - the host double analysis (build/crashsim replay --json): the same
#     trigger sample, the same severity class, and ASI, delta-V, crush and
#     predicted crush within REL = 1e-4 relative. Why 1e-4: float carries
#     6e-8 relative; the causal CFC 180 cascade (poles near 0.93 at 10 kHz)
#     amplifies its rounding about tenfold and the trapezoid integrals add up
#     ~10^3 rounded terms, a worst case of ~5e-5 (measured: <= 2e-6; 2e-5
#     for the crush of a pulse that does not stop the car, where the crush
#     grows until the event closes).
# Then the image's own guarantees: exit status says whether the run completed
# (missing tape, fault, timeout), paced run without overrun, no heap (a
# probe that calls malloc must not link), the stack check, the worst tick
# independent of the record length, and the on-logger prediction against
# the truth of a known model and on the NHTSA test with a model of another
# car (thesis Table F.1).
. tests/cli_lib.sh
T=build/target
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
REL=1e-4

if ! command -v qemu-system-arm >/dev/null 2>&1; then
    echo "target_test: qemu-system-arm missing, installing it"
    { apt-get update -qq && apt-get install -y --no-install-recommends qemu-system-arm; } >"$W/apt.log" 2>&1 ||
        tail -5 "$W/apt.log"
fi
if ! command -v qemu-system-arm >/dev/null 2>&1; then
    flunk "qemu-system-arm is not installed and could not be installed: no target test ran"
    done_checks target_test; exit 1
fi
pass
for f in $T/firmware.elf $T/mktape $T/pulse build/crashsim build/crashsim-f32; do
    [ -x "$f" ] || [ -f "$f" ] && pass || { flunk "missing $f (make firmware all)"; done_checks target_test; exit 1; }
done

# field KEY FILE: the first value of "KEY" in a one-line JSON object
field() { awk -v k="\"$1\":" '{ i = index($0, k); if (!i) exit; v = substr($0, i + length(k)); sub(/[,}].*/, "", v); gsub(/"/, "", v); print v; exit }' "$2"; }
rel_ok() { awk -v a="$1" -v b="$2" -v r="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; m = b < 0 ? -b : b; exit !(d <= r * m + 1e-12) }'; }

# case NAME INPUT [replay options]: tape, target run, host f32 and f64 runs
case_run() {
    name=$1; in=$2; shift 2
    $T/mktape "$in" "$W/$name.tape" "$@" || { flunk "$name: mktape failed"; return 1; }
    sh tests/target/run.sh "$W/$name.tape" >"$W/$name.t" 2>"$W/$name.err"
    rc=$?
    [ $rc -eq 0 ] && pass || { flunk "$name: target run exit $rc: $(tail -2 "$W/$name.err")"; return 1; }
    build/crashsim-f32 replay --json "$in" "$@" >"$W/$name.f" 2>"$W/$name.ferr" ||
        flunk "$name: crashsim-f32 replay failed: $(head -2 "$W/$name.ferr")"
    build/crashsim replay --json "$in" "$@" >"$W/$name.d" 2>"$W/$name.derr" ||
        flunk "$name: crashsim replay failed: $(head -2 "$W/$name.derr")"
    grep -q '"triggered":true' "$W/$name.t" && pass || flunk "$name: no event on the target"
    cmp -s "$W/$name.t" "$W/$name.f" && pass || { flunk "$name: target JSON differs from crashsim-f32:"; diff "$W/$name.t" "$W/$name.f" | head -4; }
    for k in trigger_time_s asi_class asi delta_v_kmh max_crush_m; do
        [ "$(field $k "$W/$name.t")" = "$(field $k "$W/$name.f")" ] && pass ||
            flunk "$name: $k target $(field $k "$W/$name.t") vs host float $(field $k "$W/$name.f")"
    done
    rate=$(field rate_hz "$W/$name.d")
    awk -v a="$(field trigger_time_s "$W/$name.t")" -v b="$(field trigger_time_s "$W/$name.d")" -v r="$rate" \
        'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 0.5 / r) }' && pass ||
        flunk "$name: trigger sample differs from the double analysis"
    [ "$(field asi_class "$W/$name.t")" = "$(field asi_class "$W/$name.d")" ] && pass || flunk "$name: class differs from double"
    for k in asi delta_v_kmh max_crush_m; do
        rel_ok "$(field $k "$W/$name.t")" "$(field $k "$W/$name.d")" $REL && pass ||
            flunk "$name: $k float $(field $k "$W/$name.t") vs double $(field $k "$W/$name.d") beyond $REL"
    done
    echo "  $name: trigger $(field trigger_time_s "$W/$name.t") s, ASI $(field asi "$W/$name.t") ($(field asi_class "$W/$name.t")), dv $(field delta_v_kmh "$W/$name.t") km/h, crush $(field max_crush_m "$W/$name.t") m; $(grep "^target:" "$W/$name.err")"
}

# predictions of a JSON report, one per line: at_s max_crush_m t_max_crush_s asi
preds() { sed -e 's/.*"predictions":\[//' -e 's/\].*//' -e 's/},{/\n/g' "$1" | sed -e 's/[{}"a-z_]*://g' -e 's/[{}]//g' -e 's/,/ /g'; }

N=tests/data/nhtsa-10146/v10146.EV5
$T/pulse halfsine "$W/half.csv" 25 0.080 && $T/pulse three "$W/three.csv" &&
    $T/pulse model tests/target/synth.model 56 "$W/model.csv" >"$W/truth" && pass || flunk "pulse generator"
case_run nhtsa $N
case_run half "$W/half.csv" --v0 40
case_run three "$W/three.csv" --v0 40
[ "$(field axes "$W/three.t")" = 3 ] && pass || flunk "three-axis case ran with $(field axes "$W/three.t") axes"
case_run model "$W/model.csv" --v0 56 --model tests/target/synth.model
case_run nhtsa_f1 $N --model tests/target/f1.model

# the comparison can fail: another input's report is not accepted
cmp -s "$W/half.t" "$W/three.f" && flunk "comparison cannot tell two inputs apart" || pass

# predictions: host double within REL of the float ones
preds "$W/model.t" >"$W/pt"; preds "$W/model.d" >"$W/pd"
[ "$(wc -l <"$W/pt")" -eq 3 ] && pass || flunk "model: $(wc -l <"$W/pt") predictions, want 3"
paste "$W/pt" "$W/pd" | while read a c t s a2 c2 t2 s2; do
    rel_ok "$c" "$c2" $REL && rel_ok "$s" "$s2" $REL || echo bad
done | grep -q bad && flunk "predictions: float vs double beyond $REL" || pass
# against the truth of the model that made the pulse (tests/target/pulse.c:
# 1 us integration, brute-force ASI). Tolerances: the predictor's own step
# error is ~0.2 % (tests/firmware/test_predict.c); the logger's measured state adds
# its kinematics error (counted from the contact switch, its measured crush of
# this pulse is within 0.1 % of the truth; from the detected onset it was
# 1.5 % high). 1.5 % crush, 1 ms, 2 % ASI.
# truth_check NAME TRUTH: the three predictions of case NAME against the truth
truth_check() {
    read _ tc _ tt _ ta <"$2"
    preds "$W/$1.t" >"$W/$1.p"
    [ "$(wc -l <"$W/$1.p")" -eq 3 ] && pass || flunk "$1: $(wc -l <"$W/$1.p") predictions, want 3"
    while read at c t s; do
        rel_ok "$c" "$tc" 0.015 && rel_ok "$s" "$ta" 0.02 &&
            awk -v a="$t" -v b="$tt" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 0.001) }' && pass ||
            flunk "$1: prediction at $at s: crush $c / $tc, time $t / $tt, ASI $s / $ta (truth)"
        echo "  $1: truth crush $tc m at $tt s, ASI $ta; predicted at $at s: $c m at $t s, ASI $s"
    done <"$W/$1.p"
}
truth_check model "$W/truth"
# the forecasts behind them: the first at the trigger's grid point, then on
# the 5 ms schedule. The latest started after the 30 ms one, from more
# measured state: within the truth tolerance above, and at least as close to
# the logger's own measured crush as the 30 ms one
nm=$(field predictions_made "$W/model.t")
[ -n "$nm" ] && [ "$nm" -ge 4 ] && pass || flunk "model: $nm forecasts made, want >= 4 (trigger, 10, 20, 30 ms)"
latest() { sed -n 's/.*"prediction_latest":{\([^}]*\)}.*/\1/p' "$1" | sed -e 's/"[a-z_]*"://g' -e 's/,/ /g'; }
read la lc lt ls <<EOF2
$(latest "$W/model.t")
EOF2
read _ tc _ tt _ ta <"$W/truth"
c30=$(sed -n 3p "$W/model.p" | awk '{ print $2 }')
mcm=$(field max_crush_m "$W/model.t")
awk -v a="$la" -v l="$lc" -v c="$c30" -v m="$mcm" -v t="$tc" 'BEGIN { d = l - m; if (d < 0) d = -d; e = c - m; if (e < 0) e = -e
    f = l - t; if (f < 0) f = -f; exit !(a > 0.030 && d <= e && f <= 0.015 * t) }' && pass ||
    flunk "model: latest forecast at $la s, crush $lc vs the 30 ms one $c30 (measured $mcm, truth $tc)"
echo "  model: $nm forecasts; latest at $la s: crush $lc m at $lt s, ASI $ls (truth $tc m at $tt s, ASI $ta)"
# a second known model: Table F.1's car at 64 km/h (above its calibration speed)
$T/pulse model tests/target/f1.model 64 "$W/f1_64.csv" >"$W/truth64" && pass || flunk "pulse generator (F.1, 64 km/h)"
case_run f1_64 "$W/f1_64.csv" --v0 64 --model tests/target/f1.model
truth_check f1_64 "$W/truth64"
# the measured crush from the contact switch against the truth of the model
# (within 0.2 %: the causal filter's distortion and the sampling)
for c in model f1_64; do
    read _ tc _ _ _ _ <"$W/$([ $c = model ] && echo truth || echo truth64)"
    rel_ok "$(field max_crush_m "$W/$c.t")" "$tc" 0.002 && [ "$(field origin "$W/$c.t")" = contact ] && pass ||
        flunk "$c: measured crush $(field max_crush_m "$W/$c.t") m ($(field origin "$W/$c.t")) vs truth $tc"
done
# a record that starts after first contact: the board has no contact input
# (the stated default), the core counts from its detected onset, as the host
awk -F, 'NR == 1 { print; next } { printf "%.6f,%s\n", $1 + 0.0201, $2 }' "$W/half.csv" >"$W/late.csv"
case_run late "$W/late.csv" --v0 40
grep -q '"origin":"onset","contact_input":false' "$W/late.t" && pass || flunk "late: origin not the detected onset on the target"
# a model but no impact speed: no prediction (crush unknown), same on both
case_run nov0 "$W/half.csv" --model tests/target/synth.model
grep -q '"predictions":\[\]' "$W/nov0.t" && grep -q '"note":' "$W/nov0.t" && pass ||
    flunk "model without v0: predictions made or no note: $(cat "$W/nov0.t")"
# NHTSA 10146 with the thesis's Table F.1 model (another car, 56 km/h): the
# error must shrink as the crash unfolds (the 30 ms prediction starts from
# more measured crush), and is reported
mc=$(field max_crush_m "$W/nhtsa_f1.t"); mt=$(field t_max_crush_s "$W/nhtsa_f1.t"); ma=$(field asi "$W/nhtsa_f1.t")
preds "$W/nhtsa_f1.t" >"$W/pn"
[ "$(wc -l <"$W/pn")" -eq 3 ] && pass || flunk "nhtsa_f1: $(wc -l <"$W/pn") predictions, want 3"
awk -v mc="$mc" -v mt="$mt" -v ma="$ma" '{ e = ($2 - mc) / mc; if (e < 0) e = -e; err[NR] = e
    printf "  NHTSA 10146 + Table F.1 model, at %.3f s: crush %.3f m (measured %.3f, %+.1f%%), time %.4f s (%+.1f ms), ASI %.3f (measured %.3f, %+.1f%%)\n",
           $1, $2, mc, 100 * ($2 - mc) / mc, $3, 1000 * ($3 - mt), $4, ma, 100 * ($4 - ma) / ma }
    END { exit !(err[3] < err[1]) }' "$W/pn" && pass || flunk "nhtsa_f1: the 30 ms prediction is not closer than the 10 ms one"
read la lc lt ls <<EOF2
$(latest "$W/nhtsa_f1.t")
EOF2
awk -v a="$la" -v c="$lc" -v t="$lt" -v s="$ls" -v mc="$mc" -v mt="$mt" -v ma="$ma" -v n="$(field predictions_made "$W/nhtsa_f1.t")" 'BEGIN {
    printf "  NHTSA 10146 + Table F.1 model, latest of %d forecasts, at %.3f s: crush %.3f m (%+.1f%%), time %.4f s (%+.1f ms), ASI %.3f (%+.1f%%)\n",
           n, a, c, 100 * (c - mc) / mc, t, 1000 * (t - mt), s, 100 * (s - ma) / ma; exit !(n >= 4) }' && pass ||
    flunk "nhtsa_f1: fewer than 4 forecasts"

# exit status: the run completed or not
sh tests/target/run.sh "$W/none.tape" >/dev/null 2>&1; rc=$?
[ $rc -eq 2 ] && pass || flunk "missing tape: exit $rc, want 2"
head -c 30000 "$W/nhtsa.tape" >"$W/short.tape"
sh tests/target/run.sh "$W/short.tape" >"$W/short.t" 2>/dev/null; rc=$?
[ $rc -eq 5 ] && [ ! -s "$W/short.t" ] && pass || flunk "truncated tape: exit $rc (want 5) and $(wc -c <"$W/short.t") bytes of report (want none)"
# the text report too is the host's (crashsim replay prints the logger console after it)
sh tests/target/run.sh "$W/nhtsa.tape" --text >"$W/text.t" 2>/dev/null
build/crashsim-f32 replay $N | awk 'blank && /^Logger console/ { exit } blank { print ""; blank = 0 } $0 == "" { blank = 1; next } { print }' >"$W/text.f"
cmp -s "$W/text.t" "$W/text.f" && pass || { flunk "text report differs from crashsim-f32's"; diff "$W/text.t" "$W/text.f" | head -5; }
sh tests/target/run.sh "$W/nhtsa.tape" --fault >/dev/null 2>"$W/fault.err"; rc=$?
[ $rc -eq 131 ] && grep -q "fault exception 0x00000003" "$W/fault.err" && pass ||
    flunk "undefined instruction: exit $rc, want 131 (HardFault through semihosting): $(cat "$W/fault.err")"
# The paced run waits for the board's timer: with QEMU sleeping while the
# core idles it cannot end before its 0.35 s of samples (a slower machine
# only makes it later), so a 0.1 s timeout always strikes.
TIMEOUT=0.1 sh tests/target/run.sh "$W/nhtsa.tape" --paced >/dev/null 2>&1; rc=$?
[ $rc -eq 124 ] && pass || flunk "paced run cut by a 0.1 s timeout: exit $rc, want 124 (0.35 s of samples)"
# What the paced run kept is checked from its log, not from the host's
# clock: with sleep=off the idle time is skipped in virtual time, so the
# schedule is the instruction count's alone and a loaded host cannot make a
# tick late. One tick per sample (3500), none missed, the same report.
ICOUNT=shift=0,sleep=off TIMEOUT=120 sh tests/target/run.sh "$W/nhtsa.tape" --paced >"$W/paced.t" 2>"$W/paced.err"; rc=$?
[ $rc -eq 0 ] && cmp -s "$W/paced.t" "$W/nhtsa.f" && grep -q "^target: ticks 3500 .* overruns 0 " "$W/paced.err" && pass ||
    flunk "paced 10 kHz run: exit $rc, $(grep '^target:' "$W/paced.err")"

# bounded tick: 5 s of rest before the same pulse must not make any tick
# longer (worst tick in timer counts, 40 instructions each, +-1 count)
awk 'NR == 1 { print; next } NR == 2 { split($0, a, ","); t0 = a[1]; for (i = 50000; i > 0; i--) printf "%.6f,0\n", t0 - i / 10000 } { print }' \
    "$W/half.csv" >"$W/long.csv"
$T/mktape "$W/long.csv" "$W/long.tape" --v0 40 && sh tests/target/run.sh "$W/long.tape" >"$W/long.t" 2>"$W/long.err" && pass ||
    flunk "long record run"
ws=$(sed -n 's/.* worst \([0-9]*\) .*/\1/p' "$W/half.err"); wl=$(sed -n 's/.* worst \([0-9]*\) .*/\1/p' "$W/long.err")
[ -n "$ws" ] && [ -n "$wl" ] && [ $((wl - ws)) -le 1 ] && pass ||
    flunk "worst tick grows with the record: $ws counts (0.42 s) vs $wl counts (5.4 s)"

# no heap: an image that calls malloc/free must not link
make -s build/target/heap_probe.elf >"$W/heap.log" 2>&1 && flunk "an image calling malloc linked" ||
    { grep -q "__wrap_malloc\|__wrap_free" "$W/heap.log" && pass || flunk "heap probe failed for another reason: $(tail -2 "$W/heap.log")"; }
[ ! -e $T/heap_probe.elf ] && pass || flunk "heap probe left an image behind"

# stack: every function's frame is known, the worst chain fits the budget,
# and the check fails when the budget is too small
make -s size >"$W/size.log" 2>&1 && grep -q "^stack: worst [0-9]* of budget [0-9]* bytes" "$W/size.log" && pass ||
    flunk "make size / stack check: $(tail -3 "$W/size.log")"
grep "stack:" "$W/size.log" | sed 's/^/  /'
[ "$(find $T/firmware $T/hal -name '*.su' | wc -l)" -ge 5 ] && pass || flunk "no -fstack-usage files"
arm-none-eabi-objdump -d $T/firmware.elf | awk -f tests/target/stack_check.awk -v budget=64 -v roots=Reset_Handler \
    $(find $T/firmware $T/hal -name '*.su') - >/dev/null 2>&1 && flunk "stack check accepts a 64-byte budget" || pass
# the checker itself on a hand-made disassembly: a (push 2 regs + sub 8 = 16)
# calls b and c; b (push 2 + vpush d8 = 16) calls c; c (push 5 = 20).
# Worst from a: 16 + 16 + 20 = 52. A .su frame of 64 for c gives 96; a call
# back from c to a (recursion) or a blx through a register makes it fail.
mkdis() {
    printf '00000100 <a>:\n     100:\tb580      \tpush\t{r7, lr}\n     102:\tb082      \tsub\tsp, #8\n'
    printf '     104:\tf000 f804 \tbl\t10c <b>\n     108:\tf000 f808 \tbl\t11c <c>\n\n'
    printf '0000010c <b>:\n     10c:\tb510      \tpush\t{r4, lr}\n     10e:\ted2d 8b02 \tvpush\t{d8}\n'
    printf '     112:\tf000 f803 \tbl\t11c <c>\n\n'
    printf '0000011c <c>:\n     11c:\tb5f0      \tpush\t{r4, r5, r6, r7, lr}\n%b     11e:\t4770      \tbx\tlr\n' "$1"
}
sc() { awk -f tests/target/stack_check.awk -v budget=100 -v roots=a "$@"; }
mkdis "" | sc - | grep -q "^stack: worst 52 of budget 100 bytes" && pass || flunk "stack check on the hand-made graph: $(mkdis "" | sc - | tail -1)"
printf 'x.c:1:1:c\t64\tstatic\n' >"$W/c.su"
mkdis "" | sc "$W/c.su" - | grep -q "^stack: worst 96 " && pass || flunk "stack check: .su frame not used"
mkdis "" | sc "$W/c.su" - >/dev/null && pass || flunk "stack check: 96 of 100 must pass"
mkdis "     11d:\tf7ff ffef \tbl\t100 <a>\n" | sc - >/dev/null 2>&1 && flunk "stack check accepts recursion" || pass
mkdis "     11d:\t4798      \tblx\tr3\n" | sc - >/dev/null 2>&1 && flunk "stack check accepts an indirect call" || pass
used=$(sed -n 's/.* stack \([0-9]*\) of.*/\1/p' "$W/nhtsa_f1.err")
worst=$(sed -n 's/^stack: worst \([0-9]*\) .*/\1/p' "$W/size.log")
[ -n "$used" ] && [ -n "$worst" ] && [ "$used" -le "$worst" ] && pass ||
    flunk "measured stack high-water $used bytes above the static worst case $worst"

done_checks target_test
