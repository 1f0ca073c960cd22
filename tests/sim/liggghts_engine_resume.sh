#!/usr/bin/env bash
# malt-sim run --engine liggghts interrupted and resumed (issue 16): a
# longer, slower penetration of the tiny scene on a bed of ours is stopped
# with SIGTERM once force.dat has a few samples (exit 3, run.lcm marked
# interrupted, restart files left), then `--resume DIR` finishes it from
# the newest complete restart file: every sample once, in order of depth,
# the samples before the restart kept as they were, run.lcm complete and
# read by malt validate. Exit 77 (skipped) when liggghts or mpirun is missing.
#   liggghts_engine_resume.sh PATH/TO/malt-sim PATH/TO/malt SCENE.toml
set -euo pipefail
SIM=$(realpath "$1")
MALT=$(realpath "$2")
SCENE=$(realpath "$3")
source "$(dirname "$0")/liggghts_test_lib.sh"
skip_unless liggghts mpirun
scratch liggghts-resume

# 8 mm deep at 0.02 m/s (start_gap 1 mm): 22,500 steps, 18 samples of 0.5 mm, a restart file
# each (restart_every = sample_every when there are few samples).
sed -e 's/^target_depth = .*/target_depth = 0.008/' -e 's/^body_length = .*/body_length = 0.012/' \
    -e 's/^velocity = .*/velocity = 0.02/' "$SCENE" > long.toml
"$SIM" prepare long.toml --out bed --quiet > /dev/null || fail "malt-sim prepare"

"$SIM" run long.toml --engine liggghts --bed bed/bed.bin "${mpi_args[@]}" --allow-substitutes --out run \
  --quiet > first.out 2> first.err &
pid=$!
samples() { grep -c '^[0-9]' run/force.dat 2>/dev/null || true; }
for _ in $(seq 1 600); do
  [ "$(samples)" -ge 5 ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.05
done
kill -TERM "$pid" 2>/dev/null || true
rc=0
wait "$pid" || rc=$?
cat first.err
[ "$rc" = 3 ] || fail "the interrupted run exited $rc, not 3 (interrupted; $(samples) samples)"
grep -q '"status": "interrupted"' run/run.json || fail "run.json does not say interrupted"
grep -q -- "--resume" first.err || fail "the interruption does not say how to resume"
ls run/restart.* > /dev/null 2>&1 || fail "no restart file left to resume from"
before=$(samples)
grep '^[0-9]' run/force.dat > before.txt

"$SIM" run --resume run --engine liggghts "${mpi_args[@]}" --allow-substitutes --quiet > resume.out 2> resume.err ||
  { cat resume.err; tail -20 run/log.resume 2>/dev/null; fail "--resume: exit $?"; }
cat resume.out
grep -q '"status": "complete"' run/run.json || fail "the resumed run is not complete"
from=$(sed -n 's/.*"resumed_from_step": \([0-9]*\).*/\1/p' run/run.json)
[ -n "$from" ] && [ "$from" -gt 0 ] || fail "run.json does not name the restart step"
# Every sample once, depths 0.5 mm apart, 18 of them (from -0.5 mm to 8 mm).
awk '/^[0-9]/ { n++; if (n > 1 && ($2 - last < 0.00049 || $2 - last > 0.00051)) { print "gap at " $0; bad = 1 }
                last = $2 } END { if (n != 18) { print n " samples, not 18"; bad = 1 } exit bad }' run/force.dat ||
  fail "force.dat is not one sample per 0.5 mm to the end"
# The samples up to the restart step are those of the first run, unchanged.
awk -v s="$from" '$1 <= s' before.txt > kept.txt
grep '^[0-9]' run/force.dat | awk -v s="$from" '$1 <= s' | cmp -s - kept.txt ||
  fail "the samples before step $from changed"
[ "$(wc -l < kept.txt)" -ge 1 ] || fail "nothing of the first run was kept"
rc=0
"$MALT" validate --log run/run.lcm --out val > validate.txt 2>&1 || rc=$?
[ "$rc" = 0 ] || [ "$rc" = 3 ] || { cat validate.txt; fail "malt validate: exit $rc"; }
! grep -q "status" validate.txt || { cat validate.txt; fail "the resumed run.lcm is not a complete run"; }
echo "ok: interrupted after $before samples, resumed from step $from, complete"
