# Shared by the hostile file tests (tests/hostile/files_*.sh): a scratch
# directory, failure reporting and the checks every case makes. Sourced.
set -euo pipefail
export LC_ALL=C
T=$(mktemp -d "${TMPDIR:-/tmp}/malt-hostile-files.XXXXXX")
cleanup_hooks=()
cleanup() {
  for hook in "${cleanup_hooks[@]+"${cleanup_hooks[@]}"}"; do eval "$hook" || true; done
  rm -rf "$T"
}
trap cleanup EXIT
# HOSTILE_KEEP_GOING=1: report every failing check instead of stopping at
# the first (to see which cases an older build fails; the status is still 1).
failures=0
fail() {
  echo "FAIL: $*" >&2
  if [ -s "$T/err" ]; then head -5 "$T/err" | sed 's/^/  stderr: /' >&2; fi
  [ -n "${HOSTILE_KEEP_GOING:-}" ] || exit 1
  failures=$((failures + 1))
}
ok() { echo "ok: $*"; }
finish() { [ "$failures" = 0 ] || { echo "$failures failing checks" >&2; exit 1; }; }

# run CMD...: runs it with stdout dropped and stderr in $T/err; its status in $rc.
run() { rc=0; "$@" > /dev/null 2> "$T/err" || rc=$?; }
# run_in SECONDS CMD...: the same, killed after SECONDS (rc 124: it hung).
run_in() { local s=$1; shift; rc=0; timeout -k 5 "$s" "$@" > /dev/null 2> "$T/err" || rc=$?; }
# run_limited KIB CMD...: the same under `ulimit -f KIB` (a write past it
# raises SIGXFSZ, or fails with EFBIG where the program ignores the signal).
run_limited() { local kib=$1; shift; rc=0; ( ulimit -f "$kib"; exec "$@" ) > /dev/null 2> "$T/err" || rc=$?; }

expect_rc() {  # WANT WHAT: the last run's status
  [ "$rc" = "$1" ] || fail "$2: exit status $rc, expected $1"
}
expect_failure() {  # WHAT: a non-zero status that is not a crash or a hang
  [ "$rc" != 0 ] || fail "$1: exit status 0, expected a failure"
  [ "$rc" -lt 124 ] || fail "$1: exit status $rc (killed, crashed or hung), expected a clean failure"
}
expect_err() {  # TEXT WHAT: stderr names TEXT
  grep -qF -- "$1" "$T/err" || fail "$2: stderr does not say '$1'"
}
expect_no_tmp() {  # DIR WHAT: no *.tmp left in DIR
  local left
  [ -d "$1" ] || return 0
  left=$(find "$1" -name '*.tmp' | head -5)
  [ -z "$left" ] || fail "$2: left behind: $left"
}
# Files that a broken build writes into / when given an empty directory
# name: if one appears that was not there before, the case fails (and the
# stray file is removed).
root_guard() {  # NAMES...
  guarded=()
  for n in "$@"; do [ -e "/$n" ] || guarded+=("/$n"); done
}
expect_root_untouched() {  # WHAT
  for f in "${guarded[@]+"${guarded[@]}"}"; do
    if [ -e "$f" ]; then rm -f "$f"; fail "$1: wrote $f into the file system's root"; fi
  done
}
