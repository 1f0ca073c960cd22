#!/bin/sh
# Guest half of the canvm self-test (runs under busybox sh inside the VM).
# Proves that vcan0 carries frames between real SocketCAN sockets:
# candump records what cansend sends, with a standard and an extended id.
# The log goes to /results/dump.log so the host can check it too.
set -eu

candump -L vcan0 > /results/dump.log &
dump_pid=$!

# Wait until candump's socket is registered on vcan0 rather than sleeping a
# fixed time: under emulation start-up times vary a lot. The kernel lists
# receivers per device in /proc/net/can/rcvlist_all; "(vcan0: no entry)"
# disappears once candump has bound.
i=0
while grep -q 'vcan0: no entry' /proc/net/can/rcvlist_all; do
  i=$((i + 1))
  [ "$i" -le 100 ] || { echo "candump never bound to vcan0" >&2; exit 1; }
  sleep 0.1
done

cansend vcan0 123#DEADBEEF
cansend vcan0 1ABCDEF0#0102  # 8 hex digits: extended (29-bit) id

# candump writes through stdio; give it a moment to read both frames, then
# SIGTERM makes it leave its loop and flush the file.
sleep 0.5
kill -TERM "$dump_pid"
wait "$dump_pid" || true

echo "dump.log:"
cat /results/dump.log
grep -q ' vcan0 123#DEADBEEF$' /results/dump.log || { echo "standard frame missing" >&2; exit 1; }
grep -q ' vcan0 1ABCDEF0#0102$' /results/dump.log || { echo "extended frame missing" >&2; exit 1; }

# Optional parts, present when selftest.sh passes them in:
# a --binary that talks SocketCAN itself (proves the shared libraries came
# along) and a --file that must come back byte for byte through /results.
if [ -x /usr/local/bin/can_socket_probe ]; then
  can_socket_probe vcan0 1000 > /results/probe.txt
  cat /results/probe.txt
fi
if [ -f /etc/canvm-selftest.bin ]; then
  cp /etc/canvm-selftest.bin /results/roundtrip.bin
fi
echo "selftest_guest: OK"
