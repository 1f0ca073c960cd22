#!/usr/bin/env bash
# Fig. 5 at a reduced scale: the failure mode measured from the strain-rate
# field of a triangular prism (Theta = 45 deg) in types A-D, dry and
# cohesive, several seeds (issue 14, part 3). Resumable: a finished run
# (its strain_rate.json) is kept, an interrupted one resumes from its
# checkpoint. Summary: out/failure_modes/summary.md (and one PNG per run).
#   scripts/run_failure_modes.sh [TYPES] [COHESION] [SEEDS]
#   e.g. scripts/run_failure_modes.sh "A D" "dry" "1 2"    (defaults: "A B C D" "dry cohesive" "1 2 3")
# Environment: SCALE (grain diameter scale, default 0.5: 0.85-1.15 mm grains),
# L (the prism's half width l [m], default 0.004, 8 mean grains across its
# width), MODULUS (Young's modulus [Pa], default 1e7; the time step scales
# as its -1/2 power), SLAB (the strain-rate slab's half thickness [m];
# default the engine's, one cell), THREADS (per run, default 1), OUT (default
# out/failure_modes), SIM (the malt-sim binary, default build/ci/sim/malt-sim).
# The paper's bed is 300 x 300 x 180 mm of 2 mm grains and its TP 45 deg
# has l = 37.5 mm (37 grains across); this one keeps the paper's shape
# ratios (l_c = 2 l, a box 5 widths across) at the grain count one core
# penetrates in minutes. See docs/simulator.md for the measured table.
set -euo pipefail
cd "$(dirname "$0")/.."
types=${1:-"A B C D"}
cohesions=${2:-"dry cohesive"}
seeds=${3:-"1 2 3"}
scale=${SCALE:-0.5}
l=${L:-0.004}
modulus=${MODULUS:-1e7}
slab=${SLAB:-}
threads=${THREADS:-1}
out=${OUT:-out/failure_modes}
sim=${SIM:-build/ci/sim/malt-sim}
[ -x "$sim" ] || scripts/build.sh ci
mkdir -p "$out/scenes"

source scripts/paper_table1.sh   # mu, chi, phi per type; C = 1000 Pa x mu_gg when cohesive

scene() {  # type cohesion seed -> scene text
  local t=$1 c=$2 seed=$3
  python3 - "$t" "$c" "$seed" "$scale" "$l" "$threads" "$out" "${mu[$t]}" "${chi[$t]}" "${phi[$t]}" "$modulus" "$slab" <<'EOF'
import sys
t, c, seed, scale, l, threads, out, mu, chi, phi, modulus, slab = sys.argv[1:]
scale, l, mu, modulus = float(scale), float(l), float(mu), float(modulus)
width = 2 * l
size_x, size_y = 5 * width, 6 * l              # 5 widths across; l_c = 2 l and 2 l of bed beyond each end
depth = 2.5 * l                                 # 2.5 tip heights (Theta = 45: h = l)
bed_height = depth + 3 * l                      # room below the final tip
grain_volume = 3.14159265 / 6 * (2e-3 * scale) ** 3 * 1.07   # mean of d^3 over 1.7/2.0/2.3 mm in 1:2:1
particles = int(round(size_x * size_y * bed_height * 0.6 / grain_volume))
cohesive = c == "cohesive"
# slope_cone's step (1e7 Pa, 0.6 x grains), scaled with the grains and the
# modulus as the Rayleigh time is: ~ r / sqrt(E)
dt = 1.5e-5 * scale / 0.6 * (1e7 / modulus) ** 0.5
print(f"""[scene]
name = "tp45-{t}-{c}"
seed = {seed}
bed_type = "{t}"
repose_angle_deg = {phi}
failure_mode = -1
threads = {threads}
[material]
youngs_modulus = {modulus:g}
restitution = 0.9
[effects]
cohesion = {"true" if cohesive else "false"}
[grains]
friction = {mu}
rolling_shape = {chi}
{"cohesion = %g" % (1000 * mu) if cohesive else ""}
[bed]
size_x = {size_x:.6g}
size_y = {size_y:.6g}
particles = {particles}
diameter_scale = {scale}
[engine]
timestep = {dt:.4g}
[preparation]
settle_speed = 0.01
relax_time = 0.02
[intruder]
shape = "triangular_prism"
tip_half_angle_deg = 45
base_half_width = {l:.6g}
prism_length = {2 * l:.6g}
body_length = {2 * l:.6g}
interface_friction = 0.3
[penetration]
velocity = 0.05
start_gap = {0.5e-3 * scale:.4g}
target_depth = {depth:.6g}
sample_dz = {depth / 20:.4g}
[strain_rate]
enabled = true
window_depth = {l / 2:.6g}
{"half_thickness = %g" % float(slab) if slab else ""}
[output]
directory = "{out}/tp45-{t}-{c}-seed{seed}"
checkpoint_every_s = 30""")
EOF
}

for t in $types; do
  for c in $cohesions; do
    for seed in $seeds; do
      name="tp45-$t-$c-seed$seed"
      dir="$out/$name"
      if [ -s "$dir/strain_rate.json" ]; then echo "== $name: done"; continue; fi
      scene "$t" "$c" "$seed" > "$out/scenes/$name.toml"
      echo "== $name ($(date -u +%H:%M:%S))"
      # A run that fails (a blow-up) keeps its windows and the others go on.
      rc=0
      if [ -s "$dir/checkpoint.bin" ]; then
        "$sim" run --resume "$dir/checkpoint.bin" --quiet || rc=$?
      else
        "$sim" run "$out/scenes/$name.toml" --quiet || rc=$?
      fi
      [ "$rc" = 0 ] || echo "== $name: malt-sim exited with $rc"
      [ -s "$dir/strain_rate.json" ] || continue
      /usr/bin/python3 scripts/plot_strain_rate.py "$dir/fig5.png" "$dir/strain_rate.json" "$name"
    done
  done
done
/usr/bin/python3 scripts/failure_mode_summary.py "$out" > "$out/summary.md"
cat "$out/summary.md"
