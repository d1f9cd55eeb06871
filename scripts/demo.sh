#!/usr/bin/env bash
# The demo: set up, build, extract the mug from the bundled scene with its box prompt, and
# render it (out/demo/object.png; under xvfb-run when there is no X display).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh" grabcut3d
build=${GRABCUT3D_BUILD_DIR:-$root/build}
out=${GRABCUT3D_DEMO_OUT:-$root/out/demo}
mkdir -p "$out"
scene=$root/datasets/demo
"$build/apps/cli/grabcut3d" segment \
  --mesh "$scene/scene.ply" --prompt "$scene/object_1.prompt.json" \
  --truth "$scene/scene.truth.txt" --object 1 \
  --labels "$out/object.labels.txt" --output "$out/object.ply" --report "$out/report.json"
# The picture: the mug in orange, the rest dimmed, the box outlined, seen through its camera.
render=("$build/apps/cli/grabcut3d" render --mesh "$scene/scene.ply" --labels "$out/object.labels.txt"
  --prompt "$scene/object_1.prompt.json" --png "$out/object.png")
if [ -n "${DISPLAY:-}" ]; then
  "${render[@]}"
else
  xvfb-run -a "${render[@]}"
fi
