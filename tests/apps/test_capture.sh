#!/usr/bin/env bash
# test_capture.sh CLI SHARED_DATASETS MODE: `grabcut3d capture` as a user runs it.
#   generated: a rendered capture of a generated scene (always runs): every frame's outputs,
#              the IoU against the per-pixel truth, the box following the object, --frame and
#              a single-file input.
#   osd:       real Kinect frames (OSD test0 and PCL's grabber sequence); exit 77 (ctest:
#              skipped) when SHARED_DATASETS is absent.
set -uo pipefail
cli=$1 shared=$2 mode=$3
work=$(mktemp -d /tmp/grabcut3d_capture_XXXXXX)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
run() { "$@" > "$work/out.txt" 2> "$work/err.txt" || fail "'$*' exited $?: $(tail -n 3 "$work/err.txt")"; }

# frame_outputs DIR N PIXELS: the five outputs of frame N are there and well-formed.
frame_outputs() {
  local dir=$1 n=$2 pixels=$3
  for suffix in object.ply object.pcd labels.txt png; do
    [ -s "$dir/frame_$n.$suffix" ] || fail "$dir/frame_$n.$suffix is missing or empty"
  done
  [ "$(wc -l < "$dir/frame_$n.labels.txt")" -eq "$pixels" ] || fail "frame $n: not one label per pixel"
  [ "$(head -c 8 "$dir/frame_$n.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
    fail "frame $n: the PNG is not a PNG"
  head -c 3 "$dir/frame_$n.object.ply" | grep -q ply || fail "frame $n: the PLY is not a PLY"
  grep -q '^DATA binary' "$dir/frame_$n.object.pcd" || fail "frame $n: the PCD is not a binary PCD"
}
# iou LABELS TRUTH K: IoU of the 0/1 labels against truth == K, line by line.
iou() {
  paste -d' ' "$1" "$2" | awk -v k="$3" '{ p = $1 == 1; t = $2 == k; i += p && t; u += p || t }
    END { printf "%.4f\n", u ? i / u : 1 }'
}

case $mode in
generated)
  run "$cli" generate --out "$work/scene" --faces 40000 --objects 3 --seed 2 --frames 5 --orbit 8 \
    --oni
  frames=$work/scene/frames
  rect=$(cat "$frames/rect.txt")
  run "$cli" capture --input "$frames" --rect "$rect" --all --output "$work/all"
  grep -q "frame 4 (" "$work/out.txt" || fail "--all did not report frame 4: $(cat "$work/out.txt")"
  for n in 0 1 2 3 4; do
    frame_outputs "$work/all" $n 307200
    value=$(iou "$work/all/frame_$n.labels.txt" "$frames/frame_00$n.truth.txt" 1)
    echo "frame $n: IoU $value"
    awk -v x="$value" 'BEGIN { exit !(x >= 0.9) }' || fail "frame $n: IoU $value < 0.9"
  done
  [ "$(grep -c '"object_points"' "$work/all/report.json")" -eq 5 ] || fail "report.json: not 5 frames"
  grep -q '"seconds"' "$work/all/report.json" || fail "report.json has no seconds"
  # Every frame's stage timings: read, mesh, graph, cut, write.
  for stage in read mesh graph cut write; do
    [ "$(grep -c "\"$stage\": " "$work/all/report.json")" -eq 5 ] ||
      fail "report.json: not 5 frames with a $stage timing"
  done
  grep -q '"whole_frame": false' "$work/all/report.json" ||
    fail "report.json: the PCD frames were meshed whole (their camera is the frame's)"
  # The box follows: frame 4's box is not frame 0's.
  first=$(tr -d ' \n' < "$work/all/report.json" | grep -o '"rect":\[[^]]*\]' | sed -n 2p)
  last=$(tr -d ' \n' < "$work/all/report.json" | grep -o '"rect":\[[^]]*\]' | sed -n 6p)
  [ -n "$first" ] && [ "$first" != "$last" ] || fail "the box did not move: $first / $last"
  # A frame of another size in mid-capture: a clear error naming it, the frames before it whole,
  # nothing of it written, and the report says where the capture stopped.
  mkdir -p "$work/sizes"
  cp "$frames/frame_000.pcd" "$work/sizes/a.pcd"
  cp "$frames/frame_001.pcd" "$work/sizes/b.pcd"
  awk 'BEGIN { printf "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
    printf "COUNT 1 1 1\nWIDTH 320\nHEIGHT 240\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 76800\nDATA ascii\n"
    for (v = 0; v < 240; v++) for (u = 0; u < 320; u++) printf "%f %f 1\n", (u - 160) / 262.5, (v - 120) / 262.5 }' \
    > "$work/sizes/c.pcd"
  if "$cli" capture --input "$work/sizes" --rect "$rect" --all --output "$work/sizes_out" \
    > "$work/out.txt" 2> "$work/err.txt"; then
    fail "a frame of another size mid-capture was accepted"
  fi
  grep -q "c.pcd: the frame is 320 x 240 where the first frame was 640 x 480" "$work/err.txt" ||
    fail "the size change is not named: $(cat "$work/err.txt")"
  for n in 0 1; do frame_outputs "$work/sizes_out" $n 307200; done
  [ ! -e "$work/sizes_out/frame_2.png" ] || fail "the frame of another size was written"
  tr -d ' \n' < "$work/sizes_out/report.json" | grep -q '"stopped":{"frame":2,' ||
    fail "report.json does not say where the capture stopped"
  # One frame of the folder, and a single file (its frame is 0).
  run "$cli" capture --input "$frames" --rect "$rect" --frame 2 --output "$work/one"
  frame_outputs "$work/one" 2 307200
  [ ! -e "$work/one/frame_0.png" ] || fail "--frame 2 wrote frame 0"
  run "$cli" capture --input "$frames/frame_003.pcd" --rect "$rect" --output "$work/file"
  frame_outputs "$work/file" 0 307200
  cmp -s "$work/file/frame_0.labels.txt" "$work/one/frame_2.labels.txt" &&
    fail "frame 3 and frame 2 gave the same labels"
  # Into a file, not a pipe: grep -q leaves at the first match, and a help text longer than
  # one write would then end the CLI with SIGPIPE (pipefail).
  run "$cli" capture --help
  grep -q -- "--all" "$work/out.txt" || fail "capture --help does not describe --all"
  grep -q -- "--colour-weight" "$work/out.txt" || fail "capture --help does not list the parameters"
  # The same frames as an OpenNI2 recording, read by OpenNI2's OniFile driver.
  [ -s "$frames/capture.oni" ] || fail "generate --oni wrote no capture.oni"
  run "$cli" capture --input "$frames/capture.oni" --rect "$rect" --all --output "$work/oni"
  for n in 0 1 2 3 4; do
    frame_outputs "$work/oni" $n 307200
    value=$(iou "$work/oni/frame_$n.labels.txt" "$frames/frame_00$n.truth.txt" 1)
    echo "frame $n from capture.oni: IoU $value"
    awk -v x="$value" 'BEGIN { exit !(x >= 0.9) }' || fail "capture.oni frame $n: IoU $value < 0.9"
  done
  # In real time: the recording's frames at its rate, those that came during work skipped and
  # counted (frame 0 is always processed).
  run "$cli" capture --input "$frames/capture.oni" --rect "$rect" --all --real-time --output "$work/rt"
  frame_outputs "$work/rt" 0 307200
  grep -q "frames processed (" "$work/out.txt" || fail "--real-time printed no rate: $(cat "$work/out.txt")"
  playback=$(tr -d ' \n' < "$work/rt/report.json" | grep -o '"playback":{[^}]*}')
  echo "$playback" | grep -q '"frames_delivered":5' || fail "--real-time: not 5 frames delivered: $playback"
  echo "$playback" | grep -q '"real_time":true' || fail "--real-time: not in real time: $playback"
  processed=$(ls "$work/rt" | grep -c '\.png$')
  skipped=$(echo "$playback" | grep -o '"frames_skipped":[0-9]*' | cut -d: -f2)
  [ $((processed + skipped)) -eq 5 ] || fail "--real-time: $processed written + $skipped skipped != 5"
  run "$cli" capture --input "$frames/capture.oni" --rect "$rect" --frame 3 --output "$work/oni3"
  frame_outputs "$work/oni3" 3 307200
  [ "$(ls "$work/oni3" | grep -c '\.png$')" -eq 1 ] || fail "--frame 3 of capture.oni wrote other frames"
  ;;
osd)
  [ -f "$shared/osd/test0.pcd" ] || { echo "SKIP: $shared/osd/test0.pcd is absent"; exit 77; }
  # test0's object 1 (the evaluation's box: its pixels' bounding rectangle + 15% per side).
  run "$cli" capture --input "$shared/osd/test0.pcd" --rect 272,189,444,393 --output "$work/osd"
  frame_outputs "$work/osd" 0 307200
  points=$(grep -c '^1$' "$work/osd/frame_0.labels.txt")
  echo "OSD test0 object 1: $points object points"
  [ "$points" -ge 12000 ] && [ "$points" -le 22000 ] || fail "OSD test0: $points object points"
  sequence=$shared/pcl/grabber_sequences
  if [ -d "$sequence" ]; then
    # The box on the floor beside the laptop, followed through three real frames.
    run "$cli" capture --input "$sequence" --rect 360,170,515,325 --all --output "$work/seq"
    cat "$work/out.txt"
    for n in 0 1 2; do frame_outputs "$work/seq" $n 307200; done
    grep -q '"lost": true' "$work/seq/report.json" && fail "the object was lost in the sequence"
  fi
  ;;
*)
  echo "unknown mode $mode"
  exit 2
  ;;
esac
[ "$failures" -eq 0 ] && echo "capture ($mode): all checks passed"
[ "$failures" -eq 0 ]
