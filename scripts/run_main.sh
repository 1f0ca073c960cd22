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

# End to end, a tiny study (sim/studies/main.toml: the 30 deg cone in types B
# and C, dry; about a minute on 2 cores): the DEM simulator prepares one bed
# per type and penetrates it, each run in its own process; every run goes
# into one LCM log (out/main/study/study.lcm), which the validator reads
# like the paper's Tables 4-6, printing k and R² (Eq. 10) of both model
# variants, with the log-log plot of F_p against depth. A rerun resumes:
# finished conditions are kept (delete out/main/study to start again).
echo
echo "== DEM study (sim/studies/main.toml) -> LCM log -> validator"
build/ci/sim/malt-sim study sim/studies/main.toml --out out/main/study --quiet
"$malt" validate --log out/main/study/study.lcm --out out/main/validation --plot \
  --study-report out/main/report
echo "plots: out/force_C_cone_30.png, out/main/validation/validation.png, out/main/report/figures/"
