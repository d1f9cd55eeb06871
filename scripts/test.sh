#!/usr/bin/env bash
# The tests: set up, build, and run the whole suite through ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
build=${GRABCUT3D_BUILD_DIR:-$root/build}
cd "$build"
ctest --output-on-failure -j "${GRABCUT3D_JOBS:-2}" "$@"
