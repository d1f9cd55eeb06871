#!/usr/bin/env bash
# Every figure of docs/evaluation.md: builds grabcut3d and grabcut3d_eval (Release,
# scripts/build.sh), generates the synthetic scenes, then runs the comparisons, the per-fold
# cross-validation of the rules and the ablation, the colour term's weights and the corrective
# clicks into out/. Needs ../shared/datasets (OSD, PSB). Two streams at once (the OSD frames;
# the generated scenes and PSB), one thread each: about 75 minutes on the 2-core machine.
# GRABCUT3D_EVAL_STREAMS=1 runs them one after the other.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/build.sh grabcut3d grabcut3d_eval
build=${GRABCUT3D_BUILD_DIR:-$root/build}
E=$build/apps/eval/grabcut3d_eval
D=../shared/datasets
CV="python3 scripts/cross_validate.py"
[ -d "$D/osd" ] && [ -d "$D/psb" ] || { echo "evaluate.sh: $D/osd and $D/psb are needed" >&2; exit 2; }
mkdir -p data/synthetic data/osd_learn data/osd_test out
# synthetic: learn = odd seeds, test = even seeds (disjoint from the unit tests' seeds 2 and 4)
for s in 1 3 5 7 6 8 10 12; do
  [ -f data/synthetic/seed$s/scene.ply ] ||
    "$build/apps/cli/grabcut3d" generate --out data/synthetic/seed$s --faces 100000 --seed $s --noise 0.1 > /dev/null
done
ln -sf "$root/$D"/osd/learn*.pcd data/osd_learn/
ln -sf "$root/$D"/osd/test*.pcd data/osd_test/

# The rules beyond the paper, each against the library's defaults, as --variant settings: the
# occlusion join, the filter's place in the refinement, the stopping rule and the guard.
rules=(--variant "defaults: --max-iterations 10"
  --variant "no_occlusion_join: --occlusion-margin 0"
  --variant "occlusion_m4c16: --occlusion-margin 4 --occlusion-continuity 16"
  --variant "occlusion_m16c64: --occlusion-margin 16 --occlusion-continuity 64"
  --variant "filter_after_refinement: --filter-after-refinement true"
  --variant "one_iteration: --max-iterations 1"
  --variant "iterations_2: --max-iterations 2"
  --variant "collapse_0.5: --collapse-ratio 0.5"
  --variant "collapse_0.9: --collapse-ratio 0.9"
  --variant "no_collapse_guard: --collapse-ratio 0"
  --variant "no_fallback: --fallback-span 0"
  --variant "fallback_0.1: --fallback-span 0.1"
  --variant "fallback_0.3: --fallback-span 0.3")
ours=grabcut3d,grabcut3d_paper,grabcut3d_one_iteration,grabcut3d_without_visibility,grabcut3d_without_hole_bridge
ours=$ours,grabcut3d_without_normal_filter,grabcut3d_without_box_edge,grabcut3d_without_filtered_sigma_u
ours=$ours,grabcut3d_without_occlusion_join,grabcut3d_without_guard

osd_stream() {
  # 1. the comparison: every method, the protocol's box, the other prompts and the jitters
  "$E" --suite osd --data $D/osd --out out/osd --jitter --images out/osd/frames --lccp-margin 0.1
  $CV out/osd/cases.csv > out/osd/folds.md
  $CV --prompt jitter out/osd/cases.csv > out/osd/folds_jitter.md
  # 2. the rules and the ablation, per fold (learn) and on the test frames apart
  "$E" --suite osd --data $D/osd --out out/osd_rules --methods none "${rules[@]}"
  $CV --baseline variant_defaults out/osd_rules/cases.csv > out/osd_rules/folds.md
  "$E" --suite osd --data $D/osd --out out/osd_ablation --ablation --methods $ours,grabcut3d_colour,pcl_lccp \
    --lccp-margin 0.1
  $CV --baseline grabcut3d out/osd_ablation/cases.csv > out/osd_ablation/folds.md
  # 3. the colour term's weight, learn and test frames apart
  for w in 0 0.5 1 2 4; do
    "$E" --suite osd --data $D/osd --out out/osd_colour_$w --methods grabcut3d_given --colour-weight $w
  done
  # 4. corrective clicks: the simulated user, 5 clicks, the defaults
  "$E" --suite osd --data $D/osd --out out/osd_clicks --methods none --clicks 5
}

mesh_stream() {
  # 1. the comparisons
  "$E" --suite synthetic --data data/synthetic --out out/synthetic --jitter \
    --mincut-sigma 0.02 --lccp-margin 0.1 --lccp-concavity 5
  "$E" --suite psb --data $D/psb --out out/psb \
    --methods box_only,grabcut3d,grabcut3d_one_iteration,grabcut3d_paper,pcl_mincut,pcl_lccp
  $CV out/psb/cases.csv > out/psb/folds.md
  # 2. the rules and the ablation
  "$E" --suite psb --data $D/psb --out out/psb_rules --methods none "${rules[@]}"
  $CV --baseline variant_defaults out/psb_rules/cases.csv > out/psb_rules/folds.md
  "$E" --suite psb --data $D/psb --out out/psb_ablation --ablation --methods $ours
  $CV --baseline grabcut3d out/psb_ablation/cases.csv > out/psb_ablation/folds.md
  "$E" --suite synthetic --data data/synthetic --out out/synthetic_ablation --ablation --jitter --methods $ours
  $CV --baseline grabcut3d out/synthetic_ablation/cases.csv > out/synthetic_ablation/folds.md
  # 4. corrective clicks
  "$E" --suite synthetic --data data/synthetic --out out/synthetic_clicks --methods none --clicks 5
}

if [ "${GRABCUT3D_EVAL_STREAMS:-2}" -ge 2 ]; then
  osd_stream > out/osd_stream.log 2>&1 &
  osd=$!
  mesh_stream > out/mesh_stream.log 2>&1 || { echo "evaluate.sh: see out/mesh_stream.log" >&2; exit 1; }
  wait $osd || { echo "evaluate.sh: see out/osd_stream.log" >&2; exit 1; }
else
  osd_stream > out/osd_stream.log 2>&1
  mesh_stream > out/mesh_stream.log 2>&1
fi
echo "evaluate.sh: tables in out/{osd,synthetic,psb}/summary.md, per-fold tables in out/*/folds*.md," \
  "the rules in out/*_rules, the ablation in out/*_ablation, clicks in out/*_clicks/clicks.md"
