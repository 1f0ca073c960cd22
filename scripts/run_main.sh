#!/usr/bin/env bash
# The main job: set up, build, predict F_p(z) for a paper condition
# (type C, cone, Theta = 30 deg, dry and cohesive) with a log-log plot, then
# the end-to-end DEM run validated over LCM (below).
# Outputs land in out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh ci
mkdir -p out
malt=build/ci/estimator/malt
"$malt" predict --type C --shape cone --theta 30 --csv out/force_C_cone_30_dry.csv
echo
"$malt" predict --type C --shape cone --theta 30 --cohesive --csv out/force_C_cone_30_cohesive.csv
/usr/bin/python3 scripts/plot_force.py out/force_C_cone_30.png out/force_C_cone_30_dry.csv out/force_C_cone_30_cohesive.csv

# End to end: simulate a small bed and penetrate it (DEM, ~30 s on 2 cores),
# publish the run through LCM (LCM's file provider: no network needed; the
# same works over udpm, see tests/interop), validate the model against it and
# print k and R² (Eq. 10), with the log-log plot of F_p against depth.
echo
echo "== DEM run (sim/scenes/slope_cone.toml) -> LCM -> validator"
rm -f out/main/dem_live.lcm
build/ci/sim/malt-sim run sim/scenes/slope_cone.toml --out out/main/dem --quiet \
  --lcm-url "file://$PWD/out/main/dem_live.lcm?mode=w"
"$malt" validate --url "file://$PWD/out/main/dem_live.lcm?mode=r&speed=0" --runs 1 --idle-timeout 5 \
  --out out/main/validation --plot
echo "plots: out/force_C_cone_30.png, out/main/validation/validation.png"
