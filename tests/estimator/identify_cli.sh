#!/usr/bin/env bash
# `malt identify FILE`: a CSV of the type C cohesive cone's own forces (from
# `malt predict --csv`) gives back phi = 35.6 deg and C' = 800 Pa; a bad row
# and a NaN force are named by file:line and give exit 3 after the good rows.
# A candump log (the replay's committed clean.log: DEPTH and MEASURED_FORCE)
# and a DEM LCM log (dem_synthetic.lcm: 16 runs, one identification each,
# set against its bed) are read by content; a malformed candump line is
# named by file:line, the rest used, exit 3.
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
# candump: detected by content, the DBC's frames paired as the node pairs them.
data=$(cd "$(dirname "$0")/../replay/data/inputs" && pwd)
out=$("$malt" identify "$data/clean.log" --every 1000)
grep -q 'clean.log: candump log, 1 run' <<<"$out"
grep -q 'final (99 accepted' <<<"$out"
grep -q 'chosen: general' <<<"$out"
# a malformed line and a cut last line: named, the rest used, exit 3
{ head -4 "$data/clean.log"; echo "(1700000000.5) can0 304#zz"; tail -n +5 "$data/clean.log"; printf '(1700000009.0) can0 30'; } \
  >"$work/bad.log"
rc=0
"$malt" identify "$work/bad.log" --every 1000 >"$work/badlog.out" 2>"$work/badlog.err" || rc=$?
[ "$rc" -eq 3 ] || { echo "candump: exit $rc, expected 3" >&2; exit 1; }
grep -q "bad.log:5: " "$work/badlog.err"
grep -q "bad.log:$(( $(wc -l <"$data/clean.log") + 2 )): .*truncated" "$work/badlog.err"
grep -q 'chosen: general' "$work/badlog.out"
# --config: the node's own TOML gives the identifier's settings (surface known here)
config=$(cd "$(dirname "$0")/../../config" && pwd)/node.example.toml
sed 's/^offset_half_range_m = .*/offset_half_range_m = 0.0/' "$config" >"$work/node.toml"
out=$("$malt" identify "$data/clean.log" --every 1000 --config "$work/node.toml")
grep -q 'z0 = 0.000 +- 0.000 mm' <<<"$out"
out=$("$malt" identify "$data/clean.log" --every 1000 --config "$work/node.toml" --offset-range-mm 5)
grep -q 'z0 = 0.439 ' <<<"$out"  # the option given wins over the file
# DEM LCM: one identification per run, its bed from the header
out=$("$malt" identify "$data/dem_synthetic.lcm" --every 1000 --track "$work/dem_track.csv")
grep -q 'DEM LCM log, 16 runs' <<<"$out"
[ "$(grep -c '^  bed: ' <<<"$out")" -eq 16 ]
grep -q "bed: A, cone 30deg, .*phi = 17.30 deg (Table 1, type A)" <<<"$out"
grep -q "the model's error seen from the other side" <<<"$out"
[ "$(cut -d, -f1 "$work/dem_track.csv" | sort -u | wc -l)" -eq 17 ]  # 16 runs and the header
out=$("$malt" identify "$data/dem_synthetic.lcm" --every 1000 --run synth-4-B-dry-cone-30deg-mu0.3)
[ "$(grep -c '^  bed: ' <<<"$out")" -eq 1 ]
rc=0
"$malt" identify "$data/dem_synthetic.lcm" --run no-such-run >/dev/null 2>"$work/norun.err" || rc=$?
[ "$rc" -eq 2 ] && grep -q "no run 'no-such-run'" "$work/norun.err"
# --plot (where matplotlib is installed)
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  "$malt" identify "$work/run.csv" --offset-range-mm 0 --plot "$work/track.png" >/dev/null
  [ -s "$work/track.png" ] && [ -s "$work/track.png.csv" ]
fi
echo "identify_cli: ok"
