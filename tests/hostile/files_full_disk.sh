#!/usr/bin/env bash
# Issue 19, item 1, on a real full disk: a 64 KiB tmpfs. Every writer
# reports ENOSPC with the path, exits 1 and leaves no .tmp; malt-sim's
# periodic checkpoint too (it used to report it and still exit 0). Skipped
# (77) where a tmpfs cannot be mounted (not root); files_write_cli.sh and
# files_sim_cli.sh cover the same paths with ulimit -f.
#   files_full_disk.sh PATH/TO/malt PATH/TO/malt-sim SCENE
source "$(dirname "$0")/files_lib.sh"
MALT=$(realpath "$1")
SIM=$(realpath "$2")
SCENE=$(realpath "$3")
cd "$T"
mkdir disk
if ! mount -t tmpfs -o size=64k tmpfs disk 2>/dev/null; then
  echo "skip: cannot mount a 64 KiB tmpfs here (needs root)"
  exit 77
fi
cleanup_hooks+=("umount '$T/disk'")
"$MALT" synth --out runs.lcm > /dev/null
"$MALT" replay-examples --out examples > /dev/null

fill() {  # leave about KIB KiB free on the tmpfs
  rm -rf disk/* disk/.[!.]* 2>/dev/null || true
  local free_kib
  free_kib=$(df -k --output=avail disk | tail -1)
  [ "$free_kib" -le "$1" ] || dd if=/dev/zero of=disk/filler bs=1k count=$((free_kib - $1)) 2>/dev/null || true
}

fill 0
run "$MALT" synth --out disk/runs.lcm
expect_rc 1 "synth onto a full disk"
expect_err "disk/runs.lcm.tmp: write failed: No space left on device" "synth onto a full disk"
expect_no_tmp disk "synth onto a full disk"

fill 4
run "$MALT" predict --csv disk/table.csv
expect_rc 1 "predict --csv onto a full disk"
expect_err "No space left on device" "predict --csv onto a full disk"
expect_no_tmp disk "predict onto a full disk"

fill 20
run "$MALT" replay examples/clean.log --out disk/replay
expect_rc 1 "replay onto a full disk"
expect_err "No space left on device" "replay onto a full disk"
expect_no_tmp disk "replay onto a full disk"

fill 1
run "$MALT" validate --log runs.lcm --out disk/validation
expect_rc 1 "validate onto a full disk"
expect_err "No space left on device" "validate onto a full disk"
expect_no_tmp disk "validate onto a full disk"
ok "synth, predict, replay and validate onto a full disk: ENOSPC named, exit 1, no .tmp"

# malt-sim: its first periodic checkpoint (checkpoint_every_s = 0: at every
# progress call) does not fit (~70 KB for 250 grains).
fill 64
sed 's/^checkpoint_every_s = .*/checkpoint_every_s = 0/' "$SCENE" > every.toml
run_in 120 "$SIM" run every.toml --out disk/sim --quiet
expect_rc 1 "malt-sim with a checkpoint that does not fit"
expect_err "disk/sim/checkpoint.bin.tmp: write failed: No space left on device" "malt-sim checkpoint on a full disk"
expect_err "an output could not be written" "malt-sim checkpoint on a full disk"
expect_no_tmp disk "malt-sim checkpoint on a full disk"
ok "malt-sim: a checkpoint that does not fit stops the run, ENOSPC named, exit 1, no .tmp"
finish
