#!/usr/bin/env bash
# Issue 19, item 1, with devices: `malt predict --rows 2 --csv /dev/null`
# used to rename its temp file over /dev/null and print "wrote /dev/null";
# /dev/full "succeeded" the same way. Devices are written in place: /dev/null
# takes the bytes, /dev/full fails with ENOSPC (exit 1), and both stay
# devices. Run on copies made with mknod in a scratch directory, so that a
# broken build replaces a copy, never the system's devices; skipped (77)
# where no device node can be made (not root, a nodev mount).
#   files_devices.sh PATH/TO/malt
source "$(dirname "$0")/files_lib.sh"
MALT=$(realpath "$1")
cd "$T"
if ! mknod null c 1 3 2>/dev/null || ! mknod full c 1 7 2>/dev/null || ! : 2>/dev/null > null; then
  echo "skip: cannot make a usable device node here (needs root and a mount without nodev)"
  exit 77
fi

run "$MALT" predict --rows 2 --csv null
expect_rc 0 "predict --csv null-device"
[ -c null ] || fail "predict --csv null-device: the device was replaced by a $(stat -c %F null)"
ok "predict --csv onto a copy of /dev/null writes into it and keeps it"

run "$MALT" predict --rows 2 --csv full
expect_rc 1 "predict --csv full-device"
expect_err "full: write failed: No space left on device" "predict --csv full-device"
[ -c full ] || fail "predict --csv full-device: the device was replaced"
run "$MALT" synth --out full
expect_rc 1 "synth --out full-device"
expect_err "No space left on device" "synth --out full-device"
[ -c full ] || fail "synth --out full-device: the device was replaced"
ok "predict and synth onto a copy of /dev/full: ENOSPC, exit 1, device kept"

# Through a link in an output directory: replay's bus.log and validate's
# validation.md pointing at the full device.
"$MALT" synth --out runs.lcm > /dev/null
"$MALT" replay-examples --out examples > /dev/null
mkdir replay validation
ln -s "$T/full" replay/bus.log
ln -s "$T/full" validation/validation.md
run "$MALT" replay examples/clean.log --out replay
expect_rc 1 "replay, bus.log -> full-device"
expect_err "bus.log: write failed: No space left on device" "replay, bus.log -> full-device"
run "$MALT" validate --log runs.lcm --out validation
expect_rc 1 "validate, validation.md -> full-device"
expect_err "validation.md: write failed: No space left on device" "validate, validation.md -> full-device"
[ -L replay/bus.log ] && [ -L validation/validation.md ] && [ -c full ] || fail "a link or the device was replaced"
expect_no_tmp . "writers onto the full device"
ok "replay and validate writing through links to /dev/full: ENOSPC, exit 1, nothing replaced"
finish
