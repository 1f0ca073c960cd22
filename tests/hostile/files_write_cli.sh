#!/usr/bin/env bash
# Issue 19, item 1, through the real `malt` (any user): only regular files
# are replaced; a FIFO is written in place; a write past the file-size
# limit (as a full disk) is reported with the path and the reason, exits
# non-zero and leaves no .tmp; an empty output directory is refused
# instead of writing into the file system's root.
#   files_write_cli.sh PATH/TO/malt
source "$(dirname "$0")/files_lib.sh"
MALT=$(realpath "$1")
cd "$T"

# A FIFO with a reader: the CSV goes through it, the FIFO stays a FIFO.
mkfifo pipe.csv
timeout 30 cat pipe.csv > piped.csv &
reader=$!
sleep 0.2  # the reader opens first; a writer that is earlier gets ENXIO and is retried below
for attempt in 1 2 3 4 5 6 7 8 9 10; do
  run_in 30 "$MALT" predict --rows 2 --csv pipe.csv
  [ "$rc" = 0 ] && break
  sleep 0.5
done
expect_rc 0 "predict --csv FIFO"
wait "$reader" || fail "the FIFO's reader did not end"
[ -p pipe.csv ] || fail "predict --csv FIFO: the FIFO was replaced by a $(stat -c %F pipe.csv)"
grep -q "^depth_m,force_N" piped.csv || fail "predict --csv FIFO: the reader did not get the CSV"
ok "predict --csv onto a FIFO writes through it and keeps it"

# A FIFO nobody reads: an error at once, not a wait (nor a rename).
mkfifo lonely.csv
run_in 30 "$MALT" predict --rows 2 --csv lonely.csv
expect_failure "predict --csv FIFO without a reader"
expect_err "lonely.csv: a FIFO that no process is reading" "predict --csv FIFO without a reader"
[ -p lonely.csv ] || fail "predict --csv FIFO without a reader: the FIFO was replaced"
ok "predict --csv onto a FIFO without a reader fails at once"

# A directory: refused, kept with what is in it.
mkdir table.csv && echo keep > table.csv/inside
run "$MALT" predict --rows 2 --csv table.csv
expect_failure "predict --csv DIR"
expect_err "table.csv: is a directory, not a regular file; refusing to replace it" "predict --csv DIR"
[ "$(cat table.csv/inside)" = keep ] || fail "predict --csv DIR: the directory's content changed"
ok "predict --csv onto a directory is refused"

# Past the file-size limit (ulimit -f 1: 1 KiB), every writer: exit 1, the
# temp file named with the reason, no .tmp left (it used to be killed by
# SIGXFSZ with bus.log.tmp, runs.lcm.tmp and validation.md.tmp left).
"$MALT" synth --out runs.lcm > /dev/null
"$MALT" replay-examples --out examples > /dev/null
mkdir limited
run_limited 1 "$MALT" predict --csv limited/table.csv
expect_rc 1 "predict --csv past ulimit -f"
expect_err "limited/table.csv.tmp: write failed: File too large" "predict --csv past ulimit -f"
run_limited 1 "$MALT" synth --out limited/runs.lcm
expect_rc 1 "synth --out past ulimit -f"
expect_err "limited/runs.lcm.tmp: write failed" "synth --out past ulimit -f"
expect_err "File too large" "synth --out past ulimit -f"
run_limited 1 "$MALT" replay examples/clean.log --out limited/replay
expect_rc 1 "replay past ulimit -f"
expect_err "limited/replay/bus.log.tmp: write failed: File too large" "replay past ulimit -f"
run_limited 1 "$MALT" validate --log runs.lcm --out limited/validation
expect_rc 1 "validate past ulimit -f"
expect_err "limited/validation/validation.md.tmp: write failed: File too large" "validate past ulimit -f"
expect_no_tmp limited "writers past ulimit -f"
[ ! -e limited/runs.lcm ] && [ ! -e limited/table.csv ] || fail "a writer past ulimit -f left a partial file"
ok "predict, synth, replay and validate past ulimit -f: exit 1, path and reason, no .tmp"

# An empty output directory: refused (joined with "/bus.log" it was the root).
root_guard bus.log report.txt report.json pairs.csv estimates.lcm validation.md validation.csv curves.csv \
  clean.log noise.log dropouts.log counter_jumps.log corrupted.log timeouts.log bus_traffic.log param_change.log \
  live_recording.log
run "$MALT" replay examples/clean.log --out ""
expect_failure "replay --out ''"
expect_err "empty output directory name" "replay --out ''"
run "$MALT" validate --log runs.lcm --out ""
expect_failure "validate --out ''"
expect_err "empty output directory name" "validate --out ''"
run "$MALT" replay-examples --out ""
expect_failure "replay-examples --out ''"
expect_root_untouched "an empty --out"
ok "replay, validate and replay-examples refuse an empty --out"
finish
