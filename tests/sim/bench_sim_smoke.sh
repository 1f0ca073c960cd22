#!/usr/bin/env bash
# bench_sim on a tiny scene, a few steps: every combination is timed once per
# round, each row keeps every round's figure and reports the fastest, and a
# bad option is refused by name instead of benchmarking defaults. Measures
# nothing about speed (no time is asserted).
#   bench_sim_smoke.sh PATH/TO/bench_sim
set -euo pipefail
BENCH=$(realpath "$1")
SCENE=$(cd "$(dirname "$0")/data" && pwd)/tiny.toml
SUMMARY=$(cd "$(dirname "$0")/../../scripts" && pwd)/sim_bench_summary.py
T=$(mktemp -d "${TMPDIR:-/tmp}/bench-sim-smoke.XXXXXX")
trap 'rm -rf "$T"' EXIT
cd "$T"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$BENCH" "$SCENE" --steps 20 --rounds 2 --mask 3 --json out.json > out.txt || fail "bench_sim failed"
python3 - out.json <<'PY' || fail "JSON check"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["rounds"] == 2, d
assert d["rows"], "no rows"
for r in d["rows"]:
    assert r["effects"] == "hertz,damping,tangential", r
    assert len(r["runs"]) == 2, r
    assert r["ns_per_particle_step_per_core"] == min(r["runs"]) > 0, r
    assert r["neighbour_entries_per_grain"] > 0, r
PY
grep -q "^fastest of 2 rounds:" out.txt || fail "no summary of the rounds"

# scripts/sim_bench_summary.py turns that JSON (as run_sim_benchmarks.sh
# names it) into a table between its markers, and replaces the table, not
# the text around it, when it runs again.
mkdir -p bench && cp out.json bench/sim_bench_small_1thread.json
printf '# doc\n\nkept text\n' > doc.md
python3 "$SUMMARY" bench doc.md > /dev/null || fail "summary failed"
python3 "$SUMMARY" bench doc.md > /dev/null || fail "summary failed the second time"
[ "$(grep -c 'generated: scripts/sim_bench_summary.py' doc.md)" = 1 ] || fail "the generated block is not replaced"
grep -q "^kept text$" doc.md || fail "the text around the block was lost"
grep -q "^| hertz,damping,tangential | [0-9.]* | - |" doc.md || fail "no row for the effects: $(cat doc.md)"
grep -q "LIGGGHTS: not run" doc.md || fail "a missing LIGGGHTS run is not said"

for bad in "--steps x" "--rounds 0" "--bogus 1" "--rounds"; do
  rc=0
  "$BENCH" "$SCENE" $bad > bad.out 2> bad.err || rc=$?
  [ "$rc" = 2 ] || fail "'$bad': exit $rc, expected 2"
  opt=${bad%% *}
  grep -q -- "$opt" bad.err || fail "'$bad': the error does not name $opt: $(cat bad.err)"
done
echo "bench_sim smoke: ok"
