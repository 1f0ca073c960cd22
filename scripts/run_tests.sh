#!/usr/bin/env bash
# Sets up, builds (warnings as errors) and runs every host test with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh ci
ctest --preset ci -j "$(nproc)"
