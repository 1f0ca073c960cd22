#!/usr/bin/env bash
# Self-test of the canvm harness (scripts/canvm/run_in_guest.sh).
#
#   scripts/canvm/selftest.sh [--full]
#
# 1. Runs selftest_guest.sh in the VM with a compiled SocketCAN probe
#    (--binary) and a random binary file (--file), then checks on the host
#    that candump's log, the probe's report and the file came back intact.
# 2. Checks that the guest script's exit code becomes ours (exit 7).
# 3. With --full, also checks that a hanging guest script is stopped by
#    --timeout and reported as 124 (costs about 20 s).
# Prints the wall time of each VM run. Exit 0 when everything passed.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
run=$here/run_in_guest.sh
full=0
[[ ${1:-} == --full ]] && full=1

tmp=$(mktemp -d "${TMPDIR:-/tmp}/canvm-selftest.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
failures=0
check() {  # check DESCRIPTION COMMAND... - run COMMAND, report pass/fail
  local what=$1; shift
  if "$@"; then echo "selftest: PASS $what"; else echo "selftest: FAIL $what"; failures=$((failures + 1)); fi
}
exec 3>&1  # timed() reports on fd 3, so callers may redirect the command
timed() {  # timed NAME COMMAND... - run COMMAND, set $rc, print wall time
  local name=$1 t0 t1; shift
  t0=$(date +%s.%N)
  rc=0
  "$@" || rc=$?
  t1=$(date +%s.%N)
  awk -v n="$name" -v a="$t0" -v b="$t1" -v rc="$rc" 'BEGIN { printf "selftest: %s took %.2f s (exit %d)\n", n, b - a, rc }' >&3
}

# A real program that opens PF_CAN sockets, dynamically linked on purpose
# so that the library copying is exercised. Skipped without a C compiler.
probe_args=()
if command -v cc > /dev/null; then
  cc -O2 -Wall -o "$tmp/can_socket_probe" "$here/can_socket_probe.c"
  probe_args=(--binary "$tmp/can_socket_probe")
else
  echo "selftest: note: no C compiler, skipping the --binary probe"
fi
head -c 65536 /dev/urandom > "$tmp/payload.bin"

# 1. SocketCAN frames, --binary, --file, /results.
timed "vcan run" "$run" --guest-script "$here/selftest_guest.sh" "${probe_args[@]}" \
  --file "$tmp/payload.bin:/etc/canvm-selftest.bin" \
  --results-dir "$tmp/results" --timeout 120 > "$tmp/out.txt"
cat "$tmp/out.txt"
check "guest script exit 0" test "$rc" -eq 0
check "guest printed OK" grep -q '^selftest_guest: OK$' "$tmp/out.txt"
check "dump.log came back" test -s "$tmp/results/dump.log"
check "dump.log has 123#DEADBEEF" grep -q ' vcan0 123#DEADBEEF$' "$tmp/results/dump.log"
check "dump.log has extended 1ABCDEF0#0102" grep -q ' vcan0 1ABCDEF0#0102$' "$tmp/results/dump.log"
check "--file round trip is byte-exact" cmp -s "$tmp/payload.bin" "$tmp/results/roundtrip.bin"
if [[ ${#probe_args[@]} -gt 0 ]]; then
  check "--binary probe sent and received frames" grep -q '^probe: 1000 frames ok' "$tmp/results/probe.txt"
fi

# 2. Exit status passes through (7 is not one the harness uses itself).
printf 'echo about to fail\nexit 7\n' > "$tmp/exit7.sh"
timed "exit-code run" "$run" --guest-script "$tmp/exit7.sh" --timeout 60 > /dev/null
check "guest exit 7 becomes exit 7" test "$rc" -eq 7

# 3. A hanging guest script is cut off by the guest-side watchdog.
if [[ $full == 1 ]]; then
  printf 'echo hanging\nsleep 1000\n' > "$tmp/hang.sh"
  timed "timeout run" env CANVM_KEEP=0 "$run" --guest-script "$tmp/hang.sh" --timeout 20 > /dev/null 2> "$tmp/hang.err"
  check "hanging guest gives exit 124" test "$rc" -eq 124
  check "timeout is reported" grep -q 'ran past its' "$tmp/hang.err"
fi

if [[ $failures -gt 0 ]]; then
  echo "selftest: $failures check(s) FAILED"
  exit 1
fi
echo "selftest: all checks passed"
