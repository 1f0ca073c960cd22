#!/usr/bin/env bash
# malt-sim end to end on a tiny scene: a prepared bed reused by two intruders,
# a bed that does not match is refused by name, SIGTERM writes a checkpoint
# and the resumed run ends with the same samples as an uninterrupted one, the
# validator reads the run's LCM log, a bed too big for the machine is handed
# to LIGGGHTS, an engine failure leaves a last good state that resumes, and
# the exit statuses are sim/cli/exit_codes.hpp's.
#   sim_cli.sh PATH/TO/malt-sim PATH/TO/malt
set -euo pipefail
SIM=$(realpath "$1")
MALT=$(realpath "$2")
SCENE=$(cd "$(dirname "$0")/data" && pwd)/tiny.toml
T=$(mktemp -d "${TMPDIR:-/tmp}/malt-sim-cli.XXXXXX")
trap 'rm -rf "$T"' EXIT
cd "$T"
fail() { echo "FAIL: $*" >&2; exit 1; }

# 1. An uninterrupted run: the reference samples.
"$SIM" run "$SCENE" --out straight --quiet > straight.out || fail "straight run failed"
[ -s straight/samples.csv ] && [ -s straight/run.lcm ] || fail "straight run wrote no results"

# 2. SIGTERM mid-run: exit 3, checkpoint written, the resumed run ends identical.
"$SIM" run "$SCENE" --out killed --quiet > killed.out 2> killed.err &
pid=$!
sleep 1.0
kill -TERM "$pid" 2>/dev/null || true  # a fast machine may have finished already: handled below
rc=0
wait "$pid" || rc=$?
if [ "$rc" = 0 ]; then
  echo "note: the run finished before SIGTERM arrived; interrupting by step count instead"
  rm -rf killed
  rc=0
  "$SIM" run "$SCENE" --out killed --quiet --stop-after-steps 3000 > killed.out 2> killed.err || rc=$?
fi
[ "$rc" = 3 ] || { cat killed.err; fail "interrupted run exited $rc, expected 3"; }
[ -s killed/checkpoint.bin ] || fail "no checkpoint after the interruption"
grep -q "resume" killed.err || fail "the interruption message does not say how to resume"
"$SIM" run --resume killed/checkpoint.bin --out killed --quiet > resumed.out || fail "resume failed"
cmp -s straight/samples.csv killed/samples.csv || { diff straight/samples.csv killed/samples.csv | head; fail "resumed samples differ"; }
# (run.lcm differs only in the run end's wall_time)
echo "ok: interrupted + resumed = uninterrupted: samples.csv byte for byte"

# 3. One prepared bed, two intruders.
"$SIM" prepare "$SCENE" --out bed --quiet > prepare.out || fail "prepare failed"
[ -s bed/bed.bin ] || fail "no bed.bin"
sed 's/tip_half_angle_deg = 30/tip_half_angle_deg = 60/' "$SCENE" > wide.toml
"$SIM" run "$SCENE" --bed bed/bed.bin --out on_bed_30 --quiet > /dev/null || fail "30 deg run on the bed failed"
"$SIM" run wide.toml --bed bed/bed.bin --out on_bed_60 --quiet > /dev/null || fail "60 deg run on the bed failed"
cmp -s on_bed_30/samples.csv straight/samples.csv || fail "the bed run differs from the straight run of the same scene"
! cmp -s on_bed_30/samples.csv on_bed_60/samples.csv || fail "two intruders gave identical samples"
sed 's/friction = 0.5/friction = 0.7/' "$SCENE" > other.toml
rc=0
"$SIM" run other.toml --bed bed/bed.bin --out other --quiet 2> other.err || rc=$?
[ "$rc" = 2 ] || fail "a mismatched bed was accepted (rc $rc)"
grep -q "grains.friction differs" other.err || { cat other.err; fail "the mismatch is not named"; }
echo "ok: one bed, two intruders; a mismatched bed refused by name"

# 4. The validator reads the run.
"$MALT" validate --log straight/run.lcm --out validation > validation.out || fail "malt validate failed"
grep -q "tiny-seed3" validation.out || fail "validator did not report the run"
echo "ok: validated"

# 5. A bed too big for this machine is handed to LIGGGHTS before anything is
# allocated (50 million grains need about 95 GB at a whole run's peak).
ram_kb=$(awk '/^MemTotal:/ { print $2 }' /proc/meminfo)
if [ "$ram_kb" -lt 90000000 ]; then
  sed 's/^particles = .*/particles = 50000000/' "$SCENE" > huge.toml
  rc=0
  "$SIM" run huge.toml --out huge --quiet > huge.out 2> huge.err || rc=$?
  [ "$rc" = 2 ] || fail "a bed of 50 million grains was not refused (rc $rc)"
  grep -q "run this scene with LIGGGHTS instead" huge.err || { cat huge.err; fail "the refusal does not name LIGGGHTS"; }
  grep -q "malt-sim run huge.toml --engine liggghts" huge.err || fail "the refusal does not give the LIGGGHTS command"
  echo "ok: a bed too big for this machine is handed to LIGGGHTS"
else
  echo "note: this machine has more than 90 GB: the too-big check is not exercised"
fi

# 6. An engine failure (the intruder driven at 100 m/s into the bed): exit 1,
# the step named, the failed and the last good state written; the last good
# state resumes and fails at the same step.
sed 's/^velocity = .*/velocity = 100/' "$SCENE" > blow.toml
rc=0
"$SIM" run blow.toml --out blow --quiet 2> blow.err || rc=$?
[ "$rc" = 1 ] || { cat blow.err; fail "an engine failure exited $rc, expected 1"; }
step=$(sed -n 's/^malt-sim: engine failure: step \([0-9]*\):.*/\1/p' blow.err)
[ -n "$step" ] || { cat blow.err; fail "the engine failure does not name its step"; }
[ -s blow/failed_state.bin ] && [ -s blow/last_good.bin ] || fail "no failed_state.bin or last_good.bin"
grep -q "last good state (step [0-9]*): blow/last_good.bin" blow.err || { cat blow.err; fail "the last good state is not named"; }
rc=0
"$SIM" run --resume blow/last_good.bin --out blow_again --quiet 2> again.err || rc=$?
[ "$rc" = 1 ] && grep -q "engine failure: step $step:" again.err ||
  { cat again.err; fail "the last good state did not resume to the same failure (rc $rc)"; }
echo "ok: an engine failure exits 1 and its last good state resumes to the same step"

# 7. A command line without a scene or --resume: exit 2, saying so.
rc=0
"$SIM" run --quiet 2> usage.err || rc=$?
[ "$rc" = 2 ] || fail "a run without a scene exited $rc, expected 2"
grep -q "give a scene file or --resume" usage.err || { cat usage.err; fail "the usage error does not say what is missing"; }
echo "ok: a run without a scene exits 2"
