#!/usr/bin/env bash
# LIGGGHTS 3.8 speed on the fixed benchmark scene (bench/sim_bench_scene.toml),
# for comparison with our engine: writes the deck with malt-sim-deck, runs the
# whole experiment (rain + settle, relax, penetration) for a fixed number of
# steps with 1 and then 2 MPI ranks, and prints ns per particle-step per core
# from LIGGGHTS's own "Loop time of X on N procs for S steps with A atoms"
# lines: X N / (S A), summed over each phase's runs. Nothing asserts times.
#
#   scripts/run_liggghts_bench.sh [RANKS...]     (default: 1 2)
# Env: MALT_SIM_DECK (default build/ci/sim/malt-sim-deck), BENCH_DIR (default
# out/liggghts-bench), SCENE (default bench/sim_bench_scene.toml).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
deck_tool=${MALT_SIM_DECK:-$root/build/ci/sim/malt-sim-deck}
scene=${SCENE:-$root/bench/sim_bench_scene.toml}
out=${BENCH_DIR:-$root/out/liggghts-bench}
ranks=("$@")
[ ${#ranks[@]} -gt 0 ] || ranks=(1 2)

command -v liggghts >/dev/null || { echo "liggghts not installed (scripts/setup.sh)"; exit 1; }
command -v mpirun >/dev/null || { echo "mpirun not installed (openmpi-bin)"; exit 1; }
[ -x "$deck_tool" ] || { echo "$deck_tool missing: cmake --build --preset ci --target malt-sim-deck"; exit 1; }

rm -rf "$out"
mkdir -p "$out"
"$deck_tool" "$scene" "$out/deck" >"$out/plan.txt"
# Fixed step counts: settle_speed 0 never counts as settled, so the settle
# phase always runs settle_max chunks (the scene's settle_time_max).
# No restart files (-var restart_every 0): the benchmark times the engine,
# as bench_sim does ours, which writes no checkpoints either.
fixed=(-var settle_speed 0 -var restart_every 0)

echo "LIGGGHTS benchmark: $(basename "$scene"), $(date -u +%Y-%m-%dT%H:%M:%SZ), $(hostname)"
echo "liggghts $(dpkg-query -W -f='${Version}' liggghts 2>/dev/null || echo '?'), $(mpirun --version 2>&1 | head -1)"
echo "plan: $(tr '\n' ' ' <"$out/plan.txt")"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg) ($(nproc) cores; another job on the machine slows the 2-rank run most)"
echo "command: mpirun --allow-run-as-root --oversubscribe -np N liggghts -in in.penetration -log log.liggghts -echo none ${fixed[*]}"
echo

for np in "${ranks[@]}"; do
  run="$out/np$np"
  cp -r "$out/deck" "$run"
  start=$(date +%s.%N)
  (cd "$run" && mpirun --allow-run-as-root --oversubscribe -np "$np" liggghts -in in.penetration -log log.liggghts -echo none \
     "${fixed[@]}" >screen.txt 2>&1) || { echo "np=$np: liggghts failed, see $run/screen.txt"; tail -20 "$run/screen.txt"; exit 1; }
  wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
  # Attribute each Loop line to the phase named by the last "MALT phase" line.
  awk -v np="$np" -v wall="$wall" '
    /^MALT phase / { phase = $3; if (!(phase in seen)) { seen[phase] = 1; order[++n] = phase } }
    /^MALT bed:/ { bed = $0 }
    /^Loop time of / {
      t = $4; procs = $6; steps = $9; atoms = $12
      T[phase] += t; S[phase] += steps; PS[phase] += steps * atoms; P = procs; A = atoms
      TT += t; SS += steps; PPS += steps * atoms
    }
    END {
      printf "np=%d (%d atoms at the end, wall %.1f s incl. start-up)   %s\n", np, A, wall, bed
      printf "  %-10s %8s %10s %14s\n", "phase", "steps", "loop [s]", "ns/(particle-step*core)"
      for (k = 1; k <= n; ++k) { p = order[k]
        printf "  %-10s %8d %10.2f %14.1f\n", p, S[p], T[p], T[p] * P / PS[p] * 1e9 }
      printf "  %-10s %8d %10.2f %14.1f\n", "all", SS, TT, TT * P / PPS * 1e9
    }' "$run/log.liggghts"
  echo
done
echo "lscpu | head -20:"
lscpu | head -20
