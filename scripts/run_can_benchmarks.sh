#!/usr/bin/env bash
# CAN node benchmarks (measure, never assert): core time per frame on the
# host, and DEPTH-in to FORCE-out latency over vcan inside the qemu guest
# (10,000 round trips). Prints the lines docs/can-node.md quotes.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh ci >/dev/null
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores, $(uname -r)"
for i in 1 2 3; do build/ci/bench/node_frame_time 200000; done
LATENCY_FRAMES=10000 tests/canvm/run_node_in_guest.sh build/ci | grep latency_us
