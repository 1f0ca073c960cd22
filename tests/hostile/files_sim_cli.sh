#!/usr/bin/env bash
# Issue 19, items 1-4, through the real malt-sim on a tiny scene:
#  1. a periodic checkpoint that cannot be written (ulimit -f) is reported
#     with the path and the reason and stops the run with exit 1, leaving no
#     .tmp (it used to be reported and the run exit 0);
#  2. --resume writes where the interrupted run wrote, from any working
#     directory, and refuses (asking for --out) when that folder is gone; a
#     resumed run continues the VTK snapshot numbering;
#  3. a second run into a directory in use is refused (exit 4), whether the
#     first holds it with flock(1) or is a real run; an empty
#     output.directory or --out is refused, and a relative one is taken
#     against the working directory;
#  4. a vtk_every_depth that would write more than 2000 files is refused
#     unless --force.
#   files_sim_cli.sh PATH/TO/malt-sim SCENE
source "$(dirname "$0")/files_lib.sh"
SIM=$(realpath "$1")
SCENE=$(realpath "$2")
cd "$T"
mkdir a b

# ---- 1. A checkpoint that cannot be written stops the run.
sed 's/^checkpoint_every_s = .*/checkpoint_every_s = 0/' "$SCENE" > every.toml
run_limited 40 "$SIM" run every.toml --out limited --quiet
expect_rc 1 "malt-sim, checkpoint past ulimit -f"
expect_err "limited/checkpoint.bin.tmp: write failed: File too large" "malt-sim, checkpoint past ulimit -f"
expect_err "an output could not be written" "malt-sim, checkpoint past ulimit -f"
expect_no_tmp limited "malt-sim, checkpoint past ulimit -f"
ok "a periodic checkpoint past ulimit -f: path and reason, exit 1, no .tmp"

# ---- 2. --resume writes where the run wrote.
(cd a && "$SIM" run "$SCENE" --out straight --quiet > /dev/null) || fail "the straight run failed"
[ -s a/straight/samples.csv ] || fail "the straight run wrote no samples.csv"
# Interrupted in a's working directory, into a/first (the scene says scene-dir).
rc=0
(cd a && "$SIM" run "$SCENE" --out first --quiet --stop-after-steps 300 > /dev/null 2> "$T/err") || rc=$?
expect_rc 3 "the interrupted run"
hint=$(sed -n 's/.*resume with \(malt-sim run --resume [^ ]*\).*/\1/p' "$T/err")
[ "$hint" = "malt-sim run --resume first/checkpoint.bin" ] || fail "the resume hint is '$hint'"
cp a/first/checkpoint.bin interrupted.bin
# The printed hint, verbatim, where it was printed.
rc=0
(cd a && $SIM ${hint#malt-sim } --quiet > /dev/null 2> "$T/err") || rc=$?
expect_rc 0 "the printed resume command"
cmp -s a/first/samples.csv a/straight/samples.csv || fail "the resumed run's samples differ from the straight run's"
[ ! -e a/scene-dir ] || fail "the resumed run wrote into the scene's output.directory (a/scene-dir)"
# From another working directory: the checkpoint's own folder, not ./scene-dir.
cp interrupted.bin a/first/checkpoint.bin
rm a/first/samples.csv
rc=0
(cd b && "$SIM" run --resume ../a/first/checkpoint.bin --quiet > /dev/null 2> "$T/err") || rc=$?
expect_rc 0 "resume from another working directory"
cmp -s a/first/samples.csv a/straight/samples.csv || fail "resumed from b/: a/first/samples.csv is not the run's"
[ ! -e b/scene-dir ] && [ ! -e a/scene-dir ] || fail "resumed from b/: wrote into a scene-dir"
ok "--resume writes into the interrupted run's folder, from any working directory"

# The run's folder moved away: refused, naming --out; with --out it goes there.
mkdir moved && cp interrupted.bin moved/checkpoint.bin
mv a/first a/first.gone
run "$SIM" run --resume moved/checkpoint.bin --quiet
expect_rc 2 "resume when the run's folder is gone"
expect_err "which is not a directory any more; give --out DIR" "resume when the run's folder is gone"
run "$SIM" run --resume moved/checkpoint.bin --out moved --quiet
expect_rc 0 "resume --out into another folder"
cmp -s moved/samples.csv a/straight/samples.csv || fail "resume --out: samples differ"
ok "--resume with the run's folder gone asks for --out; --out is obeyed"

# VTK snapshots are numbered by depth: a resumed run adds to them instead of
# starting again at snapshot_0000 over the interrupted run's.
sed 's/^\[output\]/[output]\nvtk_every_depth = 0.0005/' "$SCENE" > vtk.toml
"$SIM" run vtk.toml --out vtk_straight --quiet > vtk_straight.out || fail "the VTK straight run failed"
steps=$(sed -n 's/.* \([0-9]*\) steps in .*/\1/p' vtk_straight.out)
[ -n "$steps" ] || fail "no step count from the VTK run"
# --stop-after-steps acts at the progress calls, every 1000 steps: the last
# one before the end lies within the penetration's last 1000 steps, after
# its first snapshot (the penetration takes ~1250 steps here).
rc=0
"$SIM" run vtk.toml --out vtk_resumed --quiet --stop-after-steps $(((steps - 1) / 1000 * 1000)) > /dev/null 2>&1 || rc=$?
expect_rc 3 "the interrupted VTK run"
ls vtk_resumed | grep -q '^snapshot_' || fail "the VTK run was not interrupted within the penetration (no snapshot yet)"
run "$SIM" run --resume vtk_resumed/checkpoint.bin --quiet
expect_rc 0 "the resumed VTK run"
want=$(cd vtk_straight && ls snapshot_* | tr '\n' ' ')
got=$(cd vtk_resumed && ls snapshot_* | tr '\n' ' ')
[ "$want" = "$got" ] || fail "VTK snapshots after a resume: '$got', uninterrupted: '$want'"
ok "a resumed run continues the VTK snapshot numbering"

# ---- 3. One writer per output directory.
mkdir held
rc=0
flock held/.malt.lock "$SIM" run "$SCENE" --out held --quiet > /dev/null 2> "$T/err" || rc=$?
expect_rc 4 "a run into a directory locked with flock(1)"
expect_err "held: the output directory is in use" "a run into a locked directory"
[ ! -e held/run.lcm ] || fail "the refused run wrote run.lcm"
# Two real runs of different seeds: the second is refused while the first
# (paused with SIGSTOP to keep it mid-run) holds the folder.
sed 's/^target_depth = .*/target_depth = 0.006/' "$SCENE" > long3.toml
sed 's/^seed = .*/seed = 4/' long3.toml > long4.toml
"$SIM" run long3.toml --out alone --quiet > /dev/null || fail "the reference run of seed 3 failed"
"$SIM" run long3.toml --out shared --quiet > first.out 2> first.err &
first=$!
for _ in $(seq 1 600); do grep -qs "pid $first" shared/.malt.lock && break; sleep 0.05; done
grep -qs "pid $first" shared/.malt.lock || fail "the first run did not take the lock (shared/.malt.lock)"
kill -STOP "$first" || fail "the first run ended before it could be paused"
run "$SIM" run long4.toml --out shared --quiet
kill -CONT "$first" 2>/dev/null || true
expect_rc 4 "a second run (seed 4) into a directory in use"
expect_err "in use by pid $first, malt-sim run" "a second run into a directory in use"
rc=0
wait "$first" || rc=$?
expect_rc 0 "the first run, after the second was refused"
cmp -s shared/samples.csv alone/samples.csv || fail "the shared folder does not hold the first run's samples"
ok "a second run into a directory in use is refused (exit 4), the first run's results stay"

# An empty output directory: refused by name, nothing written into /.
root_guard run.lcm samples.csv checkpoint.bin
sed 's/^directory = .*/directory = ""/' "$SCENE" > empty.toml
run "$SIM" run empty.toml --quiet
expect_rc 2 "output.directory = \"\""
line=$(grep -n '^directory = ""' empty.toml | cut -d: -f1)
expect_err "empty.toml:$line: output.directory must not be empty" "output.directory = \"\""
run "$SIM" run "$SCENE" --out "" --quiet
expect_rc 2 "--out ''"
expect_err "--out: an empty output directory name" "--out ''"
run "$SIM" prepare "$SCENE" --out "" --quiet
expect_rc 2 "prepare --out ''"
expect_root_untouched "an empty output directory"
ok "an empty output.directory or --out is refused"

# A relative output.directory is taken against the working directory (not
# the scene file's folder).
mkdir scenes cwd
sed 's/^directory = .*/directory = "rel"/' "$SCENE" > scenes/rel.toml
rc=0
(cd cwd && "$SIM" run ../scenes/rel.toml --quiet --stop-after-steps 100 > /dev/null 2>&1) || rc=$?
expect_rc 3 "a run with a relative output.directory"
[ -s cwd/rel/checkpoint.bin ] && [ ! -e scenes/rel ] || fail "a relative output.directory was not taken against the working directory"
ok "a relative output.directory is taken against the working directory"

# ---- 4. Bounded output.
sed 's/^\[output\]/[output]\nvtk_every_depth = 1e-9/' "$SCENE" > flood.toml
line=$(grep -n '^vtk_every_depth' flood.toml | cut -d: -f1)
run_in 60 "$SIM" run flood.toml --out flood --quiet
expect_rc 2 "vtk_every_depth = 1e-9"
expect_err "flood.toml:$line: output.vtk_every_depth = 1e-09 m writes about" "vtk_every_depth = 1e-9"
expect_err "more than 2000; take a larger value, or give --force" "vtk_every_depth = 1e-9"
[ ! -e flood ] || [ -z "$(ls flood | grep snapshot_ || true)" ] || fail "vtk_every_depth = 1e-9 wrote snapshots"
run_in 60 "$SIM" run flood.toml --out forced --quiet --force --stop-after-steps 100
expect_rc 3 "vtk_every_depth = 1e-9 with --force (stopped before the penetration)"
ok "vtk_every_depth that would write more than 2000 files is refused unless --force"
finish
