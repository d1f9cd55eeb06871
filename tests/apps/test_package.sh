#!/usr/bin/env bash
# test_package.sh BUILD CONSUMER [PYTHON SITE_DIR]: installs the build tree into a temporary
# prefix, then builds a consumer project against it with find_package(grabcut3d), builds the
# consumer's program again with pkg-config's flags alone (grabcut3d.pc), and, given the Python
# interpreter and the package's site directory (relative to the prefix), imports the installed
# Python module from there and segments the demo scene with it.
set -euo pipefail
build=$1
consumer=$2
python=${3:-}
site_dir=${4:-}
work=$(mktemp -d /tmp/grabcut3d_package_XXXXXX)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" > "$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
for program in consumer consumer_modules consumer_algorithm; do
  "$work/build/$program"
done

pc=$(find "$work/prefix" -name grabcut3d.pc)
[ -n "$pc" ] || { echo "FAIL: no grabcut3d.pc installed under the prefix"; exit 1; }
config=$(find "$work/prefix" -name grabcut3dConfig.cmake)
# lib/pkgconfig/grabcut3d.pc beside lib/cmake/grabcut3d/grabcut3dConfig.cmake
[ "$(dirname "$(dirname "$pc")")" = "$(dirname "$(dirname "$(dirname "$config")")")" ] ||
  { echo "FAIL: $pc is not beside the CMake package ($config)"; exit 1; }
export PKG_CONFIG_PATH=$(dirname "$pc")
flags=$(pkg-config --cflags --libs grabcut3d)
# Relocatable: the include directory is the prefix's, wherever the prefix is.
include=$(pkg-config --variable=includedir grabcut3d)
[ "$(realpath "$include")" = "$(realpath "$work/prefix/include")" ] ||
  { echo "FAIL: grabcut3d.pc's includedir $include is not the prefix's"; exit 1; }
# shellcheck disable=SC2086
c++ -std=c++17 -O1 "$consumer/main.cpp" $flags -o "$work/consumer_pkg_config" \
  > "$work/pkg_config_build.log" 2>&1 || { cat "$work/pkg_config_build.log"; exit 1; }
"$work/consumer_pkg_config"

if [ -n "$python" ]; then
  PYTHONPATH="$work/prefix/$site_dir" "$python" - "$work/prefix" <<'PY'
import os, sys
import grabcut3d
prefix = sys.argv[1]
assert grabcut3d.__file__.startswith(prefix), f"grabcut3d imported from {grabcut3d.__file__}"
for name in ("__init__.pyi", "py.typed", "_build.py"):
    assert os.path.exists(os.path.join(os.path.dirname(grabcut3d.__file__), name)), name
vertices, faces = grabcut3d.load_mesh("datasets/demo/scene.ply")
labels = grabcut3d.segment(vertices, faces, "datasets/demo/object_1.prompt.json")
assert 0 < labels.sum() < len(faces), labels.sum()
print(f"installed Python module: {labels.sum()} object faces of {len(faces)}")
PY
fi
