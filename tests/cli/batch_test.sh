#!/bin/sh
# batch_test.sh - `crashsim batch`: a folder of tests searched down its tree
# (EV5 test folders, a CSV, an ISO-MME folder written by filter --format mme,
# a bad CSV, a file that is no record), one row per record in the input's
# order, the same bytes whatever -j is, a failed record in its row with the
# others done (exit 1), a worker killed by a signal reported in its row, the
# figures equal to severity's and fit's for the same record, a progress line
# on a terminal only, -o written whole.
. tests/cli_lib.sh
cs=${CS:-build/crashsim}
rec=tests/data/nhtsa-10146/v10146.EV5
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
s="$tmp/series"
mkdir -p "$s/t1" "$s/t2"
cp tests/data/nhtsa-10146/v10146.EV5 tests/data/nhtsa-10146/v10146.093 "$s/t1/"
cp tests/data/nhtsa-10146/v10146.EV5 tests/data/nhtsa-10146/v10146.093 "$s/t2/"
$cs filter --cfc 60 $rec --format mme -o "$s/t3" 2>/dev/null
awk 'BEGIN { print "time_s,accel_g"; for (i = -200; i <= 3000; i++) { t = i / 10000;
             printf "%.4f,%.6f\n", t, (t >= 0 && t <= 0.08) ? -30 * sin(3.14159265358979 * t / 0.08) : 0 } }' >"$s/pulse.csv"
printf 'time_s,accel_g\n0,1\nx,2\n' >"$s/bad.csv"
echo "not a record" >"$s/notes.txt"

# one row per record, sorted, the bad one failed in its row, exit 1
$cs batch "$s" >"$tmp/j1.csv" 2>"$tmp/e"; rc=$?
[ $rc -eq 1 ] && pass || flunk "a failed record: exit $rc, want 1"
[ ! -s "$tmp/e" ] && pass || flunk "stderr is not a terminal: no progress line expected, got $(cat "$tmp/e")"
[ "$(wc -l <"$tmp/j1.csv")" -eq 6 ] && pass || flunk "header and 5 rows: $(cat "$tmp/j1.csv")"
cut -d, -f1 "$tmp/j1.csv" | tail -n +2 | sed "s|$s/||" >"$tmp/files"
printf 'bad.csv\npulse.csv\nt1/v10146.EV5\nt2/v10146.EV5\nt3\n' | cmp -s - "$tmp/files" && pass || flunk "rows: $(cat "$tmp/files")"
grep "^$s/bad.csv," "$tmp/j1.csv" | grep -q ',failed: .*bad.csv:3: time_s `x` is not a finite number$' && pass \
    || flunk "bad row: $(grep bad.csv "$tmp/j1.csv")"
[ "$(grep -c ',ok$' "$tmp/j1.csv")" -eq 4 ] && pass || flunk "four rows ok"
grep "^$s/t3," "$tmp/j1.csv" | grep -q ',1 10VEHC000000ACXD,1719,57.09,' && pass || flunk "the ISO-MME folder is one record: $(grep t3 "$tmp/j1.csv")"

# the same bytes whatever -j is
$cs batch "$s" -j 3 >"$tmp/j3.csv" 2>/dev/null
cmp -s "$tmp/j1.csv" "$tmp/j3.csv" && pass || flunk "-j 3 differs from -j 1"
$cs batch --jobs=2 "$s/t2" "$s/pulse.csv" "$s/t1" >"$tmp/ops.csv" 2>/dev/null && pass || flunk "operands: exit $?"
cut -d, -f1 "$tmp/ops.csv" | tail -n +2 | sed "s|$s/||" | tr '\n' ' ' | grep -qx 't2/v10146.EV5 pulse.csv t1/v10146.EV5 ' \
    && pass || flunk "operands in their order: $(cut -d, -f1 "$tmp/ops.csv")"

col() { head -n 1 "$2" | tr ',' '\n' | grep -n "^$1$" | cut -d: -f1; }
# the row's figures are severity's for the same record (same print precision)
row=$(grep "^$s/t1/v10146.EV5," "$tmp/j1.csv" | sed 's/"[^"]*"/T/g')
$cs severity "$s/t1/v10146.EV5" --json >"$tmp/s.json"
for k in asi delta_v_kmh max_crush_m olc_g hic15 clip3ms_g; do
    want=$(grep -o "\"$k\": [-0-9.e+]*" "$tmp/s.json" | head -n 1 | sed 's/.*: //')
    got=$(echo "$row" | cut -d, -f"$(col $k "$tmp/j1.csv")")
    [ -n "$want" ] && [ "$got" = "$want" ] && pass || flunk "$k: batch $got, severity $want"
done

# --fit: the RMSE of fit with its defaults
$cs batch --fit "$s/t1" -o "$tmp/fit.csv" >"$tmp/o" 2>/dev/null && [ ! -s "$tmp/o" ] && pass || flunk "--fit -o: exit or stdout"
$cs fit --model pwlpm "$s/t1/v10146.EV5" --json >"$tmp/f.json" 2>/dev/null
want=$(sed -E 's/.*"rmse_accel_g": ([-0-9.eE+]+).*/\1/' "$tmp/f.json")
got=$(tail -n 1 "$tmp/fit.csv" | sed 's/"[^"]*"/T/g' | cut -d, -f"$(col fit_rmse_g "$tmp/fit.csv")")
awk -v a="$got" -v b="$want" 'BEGIN { exit !(a > 0 && (a - b) / b < 1e-5 && (b - a) / b < 1e-5) }' && pass \
    || flunk "--fit RMSE $got, fit says $want"

# a worker killed by a signal fails its row; the parent goes on (CPU limit 1 s, a diagnosis takes several)
( ulimit -t 1; $cs batch --diagnose --mass 1500 --v0 50 "$s/pulse.csv" "$s/bad.csv" >"$tmp/kill.csv" 2>/dev/null; echo $? >"$tmp/kill.rc" )
[ "$(cat "$tmp/kill.rc")" = 1 ] && pass || flunk "killed workers: exit $(cat "$tmp/kill.rc")"
grep "^$s/pulse.csv," "$tmp/kill.csv" | grep -q "failed: the worker was killed by signal" && pass \
    || flunk "a killed worker's row: $(cat "$tmp/kill.csv")"

# a progress line on a terminal (script(1) gives the command one), none above
script -qec "$cs batch $s/pulse.csv $s/t1 -o $tmp/tty.csv" /dev/null >"$tmp/tty.out" 2>&1
grep -q "batch: 2 of 2 done, 0 failed" "$tmp/tty.out" && pass || flunk "no progress line on a terminal: $(cat "$tmp/tty.out")"

# --channel: a row per channel a glob names (curves 93, 94, 99, 100: the rear seat crossmembers' x)
full=tests/data/nhtsa-10146-full/v10146.EV5
$cs batch "$full" --channel 'FL?R:XG' -j 2 >"$tmp/ch.csv" 2>/dev/null && pass || flunk "--channel glob: exit $?"
sed 's/"[^"]*"/T/g' "$tmp/ch.csv" | tail -n +2 | cut -d, -f4 | tr '\n' ' ' | grep -qx '93 FLLR:XG 94 FLRR:XG 99 FLLR:XG 100 FLRR:XG ' \
    && pass || flunk "rows per channel: $(cut -d, -f4 "$tmp/ch.csv")"
[ "$(grep -c ',ok$' "$tmp/ch.csv")" -eq 4 ] && pass || flunk "four channel rows ok"
$cs severity "$full" --channel 94 --json >"$tmp/s94.json"
want=$(grep -o '"asi": [-0-9.e+]*' "$tmp/s94.json" | head -n 1 | sed 's/.*: //')
got=$(grep ',94 FLRR:XG,' "$tmp/ch.csv" | sed 's/"[^"]*"/T/g' | cut -d, -f"$(col asi "$tmp/ch.csv")")
[ "$got" = "$want" ] && pass || flunk "curve 94's ASI: batch $got, severity $want"

# usage and output errors
expect_status 2 $cs batch
expect_status 2 $cs batch "$s" -j 0
expect_status 1 $cs batch "$tmp/no-such-dir-or-file"
mkdir -p "$tmp/empty"
$cs batch "$tmp/empty" >/dev/null 2>"$tmp/e"; rc=$?
[ $rc -eq 1 ] && grep -q "no records" "$tmp/e" && pass || flunk "empty folder: $rc $(cat "$tmp/e")"
expect_status 3 $cs batch "$s/pulse.csv" -o "$tmp/missing/summary.csv"
$cs batch "$s/pulse.csv" >/dev/full 2>"$tmp/e"; rc=$?
[ $rc -eq 3 ] && grep -q "No space left" "$tmp/e" && pass || flunk "batch >/dev/full: $rc"

done_checks batch_test
