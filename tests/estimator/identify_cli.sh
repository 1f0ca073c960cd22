#!/usr/bin/env bash
# `malt identify FILE`: a CSV of the type C cohesive cone's own forces (from
# `malt predict --csv`) gives back phi = 35.6 deg and C' = 800 Pa; a bad row
# and a NaN force are named by file:line and give exit 3 after the good rows.
# Usage: identify_cli.sh MALT WORKDIR
set -euo pipefail
malt=$1
work=$2
rm -rf "$work" && mkdir -p "$work"
"$malt" predict --type C --cohesive --depth-max 70 --csv "$work/p.csv" >/dev/null
awk -F, '/^[0-9]/ { print $1 "," $2 }' "$work/p.csv" >"$work/run.csv"
out=$("$malt" identify "$work/run.csv" --offset-range-mm 0 --track "$work/track.csv")
echo "$out" | tail -4
grep -Eq '^  general  phi = 35\.60 \+- 0\.00 deg, C. = 800\.0 ' <<<"$out"
grep -q 'chosen: general' <<<"$out"
[ "$(wc -l <"$work/track.csv")" -gt 100 ]
# A header, a bad row and a NaN: named, the rest used, exit 3.
{ echo "depth_m,force_N"; head -50 "$work/run.csv"; echo "oops"; echo "0.05,nan"; tail -n +51 "$work/run.csv"; } >"$work/bad.csv"
rc=0
"$malt" identify "$work/bad.csv" --offset-range-mm 0 >"$work/bad.out" 2>"$work/bad.err" || rc=$?
[ "$rc" -eq 3 ] || { echo "exit $rc, expected 3" >&2; exit 1; }
grep -q "bad.csv:52: not 'depth_m,force_N'" "$work/bad.err"
grep -q "bad.csv:53: sample rejected" "$work/bad.err"
grep -Eq '^  general  phi = 35\.60 ' "$work/bad.out"
# A bad setting: exit 2, named.
rc=0
"$malt" identify "$work/run.csv" --forgetting 2 2>"$work/opt.err" >/dev/null || rc=$?
[ "$rc" -eq 2 ] && grep -q "identifier.forgetting_factor" "$work/opt.err"
echo "identify_cli: ok"
