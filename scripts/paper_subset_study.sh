#!/usr/bin/env bash
# The paper's study as far as this machine runs it (issue 15, docs/study.md).
#   scripts/paper_subset_study.sh run      run the studies (resumable: run it again after a stop)
#   scripts/paper_subset_study.sh logs     copy their runs into docs/study/logs/, one log per part
#   scripts/paper_subset_study.sh report   docs/study/report/ from docs/study/logs/ (the committed logs)
# The parts: every type at the paper's E = 1e9 Pa:
# paper_subset_ABC_dry_1e9 (A, B and C dry), paper_subset_seeds_dry_1e9
# (their seeds 2 and 3, B and C dry cones), paper_subset_D_dry_1e9,
# paper_subset_ABC_cohesive_1e9 (A, B and C cohesive) and
# paper_subset_D_cohesive_1e9. A log holds only the complete runs of its
# part's selection, so no group mixes two moduli; a part not run yet is
# skipped. The superseded parts (the first runs at 1e7 Pa, where the locked
# groups blew up and the others read k too high; C cohesive and D dry at
# 1e8) are kept as logs for comparison (scripts/compare_study_groups.py),
# not in the report.
# Environment: SIM, MALT (the binaries), OUT (default out/study).
set -euo pipefail
cd "$(dirname "$0")/.."
sim=${SIM:-build/ci/sim/malt-sim}
malt=${MALT:-build/ci/estimator/malt}
out=${OUT:-out/study}
logs=docs/study/logs

# part name, study file, then the --select options that keep its groups
parts=(
  "abc_dry_1e9|paper_subset_ABC_dry_1e9|"
  "seeds_dry_1e9|paper_subset_seeds_dry_1e9|"
  "d_dry_1e9|paper_subset_D_dry_1e9|"
  "ab_cohesive_1e9|paper_subset_ABC_cohesive_1e9|--select type=A,B"
  "c_cohesive_1e9|paper_subset_ABC_cohesive_1e9|--select type=C"
  "d_cohesive_1e9|paper_subset_D_cohesive_1e9|"
)
superseded=(
  "ab_dry_1e7|paper_subset|--select type=A,B --select cohesion=dry"
  "c_dry_1e7|paper_subset|--select type=C --select cohesion=dry"
  "seeds_dry_1e7|paper_subset_seeds|--select cohesion=dry"
  "ab_cohesive_1e7|paper_subset|--select type=A,B --select cohesion=cohesive"
  "seeds_b_cohesive_1e7|paper_subset_seeds|--select type=B --select cohesion=cohesive"
  "c_cohesive_1e8|paper_subset_stiff_C|"
  "d_dry_1e8|paper_subset_stiff|--select cohesion=dry"
)

case "${1:-}" in
  run)
    # A failed condition (a blow-up) does not stop the others: exit 1 is
    # expected for D cohesive at 1e9 Pa and for the 1e7 Pa studies.
    for s in paper_subset_ABC_dry_1e9 paper_subset_seeds_dry_1e9 paper_subset_D_dry_1e9 paper_subset_ABC_cohesive_1e9 \
      paper_subset_D_cohesive_1e9 paper_subset paper_subset_seeds paper_subset_stiff_C paper_subset_stiff; do
      "$sim" study "sim/studies/$s.toml" --out "$out/$s" || echo "== $s: some conditions failed (listed above)"
    done
    ;;
  logs)
    mkdir -p "$logs"
    for p in "${parts[@]}" "${superseded[@]}"; do
      IFS='|' read -r name study select <<< "$p"
      [ -d "$out/$study" ] || { echo "$study: not run yet, skipped"; continue; }
      # A part without a selection takes the study's own log (its complete
      # runs; a condition that failed is left out, and not run again). With
      # one, every selected condition is complete: this runs nothing, it
      # merges their logs.
      if [ -n "$select" ] || [ ! -s "$out/$study/study.lcm" ]; then
        # shellcheck disable=SC2086
        "$sim" study "sim/studies/$study.toml" --out "$out/$study" $select --quiet > /dev/null
      fi
      cp "$out/$study/study.lcm" "$logs/$name.lcm.tmp" && mv "$logs/$name.lcm.tmp" "$logs/$name.lcm"
      echo "$logs/$name.lcm"
    done
    ;;
  report)
    args=()
    for p in "${parts[@]}"; do
      log="$logs/${p%%|*}.lcm"
      if [ -s "$log" ]; then args+=(--log "$log"); else echo "$log: not there, skipped"; fi
    done
    "$malt" validate "${args[@]}" --out "$out/validation" --study-report docs/study/report
    ;;
  *)
    sed -n '2,4p' "$0"
    exit 2
    ;;
esac
