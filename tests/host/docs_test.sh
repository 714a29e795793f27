#!/bin/sh
# docs_test.sh - the rules of the documents, checked on the whole tree:
#   - README.md (for users) has at most 300 lines, its prerequisites on the
#     first screen (a "## Prerequisites" heading within its first 30 lines);
#   - firmware/REFERENCE.md's sections are numbered 1, 2, 3, ... ("## N. ");
#   - a citation of it names it and a section that exists: in code, scripts
#     and makefiles every REFERENCE is "firmware/REFERENCE.md §N"; anywhere,
#     every §N is a section of firmware/REFERENCE.md (documents may also link
#     the file whole); the forms "REFERENCE.md section N" / "REFERENCE.md N"
#     are refused;
#   - no file tells its history (that lives in the commit messages): the
#     words the planted lines below show (written with a "~" inside each so
#     that this file does not tell a history itself; tr removes it), an issue
#     number, a numbered or determiner-led unit of work; the same word as
#     arithmetic (rounding, round trips) is fine.
# Before the tree, each pattern is run on planted lines that must and must
# not match, so a pattern that matches nothing cannot pass unnoticed.
# Skipped: build/, .git, recorded data (tests/data, tests/fuzz/corpus) and
# this file, which spells the patterns out.
cd "$(dirname "$0")/../.." || exit 1
. tests/cli_lib.sh
export LC_ALL=C
self=tests/host/docs_test.sh
ref=firmware/REFERENCE.md
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# ---- the patterns: each prints FILE:LINE:MATCH for the offending text ----

history_hits() {
    grep -HnoiE '\bsessions?\b|\bissues? *#? *[0-9]+|\(issue\b|\b(the|this|that|target) issue\b' "$@"
    # the word as a unit of work, with the word after it (to let arithmetic go)
    grep -HnoiE '\brounds? +[0-9]+|\(rounds?,|\brounds? ago\b|\b(this|that|the|each|every|per|one|two|three|an?|previous|earlier|next|last|later|first|second|third)( +(earlier|later|previous|next|last|first|second|third))? +rounds?\b( *[-a-z]+)?' "$@" |
        grep -viE 'rounds? *-? *(trip|half|robin|off|to|up|down|numbers?)\b'
}

# sections of firmware/REFERENCE.md, one number per line
ref_sections() { sed -n 's/^## \([0-9][0-9]*\)\. .*/\1/p' "$ref"; }

cite_hits() {
    secs=" $(ref_sections | tr '\n' ' ') "
    # refused forms, anywhere
    grep -HnoE 'REFERENCE\.md`? +(section|sec\.|[0-9])[^ ]*( *[0-9]+)?' "$@"
    # in code, scripts, makefiles: every REFERENCE is firmware/REFERENCE.md §N
    for f in "$@"; do
        case "$f" in *.md) continue ;; esac
        grep -HnoE '[A-Za-z/._]*REFERENCE[A-Za-z._]*( *§[0-9]+)?' "$f" | grep -vE ':firmware/REFERENCE\.md §[0-9]+$'
    done
    # every §N, anywhere, is a section that exists
    grep -HnoE '§[0-9]+' "$@" | while IFS= read -r hit; do
        n=${hit##*§}
        case "$secs" in *" $n "*) ;; *) echo "$hit (no section $n in $ref)" ;; esac
    done
}

# expect_lines WANT WHAT FUNC FILE: FUNC flags WANT distinct lines of FILE
expect_lines() {
    got=$($3 "$4" | cut -d: -f1,2 | sort -u | wc -l)
    [ "$got" -eq "$1" ] && pass || { flunk "$2: $got lines flagged, want $1"; $3 "$4" | sed 's/^/    /'; }
}

# ---- the patterns on planted lines ----------------------------------------

tr -d '~' >"$tmp/history_bad.c" <<'EOF'
/* found in ses~sion 6 */
/* the goal (is~sue 5) */
/* see is~sue 14 for it */
/* Ses~sions: */
/* The ro~und before: the barrier */
/* this ro~und's fixed-seed run */
/* How the proof got here (ro~unds, newest first) */
/* measured in ro~und 3 */
/* 8.73 two ro~unds ago */
/* the fixed set was run once per ro~und */
/* under the target is~sue */
EOF
cat >"$tmp/history_good.c" <<'EOF'
/* n = round(0.050 * fs) samples, round to nearest, ties to even */
/* the conversion rounds, afresh each time; rounding below 1 ulp */
/* after the round trip the parameters are bit-identical */
/* the M4 issues most instructions in one cycle; the round-half-even rule */
/* a round number of samples; llround(t) */
EOF
expect_lines 11 "history words in planted lines" history_hits "$tmp/history_bad.c"
expect_lines 0 "arithmetic 'round' and other words taken for history" history_hits "$tmp/history_good.c"

cat >"$tmp/cite_bad.c" <<'EOF'
/* the section (REFERENCE.md section 1) */
/* the anchor (REFERENCE.md 6) */
/* the formulas of the REFERENCE */
/* firmware/REFERENCE.md §99 */
/* see REFERENCE.md §2 */
EOF
cat >"$tmp/cite_good.c" <<'EOF'
/* the section (firmware/REFERENCE.md §2) and the anchor (firmware/REFERENCE.md §1) */
EOF
cat >"$tmp/cite_good.md" <<'EOF'
Formulas: [REFERENCE.md](REFERENCE.md); the corridor is in §1.
EOF
expect_lines 5 "bad citations in planted lines" cite_hits "$tmp/cite_bad.c"
expect_lines 0 "good citations in code" cite_hits "$tmp/cite_good.c"
expect_lines 0 "good citations in a document" cite_hits "$tmp/cite_good.md"

# ---- the tree ---------------------------------------------------------------

find -L . \( -path ./build -o -path ./.git -o -path ./tests/data -o -path ./tests/fuzz/corpus \) -prune -o \
    -type f -print | sed 's|^\./||' | grep -vxF "$self" | sort >"$tmp/files"
[ -s "$tmp/files" ] && pass || flunk "no files found to check"
xargs grep -IlE '.' <"$tmp/files" >"$tmp/text" 2>/dev/null   # text files only
grep -qxF README.md "$tmp/text" && grep -qxF "$ref" "$tmp/text" && pass || flunk "README.md or $ref missing"

lines=$(wc -l <README.md)
[ "$lines" -le 300 ] && pass || flunk "README.md has $lines lines (at most 300)"
head -n 30 README.md | grep -q '^## Prerequisites' && pass || flunk "README.md: no '## Prerequisites' in its first 30 lines"

want=1; ok_num=1
for n in $(ref_sections); do
    [ "$n" -eq "$want" ] || { flunk "$ref: section $n where $want was due"; ok_num=0; }
    want=$((want + 1))
done
[ "$want" -gt 1 ] && [ "$ok_num" -eq 1 ] && pass || flunk "$ref: sections not numbered 1, 2, 3, ..."
grep -E '^## ' "$ref" | grep -vE '^## [0-9]+\. ' >"$tmp/unnumbered"
[ ! -s "$tmp/unnumbered" ] && pass || { flunk "$ref: unnumbered sections"; cat "$tmp/unnumbered"; }

# shellcheck disable=SC2046
history_hits $(cat "$tmp/text") >"$tmp/history"
[ ! -s "$tmp/history" ] && pass || { flunk "history in the tree (it belongs in commit messages):"; sed 's/^/    /' "$tmp/history"; }
cite_hits $(cat "$tmp/text") >"$tmp/cites"
[ ! -s "$tmp/cites" ] && pass || { flunk "citations of $ref that are malformed or name no section:"; sed 's/^/    /' "$tmp/cites"; }

done_checks docs_test
