#!/usr/bin/env bash
# Every figure of docs/evaluation.md: builds grabcut3d and grabcut3d_eval (Release, scripts/build.sh),
# generates the synthetic scenes, runs the learn-part sweeps, the three suites and the
# corrective-click protocol into out/. Needs ../shared/datasets (OSD, PSB). About 42 minutes on
# the 2-core machine, single thread.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/build.sh grabcut3d grabcut3d_eval
build=${GRABCUT3D_BUILD_DIR:-$root/build}
E=$build/apps/eval/grabcut3d_eval
D=../shared/datasets
[ -d "$D/osd" ] && [ -d "$D/psb" ] || { echo "evaluate.sh: $D/osd and $D/psb are needed" >&2; exit 2; }
mkdir -p data/synthetic data/osd_learn data/osd_test
# synthetic: learn = odd seeds, test = even seeds (disjoint from the unit tests' seeds 2 and 4)
for s in 1 3 5 7 6 8 10 12; do
  [ -f data/synthetic/seed$s/scene.ply ] ||
    "$build/apps/cli/grabcut3d" generate --out data/synthetic/seed$s --faces 100000 --seed $s --noise 0.1 > /dev/null
done
ln -sf "$root/$D"/osd/learn*.pcd data/osd_learn/
ln -sf "$root/$D"/osd/test*.pcd data/osd_test/
# 1. learn-part sweeps: ours (gamma, sigma_u, sigma_v) and the peers' parameters
"$E" --suite osd --data data/osd_learn --out out/osd_sweep --methods none --sweep --tune-peers
"$E" --suite synthetic --data data/synthetic --out out/synthetic_sweep --methods none --sweep --tune-peers
# 2. the comparisons: ours with the library defaults, the peers with their learn-part parameters
"$E" --suite osd --data $D/osd --out out/osd --jitter --images out/osd/frames --lccp-margin 0.1
"$E" --suite synthetic --data data/synthetic --out out/synthetic --jitter \
  --mincut-sigma 0.02 --lccp-margin 0.1 --lccp-concavity 5
"$E" --suite psb --data $D/psb --out out/psb \
  --methods box_only,grabcut3d,grabcut3d_one_iteration,grabcut3d_paper,pcl_mincut,pcl_lccp
# 3. the colour term's weight on the OSD learn frames, and the test frames reported apart
for w in 0 0.25 0.5 1 2 4 8; do
  for part in learn test; do
    "$E" --suite osd --data data/osd_$part --out out/osd_colour_${part}_$w --methods grabcut3d_given \
      --colour-weight $w
  done
done
# 4. the ablation: ours with each idea beyond the paper off in turn (docs/evaluation.md, "Ablation")
#    (with LCCP at its learn-part parameters beside them)
ours=grabcut3d,grabcut3d_paper,grabcut3d_one_iteration,grabcut3d_without_visibility,grabcut3d_without_hole_bridge
ours=$ours,grabcut3d_without_normal_filter,grabcut3d_without_box_edge,grabcut3d_without_filtered_sigma_u
ours=$ours,pcl_lccp
"$E" --suite osd --data $D/osd --out out/osd_ablation --ablation --jitter --methods $ours,grabcut3d_colour \
  --lccp-margin 0.1
"$E" --suite synthetic --data data/synthetic --out out/synthetic_ablation --ablation --jitter --methods $ours \
  --lccp-margin 0.1 --lccp-concavity 5
"$E" --suite psb --data $D/psb --out out/psb_ablation --ablation --methods $ours
# 5. the box-edge prior's flood threshold, the normal filter's passes and sigma_u's factor on
#    filtered surfaces, on the OSD learn frames
for t in 1 1.5 2 2.5 3; do
  "$E" --suite osd --data data/osd_learn --out out/osd_box_edge_$t --methods grabcut3d_given --box-edge $t
done
for n in 0 8 16 32 64; do
  "$E" --suite osd --data data/osd_learn --out out/osd_normal_filter_$n --methods grabcut3d_given \
    --normal-filter $n --box-edge 0
done
for f in 1 1.5 2 3 4; do
  "$E" --suite osd --data data/osd_learn --out out/osd_filtered_sigma_u_$f --methods grabcut3d_given \
    --filtered-sigma-u $f --jitter
done
# 6. corrective clicks: the simulated user (5 clicks) with the defaults, then the ablation
"$E" --suite osd --data $D/osd --out out/osd_clicks --methods none --clicks 5
"$E" --suite synthetic --data data/synthetic --out out/synthetic_clicks --methods none --clicks 5
for r in 0 3; do
  "$E" --suite osd --data $D/osd --out out/osd_clicks_r$r --methods none --clicks 5 --click-radius $r
  "$E" --suite synthetic --data data/synthetic --out out/synthetic_clicks_r$r --methods none \
    --clicks 5 --click-radius $r
done
"$E" --suite osd --data $D/osd --out out/osd_clicks_r3_crease2 --methods none --clicks 5 \
  --click-radius 3 --click-crease 2
"$E" --suite synthetic --data data/synthetic --out out/synthetic_clicks_r3_crease2 --methods none \
  --clicks 5 --click-radius 3 --click-crease 2
for b in 1 2; do
  "$E" --suite osd --data $D/osd --out out/osd_clicks_reach$b --methods none --clicks 5 \
    --click-background-reach $b
  "$E" --suite synthetic --data data/synthetic --out out/synthetic_clicks_reach$b --methods none \
    --clicks 5 --click-background-reach $b
done
echo "evaluate.sh: tables in out/{osd,synthetic,psb}/summary.md, sweeps in out/*_sweep/sweep.md," \
  "the ablation in out/*_ablation/summary.md, clicks in out/*_clicks*/clicks.md"
