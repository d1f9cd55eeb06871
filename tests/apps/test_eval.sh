#!/bin/bash
# test_eval.sh EVAL CLI SHARED_DATASETS SUITE: runs grabcut3d_eval on a tiny data set of the
# suite and checks its outputs. Exit 77 (ctest: skipped) when the real data is absent.
set -euo pipefail
eval_bin=$1 cli=$2 shared=$3 suite=$4 here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
check() { cmake -DOUT="$1" -DMETHODS="$2" -DMODELS="${3:-0}" -P "$here/check_eval_output.cmake"; }

case $suite in
synthetic)
  mkdir -p "$work/data"
  "$cli" generate --out "$work/data/scene6" --faces 4000 --objects 2 --seed 6 > /dev/null
  "$eval_bin" --suite synthetic --data "$work/data" --out "$work/out" --jitter 2> "$work/log"
  grep -q "grabcut3d (box): IoU" "$work/log" || { echo "no progress on stderr"; exit 1; }
  check "$work/out" "box_only;grabcut3d;grabcut3d_one_iteration;pcl_mincut;pcl_lccp;grabcut3d_two_views;grabcut3d_jitter"
  # --prompts: each case's boxes, which give the CLI the eval's IoU.
  "$eval_bin" --suite synthetic --data "$work/data" --out "$work/p" --methods grabcut3d --jitter \
    --prompts "$work/prompts" 2> /dev/null
  [ -f "$work/prompts/scene6_1_jitter0.prompt.json" ] || { echo "--prompts: no jitter0"; exit 1; }
  for object in 1 2; do
    eval_iou=$(awk -F, -v o=$object '$3 == o && $4 == "grabcut3d" && $5 == "box" { print $6 }' \
      "$work/p/cases.csv")
    cli_iou=$("$cli" segment --mesh "$work/data/scene6/scene.ply" --quiet \
      --prompt "$work/prompts/scene6_${object}_box.prompt.json" --labels "$work/labels.txt" \
      --truth "$work/data/scene6/scene.truth.txt" --object $object | sed -n 's/^IoU.*: //p')
    awk -v a="$eval_iou" -v b="$cli_iou" 'BEGIN { d = a - b; exit !(a != "" && d < 1e-3 && d > -1e-3) }' ||
      { echo "object $object: the eval's IoU $eval_iou, the CLI's on the written prompt $cli_iou"; exit 1; }
  done
  # Bad input: exit 2, a message naming the problem, nothing written.
  for args in "--suite nope --data $work/data --out $work/bad1" \
              "--suite synthetic --data $work/missing --out $work/bad2" \
              "--suite osd --data $work/data --out $work/bad3"; do
    set +e
    "$eval_bin" $args 2> "$work/err"
    status=$?
    set -e
    [ $status -eq 2 ] || { echo "exit $status for $args"; exit 1; }
    grep -q "grabcut3d_eval: " "$work/err" || { echo "no message for $args"; exit 1; }
  done
  [ ! -e "$work/bad2/summary.json" ] && [ ! -e "$work/bad3/summary.json" ]
  # The click protocol alone: two clicks per case, the tables, IoU after 0, 1, 2 clicks.
  "$eval_bin" --suite synthetic --data "$work/data" --out "$work/clicks" --methods none \
    --clicks 2 2> "$work/clicks.log"
  grep -q "clicks: IoU" "$work/clicks.log" || { echo "no click progress on stderr"; exit 1; }
  grep -q "| test | 2 | " "$work/clicks/clicks.md" || { echo "clicks.md lacks the test row"; exit 1; }
  grep -q "NoC@90" "$work/clicks/clicks.md" || { echo "clicks.md lacks NoC@90"; exit 1; }
  [ "$(head -n 1 "$work/clicks/clicks.csv" | tr ',' '\n' | grep -c '^iou_')" -eq 3 ] ||
    { echo "clicks.csv: not three IoU columns"; exit 1; }
  # Every row has the header's number of fields (the error field is the last, empty here).
  awk -F, 'NR == 1 { n = NF } NR > 1 && NF != n { bad = 1 } END { exit bad }' \
    "$work/clicks/clicks.csv" || { echo "clicks.csv: rows and header disagree"; exit 1; }
  for args in "--clicks 0" "--clicks 99" "--clicks 2 --click-radius -1"; do
    set +e
    "$eval_bin" --suite synthetic --data "$work/data" --out "$work/bad4" --methods none $args \
      2> "$work/err"
    status=$?
    set -e
    [ $status -eq 2 ] || { echo "exit $status for $args"; exit 1; }
  done
  ;;
osd)
  [ -f "$shared/osd/test0.pcd" ] || { echo "SKIP: $shared/osd/test0.pcd is absent"; exit 77; }
  mkdir -p "$work/data" && ln -s "$shared/osd/test0.pcd" "$work/data/"
  "$eval_bin" --suite osd --data "$work/data" --out "$work/out" \
    --methods box_only,grabcut3d,grabcut3d_colour,pcl_lccp 2> "$work/log"
  check "$work/out" "box_only;grabcut3d;grabcut3d_colour;pcl_lccp;grabcut3d_depth;grabcut3d_two_views"
  ;;
psb)
  [ -f "$shared/psb/off/1.off" ] || { echo "SKIP: $shared/psb/off/1.off is absent"; exit 77; }
  mkdir -p "$work/data/off" "$work/data/seg"
  ln -s "$shared/psb/off/1.off" "$work/data/off/" && ln -s "$shared/psb/seg/1" "$work/data/seg/"
  "$eval_bin" --suite psb --data "$work/data" --out "$work/out" \
    --methods box_only,grabcut3d 2> "$work/log"
  check "$work/out" "box_only;grabcut3d" 1
  [ -f "$work/out/models.csv" ]
  ;;
esac
echo "grabcut3d_eval --suite $suite: outputs well-formed"
