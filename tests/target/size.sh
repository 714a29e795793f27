#!/bin/sh
# size.sh ELF brief|full - flash, RAM (and with `full` the worst-case stack)
# of the logger image against the budgets in linker/cortexm4f.ld.
#   flash = .text (+ .rodata, vectors) + .ARM.exidx + .data's load image
#   RAM   = .data + .bss (static state) ; the event store and the stack are
#           reserved regions and listed apart
#   core  = the part that is the firmware core (firmware/*.o) in the map
#           file, and the logger state object (`logger`, all the core's
#           state and buffers) - the figures the 64 KB / 16 KB goals are about
# Exits 1 when the stack check fails.
set -eu
elf=$1; mode=${2:-brief}
map=${elf%.elf}.map
symval() { ${ARM_NM:-arm-none-eabi-nm} "$elf" | awk -v s="$1" '$3 == s { print $1 }' | { read h && printf '%d\n' "0x$h"; }; }
secsize() { ${ARM_SIZE:-arm-none-eabi-size} -A "$elf" | awk -v s="$1" '$1 == s { print $2; f = 1 } END { if (!f) print 0 }'; }

text=$(secsize .text); exidx=$(secsize .ARM.exidx); data=$(secsize .data); bss=$(secsize .bss)
evstore=$(secsize .evstore); stack=$(secsize .stack)
flash=$((text + exidx + data)); ram=$((data + bss))
flash_budget=$((512 * 1024)); ram_budget=$((128 * 1024))
stack_budget=$(symval __stack_budget)
core_flash_goal=$(symval __core_flash_goal); core_ram_goal=$(symval __core_ram_goal)
# core flash: text/rodata the map file attributes to firmware/*.o
core_flash=$(awk '
    /^Linker script and memory map/ { on = 1 }
    !on { next }
    /^ \.(text|rodata)[^ ]* *$/ { pending = 1; next }
    pending && /^ +0x[0-9a-f]+ +0x[0-9a-f]+ / { if ($3 ~ /\/firmware\/[^\/]*\.o$/) t += strtonum_hex($2); pending = 0; next }
    /^ \.(text|rodata)[^ ]* +0x[0-9a-f]+ +0x[0-9a-f]+ / { if ($4 ~ /\/firmware\/[^\/]*\.o$/) t += strtonum_hex($3); next }
    { pending = 0 }
    function strtonum_hex(h,   i, c, v) { v = 0; h = tolower(substr(h, 3)); for (i = 1; i <= length(h); i++) { c = index("0123456789abcdef", substr(h, i, 1)) - 1; v = v * 16 + c } return v }
    END { print t + 0 }' "$map")
core_ram=$(${ARM_NM:-arm-none-eabi-nm} -S "$elf" | awk '$4 == "logger" { print $2 }' | { read h && printf '%d\n' "0x$h" || echo 0; })

pct() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f%%", 100 * a / b }'; }
echo "firmware: $elf"
echo "  flash $flash of $flash_budget bytes ($(pct $flash $flash_budget))"
echo "  RAM   $ram of $ram_budget bytes static ($(pct $ram $ram_budget)), + event store $evstore + stack $stack reserved = $((ram + evstore + stack))"
echo "  core  flash $core_flash of goal $core_flash_goal, RAM (logger state) $core_ram of goal $core_ram_goal"
[ "$mode" = full ] || exit 0
dump=$(dirname "$elf")/stack_usage.txt
rm -f "$dump"
rc=0
${ARM_OBJDUMP:-arm-none-eabi-objdump} -d "$elf" |
    awk -f tests/target/stack_check.awk -v budget="$stack_budget" -v dump="$dump" \
        -v roots="Reset_Handler" -v irqs="Fault_Handler Timer1_Handler" \
        $(find "$(dirname "$elf")" -name '*.su' ! -path '*/tests/*') - || rc=$?
echo "every function's frame and worst chain (bytes): $dump ($(($(wc -l <"$dump") - 1)) functions); the deepest:"
sed -n 1,9p "$dump" | sed 's/^/  /'
exit $rc
