#!/usr/bin/env bash
# A/B of the DEM engine's speed: two bench_sim binaries (BEFORE, AFTER)
# alternated ROUNDS times on the same pinned CPU, hertz/history (mask 3) and
# all five effects (mask 31), 1 thread. Each binary prepares its own bed in
# its own folder under out/sim_ab/ (a checkpoint format may differ between
# them). Prints every run; compare the fastest of each. Measures only.
# PRIO=N runs each timing under SCHED_FIFO priority N (root; chrt), so that
# other work on the machine waits while that CPU measures; the other CPU is
# still shared, so the last-level cache and memory bus are not quiet.
#   scripts/run_sim_ab.sh BEFORE_BENCH_SIM AFTER_BENCH_SIM
set -euo pipefail
cd "$(dirname "$0")/.."
before=$(realpath "$1") after=$(realpath "$2")
rounds=${ROUNDS:-4} steps=${STEPS:-2000} cpu=${CPU:-0}
prio=()
[ -n "${PRIO:-}" ] && prio=(chrt -f "$PRIO")
scene=$(realpath bench/sim_bench_scene.toml)
mkdir -p out/sim_ab/before out/sim_ab/after
for r in $(seq "$rounds"); do
  for mask in 3 31; do
    for side in before after; do
      bin=$before; [ "$side" = after ] && bin=$after
      ns=$(cd "out/sim_ab/$side" && OMP_NUM_THREADS=1 "${prio[@]}" taskset -c "$cpu" "$bin" "$scene" --mask "$mask" --steps "$steps" --threads 1 2>&1 |
           awk '/ns/ && $0 !~ /^grains/ { line = $0 } END { print line }')
      echo "$(date -u +%H:%M:%S) round $r mask $mask $side: $ns"
    done
  done
done
