# Shared by the interop tests (sourced after each sets NAME, GROUP, PORT,
# URL, RUNS and REQUIRED_TOOLS): expectations, logging helpers, the
# re-execution inside a private network namespace (loopback only, multicast
# on lo), the temporary folder, waiting for a subscriber, and the checks on
# the validator's results. BG_PID is the background process to stop on exit.
EXPECT_K=${MALT_INTEROP_EXPECT_K:-1.3}
K_TOL=${MALT_INTEROP_K_TOL:-0.05}
EXPECT_RUNS=${MALT_INTEROP_EXPECT_RUNS:-$RUNS}
EXPECT_SAMPLES=${MALT_INTEROP_EXPECT_SAMPLES:-50}
read -r -a SYNTH_ARGS <<<"${MALT_INTEROP_SYNTH_ARGS:-}"

LOGS=()  # files shown when the test fails
START_US=${EPOCHREALTIME/./}
elapsed() {  # seconds since the start, e.g. 1.234 s
  local ms=$(((${EPOCHREALTIME/./} - START_US) / 1000))
  printf '%d.%03d s' $((ms / 1000)) $((ms % 1000))
}
note() { echo "[$NAME] $*"; }
fail() {
  echo "FAIL [$NAME]: $*" >&2
  local f
  for f in "${LOGS[@]}"; do
    [ -s "$f" ] || continue
    echo "---- ${f##*/} (last 40 lines) ----" >&2
    tail -n 40 "$f" >&2
  done
  exit 1
}
skip() { echo "SKIP [$NAME]: $*" >&2; exit 77; }

MALT=${1:-}
[ -n "$MALT" ] || fail "usage: $0 PATH/TO/malt"
[ -x "$MALT" ] || fail "malt binary '$MALT' is not executable"

# ---- Outside: re-execute this script in a private network namespace. --------
if [ "${MALT_INTEROP_IN_NETNS:-}" != 1 ]; then
  for tool in "${REQUIRED_TOOLS[@]}"; do
    command -v "$tool" >/dev/null || skip "$tool not found on PATH"
  done
  if unshare -n true 2>/dev/null; then
    NS_FLAGS=(-n)
  elif unshare -r -n true 2>/dev/null; then
    NS_FLAGS=(-r -n)  # not root: a user namespace makes the netns possible
  else
    skip "cannot create a private network namespace: $(unshare -n true 2>&1)"
  fi
  MALT="$(cd "$(dirname "$MALT")" && pwd)/$(basename "$MALT")"
  exec unshare "${NS_FLAGS[@]}" -- env MALT_INTEROP_IN_NETNS=1 bash "$0" "$MALT"
fi

# ---- Inside the namespace. ----------------------------------------------------
# Refuse to touch multicast unless this namespace has nothing but loopback.
ifaces=$(ip -o link show | awk -F': ' '{print $2}' | tr '\n' ' ')
[ "$ifaces" = "lo " ] || fail "not in a private network namespace (interfaces: $ifaces); refusing to use multicast"
ip link set lo up || fail "ip link set lo up failed"
ip link set lo multicast on || fail "ip link set lo multicast on failed"
ip route add 224.0.0.0/4 dev lo || fail "ip route add 224.0.0.0/4 dev lo failed"

T=$(mktemp -d "${TMPDIR:-/tmp}/malt-interop-${NAME}.XXXXXX") || fail "mktemp -d failed"
BG_PID=""
cleanup() {
  if [ -n "$BG_PID" ] && kill -0 "$BG_PID" 2>/dev/null; then
    kill -TERM "$BG_PID" 2>/dev/null
    wait "$BG_PID" 2>/dev/null
  fi
  if [ "${MALT_INTEROP_KEEP:-}" = 1 ]; then
    echo "[$NAME] kept $T" >&2
  else
    rm -rf "$T"
  fi
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# A subscriber is ready once a socket is bound to PORT and GROUP is joined on
# lo. /proc/net shows this namespace only, so such a socket can only be ours.
PORT_HEX=$(printf '%04X' "$PORT")
GROUP_HEX=$(echo "$GROUP" | awk -F. '{printf "%02X%02X%02X%02X", $4, $3, $2, $1}')
wait_subscribed() {  # PID WHAT SECONDS
  local pid=$1 what=$2 n=$(($3 * 20))
  while [ "$n" -gt 0 ]; do
    kill -0 "$pid" 2>/dev/null || fail "$what exited before it subscribed to $URL"
    if grep -q "^ *[0-9]*: [0-9A-F]*:${PORT_HEX} " /proc/net/udp && grep -q "$GROUP_HEX" /proc/net/igmp; then
      return 0
    fi
    sleep 0.05
    n=$((n - 1))
  done
  fail "$what did not subscribe to $URL within $3 s (no socket on port $PORT joined to $GROUP)"
}
wait_exit() {  # PID SECONDS: 0 when the process ended in time
  local n=$(($2 * 20))
  while kill -0 "$1" 2>/dev/null; do
    [ "$n" -gt 0 ] || return 1
    sleep 0.05
    n=$((n - 1))
  done
}

lost_hint() {  # MD: a hint when the validator counted missing samples
  grep -q samples_missing "$1" 2>/dev/null || return 0
  printf '\n%s' "hint: samples were lost on the live path; an LCM subscriber drops messages when its queue (30 messages by default in LCM 1.3) is full"
}

# Assertions on DIR/validation.csv and DIR/validation.md.
check_results() {  # DIR
  local csv=$1/validation.csv md=$1/validation.md report diag first
  [ -s "$csv" ] || fail "$csv is missing or empty"
  [ -s "$md" ] || fail "$md is missing or empty"
  report=$(awk -F, -v want_k="$EXPECT_K" -v tol="$K_TOL" -v want_runs="$EXPECT_RUNS" \
                   -v want_samples="$EXPECT_SAMPLES" '
    function abs(x) { return x < 0 ? -x : x }
    NR == 1 {
      for (i = 1; i <= NF; i++) col[$i] = i
      n_need = split("run_id variant k samples status", need, " ")
      for (i = 1; i <= n_need; i++)
        if (!(need[i] in col)) { print "column " need[i] " missing from header: " $0; header_bad = 1 }
      if (header_bad) exit 1
      next
    }
    {
      runs[$col["run_id"]] = 1
      if ($col["samples"] != want_samples) {
        print $col["run_id"] " (" $col["variant"] "): " $col["samples"] " samples, expected " want_samples; bad = 1
      }
      if ($col["variant"] != "modified") next
      modified++
      if ($col["status"] != "ok") {
        print $col["run_id"] " (modified): status " $col["status"] ": " $0; bad = 1
      } else if (!(abs($col["k"] - want_k) < tol)) {
        print $col["run_id"] " (modified): k = " $col["k"] ", |k - " want_k "| is not < " tol; bad = 1
      }
    }
    END {
      if (header_bad) exit 1
      n = 0
      for (r in runs) n++
      if (n != want_runs) { print "the validator reported " n " runs, expected " want_runs; bad = 1 }
      if (modified != want_runs) { print modified + 0 " modified-model rows, expected " want_runs; bad = 1 }
      if (!bad) printf "%d runs; %d modified rows, all ok with |k - %s| < %s; %s samples per row\n", n, modified, want_k, tol, want_samples
      exit bad
    }' "$csv") || fail "validation.csv assertions failed:
$report$(lost_hint "$md")"
  note "$report"
  # The "Input diagnostics" section of validation.md must say None.
  grep -q '^## Input diagnostics' "$md" || fail "validation.md has no '## Input diagnostics' section"
  diag=$(awk '/^## /{ on = ($0 ~ /^## Input diagnostics/); next } on' "$md")
  first=$(printf '%s\n' "$diag" | awk 'NF { print; exit }')
  case "$first" in
    None*) note "input diagnostics: $first" ;;
    *) fail "validation.md reports input problems:
$diag$(lost_hint "$md")" ;;
  esac
}

