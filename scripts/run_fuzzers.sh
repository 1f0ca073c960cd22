#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for
# SECONDS (default 20) on its seed corpus: CAN frames into the node core,
# the node's configuration, DEM scene files, checkpoints (--resume) and
# prepared beds (--bed). Crashes leave a reproducer in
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
  "${can[@]}" common/input_file.cpp common/file_kind.cpp \
  -DTOML_HEADER_ONLY=0 -DTOML_SHARED_LIB=1 -ltomlplusplus

# The DEM simulator's inputs: scene files, checkpoints (--resume) and
# prepared beds (--bed). Its sources are compiled once for the three.
# (clang has no target_clones for templates: the fuzzers need no widest-vector clones)
sim_flags=(-fopenmp -Wno-pass-failed -Isim -I/usr/include/eigen3 -DMALT_SIM_NO_CLONES -DTOML_HEADER_ONLY=0 -DTOML_SHARED_LIB=1)
sim_sources=(sim/engine/*.cpp sim/geometry/intruder_surface.cpp sim/scene/scene.cpp sim/protocols/bed_analysis.cpp
             sim/protocols/penetration_run.cpp sim/protocols/bed_reuse.cpp sim/protocols/strain_rate_probe.cpp
             sim/analysis/strain_rate.cpp sim/analysis/failure_mode.cpp sim/io/checkpoint.cpp sim/io/saved_run.cpp
             sim/io/prepared_bed.cpp common/atomic_file.cpp common/input_file.cpp common/file_kind.cpp)
mkdir -p "$out/sim-objects"
sim_objects=()
for src in "${sim_sources[@]}"; do
  obj="$out/sim-objects/$(echo "$src" | tr / _).o"
  clang++ "${flags[@]/-fsanitize=fuzzer,/-fsanitize=fuzzer-no-link,}" "${sim_flags[@]}" -c "$src" -o "$obj"
  sim_objects+=("$obj")
done
for target in fuzz_scene fuzz_checkpoint fuzz_bed; do
  build "$target" "tests/fuzz/$target.cpp" -Itests/fuzz "${sim_flags[@]}" "${sim_objects[@]}" -ltomlplusplus
done

# target -> its seed corpus folders (the first is the committed one)
declare -A seeds=(
  [fuzz_frame_decoder]="tests/fuzz/corpus/frames"
  [fuzz_node_config]="tests/fuzz/corpus/config"
  [fuzz_scene]="tests/fuzz/corpus/scenes sim/scenes tests/sim/data"
  [fuzz_checkpoint]="tests/fuzz/corpus/checkpoints"
  [fuzz_bed]="tests/fuzz/corpus/beds"
)
for target in fuzz_frame_decoder fuzz_node_config fuzz_scene fuzz_checkpoint fuzz_bed; do
  work="$out/$target-corpus"
  mkdir -p "$work"
  echo "== $target for ${seconds}s"
  # shellcheck disable=SC2086  # the seed folders are words
  "$out/$target" -max_total_time="$seconds" -artifact_prefix="$out/$target-" -print_final_stats=1 \
    "$work" ${seeds[$target]} 2>&1 | grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|==[0-9]+==ERROR|SUMMARY)" || true
  if compgen -G "$out/$target-crash-*" >/dev/null || compgen -G "$out/$target-leak-*" >/dev/null ||
     compgen -G "$out/$target-timeout-*" >/dev/null; then
    echo "run_fuzzers: $target found a failing input:" >&2
    ls "$out/$target"-* >&2
    exit 1
  fi
done
echo "run_fuzzers: no crashes"
