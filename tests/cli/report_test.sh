#!/bin/sh
# report_test.sh - `--report DIR` of every command, rendered in headless
# Chromium: each page is self-contained (no script, font, file or network
# reference), every plot is present and drawn (pixels of its data inside its
# frame, at the place the page states; tests/cli/report_check.py with
# tests/cli/png_stat.c), and the browser logs no error. The checker is first
# shown to fail on pages broken on purpose. A report directory that cannot be
# made fails before the work (exit 3). The screenshots stay in
# build/reports/ (REPORT_SHOTS=DIR copies them there too, for the documents).
. tests/cli_lib.sh
cs=build/crashsim
rec=tests/data/nhtsa-10146/v10146.EV5
model=tests/target/f1.model
png_stat=build/tests/cli/png_stat
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
shots=build/reports
mkdir -p "$shots"
[ -x "$png_stat" ] || make -s "$png_stat" >/dev/null

if ! command -v chromium >/dev/null; then   # Debian's chromium, as .ci/run installs it
    { apt-get update -qq && apt-get install -y --no-install-recommends chromium; } >"$tmp/apt" 2>&1 \
        || echo "chromium could not be installed: $(tail -n 3 "$tmp/apt")"
fi
command -v chromium >/dev/null && pass || flunk "no chromium to render the reports"

# shot NAME DIR: screenshot DIR/index.html into $shots/NAME.png, the browser's log in $tmp/NAME.log
shot() {
    n=$(grep -c '<div class="plot"' "$2/index.html")
    height=$((20 + 320 * (n > 3 ? n : 3)))
    timeout 120 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --force-device-scale-factor=1 \
        --window-size=1280,$height --screenshot="$shots/$1.png" --enable-logging=stderr --v=0 \
        "file://$(cd "$2" && pwd)/index.html" >/dev/null 2>"$tmp/$1.log"
}
# check NAME DIR MIN_PLOTS
check() {
    shot "$1" "$2" && [ -s "$shots/$1.png" ] && pass || { flunk "$1: no screenshot: $(tail -n 3 "$tmp/$1.log")"; return; }
    python3 tests/cli/report_check.py "$png_stat" "$2/index.html" "$shots/$1.png" "$tmp/$1.log" "$3" >"$tmp/$1.chk" \
        && pass || { flunk "$1 report:"; cat "$tmp/$1.chk"; }
    [ -n "$REPORT_SHOTS" ] && cp "$shots/$1.png" "$REPORT_SHOTS/$1.png"
}

# --- the commands' reports
run() { # NAME MIN_PLOTS ARGS...: crashsim ARGS --report $tmp/NAME, then check it
    name=$1 min=$2; shift 2
    "$cs" "$@" --report "$tmp/$name" >"$tmp/$name.out" 2>"$tmp/$name.err" && [ -s "$tmp/$name/index.html" ] && pass \
        || { flunk "$name: crashsim $* --report: $(cat "$tmp/$name.err")"; return; }
    ls "$tmp/$name" | grep -q '\.tmp\.' && flunk "$name: a temporary file left in the report" || pass
    check "$name" "$tmp/$name" "$min"
}
run severity 4 severity $rec
run replay 4 replay $rec
run filter 1 filter --cfc 180 $rec
run fit 4 fit --model pwlpm $rec --t-end 0.12
run simulate 4 simulate $model
run predict 3 predict $model --v0 30,40,48,56,64,72
run diagnose 4 diagnose $rec
mkdir -p "$tmp/series/a" "$tmp/series/b"
cp tests/data/nhtsa-10146/v10146.EV5 tests/data/nhtsa-10146/v10146.093 "$tmp/series/a/"
cp tests/data/nhtsa-10146/v10146.EV5 tests/data/nhtsa-10146/v10146.093 "$tmp/series/b/"
$cs filter --cfc 60 $rec --format mme -o "$tmp/series/c" 2>/dev/null
run batch 4 batch "$tmp/series" -j 2

# what the pages say
[ "$(grep -c '<td style="[^"]*">ok</td>' "$tmp/batch/index.html")" -eq 3 ] && pass || flunk "batch page: three rows ok"
grep -q "NCAP - 2018 TOYOTA CAMRY" "$tmp/severity/index.html" && grep -q ">asi_class<" "$tmp/severity/index.html" \
    && grep -q "57.09 km/h" "$tmp/severity/index.html" && pass || flunk "severity page: the test's identity and figures"
grep -q "50 ms window of the maximum" "$tmp/severity/index.html" && pass || flunk "severity page: the ASI window marked"
grep -q "The logger's figures beside the standard's" "$tmp/replay/index.html" && pass || flunk "replay page: logger and standard"
# the set-up's header text keeps its bars (BARRIER R|LCB) inside one table cell
grep -q '<td[^>]*>[^<]*R|LCB' "$tmp/replay/index.html" && pass || flunk "replay page: R|LCB split across cells"
grep -q "lower bound" "$tmp/fit/index.html" && grep -q ">k1<" "$tmp/fit/index.html" && grep -q "Force against crush" "$tmp/fit/index.html" \
    && pass || flunk "fit page: parameters with bounds, force against crush"
grep -q ">input<" "$tmp/simulate/index.html" && pass || flunk "simulate page: the parameter table"
grep -q "ASI against impact speed" "$tmp/predict/index.html" && [ "$(grep -c '<circle' "$tmp/predict/index.html")" -ge 18 ] \
    && pass || flunk "predict page: a dot per speed on three plots"
for k in "finding: compartment_compliance" "Severity of the record" "Parameters of the base model" ">Crush<" \
         "sensor mount term c = " "Residual of acceleration"; do
    grep -q "$k" "$tmp/diagnose/index.html" && pass || flunk "diagnose page lacks '$k'"
done

# the report's parameter table and warning on a fit whose parameter sits on a bound
grep -q "ON LOWER BOUND\|ON UPPER BOUND" "$tmp/fit/index.html" && pass || flunk "fit page: the parameter on a bound flagged"

# --- the checker fails where it must: a plot without data, a script, a broken SVG attribute
cp -r "$tmp/severity" "$tmp/nodata"
awk '/<div class="plot" id="plot-1"/ {on = 1} on && /<path fill="none"/ {sub(/d="[^"]*"/, "d=\"M0 0\"")} /<\/div>/ {on = 0} 1' \
    "$tmp/severity/index.html" >"$tmp/nodata/index.html"
shot nodata "$tmp/nodata"
python3 tests/cli/report_check.py "$png_stat" "$tmp/nodata/index.html" "$shots/nodata.png" "$tmp/nodata.log" 4 >"$tmp/c1" \
    && flunk "a plot without data passed the check" || grep -q "plot-1: no series drawn" "$tmp/c1" && pass || flunk "checker: $(cat "$tmp/c1")"
mkdir -p "$tmp/bad"
sed 's|</body>|<script>console.log(1)</script></body>|; s|<path fill="none" stroke="#1f77b4" stroke-width="1.2" d="M|&nan |' \
    "$tmp/severity/index.html" >"$tmp/bad/index.html"
shot bad "$tmp/bad"
python3 tests/cli/report_check.py "$png_stat" "$tmp/bad/index.html" "$shots/bad.png" "$tmp/bad.log" 4 >"$tmp/c2"
grep -q "holds a script" "$tmp/c2" && grep -q "console:" "$tmp/c2" && pass || flunk "checker missed a script or a console error: $(cat "$tmp/c2")"
rm -f "$shots/nodata.png" "$shots/bad.png"

# --- a report directory that cannot be made: exit 3 before the work
for args in "severity $rec" "replay $rec" "filter --cfc 60 $rec" "simulate $model" "predict $model --v0 50" \
            "fit --model pwlpm $rec" "diagnose $rec" "batch $rec"; do
    # shellcheck disable=SC2086
    $cs $args --report "$tmp/missing/dir" >"$tmp/o" 2>"$tmp/e"; rc=$?
    [ $rc -eq 3 ] && [ ! -s "$tmp/o" ] && grep -q "missing/dir: cannot create" "$tmp/e" && pass \
        || flunk "$args --report missing/dir: exit $rc $(cat "$tmp/e")"
done

done_checks report_test
