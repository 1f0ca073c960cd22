#!/usr/bin/env bash
# Builds bench_accuracy, runs it and regenerates the accuracy report.
# The raw output goes to out/bench/accuracy/ (out/ is not committed):
#   accuracy.json     Google Benchmark's JSON (every repetition, ~1.4 MB)
#   accuracy.txt      the console table of the same run
#   lscpu.txt         the machine it ran on
#   run_info.json     command line, preset, wall time, load average
# and from it scripts/accuracy_report.py and scripts/accuracy_pareto.py write
# what is committed: docs/accuracy.md, docs/accuracy_vs_time.png,
# docs/accuracy-pareto.md, docs/accuracy_pareto.png
#
# Environment (all optional):
#   MALT_PRESET             CMake preset to build with (default: ci)
#   MALT_BENCH_MIN_TIME     --benchmark_min_time in seconds (default: 0.1)
#   MALT_BENCH_REPETITIONS  --benchmark_repetitions (default: 3)
#   PYTHON                  interpreter with matplotlib (default: /usr/bin/python3)
# Extra arguments go to bench_accuracy (e.g. --benchmark_filter=force).
# Takes about 2 minutes on a 2-core machine. Nothing here asserts: it reports.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

preset=${MALT_PRESET:-ci}
min_time=${MALT_BENCH_MIN_TIME:-0.1}
reps=${MALT_BENCH_REPETITIONS:-3}
python=${PYTHON:-/usr/bin/python3}
bin="build/$preset/bench/bench_accuracy"   # every host preset uses build/<preset>

cmake --preset "$preset"
cmake --build --preset "$preset" --target bench_accuracy
if [ ! -x "$bin" ]; then
  echo "run_benchmarks: $bin was not built (is libbenchmark-dev installed?)" >&2
  exit 1
fi

raw=out/bench/accuracy
mkdir -p "$raw"
lscpu > "$raw/lscpu.txt"

args=("--benchmark_out=$raw/accuracy.json" --benchmark_out_format=json
      "--benchmark_min_time=$min_time" "--benchmark_repetitions=$reps"
      --benchmark_report_aggregates_only=false "$@")
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
start=$(date +%s.%N)
"$bin" "${args[@]}" | tee "$raw/accuracy.txt"
end=$(date +%s.%N)
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

"$python" - "$raw/run_info.json" "$preset" "$start" "$end" "$load_before" "$load_after" "$bin" "${args[@]}" <<'EOF'
import json, sys
path, preset, start, end, before, after, binary, *args = sys.argv[1:]
info = {
    "preset": preset,
    "command": " ".join([binary] + args),
    "wall_seconds": round(float(end) - float(start), 1),
    "load_average_before": before,
    "load_average_after": after,
}
with open(path, "w") as f:
    json.dump(info, f, indent=2)
    f.write("\n")
EOF

"$python" scripts/accuracy_report.py --json "$raw/accuracy.json" \
  --markdown docs/accuracy.md --png docs/accuracy_vs_time.png
"$python" scripts/accuracy_pareto.py --json "$raw/accuracy.json" \
  --markdown docs/accuracy-pareto.md --png docs/accuracy_pareto.png
