#!/bin/sh
# conventions_test.sh - the command-line conventions every command keeps:
#   --help and -h on standard output, exit 0, every option with its unit and
#   default, each option the help lists taken by the parser and named in the
#   man page; --version from host_sim/cli/version.h with the core's number
#   type; --name=value; `-o -` as standard output; the exit statuses of
#   host_sim/cli/cmd.h (2 usage, 3 an output not written: a full disk, a
#   missing directory, checked before the work), the same text in the help,
#   the man page and README; JSON without inf or nan; the man page renders
#   (man -l, groff warnings); make install PREFIX=... installs tools and page.
. tests/cli_lib.sh
cs=build/crashsim
rec=tests/data/nhtsa-10146/v10146.EV5
model=tests/target/f1.model
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
page=build/crashsim.1
make -s "$page" >/dev/null

cmds=$($cs --help | sed -n 's/^  crashsim \([a-z]*\) .*/\1/p')
[ "$(echo $cmds | wc -w)" -ge 7 ] && pass || flunk "crashsim --help lists the commands: $cmds"
expect_status 2 $cs
expect_status 2 $cs frobnicate
expect_status 0 $cs --help

# the man page, one command's section (.SS NAME to the next .SS/.SH), plain text
man_section() { awk -v c="$1" '/^\.S[SH] /{on = ($1 == ".SS" && $2 == c) || ($0 ~ /^\.SH COMMON OPTIONS/)} on' "$page" | sed 's/\\-/-/g'; }

for c in $cmds; do
    $cs $c --help >"$tmp/h" 2>"$tmp/he"; rc=$?
    [ $rc -eq 0 ] && [ ! -s "$tmp/he" ] && pass || flunk "$c --help: exit $rc, stderr $(cat "$tmp/he")"
    head -n 1 "$tmp/h" | grep -q "^usage: crashsim $c " && pass || flunk "$c --help first line: $(head -n 1 "$tmp/h")"
    $cs $c -h >"$tmp/h2" 2>&1 && cmp -s "$tmp/h" "$tmp/h2" && pass || flunk "$c -h differs from --help"
    grep -q "^Exit status: 0 done, 1 bad input or failure, 2 usage, 3 an output could not be written" "$tmp/h" \
        && pass || flunk "$c --help lacks the exit statuses"
    # each option line ("  -x, --name ARG" or "  --name ARG") and the bracket line after it
    awk '/^  -/ && !/^  -h, --help/ {opt = $0; while ((getline br) > 0 && br !~ /^ +\[/); print opt "\t" br}' "$tmp/h" >"$tmp/opts"
    [ -s "$tmp/opts" ] && pass || flunk "$c --help lists no options"
    man_section $c >"$tmp/man"
    while IFS="$(printf '\t')" read -r line br; do
        name=$(echo "$line" | grep -o -- '--[a-z0-9-]*' | head -n 1)
        arg=$(echo "$line" | sed "s/.*$name *//; s/ .*//")
        echo "$br" | grep -q '^ *\[.*default .*\]$' && pass || flunk "$c $name: no default in '$br'"
        unit=""
        case "$arg" in KG) unit=kg ;; KMH*) unit=km/h ;; S) unit=s ;; DIR|FILE|OUT|MODEL) unit=path ;; esac
        if [ -n "$unit" ]; then echo "$br" | grep -qF "[$unit;" && pass || flunk "$c $name $arg: unit $unit not in '$br'"; fi
        # the parser takes what the help lists
        if [ -n "$arg" ]; then $cs $c "$name" x >/dev/null 2>"$tmp/e"; else $cs $c "$name" >/dev/null 2>"$tmp/e"; fi
        grep -q "unknown option '$name'" "$tmp/e" && flunk "$c: the help lists $name, the parser refuses it" || pass
        grep -q -- "$name" "$tmp/man" && pass || flunk "man page: $c's section lacks $name"
    done <"$tmp/opts"
    # a bad option: exit 2, the usage on stderr, nothing on stdout
    $cs $c --no-such-option >"$tmp/o" 2>"$tmp/e"; rc=$?
    [ $rc -eq 2 ] && [ ! -s "$tmp/o" ] && grep -q "usage: crashsim $c" "$tmp/e" && pass \
        || flunk "$c --no-such-option: exit $rc, stderr $(cat "$tmp/e")"
    grep -q "^\.SS $c" "$page" && pass || flunk "man page has no section for $c"
done

# --version: the one version, and the number type of each build
v=$(sed -n 's/^#define CRASHSIM_VERSION "\(.*\)"/\1/p' host_sim/cli/version.h)
[ -n "$v" ] && pass || flunk "no version in host_sim/cli/version.h"
[ "$($cs --version)" = "crashsim $v (core in double)" ] && pass || flunk "--version: $($cs --version)"
[ "$(build/crashsim-f32 --version)" = "crashsim $v (core in float)" ] && pass || flunk "f32 --version: $(build/crashsim-f32 --version)"
grep -q "^\.TH CRASHSIM 1 .*\"crashsim $v\"" "$page" && pass || flunk "man page version is not $v"

# --name=value is --name value
$cs severity --asi-method=2010 --json $rec >"$tmp/a" 2>/dev/null && $cs severity --asi-method 2010 --json $rec >"$tmp/b" \
    && cmp -s "$tmp/a" "$tmp/b" && grep -q '"asi_method": 2010' "$tmp/a" && pass || flunk "--asi-method=2010"
expect_status 2 $cs severity --json=1 $rec

# -o - is standard output
$cs filter --cfc 60 $rec >"$tmp/f1" && $cs filter --cfc 60 $rec -o - >"$tmp/f2" && cmp -s "$tmp/f1" "$tmp/f2" \
    && pass || flunk "filter -o - differs from filter's standard output"
[ ! -e ./- ] && pass || { flunk "filter -o - wrote a file named -"; rm -f ./-; }
$cs simulate $model -o - >"$tmp/s" && head -n 1 "$tmp/s" | grep -q '^time_s,x_m,v_ms,a_g,contact_force_n$' \
    && [ "$(wc -l <"$tmp/s")" -gt 1000 ] && pass || flunk "simulate -o -: $(head -c 200 "$tmp/s")"
$cs simulate $model -o "$tmp/s.csv" && cmp -s "$tmp/s" "$tmp/s.csv" && pass || flunk "simulate -o - differs from -o FILE"
expect_status 2 $cs simulate $model -o - --json
$cs fit --model msd1 $rec --t-end 0.12 -o - >"$tmp/m" 2>/dev/null && head -n 5 "$tmp/m" | grep -q '^model = msd1' \
    && ! grep -q "^fit: RMSE" "$tmp/m" && pass || flunk "fit -o -: $(head -c 300 "$tmp/m")"
$cs simulate "$tmp/m" --json >/dev/null && pass || flunk "simulate reads what fit -o - wrote"

# exit 3: an output that cannot be written, with its path and the reason
for args in "replay $rec --json" "replay $rec" "severity $rec" "severity $rec --json" "filter --cfc 60 $rec" \
            "simulate $model" "simulate $model --json" "predict $model --v0 40,56" "predict $model --v0 40 --json"; do
    # shellcheck disable=SC2086
    $cs $args >/dev/full 2>"$tmp/e"; rc=$?
    [ $rc -eq 3 ] && grep -q "standard output: cannot write: No space left on device" "$tmp/e" && pass \
        || flunk "$args >/dev/full: exit $rc, stderr $(cat "$tmp/e")"
    [ "$(wc -l <"$tmp/e")" -eq 1 ] && pass || flunk "$args >/dev/full: one error line, got $(cat "$tmp/e")"
done
$cs filter --cfc 60 $rec -o /dev/full 2>"$tmp/e"; rc=$?
[ $rc -eq 3 ] && grep -q "/dev/full: cannot write: No space left on device" "$tmp/e" && pass || flunk "filter -o /dev/full: $rc $(cat "$tmp/e")"
[ -c /dev/full ] && pass || flunk "/dev/full is no longer a device"
for args in "filter --cfc 60 $rec -o" "simulate $model -o" "fit --model msd1 $rec -o"; do
    # shellcheck disable=SC2086
    $cs $args "$tmp/missing/out" >"$tmp/o" 2>"$tmp/e"; rc=$?
    [ $rc -eq 3 ] && [ ! -s "$tmp/o" ] && grep -q "$tmp/missing/out: cannot create: $tmp/missing: No such file or directory" "$tmp/e" \
        && pass || flunk "$args missing/out: exit $rc, stderr $(cat "$tmp/e")"
done
# output directories are checked before the work: with a missing input too, the directory is named
for opt in --out --report; do
    $cs diagnose "$tmp/no-such.csv" $opt "$tmp/missing/dir" >"$tmp/o" 2>"$tmp/e"; rc=$?
    [ $rc -eq 3 ] && grep -q "$tmp/missing/dir: cannot create" "$tmp/e" && pass || flunk "diagnose $opt missing/dir: $rc $(cat "$tmp/e")"
done
$cs diagnose "$tmp/no-such.csv" --out "$tmp" >/dev/null 2>"$tmp/e"; rc=$?
[ $rc -eq 1 ] && grep -q "no-such.csv" "$tmp/e" && pass || flunk "diagnose --out (existing dir), missing input: $rc $(cat "$tmp/e")"
# a failed write leaves an older file whole and no temporary
echo "old" >"$tmp/keep.csv"
chmod 0500 "$tmp" 2>/dev/null
if [ "$(id -u)" -ne 0 ]; then
    $cs filter --cfc 60 $rec -o "$tmp/keep.csv" 2>/dev/null; rc=$?
    [ $rc -eq 3 ] && [ "$(cat "$tmp/keep.csv")" = old ] && pass || flunk "unwritable directory: exit $rc"
fi
chmod 0700 "$tmp"
ls "$tmp" | grep -q '\.tmp\.' && flunk "a temporary file was left behind: $(ls "$tmp")" || pass

# JSON never carries inf or nan: a 1e300 sample gives null with its reason
awk 'BEGIN { print "time_s,accel_g"; for (i = -200; i <= 3000; i++) { a = (i >= 0 && i < 800) ? -30 * sin(3.14159265 * i / 800) : 0;
             if (i == 400) a = -1.7e308; printf "%.5f,%.6g\n", i / 10000, a } }' >"$tmp/huge.csv"
$cs severity --json --v0 50 "$tmp/huge.csv" >"$tmp/j" 2>/dev/null
grep -q null "$tmp/j" && pass || flunk "a -1.7e308 sample: no figure is unknown"
python3 -c '
import json, sys
def bad(c): raise ValueError("not JSON: " + c)
d = json.load(open(sys.argv[1]), parse_constant=bad)
nulls = [k for k, v in d.items() if v is None and k not in ("asi_class",)]
missing = [k for k in nulls if k not in d["null_reasons"] and k != "v0_kmh"]
sys.exit(1 if missing or not nulls else 0)' "$tmp/j" && pass || flunk "severity --json with a 1e300 sample: $(cat "$tmp/j")"
grep -qiE '\b(inf|nan)\b' "$tmp/j" && flunk "inf or nan in JSON" || pass

# exit statuses in one place, the same in the man page and README
for n in $(sed -n 's/.*CS_EXIT_[A-Z]* = \([0-9]\).*/\1/p' host_sim/cli/cmd.h); do
    awk '/^\.SH EXIT STATUS/{on=1; next} /^\.SH/{on=0} on' "$page" | grep -q "^\.B $n$" && pass || flunk "man page: exit status $n"
done
# CS_EXIT_TEXT (cmd.h, its continuation lines joined) in the README's text (its lines joined)
want=$(sed -n '/#define CS_EXIT_TEXT/,/[^\\]$/p' host_sim/cli/cmd.h | sed 's/.*CS_EXIT_TEXT//; s/\\$//' | tr -d '\n' \
    | sed 's/" *"//g; s/^ *"//; s/" *$//')
[ -n "$want" ] && tr '\n' ' ' <README.md | tr -s ' ' | grep -qF -- "$want" && pass \
    || flunk "README does not list the exit statuses ($want)"

# the man page renders, without groff warnings
MANWIDTH=80 man -l "$page" >"$tmp/man.txt" 2>"$tmp/man.err" && [ ! -s "$tmp/man.err" ] && grep -q "EXIT STATUS" "$tmp/man.txt" \
    && pass || flunk "man -l $page: $(cat "$tmp/man.err")"
groff -man -ww -z "$page" 2>"$tmp/w"; [ ! -s "$tmp/w" ] && pass || flunk "groff warnings: $(cat "$tmp/w")"

# make install PREFIX=...
make -s install PREFIX="$tmp/p" >/dev/null 2>"$tmp/e" && pass || flunk "make install: $(cat "$tmp/e")"
[ -x "$tmp/p/bin/crashsim" ] && [ -x "$tmp/p/bin/crashsim-f32" ] && [ -s "$tmp/p/share/man/man1/crashsim.1" ] \
    && pass || flunk "installed: $(find "$tmp/p" -type f)"
[ "$("$tmp/p/bin/crashsim" --version)" = "crashsim $v (core in double)" ] && pass || flunk "the installed tool runs"
MANWIDTH=80 man -l "$tmp/p/share/man/man1/crashsim.1" 2>/dev/null | grep -q "crashsim $v" && pass || flunk "installed man page"

done_checks conventions_test
