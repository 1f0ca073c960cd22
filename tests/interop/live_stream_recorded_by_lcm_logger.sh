#!/usr/bin/env bash
# Interop test: `malt synth --url` publishes the synthetic runs live while LCM's
# stock lcm-logger records them; the logger is stopped cleanly (SIGINT) and
# `malt validate --log` (our own log reader) reads what it wrote. Checks that
# the recording is complete, that every run is there, that the modified model
# recovers the known k on every run, and that the log decodes cleanly.
#
# Usage: live_stream_recorded_by_lcm_logger.sh PATH/TO/malt
#
# UDP multicast is used only with ttl=0 and only inside a private network
# namespace that has nothing but loopback (unshare -n); the script re-executes
# itself there. Exits 77 (ctest SKIP_RETURN_CODE) when the LCM tools are
# missing or no private network namespace can be created.
#
# Optional environment overrides (used to check that the assertions can fail):
#   MALT_INTEROP_EXPECT_K (1.3)   MALT_INTEROP_K_TOL (0.05)
#   MALT_INTEROP_EXPECT_RUNS (16) MALT_INTEROP_EXPECT_SAMPLES (50)
#   MALT_INTEROP_SYNTH_ARGS       extra `malt synth` options, e.g. "--faults"
#   MALT_INTEROP_RATE             `malt synth --rate` in messages/s (default 2000)
#   MALT_INTEROP_KEEP=1           keep the temporary folder
set -u -o pipefail
export LC_ALL=C

NAME=live_stream_recorded_by_lcm_logger
GROUP=239.255.76.67
PORT=7667
URL="udpm://${GROUP}:${PORT}?ttl=0"
RUNS=16  # runs in the synthetic stream
# 832 messages at 2000/s take ~0.4 s. `malt synth` sleeps after every message,
# so it never bursts; lcm-logger keeps up easily.
RATE=${MALT_INTEROP_RATE:-2000}

REQUIRED_TOOLS=(lcm-logger unshare ip timeout)
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

# ---- Scenario. ------------------------------------------------------------------
# Reference: the same stream as a log written by malt itself. lcm-logger must
# record exactly as many bytes (same channels and payloads; only the event
# numbers and time stamps differ).
LOGS+=("$T/reference.log")
"$MALT" synth --out "$T/reference.lcm" "${SYNTH_ARGS[@]}" >"$T/reference.log" 2>&1 ||
  fail "malt synth --out (reference log) failed"
want_bytes=$(stat -c %s "$T/reference.lcm")
[ "$want_bytes" -gt 0 ] || fail "malt synth --out wrote an empty reference log"

LOGS+=("$T/logger.log")
lcm-logger --lcm-url="$URL" "$T/recorded.lcm" >"$T/logger.log" 2>&1 &
BG_PID=$!
wait_subscribed "$BG_PID" "lcm-logger" 10
note "lcm-logger (pid $BG_PID) subscribed to $URL"

LOGS+=("$T/publisher.log")
timeout 60 "$MALT" synth --url "$URL" --rate "$RATE" "${SYNTH_ARGS[@]}" >"$T/publisher.log" 2>&1 ||
  fail "malt synth --url failed (rc $?)"
note "$(cat "$T/publisher.log") (finished at $(elapsed))"

# lcm-logger 1.3 has no "flush now": it fflush()es only when it writes an
# event more than --flush-interval after the last flush, and on exit; events
# still queued inside it when SIGINT arrives are discarded. So before SIGINT,
# wait until it has taken everything: its socket's receive queue is empty and
# the log file has not grown for 0.5 s (or give up after 10 s and let the size
# check below report what is missing). The exit then writes the rest.
rx_queue() {  # the receive queue (hex) of the socket bound to PORT
  awk -v port=":$PORT_HEX" '$2 ~ port "$" { split($5, q, ":"); print q[2]; exit }' /proc/net/udp
}
last=-1 quiet=0 n=200
while [ "$n" -gt 0 ] && [ "$quiet" -lt 10 ]; do
  kill -0 "$BG_PID" 2>/dev/null || fail "lcm-logger exited before it was stopped"
  size=$(stat -c %s "$T/recorded.lcm" 2>/dev/null || echo 0)
  if [ "$size" -eq "$last" ] && [ "$(rx_queue)" = 00000000 ]; then
    quiet=$((quiet + 1))
  else
    quiet=0
  fi
  last=$size
  sleep 0.05
  n=$((n - 1))
done
kill -INT "$BG_PID" || fail "could not send SIGINT to lcm-logger (pid $BG_PID)"
wait_exit "$BG_PID" 10 || fail "lcm-logger did not exit within 10 s of SIGINT"
wait "$BG_PID"
rc=$?
BG_PID=""
[ "$rc" -eq 0 ] || fail "lcm-logger exited with $rc after SIGINT"
got_bytes=$(stat -c %s "$T/recorded.lcm" 2>/dev/null || echo 0)
[ "$got_bytes" -eq "$want_bytes" ] ||
  fail "lcm-logger recorded $got_bytes bytes, expected $want_bytes (the bytes of the same stream logged by malt synth --out): messages lost or extra"
note "lcm-logger stopped by SIGINT; recorded $got_bytes bytes, as expected"

LOGS+=("$T/validator.out" "$T/validator.err")
"$MALT" validate --log "$T/recorded.lcm" --out "$T/out" >"$T/validator.out" 2>"$T/validator.err" ||
  fail "malt validate --log failed (rc $?)"

check_results "$T/out"
note "PASS in $(elapsed)"
