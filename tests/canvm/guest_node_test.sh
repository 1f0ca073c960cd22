#!/bin/sh
# Runs inside the qemu guest (busybox sh) with vcan0 up. The node and the
# can-utils are the peers: canplayer plays the scenario, candump records
# everything on the bus, then malt-can-latency measures round trips.
set -e
cat > /tmp/node.toml <<'TOML'
[can]
interface = "vcan0"
[timing]
depth_timeout_ms = 200
status_period_ms = 100
stale_force_period_ms = 100
stale_policy = "flag"
[soil]
cohesion = 800.0
[identifier]
enabled = true
estimate_period_ms = 100
TOML
sed 's/stale_policy = "flag"/stale_policy = "stop"/' /tmp/node.toml > /tmp/node_stop.toml

candump -L vcan0 > /results/dump.log &
dump_pid=$!
malt-can-node --config /tmp/node.toml --stats > /results/node_stats.txt 2> /results/node_stderr.txt &
node_pid=$!
sleep 1
canplayer -I /input/scenario.log
sleep 1
kill -TERM $node_pid
wait $node_pid
echo "node_exit=$?" >> /results/node_stats.txt
kill $dump_pid
wait $dump_pid 2>/dev/null || true

# Latency: a fresh node that sends nothing while stale, so every FORCE is a reply.
malt-can-node --config /tmp/node_stop.toml 2> /results/latency_node_stderr.txt &
node_pid=$!
sleep 1
malt-can-latency vcan0 "${LATENCY_FRAMES:-10000}" > /results/latency.txt
kill -TERM $node_pid
wait $node_pid || true

# Hardware in the loop: `malt replay --hil` puts a recorded log's DEPTH
# frames onto vcan0 at recorded timing; a real node answers them; the replay
# captures the bus. The node's answers must equal the replay's own.
cat > /tmp/hil.toml <<'TOML'
[can]
interface = "vcan0"
[timing]
stale_policy = "stop"
TOML
malt-can-node --config /tmp/hil.toml 2> /results/hil_node_stderr.txt &
node_pid=$!
sleep 1
malt replay /input/hil.log --config /tmp/hil.toml --hil vcan0 --hil-send inputs --out /results/hil \
  > /results/hil_stdout.txt 2>&1
kill -TERM $node_pid
wait $node_pid || true
