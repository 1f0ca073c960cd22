#!/usr/bin/env bash
# Issue 19, item 5: a directory is not an empty file. Every reader refuses
# a directory or a device before reading (exit non-zero, the path and what
# it is named); `malt-sim run DIR` used to run the default scene for 219 s,
# `malt-can-node --config DIR` to start with defaults, `malt validate --log
# DIR` and `malt replay DIR` to exit 0, and `--resume DIR` and `--bed DIR`
# to abort (134). A FIFO is read where docs/files.md says so, and refused
# where the reader needs a regular file.
#   files_read_cli.sh PATH/TO/malt PATH/TO/malt-sim PATH/TO/malt-can-node PATH/TO/malt-sim-deck SCENE
source "$(dirname "$0")/files_lib.sh"
MALT=$(realpath "$1")
SIM=$(realpath "$2")
NODE=$(realpath "$3")
DECK=$(realpath "$4")
SCENE=$(realpath "$5")
cd "$T"
mkdir adir adir.lcm

run_in 60 "$SIM" run adir --out o1 --quiet
expect_rc 2 "malt-sim run DIR"
expect_err "adir: cannot read the scene file: it is a directory" "malt-sim run DIR"
run_in 60 "$SIM" run /dev/null --out o2 --quiet
expect_rc 2 "malt-sim run /dev/null"
expect_err "/dev/null: cannot read the scene file: it is a character device" "malt-sim run /dev/null"
run_in 60 "$SIM" run --resume adir --out o3 --quiet
expect_rc 2 "malt-sim run --resume DIR"
expect_err "adir: cannot read the checkpoint: it is a directory" "malt-sim run --resume DIR"
run_in 60 "$SIM" run "$SCENE" --bed adir --out o4 --quiet
expect_rc 2 "malt-sim run --bed DIR"
expect_err "adir: cannot read the checkpoint: it is a directory" "malt-sim run --bed DIR"
run_in 60 "$SIM" prepare adir --out o5 --quiet
expect_rc 2 "malt-sim prepare DIR"
run_in 60 "$SIM" import-liggghts "$SCENE" adir --packing 0.6 --surface 0.01 --out o6
expect_rc 2 "malt-sim import-liggghts SCENE DIR"
expect_err "adir: cannot read the LIGGGHTS force file: it is a directory" "malt-sim import-liggghts SCENE DIR"
run_in 60 "$DECK" --forces adir
expect_failure "malt-sim-deck --forces DIR"
expect_err "it is a directory" "malt-sim-deck --forces DIR"
ok "malt-sim run/prepare/--resume/--bed/import-liggghts and malt-sim-deck refuse a directory or device"

run_in 30 "$NODE" --config adir
expect_failure "malt-can-node --config DIR"
expect_err "adir: cannot read the node configuration: it is a directory" "malt-can-node --config DIR"
run_in 30 "$NODE" --config /dev/null
expect_failure "malt-can-node --config /dev/null"
expect_err "it is a character device" "malt-can-node --config /dev/null"
ok "malt-can-node --config refuses a directory or device"

"$MALT" synth --out runs.lcm > /dev/null
"$MALT" replay-examples --out examples > /dev/null
run_in 30 "$MALT" validate --log adir --out v1
expect_failure "malt validate --log DIR"
expect_err "adir: cannot read the LCM log: it is a directory" "malt validate --log DIR"
run_in 30 "$MALT" replay adir --out r1
expect_failure "malt replay DIR"
expect_err "adir: cannot read the candump log: it is a directory" "malt replay DIR"
run_in 30 "$MALT" replay adir.lcm --out r2
expect_failure "malt replay DIR.lcm"
expect_err "adir.lcm: cannot read the LCM log: it is a directory" "malt replay DIR.lcm"
run_in 30 "$MALT" replay examples/clean.log --config adir --out r3
expect_failure "malt replay --config DIR"
expect_err "it is a directory" "malt replay --config DIR"
run_in 30 "$MALT" replay /dev/null --out r4
expect_failure "malt replay /dev/null"
expect_err "it is a character device" "malt replay /dev/null"
ok "malt validate --log, malt replay (candump, LCM, --config) refuse a directory or device"

# FIFOs: read where the reader reads once (a shell's <(...)), refused where
# it needs a regular file (an LCM log is read with seeks after damage).
run_in 60 "$MALT" replay <(cat examples/clean.log) --out r5
expect_rc 0 "malt replay <(candump log)"
run_in 60 "$MALT" validate --log <(cat runs.lcm) --out v2
expect_failure "malt validate --log <(LCM log)"
expect_err "cannot read the LCM log: it is a FIFO, not a regular file" "malt validate --log <(LCM log)"
run_in 120 "$SIM" run <(cat "$SCENE") --out o7 --quiet --stop-after-steps 100
expect_rc 3 "malt-sim run <(scene)"
run_in 60 "$SIM" run --resume <(cat o7/checkpoint.bin) --out o8 --quiet
expect_rc 2 "malt-sim run --resume <(checkpoint)"
expect_err "it is a FIFO, not a regular file" "malt-sim run --resume <(checkpoint)"
ok "FIFOs: scenes and candump logs are read from one, LCM logs and checkpoints are not"
finish
