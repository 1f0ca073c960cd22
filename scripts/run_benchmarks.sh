#!/usr/bin/env bash
# Builds bench_accuracy, runs it and regenerates the accuracy report:
#   docs/bench/accuracy.json     raw Google Benchmark output (every repetition)
#   docs/bench/accuracy.txt      the console table of the same run
#   docs/bench/lscpu.txt         the machine it ran on
#   docs/bench/run_info.json     command line, preset, wall time, load average
#   docs/accuracy.md, docs/accuracy_vs_time.png   (scripts/accuracy_report.py)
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

mkdir -p docs/bench
lscpu > docs/bench/lscpu.txt

args=(--benchmark_out=docs/bench/accuracy.json --benchmark_out_format=json
      "--benchmark_min_time=$min_time" "--benchmark_repetitions=$reps"
      --benchmark_report_aggregates_only=false "$@")
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
start=$(date +%s.%N)
"$bin" "${args[@]}" | tee docs/bench/accuracy.txt
end=$(date +%s.%N)
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

"$python" - "$preset" "$start" "$end" "$load_before" "$load_after" "$bin" "${args[@]}" <<'EOF'
import json, sys
preset, start, end, before, after, binary, *args = sys.argv[1:]
info = {
    "preset": preset,
    "command": " ".join([binary] + args),
    "wall_seconds": round(float(end) - float(start), 1),
    "load_average_before": before,
    "load_average_after": after,
}
with open("docs/bench/run_info.json", "w") as f:
    json.dump(info, f, indent=2)
    f.write("\n")
EOF

"$python" scripts/accuracy_report.py --json docs/bench/accuracy.json \
  --markdown docs/accuracy.md --png docs/accuracy_vs_time.png
