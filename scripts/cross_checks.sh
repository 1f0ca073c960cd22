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
M4_SYSROOT=build/cortex-m4f-sysroot
M4_CONSUMER=build/cortex-m4f-consumer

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

# The library installed into a sysroot prefix as a firmware project would
# take it, and examples/consumer cross-built against it through
# find_package(malt 0.2): a toolchain file that adds the sysroot to the
# search roots. Linked with newlib's nosys stubs; the self-test above is
# what runs the code.
install_m4() {
  rm -rf "$M4_SYSROOT"
  cmake --install build/cortex-m4f --prefix "$PWD/$M4_SYSROOT/usr" >/dev/null
  local f
  for f in usr/include/malt.h usr/include/malt/malt.hpp usr/lib/libmalt.a usr/lib/cmake/malt/maltConfig.cmake \
           usr/lib/pkgconfig/malt.pc; do
    [ -f "$M4_SYSROOT/$f" ] || { echo "sysroot lacks $f" >&2; return 1; }
  done
  # Every object in the installed archive is for the M4F. (Outputs go to
  # variables before grep: grep -q in a pipe would SIGPIPE the writer, which
  # pipefail reports as a failure.)
  local machines
  machines=$(arm-none-eabi-readelf -h "$M4_SYSROOT/usr/lib/libmalt.a" | grep 'Machine:' | sort -u)
  grep -qx ' *Machine: *ARM' <<<"$machines"
}

consumer_m4() {
  rm -rf "$M4_CONSUMER"
  mkdir -p "$M4_CONSUMER"
  printf 'include(%s)\nlist(APPEND CMAKE_FIND_ROOT_PATH %s)\n' \
    "$PWD/cmake/toolchain-cortex-m4f.cmake" "$PWD/$M4_SYSROOT" >"$M4_CONSUMER/toolchain.cmake"
  local log=$M4_CONSUMER/configure.log
  cmake -S examples/consumer -B "$M4_CONSUMER/build" -G Ninja -DCMAKE_BUILD_TYPE=MinSizeRel \
    -DCMAKE_TOOLCHAIN_FILE="$PWD/$M4_CONSUMER/toolchain.cmake" -DCMAKE_EXE_LINKER_FLAGS=--specs=nosys.specs \
    >"$log" 2>&1 || { cat "$log" >&2; return 1; }
  grep -- "^-- malt 0\.2\.[0-9]* from $PWD/$M4_SYSROOT/" "$log" || { cat "$log" >&2; return 1; }
  cmake --build "$M4_CONSUMER/build" >"$log" 2>&1 || { cat "$log" >&2; return 1; }
  local p header symbols
  for p in consumer_c consumer_cpp; do
    header=$(arm-none-eabi-readelf -h "$M4_CONSUMER/build/$p")
    symbols=$(arm-none-eabi-nm "$M4_CONSUMER/build/$p")
    grep -q 'Machine:.*ARM' <<<"$header" || return 1
    grep -Eq ' [TW] (malt_configure|_ZN4malt5ModelIdE9configure)' <<<"$symbols" || return 1
  done
}

# firmware_lib is linked into machine controllers: no heap, no exceptions,
# no I/O. What libmalt.a needs from outside itself must name none of them
# (<new> is included for std::launder only, which is no call).
no_heap_m4() {
  local lib=build/cortex-m4f/firmware_lib/libmalt.a bad
  bad=$(arm-none-eabi-nm -u "$lib" | awk '$1 == "U" { print $2 }' | sort -u |
    grep -E '^(_Zn[wa]|_Zd[la]|__cxa_|_Unwind|__gxx_personality|malloc|calloc|realloc|free|_sbrk|printf|puts|putchar|fwrite|fputs|fopen|fprintf|write|_write|abort|exit)' || true)
  [ -z "$bad" ] || { echo "libmalt.a needs: $bad" >&2; return 1; }
}

check_m4() {
  step "m4: configure (cortex-m4f)" cmake --preset cortex-m4f
  step "m4: build" cmake --build --preset cortex-m4f
  step "m4: libmalt.a calls no allocator, exception or I/O function" no_heap_m4
  step "m4: self-test under qemu-system-arm mps2-an386" selftest_m4
  step "m4: negative control" negative_control_m4
  step "m4: install into a sysroot prefix ($M4_SYSROOT/usr)" install_m4
  step "m4: examples/consumer against the sysroot (find_package(malt 0.2))" consumer_m4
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
