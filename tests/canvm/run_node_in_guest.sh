#!/usr/bin/env bash
# The real SocketCAN test: boots a qemu guest (software emulation) with
# vcan0, runs malt-can-node there against can-utils, and judges the bus
# recording on the host. Args: BUILD_DIR (with estimator/ and tests/ built).
#   LATENCY_FRAMES=N overrides the 10,000 round trips of the latency probe.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:-$root/build/ci}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/tests/node_scenario" make-input "$work/scenario.log" >/dev/null
"$build/estimator/malt" replay-examples --out "$work/examples" >/dev/null
sed "s/\${LATENCY_FRAMES:-10000}/${LATENCY_FRAMES:-10000}/" "$here/guest_node_test.sh" > "$work/guest.sh"
"$root/scripts/canvm/run_in_guest.sh" --guest-script "$work/guest.sh" \
  --binary "$build/estimator/malt-can-node" --binary "$build/estimator/malt-can-latency" \
  --binary "$build/estimator/malt" --file "$work/examples/clean.log:/input/hil.log" \
  --file "$work/scenario.log:/input/scenario.log" --results-dir "$work/results" --timeout "${GUEST_TIMEOUT:-300}"
echo "--- node stats (guest)"
cat "$work/results/node_stats.txt"
grep -q "node_exit=0" "$work/results/node_stats.txt" || { echo "node did not shut down cleanly on SIGTERM" >&2; exit 1; }
grep -q "stopped" "$work/results/node_stderr.txt" || { echo "node did not report a clean stop" >&2; exit 1; }
# The scenario loses one DEPTH frame on the way (tests/canvm/node_scenario.cpp).
grep -q " lost_frames=1 " "$work/results/node_stats.txt" || { echo "node did not count the lost DEPTH frame" >&2; exit 1; }
"$build/tests/node_scenario" check "$work/results/dump.log"
echo "--- latency (guest, TCG emulation: upper bounds)"
cat "$work/results/latency.txt"
if [ -n "${LATENCY_OUT:-}" ]; then cp "$work/results/latency.txt" "$LATENCY_OUT"; fi
echo "--- hardware in the loop (guest): malt replay --hil vcan0 --hil-send inputs, a real node answering"
cat "$work/results/hil_stdout.txt"
# FORCE payloads (id 301) the replay computed, and those the real node sent on vcan0.
sed -n 's/^([0-9.]*) replay 301#//p' "$work/results/hil/bus.log" > "$work/replayed_forces.txt"
sed -n 's/^([0-9.]*) vcan0 301#//p' "$work/results/hil/hil_capture.log" > "$work/live_forces.txt"
n=$(wc -l < "$work/replayed_forces.txt")
[ "$n" -ge 90 ] || { echo "HIL: the replay produced only $n FORCE frames" >&2; exit 1; }
if ! cmp -s "$work/replayed_forces.txt" "$work/live_forces.txt"; then
  echo "HIL: the live node's FORCE frames differ from the replay's ($n replayed, $(wc -l < "$work/live_forces.txt") live):" >&2
  diff "$work/replayed_forces.txt" "$work/live_forces.txt" | head -10 >&2
  exit 1
fi
echo "HIL: the live node answered all $n DEPTH frames with exactly the replay's FORCE frames"
