#!/usr/bin/env bash
# Interop test: a log written by `malt synth --out` (our own log writer) is
# replayed by LCM's stock lcm-logplayer into a live `malt validate --url`.
# Checks that the validator saw every run, that the modified model recovers
# the known k on every run, and that no message was lost or failed to decode.
#
# Usage: logplayer_to_live_validator.sh PATH/TO/malt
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
#   MALT_INTEROP_PLAYER_SPEED     lcm-logplayer speed (default 50)
#   MALT_INTEROP_KEEP=1           keep the temporary folder
set -u -o pipefail
export LC_ALL=C

NAME=logplayer_to_live_validator
GROUP=239.255.76.67
PORT=7667
URL="udpm://${GROUP}:${PORT}?ttl=0"
RUNS=16          # runs in the synthetic stream; `malt validate --runs`
IDLE_TIMEOUT=20  # the validator gives up after this long without a message [s]
# The synthetic log spans 160 s (a run every 10 s, its 50 samples 10-20 ms
# apart). At speed 50 it plays in ~3.2 s with samples 0.2-0.4 ms apart. The
# validator keeps a deep LCM queue (LCM's default of 30 messages would drop
# samples in faster bursts); lost samples would show as samples_missing.
SPEED=${MALT_INTEROP_PLAYER_SPEED:-50}

REQUIRED_TOOLS=(lcm-logplayer unshare ip timeout)
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"

# ---- Scenario. ------------------------------------------------------------------
LOGS+=("$T/synth.log")
"$MALT" synth --out "$T/synth.lcm" "${SYNTH_ARGS[@]}" >"$T/synth.log" 2>&1 || fail "malt synth --out failed"
[ -s "$T/synth.lcm" ] || fail "malt synth --out wrote no log"
note "$(cat "$T/synth.log")"

LOGS+=("$T/validator.out" "$T/validator.err")
"$MALT" validate --url "$URL" --runs "$RUNS" --idle-timeout "$IDLE_TIMEOUT" --out "$T/out" \
  >"$T/validator.out" 2>"$T/validator.err" &
BG_PID=$!
wait_subscribed "$BG_PID" "malt validate --url" 10
note "malt validate (pid $BG_PID) subscribed to $URL"

LOGS+=("$T/player.log")
timeout 60 lcm-logplayer --speed="$SPEED" --lcm-url="$URL" "$T/synth.lcm" >"$T/player.log" 2>&1 ||
  fail "lcm-logplayer failed (rc $?)"
note "lcm-logplayer --speed=$SPEED finished at $(elapsed)"

wait_exit "$BG_PID" $((IDLE_TIMEOUT + 10)) ||
  fail "malt validate --url did not finish within $((IDLE_TIMEOUT + 10)) s after the playback"
wait "$BG_PID"
rc=$?
BG_PID=""
[ "$rc" -eq 0 ] || fail "malt validate --url exited with $rc"

check_results "$T/out"
note "PASS in $(elapsed)"
