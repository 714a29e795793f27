# stack_check.awk - worst-case stack of the firmware image, from its code.
#
#   arm-none-eabi-objdump -d firmware.elf |
#       awk -f stack_check.awk -v budget=BYTES -v roots="Reset_Handler" \
#           -v irqs="Fault_Handler Timer1_Handler" build/target/*/*.su -
#
# Frame of each function: the compiler's -fstack-usage figure (.su files)
# where there is one, else (libgcc, newlib, libm) the function's prologue in
# the disassembly (push/stmdb, vpush, sub sp); the larger of the two is used.
# Call graph: every `bl`/`blx <sym>` and every tail branch to the start of
# another function in the disassembly of the linked image, so gc'd code does
# not count and library code does. The worst chain from each root is the
# longest path; an exception taken on top of it adds its own worst chain plus
# the FPU exception frame (26 words). A cycle (recursion), an indirect call
# (blx rN) or a dynamic frame makes the bound unknown: reported, and failing.
# Prints the worst chain and "stack: worst W of budget B bytes"; exits 1 when
# W > B or the bound is unknown. With -v dump=FILE, FILE lists every function
# of the image with its own frame and its worst chain, deepest first.
function su_frame(line,   n, parts, name, f) {
    n = split(line, parts, "\t")
    name = parts[1]; sub(/.*:/, "", name)
    f = parts[2] + 0
    if (parts[3] !~ /^static/) dynamic[name] = 1
    if (f > su[name]) su[name] = f
}
function count_regs(list,   n, i, a, b, r, tot) {
    gsub(/[{} ]/, "", list)
    n = split(list, r, ",")
    tot = 0
    for (i = 1; i <= n; i++) {
        if (r[i] ~ /-/) {          # range, e.g. d8-d11 or r4-r7
            split(r[i], a, "-"); b = a[2]; sub(/^[a-z]+/, "", a[1]); sub(/^[a-z]+/, "", b)
            tot += b - a[1] + 1
        } else tot++
    }
    return tot
}
FILENAME ~ /\.su$/ { su_frame($0); next }
/^[0-9a-f]+ <[^>]+>:$/ {
    cur = $2; gsub(/[<>:]/, "", cur)
    funcs[cur] = 1; pro[cur] = 0; seen_body[cur] = 0
    next
}
cur != "" && /^ +[0-9a-f]+:\t/ {
    ins = $0
    sub(/^ +[0-9a-f]+:\t[0-9a-f ]+\t/, "", ins)   # address and encoding
    if (!seen_body[cur]) {
        if (ins ~ /^(push|stmdb)(\.w)?\t(sp!, )?\{/) { l = ins; sub(/^[^{]*/, "", l); pro[cur] += 4 * count_regs(l); next }
        if (ins ~ /^vpush\t/) { l = ins; sub(/^[^{]*/, "", l); n = count_regs(l); pro[cur] += (l ~ /d/ ? 8 : 4) * n; next }
        if (ins ~ /^sub(\.w|w)?\tsp, (sp, )?#[0-9]+/) { l = ins; sub(/.*#/, "", l); sub(/[^0-9].*/, "", l); pro[cur] += l + 0; next }
        seen_body[cur] = 1
    }
    if (ins ~ /^blx?(\.w)?\t[0-9a-f]+ <[^>+]+>/) {
        t = ins; sub(/^[^<]*</, "", t); sub(/>.*/, "", t)
        calls[cur, t] = 1; callee_list[cur] = callee_list[cur] " " t
    } else if (ins ~ /^b(\.w)?\t[0-9a-f]+ <[^>+]+>$/) {
        t = ins; sub(/^[^<]*</, "", t); sub(/>.*/, "", t)
        if (t != cur) { calls[cur, t] = 1; callee_list[cur] = callee_list[cur] " " t }
    } else if (ins ~ /^blx\tr[0-9]+/) {
        indirect[cur] = 1
    }
}
function frame(f) { return (su[f] > pro[f]) ? su[f] : pro[f] }
function worst(f,   n, i, c, w, best, bestc) {
    if (f in memo) return memo[f]
    if (onpath[f]) { unknown = unknown "\n  recursion through " f; return 0 }
    if (indirect[f]) unknown = unknown "\n  indirect call in " f
    if (dynamic[f]) unknown = unknown "\n  dynamic stack frame in " f
    onpath[f] = 1
    best = 0; bestc = ""
    n = split(callee_list[f], c, " ")
    for (i = 1; i <= n; i++) {
        w = worst(c[i])
        if (w > best) { best = w; bestc = c[i] }
    }
    onpath[f] = 0
    next_in_chain[f] = bestc
    memo[f] = frame(f) + best
    return memo[f]
}
function chain(f,   s) {
    s = ""
    while (f != "") { s = s sprintf("\n    %6d  %s", frame(f), f); f = next_in_chain[f] }
    return s
}
END {
    nr = split(roots, R, " ")
    top = 0; topr = ""
    for (i = 1; i <= nr; i++) {
        if (!(R[i] in funcs)) { unknown = unknown "\n  root " R[i] " not in the image"; continue }
        w = worst(R[i]); if (w > top) { top = w; topr = R[i] }
    }
    ni = split(irqs, I, " ")
    itop = 0; itopr = ""
    for (i = 1; i <= ni; i++) {
        if (!(I[i] in funcs)) continue
        w = worst(I[i]); if (w > itop) { itop = w; itopr = I[i] }
    }
    exc = 26 * 4     # exception frame with the FPU context (lazy stacking reserves it)
    total = top + (itop > 0 ? itop + exc : 0)
    printf "worst call chain from %s: %d bytes%s\n", topr, top, chain(topr)
    if (itop > 0)
        printf "worst exception on top: %s, %d bytes + %d bytes exception frame%s\n", itopr, itop, exc, chain(itopr)
    if (dump != "") {      # every function: its frame and its worst chain
        printf "%8s %8s  %s\n", "frame", "chain", "function" > dump
        close(dump)
        for (f in funcs) { worst(f); printf "%8d %8d  %s\n", frame(f), memo[f], f | "sort -k2,2nr -k3 >> " dump }
        close("sort -k2,2nr -k3 >> " dump)
    }
    printf "stack: worst %d of budget %d bytes\n", total, budget
    if (unknown != "") { printf "stack bound unknown:%s\n", unknown; exit 1 }
    if (total > budget + 0) { printf "stack budget exceeded\n"; exit 1 }
}
