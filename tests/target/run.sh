#!/bin/sh
# run.sh TAPE [--paced] [--text] [--fault] [QEMU options...] - run the bench image on a tape under
# QEMU (board mps2-an386), always under a timeout. The report goes to
# stdout, the logger's console and the "target:" figures to stderr; the exit
# status is the image's (0 = run completed, see hal/cortexm/main.c), 124 when
# the timeout struck. -icount shift=0 makes the CMSDK timer count exactly one
# tick per 40 instructions (board.h).
# Environment: FIRMWARE (default build/target/firmware.elf), TIMEOUT (s, 120).
tape=$1; shift
args=""
while :; do
    case "${1:-}" in --paced|--text|--fault) args="$args $1"; shift ;; *) break ;; esac
done
exec timeout "${TIMEOUT:-120}" qemu-system-arm -M mps2-an386 -cpu cortex-m4 -display none \
    -serial null -monitor none -icount "${ICOUNT:-shift=0}" \
    -semihosting-config enable=on,target=native \
    -kernel "${FIRMWARE:-build/target/firmware.elf}" -append "firmware $args $tape" "$@" </dev/null
