#!/usr/bin/env bash
# The unit tests, the CLI tests, the bad-input corpus and the fuzz smoke tests built with
# AddressSanitizer and UndefinedBehaviorSanitizer (build-sanitize/). Any report fails the run:
# the build stops at the first one (-fno-sanitize-recover=all) and ctest sees the failure.
# Leak checking is off: VTK and PCL keep singletons alive until exit, which LeakSanitizer reports
# as leaks of libraries we do not build; the rest of ASan and UBSan stay on.
# Left out, and why: the viewer tests (Mesa's software OpenGL is not built with ASan and is slow
# under it) and the installed-package test (it builds a separate consumer project).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${GRABCUT3D_SANITIZE_BUILD_DIR:-$root/build-sanitize}
"$root/scripts/setup.sh"
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DGRABCUT3D_SANITIZE=ON \
  > "$build/configure.log" 2>&1 || { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j "${GRABCUT3D_JOBS:-2}" --target \
  test_core test_synthetic test_evaluation test_cloud grabcut3d fuzz_prompt fuzz_segment fuzz_ply
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd "$build"
ctest --output-on-failure -j "${GRABCUT3D_JOBS:-2}" \
  -R '^(MeshGraph|BoxPrompt|BoxRegion|LargePageAllocator|MemoryBudget|ColourModel|ColourTerm|MeshColours|GrabCut3DCloud\.TheColourTerm|ClickPrompt|ClickSimulation|PlyReader|ComponentFilter|Visibility|EdgeWeights|DataTerm|Segmentation|MaxFlowTest|GrabCut3DMesh|Generated|PromptIo|LabelsIo|AtomicWrite|MeshIo|SyntheticScene|BinaryScores|ConsistencyError|ContingencyTable|CutDiscrepancy|HammingDistance|LabelTransfer|NormalizedProbabilisticRandIndex|ProbabilisticRandIndex|RandIndex|SegmentationComparison|CloudGraph|FrameCamera|OrganizedMesh\.Unorganized|OniRecording|NearestFramePairing|GrabCut3DCloud\.Missing|cli$|bad_inputs|fuzz_smoke)'
