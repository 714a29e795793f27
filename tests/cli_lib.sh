# cli_lib.sh - sourced by the *_test.sh scripts: counted checks on commands.
# ok/bad counters; finish with `done_checks NAME`.
ok=0; bad=0
pass() { ok=$((ok + 1)); }
flunk() { bad=$((bad + 1)); echo "FAIL $*"; }
# expect_status WANT CMD...: run CMD, compare its exit status
expect_status() { want=$1; shift; "$@" >/dev/null 2>&1; got=$?; [ "$got" -eq "$want" ] && pass || flunk "exit $got, want $want: $*"; }
done_checks() { echo "$1: $ok ok, $bad failed"; [ "$bad" -eq 0 ]; }
