#!/usr/bin/env bash
# The tiny scene through the real LIGGGHTS with malt-sim run --engine
# liggghts on 2 ranks: the run completes, run.lcm and samples.csv are
# written, the same run is published live (an LCM log file URL), and malt
# validate reads both. Then a bed settled by our engine (malt-sim prepare)
# is exported to LIGGGHTS (--bed): LIGGGHTS reads the same grain count and
# positions, and penetrates it to the end. Exit 77 (skipped) when liggghts
# or mpirun is missing.
#   liggghts_engine_runs.sh PATH/TO/malt-sim PATH/TO/malt SCENE.toml
set -euo pipefail
SIM=$(realpath "$1")
MALT=$(realpath "$2")
SCENE=$(realpath "$3")
source "$(dirname "$0")/liggghts_test_lib.sh"
skip_unless liggghts mpirun
scratch liggghts-run

rc=0
nice -n 10 "$SIM" run "$SCENE" --engine liggghts --ranks 2 "${mpi_args[@]}" --allow-substitutes --out run \
  --lcm-url "file://$T/live.lcm?mode=w" > run.out 2> run.err || rc=$?
cat run.out
[ "$rc" = 0 ] || { cat run.err; tail -30 run/log.liggghts 2>/dev/null; fail "malt-sim run --engine liggghts: exit $rc"; }
for f in in.penetration intruder.stl log.liggghts force.dat run.lcm samples.csv run.json; do
  [ -s "run/$f" ] || fail "run/$f missing"
done
grep -q '"status": "complete"' run/run.json || fail "run.json does not say complete"
grep -q '"ranks": 2' run/run.json || fail "run.json does not name 2 ranks"
grep -a -q "liggghts (LIGGGHTS-PUBLIC 3.8.0, 2 MPI ranks; substitutes: effects.rolling=epsd2)" run/run.lcm ||
  fail "run.lcm's header does not name engine, version, ranks and substitutes"
samples=$(($(wc -l < run/samples.csv) - 1))
# (start_gap 1 mm + target 3 mm) / sample_dz 0.5 mm = 8 samples.
[ "$samples" -ge 7 ] || fail "expected about 8 samples, got $samples"
# Exit 3 is validate's "no runs" (no k to fit from a few samples); the run must still be read.
for log in run/run.lcm live.lcm; do
  rc=0
  "$MALT" validate --log "$log" --out "val_$(basename "$log" .lcm)" > validate.txt 2>&1 || rc=$?
  [ "$rc" = 0 ] || [ "$rc" = 3 ] || { cat validate.txt; fail "malt validate --log $log: exit $rc"; }
  grep -q "modified" validate.txt || { cat validate.txt; fail "the validator did not report $log"; }
  grep -q "substitutes: effects.rolling=epsd2" validate.txt ||
    { cat validate.txt; fail "the validator does not name the substitutes next to k ($log)"; }
  ! grep -q "status" validate.txt || { cat validate.txt; fail "$log is not a complete run"; }
done
echo "ok: $samples samples, validated"

# Our bed in LIGGGHTS: the same grains, as LIGGGHTS read them (bed_as_read.txt, its dump).
nice -n 10 "$SIM" prepare "$SCENE" --out bed --quiet > prepare.out || fail "malt-sim prepare failed"
rc=0
nice -n 10 "$SIM" run "$SCENE" --engine liggghts --bed bed/bed.bin "${mpi_args[@]}" --allow-substitutes --out onbed \
  --quiet > onbed.out 2> onbed.err || rc=$?
[ "$rc" = 0 ] || { cat onbed.err; tail -30 onbed/log.liggghts 2>/dev/null; fail "--engine liggghts --bed: exit $rc"; }
grep -q '"bed": "bed/bed.bin"' onbed/run.json || fail "run.json does not name the bed"
grep -q '"status": "complete"' onbed/run.json || fail "the run on our bed is not complete"
grep -q "^read_data bed.data" onbed/in.penetration || fail "the deck does not read the bed"
# bed.data: "id type diameter density x y z" between "Atoms" and "Velocities";
# the dump: "id radius x y z" after "ITEM: ATOMS", both with 10 digits: 1e-11 m.
awk 'FNR == 1 { file++ }
     file == 1 && /^Atoms/ { atoms = 1; next } file == 1 && /^Velocities/ { atoms = 0 }
     file == 1 && atoms && NF == 7 { x[$1] = $5; y[$1] = $6; z[$1] = $7; d[$1] = $3; n++ }
     file == 2 && /^ITEM: ATOMS/ { dump = 1; next }
     file == 2 && dump && NF == 5 { m++
       if (!($1 in x)) { print "grain " $1 " not in bed.data"; bad++; next }
       e = (x[$1] - $3)^2 + (y[$1] - $4)^2 + (z[$1] - $5)^2
       if (e > 1e-22 || (d[$1] - 2 * $2)^2 > 1e-22) { print "grain " $1 " moved or resized"; bad++ } }
     END { if (n < 1 || n != m) { print "bed.data has " n " grains, LIGGGHTS read " m; exit 1 }
           if (bad) exit 1; print "ok: LIGGGHTS read the same " n " grains at the same positions" }' \
  onbed/bed.data onbed/bed_as_read.txt || fail "LIGGGHTS did not read our bed as written"
grains=$(sed -n 's/^bed of \([0-9]*\) grains ready.*/\1/p' prepare.out)
[ -n "$grains" ] && grep -q "^$grains atoms" onbed/bed.data || fail "bed.data does not hold the bed's $grains grains"
rc=0
"$MALT" validate --log onbed/run.lcm --out val_onbed > validate.txt 2>&1 || rc=$?
[ "$rc" = 0 ] || [ "$rc" = 3 ] || { cat validate.txt; fail "malt validate --log onbed/run.lcm: exit $rc"; }
echo "ok: our bed penetrated by LIGGGHTS, validated"
