#!/usr/bin/env bash
# examples/consumer (one C, one C++ program) built outside the tree against an
# installed MALT-RT, through its CMake package and through pkg-config:
#   consumer_against_install.sh BUILD_DIR   installs BUILD_DIR's dev component
#                                           into a temporary prefix first
#   consumer_against_install.sh --system    against what libmalt-dev put in /usr
# Checks: the installed files, that they name no build or source path, that
# find_package(malt 0.2) finds the install and refuses 0.1 and 0.3, that both
# programs build both ways (and the C one from a C-only CMake project) and
# print the same model values, and that a bad input is refused by name.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
consumer=$src/examples/consumer

fail() { echo "consumer_against_install: FAIL: $*" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake_args=()
pkg_path=${PKG_CONFIG_PATH:-}
if [ "${1:-}" = "--system" ]; then
  where=/usr
else
  [ $# -eq 1 ] || { echo "usage: $0 BUILD_DIR | --system" >&2; exit 2; }
  build=$(cd "$1" && pwd)
  where=$work/prefix
  cmake --install "$build" --component dev --prefix "$where" >"$work/install.log" ||
    { cat "$work/install.log" >&2; fail "cmake --install --component dev"; }
  for f in include/malt.h include/malt/malt.hpp include/malt/model.hpp lib/libmalt.a \
           lib/cmake/malt/maltConfig.cmake lib/cmake/malt/maltConfigVersion.cmake \
           lib/cmake/malt/maltTargets.cmake lib/pkgconfig/malt.pc; do
    [ -f "$where/$f" ] || fail "install lacks $f"
  done
  # The dev component is the library alone: no program, no test, no tool.
  extra=$(cd "$where" && find . -type f ! -path './include/*' ! -path './lib/cmake/malt/*' \
          ! -name libmalt.a ! -name malt.pc)
  [ -z "$extra" ] || fail "dev component installs more than the library: $extra"
  # Text files only: the archive's debug information names its sources.
  if grep -rlI -e "$src" -e "$build" "$where" >/dev/null; then
    fail "installed files name the source or build tree: $(grep -rlI -e "$src" -e "$build" "$where" | tr '\n' ' ')"
  fi
  grep -qx "prefix=$where" "$where/lib/pkgconfig/malt.pc" || fail "malt.pc's prefix is not the install prefix $where"
  cmake_args+=("-DCMAKE_PREFIX_PATH=$where")
  pkg_path=$where/lib/pkgconfig
fi

# Through the CMake package.
cmake -S "$consumer" -B "$work/cmake" "${cmake_args[@]}" >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log" >&2; fail "configuring examples/consumer (find_package(malt 0.2))"; }
grep -q "^-- malt 0\.2\.[0-9]* from $where/" "$work/configure.log" ||
  fail "find_package did not take malt 0.2 from $where: $(grep -- '-- malt' "$work/configure.log" || true)"
cmake --build "$work/cmake" >"$work/build.log" 2>&1 || { cat "$work/build.log" >&2; fail "building examples/consumer"; }
for wrong in 0.1 0.3; do
  if cmake -S "$consumer" -B "$work/wrong-$wrong" "${cmake_args[@]}" -DMALT_CONSUMER_WANTS=$wrong \
       >"$work/wrong.log" 2>&1; then
    fail "find_package(malt $wrong) accepted malt 0.2"
  fi
  grep -q "version" "$work/wrong.log" || { cat "$work/wrong.log" >&2; fail "refusal of $wrong does not name the version"; }
done

# A C project that enables no C++ links the C++-built archive with the C
# driver: its only dependency is libm.
mkdir -p "$work/c-only-src"
printf '%s\n' 'cmake_minimum_required(VERSION 3.16)' 'project(c_only LANGUAGES C)' 'find_package(malt 0.2 REQUIRED)' \
  "add_executable(consumer_c \"$consumer/consumer.c\")" 'target_link_libraries(consumer_c PRIVATE malt::malt)' \
  >"$work/c-only-src/CMakeLists.txt"
{ cmake -S "$work/c-only-src" -B "$work/c-only" "${cmake_args[@]}" && cmake --build "$work/c-only"; } \
  >"$work/c-only.log" 2>&1 || { cat "$work/c-only.log" >&2; fail "a C-only CMake project against malt::malt"; }

# Through pkg-config, from a plain Makefile.
mkdir -p "$work/make"
PKG_CONFIG_PATH=$pkg_path make -s -C "$consumer" OUT="$work/make" >"$work/make.log" 2>&1 ||
  { cat "$work/make.log" >&2; fail "make with pkg-config"; }

# Every program prints the same double-precision values and refusal.
for prog in cmake/consumer_c cmake/consumer_cpp c-only/consumer_c make/consumer_c make/consumer_cpp; do
  "$work/$prog" 0.03 >"$work/$(tr / _ <<<"$prog").out" || fail "$prog exited non-zero"
done
ref=$work/cmake_consumer_c.out
cat "$ref"
grep -Eq '^double: F_p [0-9.]+e[+-][0-9]+ N, .*status ok$' "$ref" || fail "no positive force with status ok"
grep -q '^float: .*status ok$' "$ref" || fail "float path not ok"
grep -q '^refused: soil.gravity ' "$ref" || fail "negative gravity not refused by name"
for out in "$work"/*.out; do
  diff <(grep -v '^float' "$ref") <(grep -v '^float' "$out") >/dev/null ||
    fail "$(basename "$out") differs from consumer_c: $(diff "$ref" "$out" | tr '\n' ' ')"
done
echo "consumer_against_install: C and C++ consumers built against $where with CMake and pkg-config agree"
