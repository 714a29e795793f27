#!/bin/sh
# synth_test.sh - the proof's sets keep their design (tests/proof/synth.h),
# in every generator configuration, on the fixed seeds and the first
# held-out family (`crashsynth --list`): every effect concealed below 20% of the
# pulse's peak; the tier named from the strength reached (edge < 4% <=
# moderate < 10% <= clear); mass 800-2200 kg, 30-64 km/h, 10 or 20 kHz; 36
# cases with 8 controls; every compartment link at most 150 Hz, the
# structural ringing band's lower edge (a link in the band is a sensor-mount
# mode, the noise itself); and the truth files say which conventions and
# noise each configuration draws.
. tests/cli_lib.sh
list=$(mktemp); tmp=$(mktemp -d); trap 'rm -rf "$list" "$tmp"' EXIT
for cf in pwlpm rebound measured; do
    for base in 0 101; do
        build/crashsynth --config $cf --seed-base $base --list > "$list" || { flunk "crashsynth --list $cf $base"; continue; }
        out=$(awk -v base=$base -v cf=$cf '
            { eff = $2; tier = $3; s = $5 + 0; m = $7 + 0; v = $10 + 0; fs = $12 + 0; n++ }
            eff == "none" { ctl++; if (s != 0 || tier != "control") print "control with an effect: " $0 }
            eff != "none" {
                if (!(s > 0 && s < 20)) print "strength not in (0, 20%): " $0
                want = s < 4 ? "edge" : s < 10 ? "moderate" : "clear"
                if (tier != want) print "tier " tier ", strength says " want ": " $0
            }
            eff == "compartment_compliance" { for (i = 1; i <= NF; i++) if ($i == "frequency_hz" && !($(i + 1) <= 150)) print "link in the ringing band: " $0 }
            m < 800 || m > 2200 || v < 30 || v > 64 || (fs != 10 && fs != 20) { print "outside the drawn ranges: " $0 }
            END { if (n != 36 || ctl != 8) print cf " seed base " base ": " n " cases, " ctl " controls, want 36 and 8" }
        ' "$list")
        [ -z "$out" ] && pass || flunk "$cf seed base $base: $out"
    done
done
# the conventions and noise of each configuration, from the truth files
val() { grep "^$1 = " "$2" | cut -d' ' -f3; }
for c in 0 7; do
    build/crashsynth --config pwlpm $c "$tmp/p.csv" >/dev/null && build/crashsynth --config rebound $c "$tmp/r.csv" >/dev/null \
        && build/crashsynth --config measured $c "$tmp/m.csv" >/dev/null || { flunk "crashsynth case $c"; continue; }
    [ "$(val law "$tmp/p.csv.truth") $(val rebound_damping "$tmp/p.csv.truth") $(val separation "$tmp/p.csv.truth") $(val noise "$tmp/p.csv.truth")" = "pwl hold resume white" ] \
        && pass || flunk "pwlpm case $c: $(grep -E '^(law|rebound|separation|noise) ' "$tmp/p.csv.truth" | tr '\n' ' ')"
    [ "$(val law "$tmp/r.csv.truth") $(val rebound_damping "$tmp/r.csv.truth") $(val extrapolate "$tmp/r.csv.truth") $(val separation "$tmp/r.csv.truth") $(val noise "$tmp/r.csv.truth")" = "pwl speed 1 sticky coloured" ] \
        && pass || flunk "rebound case $c: $(grep -E '^(law|rebound|extrap|separation|noise) ' "$tmp/r.csv.truth" | tr '\n' ' ')"
    [ "$(val law "$tmp/m.csv.truth")" = measured ] && [ ! -e "$tmp/m.csv.model" ] && pass || flunk "measured case $c"
done
# the rebound configuration's knots end before the deepest crush it reaches
build/crashsynth --config rebound 7 "$tmp/r.csv" >/dev/null
cm=$(grep '^cm_m' "$tmp/r.csv.model" | cut -d' ' -f3)
build/crashsynth --config rebound --clean 7 "$tmp/rc.csv" >/dev/null
awk -F, -v cm="$cm" -v v0="$(val v0_kmh "$tmp/rc.csv.truth")" 'NR > 1 && $1 >= 0 {
        if (n++) { v += 9.80665 * ($2 + a) / 2 * ($1 - t); x += (v + vp) / 2 * ($1 - t) }
        else v = v0 / 3.6
        if (x > xm) xm = x; vp = v; a = $2; t = $1 }
    END { exit !(cm > 0 && xm > cm) }' "$tmp/rc.csv" && pass || flunk "rebound: the crush does not pass the last knot $cm m"
done_checks synth_test
