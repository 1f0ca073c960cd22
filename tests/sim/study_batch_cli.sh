#!/usr/bin/env bash
# malt-sim study --batch slurm on sim/studies/ci_tiny.toml (4 conditions, 2
# beds), with no SLURM here: the scripts are generated, bash -n accepts each,
# their array sizes match beds.txt and runs.txt, submit.sh chains the jobs
# (a fake sbatch records them), and bad options are refused. Then, with the
# real LIGGGHTS, every array task runs as plain bash with SLURM's variables
# set, a finished task exits at once, and malt-sim study on the same folder
# only merges (every condition complete, engine liggghts). Last, a study
# with --liggghts-select runs both engines. Exit 77 (skipped) when liggghts
# or mpirun is missing, after the parts that need neither.
#   study_batch_cli.sh PATH/TO/malt-sim PATH/TO/ci_tiny.toml
set -euo pipefail
SIM=$(realpath "$1")
STUDY=$(realpath "$2")
source "$(dirname "$0")/liggghts_test_lib.sh"
scratch study-batch
OUT=$T/study
B=$OUT/batch

# Refusals: nothing written.
expect_refused() {
  local want=$1; shift
  local rc=0
  "$SIM" study "$STUDY" --out "$T/refused" "$@" > refused.out 2>&1 || rc=$?
  [ "$rc" = 2 ] || { cat refused.out; fail "$* : exit $rc, not 2"; }
  grep -q -- "$want" refused.out || { cat refused.out; fail "$* : no \"$want\""; }
  [ ! -e "$T/refused" ] || fail "$* : wrote $T/refused"
}
expect_refused "not with --engine malt-sim" --batch slurm --engine malt-sim
expect_refused "must be HH:MM:SS" --batch slurm --time-limit 90
expect_refused "are for --batch" --partition debug
expect_refused "--liggghts-select type=B keeps none" --liggghts-select type=B
expect_refused "--liggghts-select colour=1: colour is not a selection key" --liggghts-select colour=1
echo "ok: refusals"

"$SIM" study "$STUDY" --out "$OUT" --batch slurm --ranks 1 --cpus-per-bed 1 --time-limit 00:10:00 \
  --partition debug --allow-substitutes "${mpi_args[@]}" > gen.out 2>&1 || { cat gen.out; fail "--batch slurm"; }
for f in beds.sbatch runs.sbatch merge.sbatch submit.sh beds.txt runs.txt; do
  [ -s "$B/$f" ] || fail "batch/$f missing"
done
[ -d "$B/logs" ] || fail "batch/logs/ (SLURM's --output folder) missing"
for f in beds.sbatch runs.sbatch merge.sbatch submit.sh; do
  bash -n "$B/$f" || fail "bash -n batch/$f"
done
# The array sizes and the index files: one task per line.
array_size() { sed -n 's/^#SBATCH --array=0-\([0-9]*\)$/\1/p' "$1"; }
[ "$(array_size "$B/beds.sbatch")" = "$(($(wc -l < "$B/beds.txt") - 1))" ] || fail "beds array vs beds.txt"
[ "$(array_size "$B/runs.sbatch")" = "$(($(wc -l < "$B/runs.txt") - 1))" ] || fail "runs array vs runs.txt"
[ "$(wc -l < "$B/beds.txt")" = 2 ] && [ "$(wc -l < "$B/runs.txt")" = 4 ] || fail "ci_tiny: 2 beds, 4 conditions"
while read -r label bed; do
  [ -s "$OUT/runs/$label/scene.toml" ] && [ -s "$OUT/beds/$bed/scene.toml" ] || fail "$label or $bed: no scene.toml"
done < "$B/runs.txt"
# Absolute paths of this binary and of the folder; the options written in.
for f in beds.sbatch runs.sbatch; do
  grep -qx "SIM=$SIM" "$B/$f" && grep -qx "OUT=$OUT" "$B/$f" || fail "$f: SIM or OUT not absolute"
  grep -qx "#SBATCH --time=00:10:00" "$B/$f" && grep -qx "#SBATCH --partition=debug" "$B/$f" ||
    fail "$f: --time or --partition missing"
done
grep -qx "#SBATCH --ntasks=1" "$B/runs.sbatch" || fail "runs.sbatch: --ntasks"
grep -q -- "--engine liggghts.*--mpirun-arg=--oversubscribe.*--allow-substitutes" "$B/runs.sbatch" ||
  fail "runs.sbatch: the LIGGGHTS options"
grep -q "^exec $SIM study $STUDY --out $OUT --engine liggghts" "$B/merge.sbatch" ||
  fail "merge.sbatch: the study command"
echo "ok: scripts generated"

# submit.sh against a fake sbatch: beds, then runs after the beds, then the merge.
mkdir fakebin
cat > fakebin/sbatch <<EOF
#!/bin/bash
echo "\$*" >> "$T/sbatch.log"
echo "\$((\$(wc -l < "$T/sbatch.log") + 100));testcluster"
EOF
chmod +x fakebin/sbatch
PATH="$T/fakebin:$PATH" bash "$B/submit.sh" > submit.out || { cat submit.out; fail "submit.sh"; }
sed -n 1p sbatch.log | grep -q -- "--parsable $B/beds.sbatch$" || fail "submit.sh: beds first ($(cat sbatch.log))"
sed -n 2p sbatch.log | grep -q -- "--dependency=afterok:101 .*$B/runs.sbatch$" || fail "submit.sh: runs after beds"
sed -n 3p sbatch.log | grep -q -- "--dependency=afterok:102 .*$B/merge.sbatch$" || fail "submit.sh: merge after runs"
grep -q "beds job 101, runs job 102, merge job 103" submit.out || { cat submit.out; fail "submit.sh's job ids"; }
echo "ok: submit.sh chains the jobs"

for p in liggghts mpirun; do
  command -v "$p" >/dev/null 2>&1 || { echo "$p not installed (apt-get install liggghts): the rest skipped"; exit 77; }
done

# Every array task as plain bash, as SLURM would start it.
task() {  # task SCRIPT INDEX
  SLURM_ARRAY_TASK_ID=$2 SLURM_CPUS_PER_TASK=1 SLURM_NTASKS=1 nice -n 10 bash "$B/$1" >> tasks.out 2>&1 ||
    { cat tasks.out; fail "$1 task $2"; }
}
for i in $(seq 0 "$(array_size "$B/beds.sbatch")"); do task beds.sbatch "$i"; done
for i in $(seq 0 "$(array_size "$B/runs.sbatch")"); do task runs.sbatch "$i"; done
for bed in $(cat "$B/beds.txt"); do [ -s "$OUT/beds/$bed/bed.bin" ] || fail "bed $bed not prepared"; done
while read -r label bed; do
  grep -q '"status": "complete"' "$OUT/runs/$label/run.json" || { cat "$OUT/runs/$label/log.txt"; fail "$label"; }
done < "$B/runs.txt"
# A finished task exits 0 at once; an index past the end fails.
: > tasks.out
task beds.sbatch 0
task runs.sbatch 0
grep -q "prepared already" tasks.out && grep -q "complete already" tasks.out || { cat tasks.out; fail "rerun tasks"; }
rc=0
SLURM_ARRAY_TASK_ID=4 bash "$B/runs.sbatch" > past.out 2>&1 || rc=$?
[ "$rc" != 0 ] && grep -q "no line for task 4" past.out || fail "task 4 of 4 conditions: exit $rc"
echo "ok: every array task ran"

# The merge job, then the plain study command: nothing left to run, study.lcm merged.
for cmd in "bash $B/merge.sbatch" "$SIM study $STUDY --out $OUT --quiet"; do
  rc=0
  $cmd > merge.out 2>&1 || rc=$?
  [ "$rc" = 0 ] || { cat merge.out; fail "$cmd: exit $rc"; }
  grep -q "4 finished before, 0 to run" merge.out && grep -q "4/4 conditions complete" merge.out ||
    { cat merge.out; fail "$cmd ran something or did not finish"; }
  [ -s "$OUT/study.lcm" ] || fail "no study.lcm"
  [ "$(grep -c ',complete,.*,liggghts$' "$OUT/conditions.csv")" = 4 ] ||
    { cat "$OUT/conditions.csv"; fail "conditions.csv: 4 complete on liggghts"; }
  [ "$(grep -c '"engine": "liggghts"' "$OUT/study.json")" = 4 ] || fail "study.json: engine liggghts"
done
echo "ok: merged after the batch"

# --liggghts-select: the dry conditions on LIGGGHTS, the cohesive ones on ours.
rc=0
nice -n 10 "$SIM" study "$STUDY" --out mixed --liggghts-select cohesion=dry --allow-substitutes "${mpi_args[@]}" \
  --quiet > mixed.out 2>&1 || rc=$?
[ "$rc" = 0 ] || { cat mixed.out; fail "--liggghts-select: exit $rc"; }
[ "$(grep -c '^A-dry-.*,complete,.*,liggghts$' mixed/conditions.csv)" = 2 ] &&
  [ "$(grep -c '^A-cohesive-.*,complete,.*,malt-sim$' mixed/conditions.csv)" = 2 ] ||
  { cat mixed/conditions.csv; fail "--liggghts-select cohesion=dry: engines in conditions.csv"; }
echo "ok: --liggghts-select ran both engines"
