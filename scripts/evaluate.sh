#!/usr/bin/env bash
# Every figure of docs/evaluation.md: builds grabcut3d and grabcut3d_eval (Release,
# scripts/build.sh), generates the synthetic scenes, then runs the comparisons, the ablation
# and the rules per fold (scripts/cross_validate.py), and the corrective clicks into out/.
# Needs ../shared/datasets (OSD, PSB). Two streams at once (the OSD frames; the generated
# scenes and PSB), one thread each: about 25 minutes on the 2-core machine; then the overlays
# of the cases where ours loses most.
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

# The rules beyond the paper, each against the library's defaults, as --variant settings: gamma's
# reference box, the hidden and the plain depth reach, the occlusion join, the filter's place in
# the refinement, the stopping rule and the guard.
rules=(--variant "gamma_reference_10k: --gamma-reference-faces 10000"
  --variant "gamma_reference_40k: --gamma-reference-faces 40000"
  --variant "gamma_reference_80k: --gamma-reference-faces 80000"
  --variant "hidden_reach_0.5: --hidden-reach 0.5"
  --variant "hidden_reach_2: --hidden-reach 2"
  --variant "depth_reach_1: --depth-reach 1"
  --variant "depth_reach_2: --depth-reach 2"
  --variant "occlusion_m4c16: --occlusion-margin 4 --occlusion-continuity 16"
  --variant "occlusion_m16c64: --occlusion-margin 16 --occlusion-continuity 64"
  --variant "filter_after_refinement: --filter-after-refinement true"
  --variant "collapse_0.5: --collapse-ratio 0.5"
  --variant "collapse_0.9: --collapse-ratio 0.9"
  --variant "no_collapse_guard: --collapse-ratio 0"
  --variant "no_fallback: --fallback-span 0"
  --variant "fallback_0.3: --fallback-span 0.3"
  --variant "fallback_0.4: --fallback-span 0.4"
  --variant "fallback_0.5: --fallback-span 0.5")
ours=grabcut3d,grabcut3d_paper,grabcut3d_one_iteration,grabcut3d_without_visibility,grabcut3d_without_hole_bridge
ours=$ours,grabcut3d_without_normal_filter,grabcut3d_without_box_edge,grabcut3d_without_filtered_sigma_u
ours=$ours,grabcut3d_without_occlusion_join,grabcut3d_without_guard,grabcut3d_without_visible_span
ours=$ours,grabcut3d_without_box_scaled_gamma,grabcut3d_without_hidden_reach

osd_stream() {
  # 1. the comparison: every method on the protocol's box (and ours, LCCP on the tight box;
  #    ours on the depth and two-view prompts), ours on the jitters too
  "$E" --suite osd --data $D/osd --out out/osd --lccp-margin 0.1 \
    --methods box_only,grabcut3d,grabcut3d_colour,pcl_mincut,pcl_lccp --jitter --jitter-methods grabcut3d
  $CV out/osd/cases.csv > out/osd/folds.md
  $CV --prompt jitter out/osd/cases.csv > out/osd/folds_jitter.md
  # 2. the ablation (each idea off in turn, box prompt) and the rules (each against the defaults,
  #    every prompt)
  "$E" --suite osd --data $D/osd --out out/osd_ablation --ablation --methods $ours "${rules[@]}"
  $CV --baseline grabcut3d out/osd_ablation/cases.csv > out/osd_ablation/folds.md
  # the rules act on every prompt: each is chosen on the depth-limited, two-view and tight boxes too
  for prompt in two_views depth tight; do
    $CV --baseline grabcut3d --prompt $prompt out/osd_ablation/cases.csv > out/osd_ablation/folds_$prompt.md
  done
  # 3. corrective clicks: the simulated user, 5 clicks, the defaults
  "$E" --suite osd --data $D/osd --out out/osd_clicks --methods none --clicks 5
}

mesh_stream() {
  # 1. the comparisons
  "$E" --suite synthetic --data data/synthetic --out out/synthetic --jitter \
    --jitter-methods grabcut3d,pcl_lccp --mincut-sigma 0.02 --lccp-margin 0.1 --lccp-concavity 5
  "$E" --suite psb --data $D/psb --out out/psb --methods box_only,grabcut3d,pcl_mincut,pcl_lccp
  $CV out/psb/cases.csv > out/psb/folds.md
  # 2. the ablation and the rules
  "$E" --suite psb --data $D/psb --out out/psb_ablation --ablation --methods $ours "${rules[@]}"
  $CV --baseline grabcut3d out/psb_ablation/cases.csv > out/psb_ablation/folds.md
  "$E" --suite synthetic --data data/synthetic --out out/synthetic_ablation --ablation --methods $ours
  $CV --baseline grabcut3d out/synthetic_ablation/cases.csv > out/synthetic_ablation/folds.md
  # 3. corrective clicks
  "$E" --suite synthetic --data data/synthetic --out out/synthetic_clicks --methods none --clicks 5
  # 4. following object 1 through generated 100-frame recordings (docs/evaluation.md): learn
  # seeds 1-9 (the whole view and the refused fallback, together and alone, object seeds, the
  # old rule), the
  # parameters tried on seeds 1-5, then test seeds 10-13
  mkdir -p out/follow
  local old="old: --follow-gate 1e9 --follow-min-kept 0 --follow-whole-view 0 --follow-refuse-fallback false"
  python3 scripts/follow_recordings.py --cli "$build/apps/cli/grabcut3d" --work data/follow \
    --seeds 1,2,3,4,5,6,7,8,9 \
    --variant "whole_view_refuse: --follow-whole-view 0.9 --follow-refuse-fallback true" \
    --variant "whole_view: --follow-whole-view 0.9" --variant "refuse: --follow-refuse-fallback true" \
    --variant "seeds_0.1: --follow-seeds 0.1" --variant "$old" > out/follow/learn.md
  python3 scripts/follow_recordings.py --cli "$build/apps/cli/grabcut3d" --work data/follow \
    --seeds 1,2,3,4,5 --variant "gate_0.5: --follow-gate 0.5" --variant "gate_2: --follow-gate 2" \
    --variant "margin_0.1: --follow-box-margin 0.1" --variant "margin_0.25: --follow-box-margin 0.25" \
    --variant "reach_0.15: --follow-reach 0.15" --variant "reach_0.5: --follow-reach 0.5" \
    --variant "kept_0.3: --follow-min-kept 0.3" > out/follow/rules.md
  python3 scripts/follow_recordings.py --cli "$build/apps/cli/grabcut3d" --work data/follow \
    --seeds 10,11,12,13 --variant "whole_view_refuse: --follow-whole-view 0.9 --follow-refuse-fallback true" \
    --variant "$old" > out/follow/test.md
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
# The overlays of ours' five worst OSD objects (box prompt), for "Where ours loses".
mkdir -p data/osd_worst
rm -f data/osd_worst/*.pcd
awk -F, '$4 == "grabcut3d" && $5 == "box" { print $6, $1 }' out/osd/cases.csv | sort -g | head -5 |
  while read -r _ scene; do ln -sf "$root/$D/osd/$scene.pcd" data/osd_worst/; done
"$E" --suite osd --data data/osd_worst --out out/osd_worst --methods grabcut3d --images out/osd_worst/frames \
  > out/osd_worst.log 2>&1
echo "evaluate.sh: tables in out/{osd,synthetic,psb}/summary.md, per-fold tables in out/*/folds*.md," \
  "the ablation and the rules in out/*_ablation, clicks in out/*_clicks/clicks.md, following in" \
  "out/follow/{learn,rules,test}.md"
