#!/bin/sh
# make.sh - write this folder's header v10146.EV5 and curve v10146.900 (the
# barrier's total Fx) from NHTSA 10146's whole download (run from this folder:
# sh make.sh [DIR], DIR = the download, /work/shared/data/nhtsa-10146-full by
# default). v10146.900 sums, sample by sample, every instrumentation row of
# the barrier (VEHNO 0) in newtons (YUNITS NWT: the cells' Fx; their My and Mz
# rows are NWM, and curve 109, an Mz, says XG) whose STATUS is AM, as printed
# (the curves share one time axis, -500..2999 x 100 us); the failed cells
# (STATUS CF, "No valid data": curves 347 and 500) are left out. The header
# keeps the download's TEST, VEHICLE and BARRIER sections, the rows of curves
# 93, 94, 95, 99 and 100 (whose curve files here are links to
# ../nhtsa-10146-full/) and one row for curve 900.
set -e
src=${1:-/work/shared/data/nhtsa-10146-full}
hdr=$src/v10146.EV5
cells=$(awk -F'|' 'NF >= 20 && $1 == "0" && $8 == "NWT" && $18 == "AM" { printf "%03d\n", $2 }' "$hdr")
n=$(echo "$cells" | wc -l)
for c in $cells; do cat "$src/v10146.$c"; done | awk -v n="$n" '
    { i = FNR_ALL++ % 3500; t[i] = $1; f[i] += $2 }
    END { if (FNR_ALL != 3500 * n) { print "make.sh: curves of unequal length" > "/dev/stderr"; exit 1 }
          for (i = 0; i < 3500; i++) printf "%s\t%.1f\n", t[i], f[i] }' >v10146.900
{
    sed -n '1,/^----- INSTRUMENTATION -----/p' "$hdr" | sed '/^----- OCCUPANT -----/,/^----- INSTRUMENTATION -----/{/^----- INSTRUMENTATION -----/!d;}'
    awk -F'|' 'NF >= 20 && $1 == "1" && ($2 == 93 || $2 == 94 || $2 == 95 || $2 == 99 || $2 == 100)' "$hdr"
    echo "0|900|LC|NA|LCSUM|XG|SEC|NWT|2800|SUM OF THE $n BARRIER FX ROWS WITH STATUS AM (make.sh)||0|0|0.0|-500|2999|100|AM|P|BARRIER TOTAL FX"
    echo "----- END -----"
} >v10146.EV5
for c in 093 094 095 099 100; do ln -sf "../nhtsa-10146-full/v10146.$c" "v10146.$c"; done
echo "make.sh: v10146.900 = sum of $n cells"
