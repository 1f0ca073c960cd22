#!/usr/bin/env bash
# malt-sim calibrate end to end on the tiny pile (tests/sim/data/tiny_pile.toml):
# the two ends of the χ bracket (from 0.3: with χ = 0 the tiny pile runs off
# the saucer entirely and has no φ), a target outside it (exit 1, reported, files
# written), then a target between the ends with one bisection step: the
# ends' folders are read, not run again, one midpoint is run, and
# calibration.json and the rolling_shape.toml fragment give a χ inside the
# final bracket.
#   calibrate_cli.sh PATH/TO/malt-sim
set -euo pipefail
SIM=$(realpath "$1")
SCENE=$(cd "$(dirname "$0")/data" && pwd)/tiny_pile.toml
T=$(mktemp -d "${TMPDIR:-/tmp}/malt-sim-calibrate.XXXXXX")
trap 'rm -rf "$T"' EXIT
cd "$T"
fail() { echo "FAIL: $*" >&2; exit 1; }
json_number() { sed -n "s/.*\"$1\": \([-0-9.e+]*\).*/\1/p" "$2" | head -1; }

# 1. The two ends, and a target above them both: exit 1, said so, both written.
rc=0
"$SIM" calibrate "$SCENE" --target-phi 89 --chi-min 0.3 --chi-max 0.9 --iterations 1 --out study --threads 1 \
  > above.out 2> above.err || rc=$?
[ "$rc" = 1 ] || { cat above.err; fail "a target above the bracket exited $rc, expected 1"; }
for f in calibration.json rolling_shape.toml; do [ -s "study/$f" ] || fail "no study/$f"; done
grep -q '"verdict": "above the bracket"' study/calibration.json || fail "calibration.json does not say 'above the bracket'"
grep -q 'above the bracket' study/rolling_shape.toml || fail "the fragment does not say 'above the bracket'"
lo=study/chi_0.300000_seed3 hi=study/chi_0.900000_seed3
for d in "$lo" "$hi"; do [ -s "$d/result.json" ] && [ -s "$d/scene.toml" ] || fail "no result or scene in $d"; done
grep -q '^rolling_shape = 0.9' "$hi/scene.toml" || fail "the upper end's scene does not have chi 0.9"
phi_lo=$(json_number phi_deg "$lo/result.json")
phi_hi=$(json_number phi_deg "$hi/result.json")
echo "phi(chi 0.3) = $phi_lo deg, phi(chi 0.9) = $phi_hi deg"
awk -v a="$phi_lo" -v b="$phi_hi" 'BEGIN { exit !(b > a) }' || fail "phi does not grow with chi ($phi_lo, $phi_hi)"
cp "$lo/result.json" lo.json
cp "$hi/result.json" hi.json

# 2. A target between the ends: the ends are read (no run), one midpoint runs.
target=$(awk -v a="$phi_lo" -v b="$phi_hi" 'BEGIN { printf "%.4f", a + 0.5 * (b - a) }')
"$SIM" calibrate "$SCENE" --target-phi "$target" --chi-min 0.3 --chi-max 0.9 --iterations 1 --tolerance 0 --out study \
  --threads 1 > mid.out 2> mid.err || { cat mid.err; fail "a bracketed target exited $?"; }
runs=$(grep -c 'malt-sim calibrate: chi = [0-9.]*, seed' mid.err || true)
[ "$runs" = 1 ] || { cat mid.err; fail "$runs runs started for one bisection step, expected 1 (the ends are read)"; }
cmp -s lo.json "$lo/result.json" && cmp -s hi.json "$hi/result.json" || fail "an end's result.json was rewritten"
[ -s study/chi_0.600000_seed3/result.json ] || fail "the midpoint chi 0.6 was not run"
grep -q '"verdict": "bracketed"' study/calibration.json || fail "calibration.json does not say 'bracketed'"
[ "$(grep -c '"chi": ' study/calibration.json)" = 4 ] || fail "calibration.json should list the result and 3 runs"
chi=$(sed -n 's/^rolling_shape = //p' study/rolling_shape.toml)
grep -q '^\[grains\]' study/rolling_shape.toml || fail "the fragment has no [grains] table"
awk -v c="$chi" 'BEGIN { exit !(c > 0.3 && c < 0.9) }' || fail "chi $chi is not inside the bracket (0.3, 0.9)"

# 3. A target below phi(chi_min): reported from the folders alone, exit 1.
rc=0
"$SIM" calibrate "$SCENE" --target-phi 0.01 --chi-min 0.3 --chi-max 0.9 --iterations 1 --out study --threads 1 \
  > below.out 2> below.err || rc=$?
[ "$rc" = 1 ] || fail "a target below the bracket exited $rc, expected 1"
grep -q '"verdict": "below the bracket"' study/calibration.json || fail "calibration.json does not say 'below the bracket'"
! grep -q 'malt-sim calibrate: chi = [0-9.]*, seed' below.err || fail "a run started for a target below the bracket"
# 4. A bracket the wrong way round is refused before anything runs: exit 2.
rc=0
"$SIM" calibrate "$SCENE" --target-phi 20 --chi-min 0.9 --chi-max 0.3 --out refused --quiet 2> refused.err || rc=$?
[ "$rc" = 2 ] || fail "--chi-min above --chi-max exited $rc, expected 2"
grep -q -- "--chi-min" refused.err || fail "the refusal does not name --chi-min"
echo "calibrate_cli: ok (chi = $chi for target $target deg)"
