#!/usr/bin/env bash
# The tests labelled unit, apps and python (tests/CMakeLists.txt says what each label holds) built with
# AddressSanitizer and UndefinedBehaviorSanitizer (build-sanitize/). Any report fails the run:
# the build stops at the first one (-fno-sanitize-recover=all) and ctest sees the failure.
# Leak checking is off: VTK and PCL keep singletons alive until exit, which LeakSanitizer reports
# as leaks of libraries we do not build; the rest of ASan and UBSan stay on.
# Left out by label: viewer (Mesa's software OpenGL is not built with ASan and is slow under it)
# and slow (builds of other projects: the installed package's consumer, the algorithm alone).
# The Python tests run Debian's interpreter with the ASan and UBSan runtimes preloaded
# (tests/python/CMakeLists.txt); where the Python module is not built, their one ctest entry
# says why and is skipped.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${GRABCUT3D_SANITIZE_BUILD_DIR:-$root/build-sanitize}
"$root/scripts/setup.sh"
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DGRABCUT3D_SANITIZE=ON \
  > "$build/configure.log" 2>&1 || { cat "$build/configure.log" >&2; exit 1; }
# The programs the unit and apps tests run (the viewer's are not needed).
cmake --build "$build" -j "${GRABCUT3D_JOBS:-2}" --target \
  test_algorithm test_mesh test_io test_synthetic test_evaluation test_cloud test_parameter_options \
  grabcut3d grabcut3d_eval fuzz_prompt fuzz_segment fuzz_ply
# The Python module, where pybind11 and Python's headers are found (its CMakeLists.txt).
targets=$(cmake --build "$build" --target help)
if grep -q grabcut3d_python <<< "$targets"; then
  cmake --build "$build" -j "${GRABCUT3D_JOBS:-2}" --target grabcut3d_python
fi
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd "$build"
ctest --output-on-failure -j "${GRABCUT3D_JOBS:-2}" -L '^(unit|apps|python)$'
