#!/usr/bin/env bash
# The bad-input corpus: each case is a file (or prompt) a user might feed the CLI, with its
# expected outcome: a correct result (exit 0), or exit status 2 with a message that names the
# file and the problem. No case may crash (any other status), and a failed run writes nothing.
set -uo pipefail
cli=$1
source_dir=$2
viewer=${3:-}  # grabcut3d_viewer, when built: its loader gets the bad files too
work=$(mktemp -d /tmp/grabcut3d_bad_XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
passed=0
failed=0
prompt=$source_dir/datasets/demo/object_1.prompt.json

# check NAME STATUS PHRASE MESH PROMPT [extra args]
check() {
  local name=$1 status=$2 phrase=$3 mesh=$4 prompt_file=$5
  shift 5
  rm -f labels.txt
  "$cli" segment --mesh "$mesh" --prompt "$prompt_file" --labels labels.txt "$@" \
    > out.txt 2> err.txt
  local got=$?
  local ok=1
  if [ "$got" -ne "$status" ]; then
    echo "FAIL $name: exit $got, expected $status: $(tail -n 2 err.txt)"
    ok=0
  elif [ -n "$phrase" ] && ! grep -qF -- "$phrase" err.txt out.txt; then
    echo "FAIL $name: the message does not say '$phrase': $(tail -n 2 err.txt)"
    ok=0
  elif [ "$status" -eq 2 ] && [ -e labels.txt ]; then
    echo "FAIL $name: a failed run wrote labels.txt"
    ok=0
  elif [ "$status" -eq 0 ] && [ "$(wc -l < labels.txt)" -ne "$(faces_of "$mesh")" ]; then
    echo "FAIL $name: not one label per face"
    ok=0
  fi
  if [ "$ok" -eq 1 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
}
faces_of() {
  case "$1" in
    *.vtk) sed -n 's/^POLYGONS \([0-9]*\) .*/\1/p' "$1" | head -n 1 ;;
    *) sed -n 's/^element face \([0-9]*\)/\1/p' "$1" | head -n 1 ;;
  esac
}

# An ascii PLY: ply_file NAME VERTEX_LINES FACE_LINES (counts taken from the lines given).
ply_file() {
  local name=$1 vertices=$2 faces=$3
  {
    printf 'ply\nformat ascii 1.0\nelement vertex %d\n' "$(printf '%s' "$vertices" | grep -c .)"
    printf 'property float x\nproperty float y\nproperty float z\n'
    printf 'element face %d\nproperty list uchar int vertex_indices\nend_header\n' \
      "$(printf '%s' "$faces" | grep -c .)"
    printf '%s\n' "$vertices"
    [ -n "$faces" ] && printf '%s\n' "$faces"
  } > "$name"
}

# A prompt looking down at the unit square from 2 m above, its box over the whole square.
cat > top.json <<'JSON'
{"boxes":[{"camera":{"width":640,"height":480,"fx":525,"fy":525,"cx":319.5,"cy":239.5,
"world_to_camera":[[1,0,0,-0.5],[0,-1,0,0.5],[0,0,-1,2],[0,0,0,1]]},"rect":[100,20,540,460]}]}
JSON
square='0 0 0
1 0 0
1 1 0
0 1 0'

# --- meshes -----------------------------------------------------------------------------------
: > empty.ply
check empty_file 2 "empty.ply" empty.ply top.json
ply_file zero_faces.ply "$square" ""
check zero_faces 2 "no faces" zero_faces.ply top.json
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' > points.obj
check only_points 2 "points.obj" points.obj top.json
ply_file nan.ply "0 0 0
1 0 0
nan 1 0
0 1 0" "3 0 1 2
3 0 2 3"
check nan_coordinate 2 "nan.ply: vertex 2 has a non-finite coordinate" nan.ply top.json
ply_file inf.ply "0 0 0
1 0 inf
1 1 0
0 1 0" "3 0 1 2
3 0 2 3"
check infinite_coordinate 2 "inf.ply: vertex 1" inf.ply top.json
ply_file degenerate.ply "$square
0.5 0.5 0" "3 0 1 2
3 0 2 3
3 0 4 2"
check zero_area_face 0 "" degenerate.ply top.json
ply_file repeated.ply "$square" "3 0 1 2
3 0 2 3
3 1 1 2"
check repeated_vertex 0 "" repeated.ply top.json
ply_file duplicate.ply "$square" "3 0 1 2
3 0 2 3
3 0 2 3"
check duplicate_faces 0 "" duplicate.ply top.json
ply_file range.ply "$square" "3 0 1 2
3 0 2 7"
check index_out_of_range 2 "range.ply: face 1 names vertex 7" range.ply top.json
ply_file ngons.ply "$square
2 0 0
2 1 0
1.5 2 0" "4 0 1 2 3
4 1 4 5 2
4 2 5 6 3"
check ngons_and_mixed 0 "" ngons.ply top.json
ply_file fins.ply "$square
0.5 0.5 1
0.5 0.5 -1" "3 0 1 2
3 0 2 3
3 0 2 4
3 0 2 5"
check nonmanifold_edge 0 "" fins.ply top.json
ply_file bowtie.ply "$square
0.5 0.5 0
2 0.5 0.5
2 0.6 -0.5" "3 0 1 4
3 1 2 4
3 4 5 6"
check nonmanifold_vertex 0 "" bowtie.ply top.json
ply_file flipped.ply "$square" "3 0 1 2
3 0 3 2"
check inconsistent_orientation 0 "" flipped.ply top.json
ply_file parts.ply "$square
0.2 0.2 0.5
0.4 0.2 0.5
0.3 0.4 0.5" "3 0 1 2
3 0 2 3
3 4 5 6"
check disconnected_components 0 "" parts.ply top.json
ply_file isolated.ply "$square
0.5 0.5 3" "3 0 1 2
3 0 2 3"
check isolated_vertex 0 "" isolated.ply top.json
# Binary PLY cut short, and a header claiming more faces than follow.
head -c 600000 "$source_dir/datasets/demo/scene.ply" > truncated.ply
check truncated_binary 2 "truncated.ply" truncated.ply "$prompt"
ply_file lies.ply "$square" "3 0 1 2
3 0 2 3"
sed -i 's/^element face 2/element face 5/' lies.ply
check header_lies 2 "lies.ply" lies.ply top.json
# A header claiming two billion faces in a few bytes: refused before anything is allocated.
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 2000000000\nproperty list uchar int vertex_indices\nend_header\n' > huge.ply
head -c 36 /dev/zero >> huge.ply
check header_claims_too_much 2 "huge.ply: the PLY header declares 3 vertex, 2000000000 face" huge.ply top.json
cp "$source_dir/datasets/demo/scene.ply" scene.xyz
check unknown_extension 2 "unknown mesh extension '.xyz'" scene.xyz top.json
check missing_file 2 "missing.ply: No such file" missing.ply top.json
check path_through_file 2 "empty.ply/x.ply: Not a directory" empty.ply/x.ply top.json
mkdir folder.ply
check directory 2 "folder.ply: is a directory" folder.ply top.json
# Legacy VTK and binary STL headers whose counts the file cannot hold: refused before VTK
# allocates for them.
vtk_square() {  # vtk_square NAME POINTS_LINE POLYGONS_LINE
  printf '# vtk DataFile Version 4.2\nsquare\nASCII\nDATASET POLYDATA\n%s\n' "$2" > "$1"
  printf '%s\n' "$square" >> "$1"
  printf '%s\n3 0 1 2\n3 0 2 3\n' "$3" >> "$1"
}
vtk_square square.vtk "POINTS 4 float" "POLYGONS 2 8"
check vtk_honest 0 "" square.vtk top.json
vtk_square points_lie.vtk "POINTS 1000000000 float" "POLYGONS 2 8"
check vtk_points_lie 2 "points_lie.vtk: the VTK header line 'POINTS 1000000000 float' needs at least" points_lie.vtk top.json
vtk_square polygons_lie.vtk "POINTS 4 float" "POLYGONS 2 2000000000"
check vtk_polygons_lie 2 "polygons_lie.vtk: the VTK header line 'POLYGONS 2 2000000000' needs at least" \
  polygons_lie.vtk top.json
{ head -c 80 /dev/zero; printf '\x40\x42\x0f\x00'; head -c 50 /dev/zero; } > short.stl
check stl_count_lies 2 "short.stl: the binary STL header declares 1000000 triangles" short.stl top.json
# Files that fit on the disk but not in the memory (GRABCUT3D_MEMORY_LIMIT stands in for a
# small machine; the OBJ is sparse, it takes no disk space).
truncate -s 8G big.obj
GRABCUT3D_MEMORY_LIMIT=1073741824 check obj_beyond_memory 2 \
  "big.obj: reading it needs at least 2048 MiB of memory, but only 1024 MiB are available" \
  big.obj top.json
rm -f big.obj
GRABCUT3D_MEMORY_LIMIT=100000 check ply_beyond_memory 2 "scene.ply: reading it needs at least" \
  "$source_dir/datasets/demo/scene.ply" "$prompt"
GRABCUT3D_MEMORY_LIMIT=lots check memory_limit_malformed 2 \
  "GRABCUT3D_MEMORY_LIMIT: expected a number of bytes, got 'lots'" square.vtk top.json
ply_file square.ply "$square" "3 0 1 2
3 0 2 3"

# --- prompts ----------------------------------------------------------------------------------
printf '{"boxes": [{"camera": ' > malformed.json
check prompt_malformed 2 "malformed.json: malformed JSON" square.ply malformed.json
printf '{"boxes": [{"rect": [0, 0, 10, 10]}]}' > nocamera.json
check prompt_missing_field 2 "nocamera.json: boxes[0]: missing field \"camera\"" square.ply nocamera.json
sed 's/"fx":525/"fx":"525"/' top.json > types.json
check prompt_wrong_type 2 "types.json: boxes[0].camera.fx: expected a number" square.ply types.json
sed 's/"rect":\[100,20,540,460\]/"rect":[700,500,900,600]/' top.json > outside.json
check rect_outside_image 2 "outside.json: box 0: rect lies wholly outside" square.ply outside.json
sed 's/"rect":\[100,20,540,460\]/"rect":[540,20,100,460]/' top.json > inverted.json
check rect_inverted 2 "inverted" square.ply inverted.json
sed 's/"rect":\[100,20,540,460\]/"rect":[100,20,100,460]/' top.json > zero.json
check rect_zero_size 2 "zero-size" square.ply zero.json
sed 's/"fx":525/"fx":0/' top.json > focal.json
check focal_not_positive 2 "focal.json: box 0: camera fx and fy must be finite and positive" square.ply focal.json
sed 's/\[0,0,-1,2\]/[0,0,0,2]/' top.json > singular.json
check singular_pose 2 "singular.json: box 0: world_to_camera is singular" square.ply singular.json
sed 's/"rect":\[100,20,540,460\]/"rect":[0,0,20,20]/' top.json > nothing.json
check box_holds_no_face 2 "no face of square.ply lies inside" square.ply nothing.json
check box_holds_every_face 0 "object: 2" square.ply top.json
sed 's/"rect":\[100,20,540,460\]/"rect":[100,20,300,460]/' top.json > left.json
sed 's/"rect":\[100,20,540,460\]/"rect":[340,20,540,460]/' top.json > right.json
sed -n '1,2p' left.json | tr -d '\n' | sed 's/]}$//' > both.json
printf ',' >> both.json
sed -n '1,2p' right.json | tr -d '\n' | sed 's/^{"boxes":\[//' >> both.json
check frusta_do_not_intersect 2 "no face of square.ply lies inside" square.ply both.json

# --- the viewer's loader -----------------------------------------------------------------------
# The viewer reads and checks the scene and the prompt before it opens a window, so these
# need no display (DISPLAY is unset: a file that got past the checks would end in the
# no-display error instead, and fail the phrase test).
check_viewer() {
  local name=$1 phrase=$2
  shift 2
  env -u DISPLAY "$viewer" "$@" --exit > out.txt 2> err.txt
  local got=$?
  if [ "$got" -ne 2 ]; then
    echo "FAIL viewer_$name: exit $got, expected 2: $(tail -n 2 err.txt)"
    failed=$((failed + 1))
  elif ! grep -qF -- "$phrase" err.txt out.txt; then
    echo "FAIL viewer_$name: the message does not say '$phrase': $(tail -n 2 err.txt)"
    failed=$((failed + 1))
  else
    passed=$((passed + 1))
  fi
}
if [ -n "$viewer" ] && [ -x "$viewer" ]; then
  for file in empty.ply zero_faces.ply points.obj nan.ply inf.ply range.ply truncated.ply lies.ply \
    huge.ply scene.xyz missing.ply folder.ply points_lie.vtk polygons_lie.vtk short.stl; do
    check_viewer "${file%.*}" "$file" "$file"
  done
  check_viewer prompt_malformed "malformed.json: malformed JSON" square.ply --prompt malformed.json
  check_viewer prompt_wrong_type "types.json: boxes[0].camera.fx: expected a number" square.ply \
    --prompt types.json
  check_viewer focal_not_positive "focal.json: box 0: camera fx and fy must be finite" square.ply \
    --prompt focal.json
else
  echo "SKIP the viewer's loader: grabcut3d_viewer was not built${viewer:+ ($viewer is missing)}"
fi
# --- clicks -----------------------------------------------------------------------------------
# with_clicks NAME CLICKS: top.json with a "clicks" member.
cam='{"width":640,"height":480,"fx":525,"fy":525,"cx":319.5,"cy":239.5,"world_to_camera":[[1,0,0,-0.5],[0,-1,0,0.5],[0,0,-1,2],[0,0,0,1]]}'
with_clicks() { { tr -d '\n' < top.json | sed 's/}$//'; printf ',"clicks":%s}\n' "$2"; } > "$1"; }
with_clicks click_ok.json "[{\"camera\":$cam,\"pixel\":[319.5,239.5],\"object\":true}]"
check click_on_the_object 0 "clicks: 1" square.ply click_ok.json
with_clicks click_bg.json "[{\"camera\":$cam,\"pixel\":[300,200],\"object\":false}]"
check click_on_the_background 0 "object: 0" square.ply click_bg.json
with_clicks click_miss.json "[{\"camera\":$cam,\"pixel\":[319.5,239.5],\"object\":true},{\"camera\":$cam,\"pixel\":[10,10],\"object\":false}]"
check click_hits_no_face 2 "click_miss.json: click 1: the ray through pixel (10.000000, 10.000000) hits no face of the mesh" square.ply click_miss.json
with_clicks click_object.json '{"pixel":[1,2]}'
check clicks_not_an_array 2 "click_object.json: clicks: expected an array of clicks" square.ply click_object.json
with_clicks click_pixel.json "[{\"camera\":$cam,\"pixel\":[1,2],\"object\":true},{\"camera\":$cam,\"pixel\":[1],\"object\":true}]"
check click_pixel_one_number 2 "click_pixel.json: clicks[1].pixel: expected an array of 2 numbers" square.ply click_pixel.json
with_clicks click_type.json "[{\"camera\":$cam,\"pixel\":[\"1\",2],\"object\":true}]"
check click_pixel_not_a_number 2 "click_type.json: clicks[0].pixel[0]: expected a number" square.ply click_type.json
with_clicks click_flag.json "[{\"camera\":$cam,\"pixel\":[1,2],\"object\":\"yes\"}]"
check click_object_not_boolean 2 "click_flag.json: clicks[0].object: expected true (object) or false (background)" square.ply click_flag.json
with_clicks click_nocam.json '[{"pixel":[1,2],"object":true}]'
check click_missing_camera 2 "click_nocam.json: clicks[0]: missing field \"camera\"" square.ply click_nocam.json
with_clicks click_noflag.json "[{\"camera\":$cam,\"pixel\":[1,2]}]"
check click_missing_object 2 "click_noflag.json: clicks[0]: missing field \"object\"" square.ply click_noflag.json
with_clicks click_outside.json "[{\"camera\":$cam,\"pixel\":[641,2],\"object\":true}]"
check click_pixel_outside_image 2 "click_outside.json: click 0: pixel (641.000000, 2.000000) lies outside the 640 x 480 image" square.ply click_outside.json
with_clicks click_singular.json "[{\"camera\":$(printf '%s' "$cam" | sed 's/\[0,0,-1,2\]/[0,0,0,2]/'),\"pixel\":[1,2],\"object\":true}]"
check click_singular_pose 2 "click_singular.json: click 0: world_to_camera is singular" square.ply click_singular.json
with_clicks click_element.json '[3]'
check click_not_an_object 2 "click_element.json: clicks[0]: expected an object" square.ply click_element.json

# --- outputs ----------------------------------------------------------------------------------
check output_in_missing_folder 2 "nofolder/object.ply: the folder nofolder does not exist" \
  square.ply top.json --output nofolder/object.ply
echo keep > kept.ply
"$cli" segment --mesh square.ply --prompt nothing.json --labels kept.txt --output kept.ply \
  > /dev/null 2>&1
if [ "$(cat kept.ply)" = keep ]; then passed=$((passed + 1)); else
  echo "FAIL existing_output_kept: a failed run replaced an existing output"
  failed=$((failed + 1))
fi
"$cli" segment --mesh square.ply --prompt top.json --labels labels.txt --output kept.ply \
  > /dev/null 2>&1
if head -c 3 kept.ply | grep -q ply; then passed=$((passed + 1)); else
  echo "FAIL existing_output_replaced: a successful run did not replace the output"
  failed=$((failed + 1))
fi
if ls | grep -q '\.tmp-'; then
  echo "FAIL temporary files were left behind"
  failed=$((failed + 1))
fi

# --- capture ----------------------------------------------------------------------------------
# check_capture NAME PHRASE [capture args]: exit status 2, the phrase in the message, and no
# output folder written.
check_capture() {
  local name=$1 phrase=$2
  shift 2
  rm -rf capture_out
  "$cli" capture "$@" --output capture_out > out.txt 2> err.txt
  local got=$?
  if [ "$got" -ne 2 ]; then
    echo "FAIL $name: exit $got, expected 2: $(tail -n 2 err.txt)"
    failed=$((failed + 1))
  elif ! grep -qF -- "$phrase" err.txt; then
    echo "FAIL $name: the message does not say '$phrase': $(tail -n 2 err.txt)"
    failed=$((failed + 1))
  elif [ -e capture_out ]; then
    echo "FAIL $name: a failed run wrote capture_out"
    failed=$((failed + 1))
  else
    passed=$((passed + 1))
  fi
}
# A 4 x 3 organized frame, and the same 12 points as a list (height 1).
pcd_file() {
  local name=$1 width=$2 height=$3
  printf '# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n' > "$name"
  printf 'WIDTH %d\nHEIGHT %d\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 12\nDATA ascii\n' \
    "$width" "$height" >> "$name"
  for v in 0 1 2; do for u in 0 1 2 3; do echo "0.0$u 0.0$v 1"; done; done >> "$name"
}
pcd_file frame.pcd 4 3
pcd_file list.pcd 12 1
check_capture capture_missing_file "missing.pcd: No such file" --input missing.pcd --rect 0,0,3,2
check_capture capture_not_organized "list.pcd: not an organized cloud (12 x 1 points)" \
  --input list.pcd --rect 0,0,3,2
check_capture capture_rect_outside "frame.pcd: the box [10.0, 10.0, 20.0, 20.0] does not fit the frame: rect lies wholly outside the 4 x 3 image" \
  --input frame.pcd --rect 10,10,20,20
# The same frame with its two right columns without depth: a box over them alone holds no
# valid pixel.
sed 's/^0\.0[23] \(.*\)/nan nan nan/' frame.pcd > holes.pcd
check_capture capture_rect_no_valid_pixel "holes.pcd: organized frame: the rectangle [2.5, 0, 3, 2] holds no valid pixel of the 4 x 3 frame" \
  --input holes.pcd --rect 2.5,0,3,2
check_capture capture_rect_malformed "--rect 1,2,3: expected four numbers" --input frame.pcd --rect 1,2,3
mkdir -p empty_capture
check_capture capture_empty_folder "empty_capture: no .pcd file in the folder" --input empty_capture \
  --rect 0,0,3,2
check_capture capture_frame_out_of_range "--frame 5: frame.pcd has 1 frame(s)" --input frame.pcd \
  --rect 0,0,3,2 --frame 5
# A binary PCD header claiming a 40000 x 30000 frame over a few bytes.
printf '# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 40000\nHEIGHT 30000\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1200000000\nDATA binary\n' > lies.pcd
head -c 144 /dev/zero >> lies.pcd
check_capture capture_pcd_header_lies "lies.pcd: the PCD header declares 40000 x 30000 points" \
  --input lies.pcd --rect 0,0,3,2
GRABCUT3D_MEMORY_LIMIT=100 check_capture capture_beyond_memory \
  "frame.pcd: reading it needs at least 528 bytes of memory, but only 100 bytes are available" \
  --input frame.pcd --rect 0,0,3,2
echo 'not a recording' > junk.oni
check_capture capture_oni_missing "missing.oni: No such file" --input missing.oni --rect 0,0,3,2
check_capture capture_oni_not_a_recording "junk.oni: OpenNI2 cannot open it" --input junk.oni \
  --rect 0,0,3,2
# A real recording cut off halfway: its seek tables, at the end, are gone.
"$cli" generate --out oni_scene --faces 4000 --objects 1 --seed 1 --frames 2 --oni > /dev/null
head -c "$(($(stat -c %s oni_scene/frames/capture.oni) / 2))" oni_scene/frames/capture.oni \
  > truncated.oni
check_capture capture_oni_truncated "truncated.oni: OpenNI2 cannot open it" --input truncated.oni \
  --rect 0,0,3,2
# No depth camera is attached where the tests run.
check_capture capture_no_device "openni2: no OpenNI2 device is attached" --input openni2: \
  --rect 0,0,3,2
echo 'ONI?' > capture.avi
check_capture capture_unknown_format "capture.avi: unknown capture format '.avi'" \
  --input capture.avi --rect 0,0,3,2

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
