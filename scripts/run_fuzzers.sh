#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for
# SECONDS (default 20) on its seed corpus. Crashes leave a reproducer in
# build/fuzz/<target>-crash-*; the script then fails.
#   scripts/run_fuzzers.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
out=build/fuzz
mkdir -p "$out"
flags=(-std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -Ifirmware_lib/include -Ifirmware_lib/src -Iestimator -Icommon)
firmware=(firmware_lib/src/*.cpp)
can=(estimator/can/signals.cpp estimator/can/codec.cpp estimator/can/ids.cpp estimator/node/node_core.cpp)

build() {  # name sources...
  local name=$1
  shift
  clang++ "${flags[@]}" "$@" "${firmware[@]}" -o "$out/$name"
}
build fuzz_frame_decoder tests/fuzz/fuzz_frame_decoder.cpp "${can[@]}"
# Link the same (release) toml++ library the node ships with: its header-only
# form, compiled here without NDEBUG, asserts on inputs that the shipped
# library reports as ordinary parse errors (e.g. "[# ..." as a table header).
build fuzz_node_config tests/fuzz/fuzz_node_config.cpp estimator/node/node_config.cpp estimator/fields/input_fields.cpp \
  "${can[@]}" \
  -DTOML_HEADER_ONLY=0 -DTOML_SHARED_LIB=1 -ltomlplusplus

for target in fuzz_frame_decoder fuzz_node_config; do
  corpus=tests/fuzz/corpus/${target#fuzz_}
  [ "$target" = fuzz_frame_decoder ] && corpus=tests/fuzz/corpus/frames
  [ "$target" = fuzz_node_config ] && corpus=tests/fuzz/corpus/config
  work="$out/$target-corpus"
  mkdir -p "$work"
  echo "== $target for ${seconds}s"
  "$out/$target" -max_total_time="$seconds" -artifact_prefix="$out/$target-" -print_final_stats=1 \
    "$work" "$corpus" 2>&1 | grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|==[0-9]+==ERROR|SUMMARY)" || true
  if compgen -G "$out/$target-crash-*" >/dev/null || compgen -G "$out/$target-leak-*" >/dev/null ||
     compgen -G "$out/$target-timeout-*" >/dev/null; then
    echo "run_fuzzers: $target found a failing input:" >&2
    ls "$out/$target"-* >&2
    exit 1
  fi
done
echo "run_fuzzers: no crashes"
