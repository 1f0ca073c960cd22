#!/usr/bin/env bash
# DEM engine speed on both benchmark scenes: bench/sim_bench_scene.toml
# (4,000 grains, fits in cache) and bench/sim_bench_scene_50k.toml (50,000
# grains, where the studies run). For each scene: the cost of each effect
# with 1 thread pinned to CPU 0 and with 2 threads (bench_sim, three rounds
# with the combinations taking turns, each row its fastest run), a whole
# run of ours (malt-sim run: rain, settle, relax, penetrate) on one thread,
# and LIGGGHTS 3.8 on the same scene in the same run, 1 and 2 ranks
# (scripts/run_liggghts_bench.sh). Raw output goes to out/bench/; then
# scripts/sim_bench_summary.py writes the tables into docs/sim-performance.md
# (between its "generated" markers). Nothing asserts times.
#   scripts/run_sim_benchmarks.sh            both scenes, about 30 minutes on 2 cores
#   SCENES=small scripts/run_sim_benchmarks.sh   the 4,000-grain scene only (about 8 minutes)
# Env: SKIP_LIGGGHTS=1 leaves LIGGGHTS out (its columns then read "not run").
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build --preset ci --target bench_sim malt-sim malt-sim-deck >/dev/null
out=out/bench
mkdir -p "$out"
declare -A scene_of=([small]=bench/sim_bench_scene.toml [50k]=bench/sim_bench_scene_50k.toml)
declare -A steps_of=([small]=2000 [50k]=1000)
read -r -a scenes <<<"${SCENES:-small 50k}"
{
  echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), family $(lscpu | sed -n 's/^CPU family: *//p') model $(lscpu | sed -n 's/^Model: *//p'), $(nproc) cores"
  echo "commit: $(git rev-parse --short HEAD)$(git diff --quiet || echo ' (with uncommitted changes)')"
  echo "started: $(date -u +%Y-%m-%dT%H:%M:%SZ), load average $(cut -d' ' -f1-3 /proc/loadavg)"
} >"$out/machine.txt"
cat "$out/machine.txt"
for key in "${scenes[@]}"; do
  scene=${scene_of[$key]:?unknown scene key $key (small, 50k)}
  steps=${steps_of[$key]}
  echo "== $scene: bench_sim, 1 thread on CPU 0, then 2 threads"
  taskset -c 0 build/ci/bench/bench_sim "$scene" --steps "$steps" --rounds 3 --threads 1 \
    --json "$out/sim_bench_${key}_1thread.json" | tee "$out/sim_bench_${key}_1thread.txt"
  build/ci/bench/bench_sim "$scene" --steps "$steps" --rounds 3 --threads 2 \
    --json "$out/sim_bench_${key}_2threads.json" | tee "$out/sim_bench_${key}_2threads.txt"
  echo "== $scene: a whole run of ours, 1 thread on CPU 0"
  rm -rf "$out/whole_$key"
  /usr/bin/time -f "wall_s %e user_s %U max_rss_kb %M" -o "$out/whole_${key}_time.txt" \
    taskset -c 0 build/ci/sim/malt-sim run "$scene" --threads 1 --quiet --out "$out/whole_$key" \
    | tee "$out/whole_${key}.txt"
  cat "$out/whole_${key}_time.txt"
  if [ "${SKIP_LIGGGHTS:-0}" != 1 ]; then
    echo "== $scene: LIGGGHTS, 1 and 2 ranks"
    SCENE="$scene" BENCH_DIR="$out/liggghts_$key" scripts/run_liggghts_bench.sh | tee "$out/liggghts_${key}.txt"
  fi
done
/usr/bin/python3 scripts/sim_bench_summary.py "$out" docs/sim-performance.md
