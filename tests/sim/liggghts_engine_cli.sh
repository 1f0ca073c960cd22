#!/usr/bin/env bash
# malt-sim run --engine liggghts without LIGGGHTS: a scene with Eq. 2 rolling
# is refused by its key unless --allow-substitutes; a PATH without mpirun or
# liggghts gets the Debian package to install; and, with a fake mpirun in
# PATH standing in for LIGGGHTS, a force file that stops short of the target
# depth is marked incomplete (never complete), LIGGGHTS's ERROR lines and the
# deck's path are shown when it fails, and SIGTERM stops its process group.
#   liggghts_engine_cli.sh PATH/TO/malt-sim PATH/TO/malt SCENE.toml
set -euo pipefail
SIM=$(realpath "$1")
MALT=$(realpath "$2")
SCENE=$(realpath "$3")
source "$(dirname "$0")/liggghts_test_lib.sh"
scratch liggghts-cli
BASH_PATH=$(command -v bash)

# 1. The tiny scene has effects.rolling = true (line 17): refused by key and line.
rc=0
"$SIM" run "$SCENE" --engine liggghts --out refused 2> refused.err || rc=$?
[ "$rc" = 2 ] || fail "Eq. 2 rolling without --allow-substitutes: exit $rc, expected 2"
grep -q "liggghts_tiny_scene.toml:17: effects.rolling: Eq. 2 rolling resistance has no LIGGGHTS 3.8 model" \
  refused.err || { cat refused.err; fail "the refusal does not name the key and its line"; }
grep -q -- "--allow-substitutes" refused.err || fail "the refusal does not say how to go on"
[ ! -e refused/in.penetration ] || fail "a refused scene still wrote a deck"

# 2. Neither program in PATH: both are named with their Debian package.
mkdir empty
rc=0
PATH="$T/empty" "$SIM" run "$SCENE" --engine liggghts --allow-substitutes --out missing 2> missing.err || rc=$?
[ "$rc" = 1 ] || fail "missing programs: exit $rc, expected 1"
grep -q "apt-get install openmpi-bin" missing.err || { cat missing.err; fail "no hint for mpirun"; }
grep -q "apt-get install liggghts" missing.err || { cat missing.err; fail "no hint for liggghts"; }

# A fake mpirun (and liggghts, so that both are found): it runs in the run
# folder and does what $FAKE says.
mkdir fake
printf '#!%s\nexit 0\n' "$BASH_PATH" > fake/liggghts
cat > fake/mpirun <<FAKE
#!$BASH_PATH
echo \$\$ > "$T/fake.pid"
banner="LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled by fake, git commit unknown)"
case "\$FAKE" in
  short)   # the bed, then two samples of a 3 mm penetration, and a clean exit
    printf '%s\nMALT phase penetrate\nMALT bed: psi = 0.58, surface = 0.004 m, tip starts at 0.005 m\n' "\$banner" > log.liggghts
    printf '# step depth_m fx_N fy_N fz_N ztip_reported_m\n500 -0.0005 0 0 0.01 0.0045\n1000 0 0 0 0.02 0.004\n' > force.dat
    exit 0 ;;
  error)
    printf '%s\nERROR: Unknown command: foo bar (./src/input.cpp:259)\n' "\$banner" > log.liggghts
    exit 1 ;;
  hang)
    printf '%s\nMALT phase settle\n' "\$banner" > log.liggghts
    sleep 60 &
    echo \$! > "$T/fake_rank.pid"
    wait ;;
esac
FAKE
chmod +x fake/mpirun fake/liggghts

# 3. A force file that stops at depth 0 of 3 mm: failed, "incomplete", never complete.
rc=0
FAKE=short PATH="$T/fake:$PATH" "$SIM" run "$SCENE" --engine liggghts --allow-substitutes --out short --quiet \
  2> short.err || rc=$?
[ "$rc" = 1 ] || { cat short.err; fail "a short force file: exit $rc, expected 1"; }
grep -q "incomplete: the force file ends at depth 0 m, short of the target 0.003 m" short.err ||
  { cat short.err; fail "the short force file is not called incomplete"; }
grep -q '"status": "incomplete"' short/run.json || fail "run.json does not say incomplete"
[ "$(wc -l < short/samples.csv)" = 3 ] || fail "samples.csv should hold the header and the 2 samples"
rc=0
"$MALT" validate --log short/run.lcm --out short/validation > short_validate.txt 2>&1 || rc=$?
grep -q "run ended with status 2" short_validate.txt ||
  { cat short_validate.txt; fail "the validator does not see the short run as incomplete"; }
# The header names the engine, its version, the ranks and the substitute.
grep -a -q "liggghts (LIGGGHTS-PUBLIC 3.8.0, 1 MPI rank; substitutes: effects.rolling=epsd2)" short/run.lcm ||
  fail "run.lcm's header does not name engine, version, ranks and substitutes"
grep -q '"model": "epsd2"' short/run.json || fail "run.json does not name the substitute"

# 4. LIGGGHTS fails: its ERROR line and the deck's path, exit 1, the run marked failed.
rc=0
FAKE=error PATH="$T/fake:$PATH" "$SIM" run "$SCENE" --engine liggghts --allow-substitutes --out error --quiet \
  2> error.err || rc=$?
[ "$rc" = 1 ] || fail "a failing LIGGGHTS: exit $rc, expected 1"
grep -q "ERROR: Unknown command: foo bar" error.err || { cat error.err; fail "LIGGGHTS's ERROR line not shown"; }
grep -q "deck: .*error/in.penetration" error.err || { cat error.err; fail "the deck's path not shown"; }
grep -q '"status": "failed"' error/run.json || fail "run.json does not say failed"

# 5. SIGTERM: mpirun's whole group is stopped, the run marked interrupted, exit 3.
FAKE=hang PATH="$T/fake:$PATH" "$SIM" run "$SCENE" --engine liggghts --allow-substitutes --out hang --quiet \
  2> hang.err &
pid=$!
for _ in $(seq 100); do [ -s "$T/fake_rank.pid" ] && break; sleep 0.1; done
[ -s "$T/fake_rank.pid" ] || fail "the fake mpirun did not start"
kill -TERM "$pid"
rc=0
wait "$pid" || rc=$?
[ "$rc" = 3 ] || { cat hang.err; fail "SIGTERM: exit $rc, expected 3"; }
# Running: in /proc and not a zombie (an orphaned rank waits there for its new parent to reap it).
running() { [ -r "/proc/$1/stat" ] && [ "$(sed 's/.*) \([A-Z]\).*/\1/' "/proc/$1/stat" 2>/dev/null)" != Z ]; }
for p in "$(cat "$T/fake.pid")" "$(cat "$T/fake_rank.pid")"; do
  for _ in $(seq 20); do running "$p" || break; sleep 0.1; done
  ! running "$p" || fail "process $p of mpirun's group still runs after SIGTERM"
done
grep -q '"status": "interrupted"' hang/run.json || fail "run.json does not say interrupted"
echo "ok"
