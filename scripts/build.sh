#!/usr/bin/env bash
# Configures and builds one CMake preset (default: ci). Used by run_main.sh and run_tests.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-ci}
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
