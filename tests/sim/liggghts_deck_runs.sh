#!/usr/bin/env bash
# The deck malt-sim-deck writes runs in the real LIGGGHTS (one rank) and the
# force file it leaves parses with our reader. Usage: DECK_TOOL SCENE.toml.
# Exit 77 (skipped) when there is no liggghts binary.
set -euo pipefail
tool=$1 scene=$2
if ! command -v liggghts >/dev/null 2>&1; then
  echo "liggghts not installed (apt-get install liggghts): skipped"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$tool" "$scene" "$work/deck"
cd "$work/deck"
# The tiny scene settles in a few thousand steps; the penetration is cut to
# 400 steps (4 samples) to keep the test short.
# (Not -screen none: LIGGGHTS 3.8's insertion writes to the screen handle
# unchecked and crashes without one; the screen goes to a file instead.)
if ! liggghts -in in.penetration -log log.liggghts -echo none \
     -var pen_steps 400 -var sample_every 100 >screen.txt 2>&1; then
  echo "liggghts failed; end of its log:"
  tail -40 log.liggghts
  exit 1
fi
grep -E "^(MALT|Loop time)" log.liggghts
"$tool" --forces force.dat
samples=$("$tool" --forces force.dat 2>/dev/null | wc -l)
if [ "$samples" -lt 3 ]; then
  echo "expected at least 3 force samples, got $samples"
  exit 1
fi
echo "ok: $samples samples"

# The LIGGGHTS run as our run log (the manual path): import it and let the
# validator read it.
sim=${3:-}
malt=${4:-}
if [ -n "$sim" ] && [ -n "$malt" ]; then
  psi=$(sed -n 's/.*MALT bed: psi = \([0-9.eE+-]*\).*/\1/p' log.liggghts | tail -1)
  surface=$(sed -n 's/.*surface = \([0-9.eE+-]*\) m.*/\1/p' log.liggghts | tail -1)
  [ -n "$psi" ] && [ -n "$surface" ] || { echo "no 'MALT bed: psi = ..., surface = ...' line in log.liggghts"; exit 1; }
  # The penetration was cut to 400 steps, short of the target depth: the
  # import writes the run but marks it failed ("incomplete"), exit 1.
  rc=0
  "$sim" import-liggghts "$scene" force.dat --packing "$psi" --surface "$surface" --out imported 2> import.err || rc=$?
  [ "$rc" = 1 ] || { cat import.err; echo "import of a force file cut short: exit $rc, expected 1"; exit 1; }
  grep -q "incomplete: the force file ends at depth" import.err || { cat import.err; echo "not called incomplete"; exit 1; }
  # Exit 3 is validate's "no runs": the tiny deck's few samples all lie
  # above the surface, so there is no k to fit; the run must still be read,
  # and as an incomplete one.
  rc=0
  "$malt" validate --log imported/run.lcm --out imported/validation > validate.txt || rc=$?
  [ "$rc" = 0 ] || [ "$rc" = 3 ] || { cat validate.txt; echo "malt validate failed (exit $rc)"; exit 1; }
  grep -q "modified" validate.txt || { cat validate.txt; echo "validator did not report the imported run"; exit 1; }
  grep -q "run ended with status 2" validate.txt || { cat validate.txt; echo "the short run is not incomplete"; exit 1; }
  echo "ok: imported and validated"
fi
