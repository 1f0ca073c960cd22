#!/usr/bin/env bash
# CAN node benchmarks (measure, never assert): core time per frame on the
# host (DEPTH -> FORCE, and MEASURED_FORCE -> one identifier update()), the
# identifier's update() and estimate() alone, and DEPTH-in to FORCE-out
# latency over vcan inside the qemu guest (10,000 round trips). Prints the
# lines docs/can-node.md and docs/identifier.md ("Cost") quote.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh ci >/dev/null
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores, $(uname -r)"
for i in 1 2 3; do taskset -c 0 build/ci/bench/node_frame_time 200000; done
taskset -c 0 build/ci/bench/bench_identifier --benchmark_repetitions=3 --benchmark_min_time=0.2 \
  --benchmark_report_aggregates_only=true
LATENCY_FRAMES=10000 tests/canvm/run_node_in_guest.sh build/ci | grep latency_us
