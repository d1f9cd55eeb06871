#!/usr/bin/env bash
# Configures and builds grabcut3d in Release into build/ (or $GRABCUT3D_BUILD_DIR); the
# arguments, if any, are the targets to build (default: everything).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${GRABCUT3D_BUILD_DIR:-$root/build}
jobs=${GRABCUT3D_JOBS:-2}
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > "$build/configure.log" 2>&1 || {
  cat "$build/configure.log" >&2
  exit 1
}
targets=()
for target in "$@"; do targets+=(--target "$target"); done
cmake --build "$build" -j "$jobs" "${targets[@]}"
