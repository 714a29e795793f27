#!/bin/sh
# channels_test - whole tests from the outside: the unedited NHTSA header
# (tests/data/nhtsa-10146-full), --channel by number, LOC:AXIS or code, the
# refusals that say what a channel is, a failed channel used to its valid
# time, the set-up printed and overridden, and the ISO-MME folder written
# from the same curves giving the same figures.
. tests/cli_lib.sh
CS=build/crashsim
EV5=tests/data/nhtsa-10146-full/v10146.EV5
MME=tests/data/mme-10146/10146
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

$CS severity $EV5 >"$tmp/s.txt" 2>"$tmp/e"; rc=$?
[ $rc -eq 0 ] && [ ! -s "$tmp/e" ] && pass || flunk "severity on the unedited header: exit $rc: $(cat "$tmp/e")"
grep -q "curve 93" "$tmp/s.txt" && pass || flunk "the default channel is curve 93"
grep -q "set-up .*vehicle into a rigid load-cell barrier; 1719 kg, 57.09 km/h" "$tmp/s.txt" && pass ||
    flunk "the set-up from the header: $(grep set-up "$tmp/s.txt")"
$CS severity $EV5 --json >"$tmp/s.json"
grep -q '"setup": {"test": "barrier", "barrier": "loadcell", "mass_kg": 1719' "$tmp/s.json" && pass || flunk "set-up in JSON"
python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$tmp/s.json" && pass || flunk "severity JSON does not parse"

for sel in 94 FLRR:XG 1:FLRR:XG; do
    $CS severity $EV5 --channel $sel >"$tmp/o" 2>&1 && grep -q "curve 94" "$tmp/o" && pass || flunk "--channel $sel: $(head -2 "$tmp/o")"
done
$CS severity $EV5 --channel ENGN:XG 2>&1 | grep -q "curve 95" && pass || flunk "ENGN:XG is the top of engine (96 failed)"

# refused for vehicle figures, saying what it is; nothing on stdout
for c in "1 occupant" "13 occupant" "97 Z axis" "107 in N"; do
    set -- $c
    n=$1; shift
    for cmd in severity replay; do
        $CS $cmd $EV5 --channel $n >"$tmp/o" 2>"$tmp/e"; rc=$?
        [ $rc -eq 1 ] && [ ! -s "$tmp/o" ] && grep -q "curve $n .*$*" "$tmp/e" && pass ||
            flunk "$cmd --channel $n: exit $rc, want 1 saying '$*': $(cat "$tmp/e")"
    done
done
$CS severity $EV5 --channel 1 --force-channel >"$tmp/o" 2>"$tmp/e" && grep -q "forced" "$tmp/e" && pass ||
    flunk "--force-channel takes curve 1 with a warning: $(cat "$tmp/e")"
$CS severity $EV5 --channel 96 >"$tmp/o" 2>"$tmp/e" && grep -q "No valid data after 67ms.*used up to 0.067 s" "$tmp/e" &&
    pass || flunk "curve 96 used to 67 ms with its comment: $(cat "$tmp/e")"
expect_status 1 $CS severity $EV5 --channel 'FL*:XG'
expect_status 1 $CS replay $EV5 --channel 45
expect_status 2 $CS severity $EV5 --channel
expect_status 2 $CS severity $EV5 --barrier bogus

# the set-up overridden on the command line
$CS severity $EV5 --barrier deformable --mass 1800 | grep -q "vehicle into a deformable barrier; 1800 kg (given), 57.09 km/h; set-up given" &&
    pass || flunk "--barrier and --mass override the header"

# ISO-MME from the same curves: the same figures (the file's name aside)
strip() { sed 's/"file": "[^"]*", "setup": {[^}]*}//; s/"source":"[^"]*"//'; }
for pair in "93 10SECMLE0000ACX0" "94 10SECMRI*" "95 3" "96 10ENGNBO0000ACX0"; do
    set -- $pair
    $CS severity $EV5 --channel $1 --json 2>/dev/null | strip >"$tmp/a"
    $CS severity $MME --channel "$2" --json 2>/dev/null | strip >"$tmp/b"
    [ -s "$tmp/a" ] && cmp -s "$tmp/a" "$tmp/b" && pass || flunk "severity: ISO-MME $2 differs from EV5 curve $1"
    $CS replay $EV5 --channel $1 --json 2>/dev/null | strip >"$tmp/a"
    $CS replay $MME --channel "$2" --json 2>/dev/null | strip >"$tmp/b"
    [ -s "$tmp/a" ] && cmp -s "$tmp/a" "$tmp/b" && pass || flunk "replay: ISO-MME $2 differs from EV5 curve $1"
done
$CS severity $MME | grep -q "vehicle into a rigid load-cell barrier; 1719 kg, 57.09 km/h" && pass || flunk "ISO-MME set-up"
$CS severity $MME --channel 6 >"$tmp/o" 2>"$tmp/e"; rc=$?
[ $rc -eq 1 ] && grep -q "occupant" "$tmp/e" && pass || flunk "ISO-MME head channel refused: exit $rc $(cat "$tmp/e")"
$CS severity $EV5 --test vehicle --other-mass 1500 | grep -q "vehicle to vehicle (the other 1500 kg" && pass ||
    flunk "--test vehicle --other-mass"

# NOVALUE samples: interpolated for the figures, flagged missing to the replayed logger
cp -r $MME "$tmp/m"
awk 'NR >= 20 && NR <= 22 { print "NOVALUE"; next } { print }' $MME/Channel/10146.001 >"$tmp/m/Channel/10146.001"
$CS replay "$tmp/m" --json >"$tmp/o" 2>"$tmp/e"
grep -q '"faults":3,' "$tmp/o" && grep -q "3 samples missing (NOVALUE)" "$tmp/e" && pass ||
    flunk "three NOVALUE samples reach the logger as missing: $(cat "$tmp/e")"
$CS replay $MME --json | grep -q '"faults":0,' && pass || flunk "the folder itself has no fault"
done_checks channels_test
