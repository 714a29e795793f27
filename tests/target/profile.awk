# profile.awk - instructions per function from insn_plugin.c's block counts.
#   arm-none-eabi-nm -n ELF | awk -f profile.awk -v per=SAMPLES - PROFILE
# Prints the functions in decreasing order of instructions, per sample.
FILENAME == "-" || FNR == NR && $2 ~ /^[tTwW]$/ {
    if ($2 ~ /^[tTwW]$/) { a = strtonum_hex($1); a -= a % 2; addr[n] = a; name[n] = $3; n++ }
    next
}
function strtonum_hex(h,   i, v) { v = 0; h = tolower(h); for (i = 1; i <= length(h); i++) v = v * 16 + index("0123456789abcdef", substr(h, i, 1)) - 1; return v }
$1 == "total" { total = $2; next }
{
    a = strtonum_hex($1); lo = 0; hi = n - 1
    while (lo < hi) { mid = int((lo + hi + 1) / 2); if (addr[mid] <= a) lo = mid; else hi = mid - 1 }
    f[name[lo]] += $2
}
END {
    for (k in f) printf "%12.1f %6.2f%%  %s\n", f[k] / per, 100 * f[k] / total, k | "sort -rn | head -" (top ? top : 12)
}
