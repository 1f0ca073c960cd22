#!/usr/bin/env bash
# Replay regression: every committed input log in tests/replay/data/inputs is
# replayed and its outputs (candump bus log, LCM estimates, JSON report) must
# be byte-identical to the committed ones in tests/replay/data/expected/NAME/.
# Also checks that `malt replay-examples` still writes the committed example
# inputs byte for byte (the generator has not drifted), and that a second
# replay of the same input gives the same bytes (determinism within a run).
#
# Usage: golden_replay.sh PATH/TO/malt [--update]
#   --update rewrites the expected outputs (review the diff before committing).
set -euo pipefail
export LC_ALL=C
MALT=$(realpath "$1")
UPDATE=${2:-}
DATA=$(cd "$(dirname "$0")/data" && pwd)
T=$(mktemp -d "${TMPDIR:-/tmp}/malt-golden-replay.XXXXXX")
trap 'rm -rf "$T"' EXIT
fail=0

# 1. The example generator writes the committed inputs.
"$MALT" replay-examples --out "$T/examples" >/dev/null
for f in "$T"/examples/*.log; do
  name=$(basename "$f")
  if [ "$UPDATE" = --update ]; then cp "$f" "$DATA/inputs/$name"; continue; fi
  if ! cmp -s "$f" "$DATA/inputs/$name"; then
    echo "FAIL: malt replay-examples wrote a different $name than tests/replay/data/inputs/$name"
    diff "$DATA/inputs/$name" "$f" | head -10 || true
    fail=1
  fi
done

# 2. Each input replays to the committed outputs. Paths relative to inputs/
# so that the report names the input the same way on every machine.
cd "$DATA/inputs"
for input in *.log *.lcm; do
  name=${input%.*}
  for pass in 1 2; do
    if ! "$MALT" replay "$input" --out "$T/$name.$pass" >"$T/$name.$pass.stdout" 2>&1; then
      echo "FAIL: malt replay $input exited non-zero:"; cat "$T/$name.$pass.stdout"; fail=1; continue 2
    fi
  done
  for out in bus.log estimates.lcm report.json; do
    if ! cmp -s "$T/$name.1/$out" "$T/$name.2/$out"; then
      echo "FAIL: two replays of $input gave different $out"; fail=1
    fi
    if [ "$UPDATE" = --update ]; then
      mkdir -p "$DATA/expected/$name"; cp "$T/$name.1/$out" "$DATA/expected/$name/$out"; continue
    fi
    if ! cmp -s "$T/$name.1/$out" "$DATA/expected/$name/$out"; then
      echo "FAIL: replay of $input: $out differs from tests/replay/data/expected/$name/$out"
      case $out in *.lcm) cmp "$T/$name.1/$out" "$DATA/expected/$name/$out" || true ;;
                   *) diff "$DATA/expected/$name/$out" "$T/$name.1/$out" | head -20 || true ;; esac
      fail=1
    fi
  done
  echo "ok: $input"
done
exit $fail
