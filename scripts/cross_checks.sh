#!/usr/bin/env bash
# Cross builds and the checks that run them under QEMU.
#   scripts/cross_checks.sh m4       cortex-m4f preset: build, then run the bare-metal
#                                    float self-test on qemu-system-arm -M mps2-an386
#   scripts/cross_checks.sh aarch64  aarch64 preset: configure, build, ctest under qemu-user
#   scripts/cross_checks.sh all      both
# Stops at the first failing step with a message naming it and that step's
# exit code (the self-test's is qemu's: 0 pass, 1 fail, 124 timeout).
set -euo pipefail
cd "$(dirname "$0")/.."

QEMU_TIMEOUT=60
M4_DIR=build/cortex-m4f/firmware_lib/selftest

now() { date +%s.%N; }

# step NAME COMMAND...: runs COMMAND, prints its wall time, exits on failure.
step() {
  local name=$1 t0 rc=0
  shift
  echo "== ${name}"
  t0=$(now)
  "$@" || rc=$?
  if [ "$rc" -ne 0 ]; then
    echo "cross_checks: FAILED: ${name} (exit ${rc})" >&2
    exit "$rc"
  fi
  awk -v n="$name" -v a="$t0" -v b="$(now)" 'BEGIN { printf "== %s: ok (%.1f s)\n", n, b - a }'
}

qemu_m4() {
  # Semihosting output goes to qemu's stderr: merge it so it reads in order.
  timeout "$QEMU_TIMEOUT" qemu-system-arm -M mps2-an386 -nographic \
    -semihosting-config enable=on,target=native -kernel "$1" 2>&1
}

selftest_m4() {
  local rc=0
  qemu_m4 "$M4_DIR/malt_selftest_m4.elf" || rc=$?
  [ "$rc" -eq 124 ] && echo "self-test: no exit within ${QEMU_TIMEOUT} s (hung?)" >&2
  return "$rc"
}

# The negative control carries wrong expected values: it must report FAIL
# and exit non-zero, or a pass above would prove nothing.
negative_control_m4() {
  local out rc=0
  out=$(qemu_m4 "$M4_DIR/malt_selftest_m4_negative.elf") || rc=$?
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 124 ] && grep -q '^selftest: FAIL' <<<"$out"; then
    echo "negative control failed as it must (qemu exit ${rc}, $(grep -c '  FAIL ' <<<"$out") checks)"
    return 0
  fi
  echo "negative control did not fail (qemu exit ${rc}):" >&2
  echo "$out" >&2
  return 1
}

check_m4() {
  step "m4: configure (cortex-m4f)" cmake --preset cortex-m4f
  step "m4: build" cmake --build --preset cortex-m4f
  step "m4: self-test under qemu-system-arm mps2-an386" selftest_m4
  step "m4: negative control" negative_control_m4
}

check_aarch64() {
  step "aarch64: configure" cmake --preset aarch64
  step "aarch64: build" cmake --build --preset aarch64
  step "aarch64: unit tests under qemu-aarch64" ctest --preset aarch64
}

case "${1:-}" in
  m4) check_m4 ;;
  aarch64) check_aarch64 ;;
  all) check_m4 && check_aarch64 ;;
  *)
    echo "usage: $0 m4|aarch64|all" >&2
    exit 2
    ;;
esac
echo "cross_checks: ${1}: all passed"
