#!/usr/bin/env bash
# DEM engine speed: the cost of each effect on the fixed benchmark bed
# (bench/sim_bench_scene.toml, 4,000 grains) with 1 and all threads, three
# rounds with the combinations taking turns (each row: its fastest run), then
# LIGGGHTS 3.8 on the same scene (scripts/run_liggghts_bench.sh). Results:
# docs/bench/sim_bench.txt (+ _1thread.json, _2threads.json),
# docs/bench/liggghts_bench.txt; the table in
# docs/sim-performance.md is copied from them by hand. Nothing asserts times.
# About 4 minutes on 2 cores (the bed is prepared once and cached).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build --preset ci --target bench_sim malt-sim-deck
# One thread pinned to CPU 0: the VM's two vCPUs are unequal, and an
# unpinned run lands on either. Two threads on both.
{
  echo "$(date -u +%Y-%m-%dT%H:%M:%SZ) 1 thread: taskset -c 0 build/ci/bench/bench_sim bench/sim_bench_scene.toml --steps 2000 --rounds 3 --threads 1"
  taskset -c 0 build/ci/bench/bench_sim bench/sim_bench_scene.toml --steps 2000 --rounds 3 --threads 1 --json docs/bench/sim_bench_1thread.json
  echo "$(date -u +%Y-%m-%dT%H:%M:%SZ) 2 threads: build/ci/bench/bench_sim bench/sim_bench_scene.toml --steps 2000 --rounds 3 --threads 2"
  build/ci/bench/bench_sim bench/sim_bench_scene.toml --steps 2000 --rounds 3 --threads 2 --json docs/bench/sim_bench_2threads.json
} | tee docs/bench/sim_bench.txt
scripts/run_liggghts_bench.sh | tee docs/bench/liggghts_bench.txt
lscpu | head -20 >> docs/bench/liggghts_bench.txt
