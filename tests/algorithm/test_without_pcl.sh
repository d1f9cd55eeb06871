#!/usr/bin/env bash
# The algorithm module without PCL or VTK: configures the project with GRABCUT3D_ALGORITHM_ONLY
# and both packages made unfindable, builds the module, its header test and its tests, and runs
# them. Usage: test_without_pcl.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$1 build=$2
mkdir -p "$build"
cmake -S "$source_dir" -B "$build" -DCMAKE_BUILD_TYPE=Release -DGRABCUT3D_ALGORITHM_ONLY=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_PCL=ON -DCMAKE_DISABLE_FIND_PACKAGE_VTK=ON > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "${GRABCUT3D_JOBS:-2}" --target test_algorithm algorithm_headers
# No PCL or VTK include path reached a compile command of the module or its tests.
if grep -rlE -- "(-I|-isystem )[^ ]*(pcl|vtk)" "$build/modules" "$build/tests" --include=flags.make; then
  echo "a PCL or VTK include path in the flags above"; exit 1
fi
cd "$build"
ctest --output-on-failure -j "${GRABCUT3D_JOBS:-2}" -L unit
