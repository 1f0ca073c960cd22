#!/usr/bin/env bash
# The Debian packages of a host build (packaging/), made with CPack from an
# existing build tree (no rebuild), then checked:
#   scripts/check_packages.sh [BUILD_DIR]            make them, check names,
#                                                    fields and contents
#   scripts/check_packages.sh [BUILD_DIR] --install  also dpkg -i them (root or
#                                                    sudo), run the tools from
#                                                    /usr/bin, read a log in
#                                                    Python, build
#                                                    examples/consumer against
#                                                    /usr; removes them after
# BUILD_DIR defaults to build/ci (built by scripts/build.sh ci).
set -euo pipefail
cd "$(dirname "$0")/.."
src=$(pwd)

build=build/ci
install=0
for a in "$@"; do
  case "$a" in
    --install) install=1 ;;
    -*) echo "usage: $0 [BUILD_DIR] [--install]" >&2; exit 2 ;;
    *) build=$a ;;
  esac
done
[ -f "$build/CPackConfig.cmake" ] || { echo "check_packages: $build/CPackConfig.cmake missing: build first (scripts/build.sh ci)" >&2; exit 2; }
build=$(cd "$build" && pwd)

fail() { echo "check_packages: FAIL: $*" >&2; exit 1; }
step() { echo "== $*"; }

out=$build/packages
rm -rf "$out"
step "cpack (DEB) from $build"
cpack --config "$build/CPackConfig.cmake" -B "$out" >"$build/cpack.log" 2>&1 ||
  { cat "$build/cpack.log" >&2; fail "cpack"; }
rm -rf "$out/_CPack_Packages"

version=$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")
arch=$(dpkg --print-architecture)
deb_dev=$out/libmalt-dev_${version}_${arch}.deb
deb_tools=$out/malt-tools_${version}_${arch}.deb
deb_python=$out/python3-malt-rt_${version}_all.deb
for d in "$deb_dev" "$deb_tools" "$deb_python"; do
  [ -f "$d" ] || fail "cpack made no $(basename "$d") (made: $(ls "$out" | tr '\n' ' '))"
done

# has DEB PATH...: each path is in the package.
has() {
  local deb=$1 list
  shift
  list=$(dpkg-deb -c "$deb" | awk '{print $6}')
  for p in "$@"; do
    grep -qx "./$p" <<<"$list" || fail "$(basename "$deb") lacks /$p"
  done
}
# file_in DEB PATH: that file's text.
file_in() { dpkg-deb --fsys-tarfile "$1" | tar -xO "./$2"; }

step "libmalt-dev: the library, headers, CMake package, pkg-config"
has "$deb_dev" usr/include/malt.h usr/include/malt/malt.hpp usr/lib/libmalt.a \
  usr/lib/cmake/malt/maltConfig.cmake usr/lib/cmake/malt/maltConfigVersion.cmake usr/lib/pkgconfig/malt.pc
pc=$(file_in "$deb_dev" usr/lib/pkgconfig/malt.pc)  # into a variable: grep -q in a pipe can SIGPIPE the writer
grep -qx 'prefix=/usr' <<<"$pc" || fail "malt.pc: prefix is not /usr"
grep -qx "Version: $version" <<<"$pc" || fail "malt.pc: version is not $version"

step "malt-tools: programs, systemd unit, example config, dependencies"
has "$deb_tools" usr/bin/malt usr/bin/malt-can-node usr/bin/malt-sim usr/bin/malt-sim-deck \
  usr/lib/systemd/system/malt-can-node.service usr/share/malt/node.example.toml usr/share/malt/malt_node.dbc \
  usr/share/malt/scripts/plot_validation.py usr/share/malt/scripts/plot_study.py \
  usr/share/malt/scenes/small_cone.toml
unit=$(file_in "$deb_tools" usr/lib/systemd/system/malt-can-node.service)
grep -qx 'ExecStart=/usr/bin/malt-can-node --config /etc/malt/node.toml' <<<"$unit" ||
  fail "malt-can-node.service: ExecStart is not /usr/bin/malt-can-node --config /etc/malt/node.toml"
depends=$(dpkg-deb -f "$deb_tools" Depends)
for lib in liblcm1 libgomp1; do
  grep -q "\b$lib\b" <<<"$depends" || fail "malt-tools does not depend on $lib (Depends: $depends)"
done
if dpkg-deb -c "$deb_tools" | awk '{print $6}' | grep -Eq '\.(a|h|hpp)$|malt-can-latency|/test_'; then
  fail "malt-tools carries libraries, headers or test programs"
fi

step "python3-malt-rt: LCM types and maltlog"
has "$deb_python" usr/lib/python3/dist-packages/maltlog.py usr/lib/python3/dist-packages/malt_rt/__init__.py \
  usr/lib/python3/dist-packages/malt_rt/penetration_sample_t.py
[ "$(dpkg-deb -f "$deb_python" Architecture)" = all ] || fail "python3-malt-rt is not Architecture: all"

for d in "$deb_dev" "$deb_tools" "$deb_python"; do
  echo "   $(basename "$d"): $(dpkg-deb -f "$d" Package) $(dpkg-deb -f "$d" Version), $(du -k "$d" | cut -f1) KiB"
done

if [ "$install" -eq 0 ]; then
  echo "check_packages: packages made and checked in $out (not installed)"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
packages=(python3-malt-rt malt-tools libmalt-dev)
remove() { $SUDO dpkg -r "${packages[@]}" >/dev/null 2>&1 || true; }
trap remove EXIT
step "dpkg -i"
$SUDO dpkg -i "$deb_dev" "$deb_tools" "$deb_python" >/dev/null || fail "dpkg -i"

work=$(mktemp -d)
trap 'remove; rm -rf "$work"' EXIT
cd "$work"  # nothing from the source or build tree below
for p in malt malt-can-node malt-sim malt-sim-deck; do
  [ "$(command -v $p)" = "/usr/bin/$p" ] || fail "$p is not found as /usr/bin/$p (found: $(command -v $p || echo nothing))"
done

step "malt predict from /usr/bin"
/usr/bin/malt predict --rows 3 >predict.txt || fail "malt predict exited non-zero"
rows=$(awk '/F_p \[N\]/ {t = 1; next} t && $1 ~ /^[0-9.]+$/ && $2 ~ /^[0-9.e+-]+$/ {n++} END {print n + 0}' predict.txt)
[ "$rows" -eq 3 ] || { cat predict.txt >&2; fail "malt predict --rows 3 printed $rows rows"; }
tail -n 4 predict.txt

step "malt-sim --help, malt-can-node --help"
/usr/bin/malt-sim --help >sim_help.txt || fail "malt-sim --help exited non-zero"
grep -q 'run' sim_help.txt || fail "malt-sim --help names no run command"
/usr/bin/malt-can-node --help >node_help.txt 2>&1 || true  # exits 2 on main today
grep -q 'usage: malt-can-node' node_help.txt || fail "malt-can-node --help prints no usage"
if command -v systemd-analyze >/dev/null; then
  systemd-analyze verify /usr/lib/systemd/system/malt-can-node.service || fail "systemd-analyze verify"
fi

step "a log written by the installed malt, read by the installed maltlog"
/usr/bin/malt synth --out runs.lcm --samples 12 --seed 5 >synth.txt || fail "malt synth"
/usr/bin/python3 -m maltlog runs.lcm >summary.txt || { cat summary.txt >&2; fail "python3 -m maltlog"; }
head -n 3 summary.txt
/usr/bin/python3 - <<'PY' || fail "maltlog's view of runs.lcm"
import maltlog
log = maltlog.load("runs.lcm")
assert maltlog.__file__ == "/usr/lib/python3/dist-packages/maltlog.py", maltlog.__file__
assert log.runs and not log.issues, (len(log.runs), log.issues)
assert all(r.complete and len(r.samples) == 12 for r in log.runs.values())
PY
/usr/bin/malt validate --log runs.lcm --out validation --plot >validate.txt 2>&1 || { cat validate.txt >&2; fail "malt validate"; }
[ -s validation/validation.png ] || fail "malt validate --plot made no plot with the installed script"

step "examples/consumer against /usr"
"$src/tests/package/consumer_against_install.sh" --system

echo "check_packages: installed, ran and removed $(basename "$deb_dev"), $(basename "$deb_tools"), $(basename "$deb_python")"
