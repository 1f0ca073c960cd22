#!/usr/bin/env bash
# The guest's CAN scenario through the node core on a virtual clock (no VM):
# make the input, simulate, judge. Args: node_scenario binary.
set -euo pipefail
tool=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$tool" make-input "$dir/in.log" >/dev/null
"$tool" simulate "$dir/in.log" "$dir/out.log"
"$tool" check "$dir/out.log"
# The judge must also be able to say no: the bare input has no FORCE frames.
if "$tool" check "$dir/in.log" >/dev/null 2>&1; then
  echo "simulated_scenario: the judge accepted a log without any FORCE frame" >&2
  exit 1
fi
