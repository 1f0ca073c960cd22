#!/bin/bash
# malt-sim against LIGGGHTS on one vCPU: both pinned to CPU 0, alternated
# ROUNDS times (default 3) and malt-sim once more at the end, so that the
# VM's unequal CPUs and the host's passing load can be told apart: compare
# the least disturbed run of each. Writes docs/bench/sim_bench_pinned.txt
# (every run) and docs/bench/liggghts_bench_pinned.txt (the LIGGGHTS run
# with the fastest penetration phase). See docs/sim-performance.md.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${ROUNDS:-3}
cmake --build --preset ci --target bench_sim malt-sim-deck
bench="taskset -c 0 build/ci/bench/bench_sim bench/sim_bench_scene.toml --mask 3 --steps 3000 --threads 1"
log=docs/bench/sim_bench_pinned.txt
best=""
best_ns=""
{
  echo "# scripts/run_pinned_comparison.sh: malt-sim and LIGGGHTS alternated $rounds times, all pinned to CPU 0"
  for r in $(seq "$rounds"); do
    echo "$(date -u +%Y-%m-%dT%H:%M:%SZ) $bench"
    $bench --json "out/pinned_$r.json" 2>&1 | grep -v '^grains'
    echo "$(date -u +%Y-%m-%dT%H:%M:%SZ) BENCH_DIR=out/liggghts-pinned taskset -c 0 scripts/run_liggghts_bench.sh 1"
    BENCH_DIR=out/liggghts-pinned taskset -c 0 scripts/run_liggghts_bench.sh 1 >"out/liggghts_pinned_$r.txt" 2>&1
    grep -A6 '^np=' "out/liggghts_pinned_$r.txt"
  done
  echo "$(date -u +%Y-%m-%dT%H:%M:%SZ) last: $bench"
  $bench --json out/pinned_last.json 2>&1 | grep -v '^grains'
} | tee "$log"
for r in $(seq "$rounds"); do
  ns=$(awk '$1 == "penetrate" { print $4 }' "out/liggghts_pinned_$r.txt")
  if [ -z "$best_ns" ] || awk -v a="$ns" -v b="$best_ns" 'BEGIN { exit !(a < b) }'; then
    best_ns=$ns
    best=out/liggghts_pinned_$r.txt
  fi
done
cp "$best" docs/bench/liggghts_bench_pinned.txt
echo "fastest LIGGGHTS penetration phase: $best_ns ns ($best -> docs/bench/liggghts_bench_pinned.txt)"
