#!/usr/bin/env bash
# Hostile inputs through the programs themselves (issue 19, items 7, 11, 12):
# exit statuses, messages, and no hang (every case runs under `timeout`).
#   inputs_cli.sh MALT MALT_CAN_NODE MALT_SIM REPLAY_INPUTS_DIR
set -uo pipefail
MALT=$1 NODE=$2 SIM=$3 DATA=$4
T=$(mktemp -d "${TMPDIR:-/tmp}/malt-hostile-inputs.XXXXXX")
trap 'rm -rf "$T"' EXIT
cd "$T"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { echo "ok: $*"; }
# run NAME SECONDS CMD...: stdout in NAME.out, stderr in NAME.err, status in $rc
run() {
  local name=$1 secs=$2
  shift 2
  rc=0
  timeout "$secs" "$@" > "$name.out" 2> "$name.err" || rc=$?
}
expect() {  # NAME WANT_RC GREP_PATTERN FILE WHAT
  if [ "$rc" != "$2" ]; then fail "$5: exit $rc, expected $2"; sed 's/^/  /' "$1.err" | head -5; return; fi
  if [ -n "$3" ] && ! grep -q -- "$3" "$4"; then fail "$5: no '$3' in $4"; sed 's/^/  /' "$4" | head -5; return; fi
  ok "$5"
}

cat > node.toml <<'TOML'
[can]
interface = "vcan0"
TOML

# ---- malt-can-node: its command line ------------------------------------
run help 10 "$NODE" --help
expect help 0 "usage: malt-can-node" help.out "malt-can-node --help exits 0 with the usage on stdout"
for bad in abc nan -1 0 inf 1e300; do
  run duration 10 "$NODE" --config node.toml --duration "$bad"
  expect duration 2 "--duration '$bad' must be a number of seconds" duration.err "--duration $bad is an error"
done

# ---- malt-can-node: configuration refused before it runs ----------------
printf '[can]\ninterface = "vcan0_and_more_16"\n' > long.toml
run long 10 "$NODE" --config long.toml
expect long 2 "long.toml:2: can.interface must be 1 to 15 characters" long.err \
  "an interface name longer than IFNAMSIZ-1 is refused"
printf '[can]\ndepth_id = 0x301\n' > clash.toml
run clash 10 "$NODE" --config clash.toml
expect clash 2 "clash.toml:2: can.depth_id = 0x301 is also can.force_id" clash.err "clashing ids are refused"
printf '[can]\nid_format = "j1939"\n[j1939]\nstatus_pgn = 0xFF13\n' > pgn.toml
run pgn 10 "$NODE" --config pgn.toml
expect pgn 2 "pgn.toml:4: j1939.status_pgn = 0xFF13 is also j1939.param_pgn" pgn.err "clashing PGNs are refused"

# ---- malt-can-node: a kernel without SocketCAN is fatal, not retried ----
# (this project's host has no AF_CAN; where it has, the case is skipped: an
# interface that is missing or down keeps the backoff, tested in the guest)
if python3 -c 'import socket; socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)' 2>/dev/null; then
  echo "skip: this kernel has SocketCAN (the EAFNOSUPPORT case needs one without)"
else
  run nocan 20 "$NODE" --config node.toml
  expect nocan 1 "this kernel has no SocketCAN" nocan.err "EAFNOSUPPORT is a clear fatal error"
  if grep -q "retry in" nocan.err; then fail "EAFNOSUPPORT was retried"; fi
fi

# ---- malt replay: timestamp jumps ---------------------------------------
# A DEPTH log of the examples, with one frame 1e5 s ahead; and one whose
# timestamps jump to 1e15 s.
"$MALT" replay-examples --out examples > /dev/null || fail "replay-examples"
awk 'NR == 30 && /^\(/ { sub(/^\([0-9]+/, "(1700100000") } { print }' examples/clean.log > spike.log
run spike 60 "$MALT" replay spike.log --out spike
expect spike 0 "discontinuit" spike.out "a frame 1e5 s ahead is a reported discontinuity, and the replay ends"
if grep -q "goes backwards" spike.out; then fail "frames after the jump were discarded as backwards"; fi
size=$(stat -c %s spike/bus.log 2>/dev/null || echo 0)
[ "$size" -lt 1000000 ] && ok "bus.log after the jump is small ($size bytes)" || fail "bus.log is $size bytes"
awk 'NR > 60 && /^\(/ { sub(/^\([0-9]+/, "(1000000000000000") } { print }' examples/clean.log > huge.log
run huge 60 "$MALT" replay huge.log --out huge
expect huge 0 "timestamp out of range" huge.out "timestamps jumping to 1e15 s end the replay instead of hanging"
run gap 20 "$MALT" replay spike.log --out gap --max-gap nan
expect gap 2 "--max-gap must be" gap.err "--max-gap nan is an error"
ls spike/*.tmp > /dev/null 2>&1 && fail "a .tmp file was left in spike/"

# ---- malt replay: a damaged DEM run header ------------------------------
cp "$DATA/dem_synthetic.lcm" header.lcm
at=$(grep -boa MALT_DEM_HEADER header.lcm | head -1 | cut -d: -f1)
printf '\xA5' | dd of=header.lcm bs=1 seek=$((at + 15)) conv=notrunc status=none  # the fingerprint's first byte
run header 60 "$MALT" replay header.lcm --out header
expect header 2 "the run header is damaged" header.err "a damaged run header is an error, not a default model"
run header_cfg 60 "$MALT" replay header.lcm --config node.toml --out header_cfg
expect header_cfg 0 "does not decode" header_cfg.err "with --config the damaged header is reported and the configured model used"

# ---- malt-sim: scenes refused up front ----------------------------------
cat > narrow.toml <<'TOML'
[material]
youngs_modulus = 1e7
[bed]
size_x = 0.012
size_y = 0.003
particles = 100
[engine]
timestep = 2e-5
[intruder]
base_half_width = 0.0009
[output]
directory = "narrow_out"
TOML
run narrow 30 "$SIM" run narrow.toml --quiet
expect narrow 2 "narrow.toml:5: bed.size_y = 3 mm cannot hold the grains" narrow.err \
  "a bed that cannot hold its grains is refused up front"
[ -e narrow_out ] && fail "a refused scene created its output directory"
sed -e 's/size_y = 0.003/size_y = 0.012/' -e 's/base_half_width = 0.0009/base_half_width = 0.007/' narrow.toml > wide.toml
run wide 30 "$SIM" run wide.toml --quiet
expect wide 2 "wide.toml:10: intruder is 14 mm wide along x" wide.err "an intruder wider than the box is refused"
sed -e 's/size_y = 0.003/size_y = 0.012/' -e 's/^\[bed\]$/[bed]\nnumber_ratio = [0, 0, 0]/' narrow.toml > zero.toml
run zero 30 "$SIM" run zero.toml --quiet
expect zero 2 "zero.toml:4: bed.number_ratio needs at least one entry > 0" zero.err "number_ratio = [0,0,0] is refused"

echo "inputs_cli: $failures failure(s)"
[ "$failures" = 0 ]
