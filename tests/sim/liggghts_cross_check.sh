#!/usr/bin/env bash
# The same-bed cross-check on the tiny bed (issue 16): three beds settled by
# our engine, each penetrated by both engines (scripts/liggghts_cross_check.py,
# dry Hertz + history). Passes when the engines' mean RMS difference of
# F_p(z) is at most the seeds' (the bar of docs/liggghts.md): a tolerance from
# the run's own seed spread, no fixed number, no time. Exit 77 (skipped) when
# liggghts or mpirun is missing.
#   liggghts_cross_check.sh PATH/TO/malt-sim PATH/TO/malt SCENE.toml
set -euo pipefail
source "$(dirname "$0")/liggghts_test_lib.sh"
skip_unless liggghts mpirun python3
root=$(cd "$(dirname "$0")/../.." && pwd)
export SIM=$(realpath "$1") MALT=$(realpath "$2") SCENE=$(realpath "$3")
scratch xcheck
export OUT=$T
"$root/scripts/liggghts_cross_check.py" run 1 2 3
"$root/scripts/liggghts_cross_check.py" summary --check
