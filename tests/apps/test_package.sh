#!/usr/bin/env bash
# Installs the build tree into a temporary prefix and builds a consumer project against it
# with find_package(grabcut3d).
set -euo pipefail
build=$1
consumer=$2
work=$(mktemp -d /tmp/grabcut3d_package_XXXXXX)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" > "$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
for program in consumer consumer_modules consumer_algorithm; do
  "$work/build/$program"
done
