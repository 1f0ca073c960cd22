#!/usr/bin/env bash
# The main job: set up, build, and predict F_p(z) for a paper condition
# (type C, cone, Theta = 30 deg, dry and cohesive), with a log-log plot.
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
