#!/bin/sh
# batch.sh - throughput of `crashsim batch` on a series of 20 records (the
# shipped NHTSA 10146 test copied into 20 test folders): batch -j 1 and
# -j 2 against one process per record (a shell loop over the same files
# running severity and fit, the work of batch --fit), and with severity
# alone. Wall-clock seconds (the machine's load shows in them: run it
# idle); prints a Markdown table and the -j 2 speed-up (goal >= 1.6).
CS=${CS:-build/crashsim}
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
N=20
i=1
while [ $i -le $N ]; do
    mkdir -p "$d/series/t$i"
    cp tests/data/nhtsa-10146/v10146.EV5 tests/data/nhtsa-10146/v10146.093 "$d/series/t$i/"
    i=$((i + 1))
done
now() { date +%s.%N; }
# time_of CMD...: wall seconds of CMD
time_of() { t0=$(now); "$@" >/dev/null 2>&1; t1=$(now); echo "$t0 $t1" | awk '{ printf "%.3f", $2 - $1 }'; }
loop() { # one process per record and figure, as a shell script would
    for f in "$d"/series/t*/v10146.EV5; do
        "$CS" severity "$f" >/dev/null
        [ "$1" = fit ] && "$CS" fit --model pwlpm "$f" >/dev/null
    done
}
echo "| workload ($N records) | shell loop | batch -j 1 | batch -j 2 | -j 2 speed-up over -j 1 |"
echo "|---|---|---|---|---|"
for w in severity fit; do
    opt=""; [ $w = fit ] && opt="--fit"
    tl=$(time_of loop $w)
    t1=$(time_of "$CS" batch $opt -j 1 "$d/series")
    t2=$(time_of "$CS" batch $opt -j 2 "$d/series")
    awk -v w="$w" -v l="$tl" -v a="$t1" -v b="$t2" -v n=$N 'BEGIN {
        printf "| %s | %.2f s | %.2f s (%.1f records/s) | %.2f s (%.1f records/s) | %.2f |\n",
               w == "fit" ? "severity + pwlpm fit" : "severity", l, a, n / a, b, n / b, a / b }'
done
echo "cores: $(nproc); load before: $(cut -d' ' -f1-3 /proc/loadavg)"
