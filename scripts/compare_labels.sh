#!/usr/bin/env bash
# Labels of two builds, compared case by case on every suite of the shared data:
#   scripts/compare_labels.sh OLD_BUILD NEW_BUILD [OUT]     (NEW_BUILD none: the old side alone)
# Each build's grabcut3d_eval writes a label digest (--label-digest: per prediction of ours and
# box_only, its size, object count and a hash of the labels) on the generated scenes (made by
# each build's own `grabcut3d generate`, compared byte for byte), the OSD frames (jittered boxes
# and the corrective clicks included) and the PSB models, with the ablation's variants; then the
# digests are compared. Exits 0 when every label of every case is the same, 1 with the differing
# lines otherwise, 2 when the data or a build is missing. About 25 minutes per build on the
# 2-core machine.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: compare_labels.sh OLD_BUILD NEW_BUILD [OUT]" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
D=${GRABCUT3D_DATASETS:-$root/../shared/datasets}
out=${3:-$root/out/compare_labels}
[ -d "$D/osd" ] && [ -d "$D/psb" ] || { echo "compare_labels.sh: $D/osd and $D/psb are needed" >&2; exit 2; }
ours=grabcut3d,grabcut3d_paper,grabcut3d_one_iteration,grabcut3d_without_visibility
ours=$ours,grabcut3d_without_hole_bridge,grabcut3d_without_normal_filter,grabcut3d_without_box_edge
ours=$ours,grabcut3d_without_filtered_sigma_u,box_only

digest() {  # build side
  local build=$1 side=$2 E=$1/apps/eval/grabcut3d_eval G=$1/apps/cli/grabcut3d
  [ -x "$E" ] && [ -x "$G" ] || { echo "compare_labels.sh: $E or $G is not built" >&2; exit 2; }
  local dir=$out/$side
  rm -rf "$dir" && mkdir -p "$dir/synthetic"
  for s in 1 3 6 8; do  # learn seeds 1, 3 and test seeds 6, 8 of scripts/evaluate.sh
    "$G" generate --out "$dir/synthetic/seed$s" --faces 100000 --seed "$s" --noise 0.1 > /dev/null
  done
  "$E" --suite synthetic --data "$dir/synthetic" --out "$dir/e1" --methods grabcut3d,box_only \
    --jitter --clicks 5 --label-digest "$dir/synthetic_jitter_clicks.txt" 2> /dev/null
  "$E" --suite synthetic --data "$dir/synthetic" --out "$dir/e2" --ablation --methods "$ours" \
    --label-digest "$dir/synthetic_ablation.txt" 2> /dev/null
  "$E" --suite osd --data "$D/osd" --out "$dir/e3" --methods grabcut3d,grabcut3d_colour,box_only \
    --jitter --clicks 5 --label-digest "$dir/osd_jitter_clicks.txt" 2> /dev/null
  "$E" --suite osd --data "$D/osd" --out "$dir/e4" --ablation --methods "$ours" \
    --label-digest "$dir/osd_ablation.txt" 2> /dev/null
  "$E" --suite psb --data "$D/psb" --out "$dir/e5" --ablation --methods "$ours" \
    --label-digest "$dir/psb_ablation.txt" 2> /dev/null
}

# GRABCUT3D_KEEP_OLD=1 keeps the old build's digests of an earlier run (one build to compare with
# several others).
if [ "${GRABCUT3D_KEEP_OLD:-0}" = 1 ] && [ -s "$out/old/psb_ablation.txt" ]; then
  echo "compare_labels.sh: keeping the old digests in $out/old"
else
  digest "$1" old
fi
[ "$2" = none ] && exit 0  # the old side alone
digest "$2" new
status=0
for s in 1 3 6 8; do
  for f in "$out/old/synthetic/seed$s"/*; do
    cmp -s "$f" "$out/new/synthetic/seed$s/$(basename "$f")" ||
      { echo "generated scene differs: seed$s/$(basename "$f")"; status=1; }
  done
done
for f in "$out"/old/*.txt; do
  name=$(basename "$f")
  lines=$(wc -l < "$f")
  [ "$lines" -gt 0 ] || { echo "$name: no prediction written"; status=1; continue; }
  if diff <(sort "$f") <(sort "$out/new/$name") > "$out/$name.diff"; then
    echo "$name: $lines predictions, all labels identical"
  else
    echo "$name: $(grep -c '^[<>]' "$out/$name.diff") differing lines (of $lines): $out/$name.diff"
    status=1
  fi
done
exit $status
