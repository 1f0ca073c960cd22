#!/usr/bin/env bash
# Hostile values for `malt predict`, `malt synth` and `malt validate`
# (issue 19 items 8-10): every one is refused with exit status 2 and a
# message naming the option and the allowed range, nothing hangs (each run
# is under `timeout`), and depths beyond the model's range show a status.
# Usage: modelcli_cli.sh PATH/TO/malt
set -uo pipefail
export LC_ALL=C
MALT=$(realpath "$1")
T=$(mktemp -d "${TMPDIR:-/tmp}/malt-hostile-modelcli.XXXXXX")
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 1
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# run_case WANT_RC TEXT ARGS...: runs malt ARGS (at most 20 s); the exit
# status must be WANT_RC and stderr must contain TEXT.
run_case() {
  local want=$1 text=$2
  shift 2
  timeout 20 "$MALT" "$@" >"$T/out" 2>"$T/err"
  local rc=$?
  if [ "$rc" = 124 ]; then bad "malt $* hung (killed after 20 s)"; return; fi
  if [ "$rc" != "$want" ]; then bad "malt $*: exit $rc, want $want; stderr: $(head -c 300 "$T/err")"; return; fi
  if ! grep -qF -- "$text" "$T/err"; then bad "malt $*: stderr lacks '$text': $(head -c 300 "$T/err")"; fi
}

# ---- 19.8 malt predict: --depth-max and --rows
run_case 2 "--depth-max = nan is not finite (NaN or Inf): must be in (0, 1e+06] mm" predict --depth-max nan
run_case 2 "--depth-max = -1 is out of range: must be in (0, 1e+06] mm" predict --depth-max -1
run_case 2 "--depth-max = 0 is out of range" predict --depth-max 0
run_case 2 "--depth-max = inf is not finite" predict --depth-max inf
run_case 2 "--depth-max = 1e9 is out of range" predict --depth-max 1e9
run_case 2 "--depth-max = \"ten\" must be a number" predict --depth-max ten
run_case 2 "--rows = 0 is out of range: must be a whole number in [2, 10000]" predict --rows 0
run_case 2 "--rows = -1 is out of range" predict --rows -1
run_case 2 "--rows = 1000000000 is out of range" predict --rows 1000000000
run_case 2 "--rows = 2.5 is out of range" predict --rows 2.5
run_case 2 "--rows = nan is not finite" predict --rows nan

# ---- 19.8 every model field: NaN, Inf, negative, absurd
for opt in soil.friction_angle_deg soil.grain_density soil.packing_fraction soil.gravity soil.cohesion \
           soil.grain_friction intruder.tip_half_angle_deg intruder.base_half_width intruder.body_length \
           intruder.interface_friction; do
  run_case 2 "--$opt = nan is not finite (NaN or Inf): must be in" predict --$opt nan
  run_case 2 "--$opt = -1 is out of range: must be in" predict --$opt -1
  run_case 2 "--$opt = \"x\" must be a number" predict --$opt x
done
# Absurd: 1e300 of anything but a body length (an endless body is fine: [0, inf]).
for opt in soil.friction_angle_deg soil.grain_density soil.packing_fraction soil.gravity soil.cohesion \
           soil.grain_friction intruder.tip_half_angle_deg intruder.base_half_width intruder.interface_friction; do
  run_case 2 "--$opt = inf is not finite" predict --$opt inf
  run_case 2 "--$opt = 1e+300 is out of range: must be in" predict --$opt 1e300
done
run_case 2 "--intruder.prism_length = -1 is out of range" predict --intruder.shape triangular_prism --intruder.prism_length -1
run_case 2 "--intruder.tooth_count = 0 is out of range: must be a whole number in [1, 1024]" predict --intruder.tooth_count 0
run_case 2 "--intruder.tooth_count = 70000 is out of range" predict --intruder.tooth_count 70000
run_case 2 "--intruder.tooth_count = \"2.5\" must be a whole number" predict --intruder.tooth_count 2.5
run_case 2 "--theta = nan is not finite" predict --theta nan
run_case 2 "--theta = 90 is out of range: must be in [0.5, 89] deg" predict --theta 90
run_case 2 "--mu-og = -0.1 is out of range: must be in [0, 10]" predict --mu-og -0.1
run_case 2 "--intruder.shape must be one of cone, square_pyramid, triangular_prism (got \"disc\")" \
  predict --intruder.shape disc
run_case 2 "--model.accuracy must be one of fast, low, standard, high (got \"best\")" predict --model.accuracy best
run_case 2 "--model.interface_friction must be true or false" predict --model.interface_friction yes
# The overflow of issue 18 item 4, refused with the bound that keeps C' finite.
run_case 2 "--soil.grain_friction = 1e-30 is inconsistent with other fields: must be in [0.6, 10]" \
  predict --model.failure_mode punching --soil.cohesion 1e9 --soil.grain_friction 1e-30

# ---- 19.8 depths beyond the model's range print a status, never a silent 0
timeout 20 "$MALT" predict --depth-max 500 --rows 4 --intruder.body_length 0.2 >"$T/deep" 2>&1 || bad "deep predict failed"
grep -q "status" "$T/deep" || bad "predict prints no status column"
grep -q "past_tip+past_body+beyond_tested" "$T/deep" || bad "a depth past the body is not flagged: $(tail -5 "$T/deep")"
grep -Eq "^ +5\.000 .* ok *$" "$T/deep" || bad "a depth in the tip is not 'ok': $(cat "$T/deep")"
timeout 20 "$MALT" predict --rows 2 --csv "$T/f.csv" >/dev/null 2>&1 || bad "predict --csv failed"
head -2 "$T/f.csv" | grep -q "slope_N_per_m,status" || bad "the CSV has no status column"

# ---- 19.10 malt synth
run_case 2 "--k = -1 is out of range: must be in [0.001, 1000]" synth --k -1 --out "$T/s.lcm"
run_case 2 "--k = 0 is out of range" synth --k 0 --out "$T/s.lcm"
run_case 2 "--k = nan is not finite" synth --k nan --out "$T/s.lcm"
run_case 2 "--noise = -0.5 is out of range: must be in [0, 0.2]" synth --noise -0.5 --out "$T/s.lcm"
run_case 2 "--noise = inf is not finite" synth --noise inf --out "$T/s.lcm"
run_case 2 "--samples = 2000000000 is out of range: must be a whole number in [2, 10000]" \
  synth --samples 2000000000 --out "$T/s.lcm"
run_case 2 "--samples = 0 is out of range" synth --samples 0 --out "$T/s.lcm"
run_case 2 "--rate = -1 is out of range" synth --rate -1 --url memq://
[ -e "$T/s.lcm" ] && bad "a refused synth still wrote its log"

# ---- 19.9 malt validate: no usable run is an error and says "no runs"
: >"$T/empty.lcm"
run_case 3 "no runs" validate --log "$T/empty.lcm" --out "$T/v"
grep -q "no runs" "$T/out" || bad "validate prints a summary over 0 runs: $(cat "$T/out")"
grep -q "over 0 runs" "$T/out" "$T/v/validation.md" && bad "validate still reports 'over 0 runs'"
grep -q "no runs" "$T/v/validation.md" || bad "validation.md does not say 'no runs'"
run_case 2 "--idle-timeout = nan is not finite" validate --url memq:// --idle-timeout nan
run_case 2 "--idle-timeout = -1 is out of range" validate --url memq:// --idle-timeout -1
run_case 2 "--runs = -3 is out of range" validate --url memq:// --runs -3

exit $fail
