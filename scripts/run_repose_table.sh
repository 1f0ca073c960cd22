#!/usr/bin/env bash
# Table 1 of the paper from sand piles: types A-D at the paper's mu_gg and
# chi, several seeds, on a smooth or glued saucer (issue 14, part 1).
# Resumable: a finished pile (its result.json) is kept, an interrupted one
# resumes from its checkpoint. Summary: OUT/summary.md.
#   scripts/run_repose_table.sh [TYPES] [SEEDS] [SURFACE]
#   e.g. scripts/run_repose_table.sh "A B C D" "1 2 3" glued   (the defaults)
# Environment: MODULUS (Young's modulus [Pa], default 1e7; the time step
# scales as its -1/2 power), RADIUS (cylinder radius [m], default 0.02:
# 20 mean grains across; its height is twice that), THREADS (per pile,
# default 1), OUT (default out/repose_table), SIM (the malt-sim binary,
# default build/ci/sim/malt-sim; a copy lets a long table run while the
# tree is rebuilt).
# Every other setting is sim/scenes/repose_B.toml's (docs/simulator.md,
# "Sand piles").
set -euo pipefail
cd "$(dirname "$0")/.."
types=${1:-"A B C D"}
seeds=${2:-"1 2 3"}
surface=${3:-glued}
modulus=${MODULUS:-1e7}
radius=${RADIUS:-0.02}
threads=${THREADS:-1}
out=${OUT:-out/repose_table}
sim=${SIM:-build/ci/sim/malt-sim}
[ -x "$sim" ] || scripts/build.sh ci
mkdir -p "$out/scenes"

source scripts/paper_table1.sh   # mu, chi, phi per type

scene() {  # type seed dir -> scene text, from repose_B.toml
  /usr/bin/python3 - "$1" "$2" "$3" "${mu[$1]}" "${chi[$1]}" "$surface" "$modulus" "$radius" <<'PY'
import re, sys
t, seed, out, mu, chi, surface, modulus, radius = sys.argv[1:]
modulus, radius = float(modulus), float(radius)
text = open("sim/scenes/repose_B.toml").read()
def put(key, value, text):
    new, n = re.subn(rf"(?m)^{key}\s*=.*$", f"{key} = {value}", text)
    assert n == 1, key
    return new
text = put("name", f'"repose-{t}-{surface}"', text)
text = put("seed", seed, text)
text = put("bed_type", f'"{t}"', text)
text = put("friction", mu, text)
text = put("rolling_shape", chi, text)
text = put("youngs_modulus", f"{modulus:g}", text)
# repose_B's step is 0.27 of the Rayleigh time at 1e7 Pa; that time goes as E^-1/2
text = put("timestep", f"{2e-5 * (1e7 / modulus) ** 0.5:.4g}", text)
text = put("cylinder_radius", f"{radius:g}", text)
text = put("cylinder_height", f"{2 * radius:g}", text)
# the box: the saucer plus the same clearance as repose_B's (5 mm each side)
text = put("size_x", f"{2 * radius + 0.01:g}", text)
text = put("size_y", f"{2 * radius + 0.01:g}", text)
text = put("directory", f'"{out}"', text)
text = put("relax_time", "1.0   # the paper's 1 s", text)
text = put("saucer_surface", f'"{surface}"', text)
print(text)
PY
}

for t in $types; do
  for seed in $seeds; do
    name="$t-$surface-seed$seed"
    dir="$out/$name"
    if [ -s "$dir/result.json" ]; then echo "== $name: done"; continue; fi
    scene "$t" "$seed" "$dir" > "$out/scenes/$name.toml"
    echo "== $name ($(date -u +%H:%M:%S))"
    if [ -s "$dir/checkpoint.bin" ]; then
      /usr/bin/time -o "$dir.time" -a "$sim" repose --resume "$dir/checkpoint.bin" --threads "$threads" --quiet
    else
      mkdir -p "$dir"
      /usr/bin/time -o "$dir.time" "$sim" repose "$out/scenes/$name.toml" --threads "$threads" --quiet
    fi
  done
done
/usr/bin/python3 scripts/repose_table_summary.py "$out" > "$out/summary.md"
cat "$out/summary.md"
