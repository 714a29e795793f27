#!/bin/sh
# catalogue_test.sh - the diagnosis catalogue is one list (host_sim/diagnose/
# ext/catalogue.h): every extension file has its line and every line its
# file, and no code outside an extension's own file names it (a string
# "NAME" in host_sim: the finding's words, bounds, look-alikes and kinds are
# the descriptor's, diagnose/ext/README.md).
. tests/cli_lib.sh
list=host_sim/diagnose/ext/catalogue.h
names=$(sed -n 's/^ *X(\([a-z_0-9]*\)).*/\1/p' "$list")
[ -n "$names" ] && pass || flunk "$list: no X(NAME) lines"
for n in $names; do
    [ -f "host_sim/diagnose/ext/ext_$n.c" ] && pass || flunk "$list: X($n) has no host_sim/diagnose/ext/ext_$n.c"
    hits=$(grep -rn "\"$n\"" host_sim --include='*.c' --include='*.h' | grep -v "^host_sim/diagnose/ext/ext_$n\.[ch]:")
    [ -z "$hits" ] && pass || flunk "\"$n\" named outside its file: $hits"
done
for f in host_sim/diagnose/ext/ext_*.c; do
    n=$(basename "$f" .c); n=${n#ext_}
    echo "$names" | grep -qx "$n" && pass || flunk "$f: no X($n) line in $list"
done
done_checks catalogue_test
