#!/usr/bin/env bash
# Command-line tests of what `render` and `poses` read (pipeline::prepare_scene): `poses`
# describes exactly the frames `render` writes (size, dpi, scale, model files), F3D's options for
# model files (--camera-position, --camera-target, --up, --fov, --resolution, --background), and
# the warning for a camera that sees nothing.
# Usage: input_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error, png_size
GLMARK2_MODELS=$5
begin_case "$1" "$2"

BUNNY=$GLMARK2_MODELS/bunny.obj

# same_poses A B: two poses.json files hold the same poses: equal but for "scene", which names
# the scene relative to each file's own folder.
same_poses() {
  cmp -s <(grep -v '^  "scene": ' "$1") <(grep -v '^  "scene": ' "$2") ||
    fail "$1 and $2 differ: $(diff <(grep -v '^  "scene": ' "$1") <(grep -v '^  "scene": ' "$2") | head -5)"
}

# png_color_type FILE: the IHDR colour type (2 RGB, 6 RGBA), byte 25 of the file.
png_color_type() { od -An -tu1 -j25 -N1 "$1" | tr -d ' '; }

# Issue 18, defect 3: with render.dpi 300 render wrote 200x150 frames while `poses --format
# colmap` wrote a 64x48 camera with fx 57.9.
case_poses_describe_the_frames_render_writes() {
  printf 'render: {width: 64, height: 48, dpi: 300, samples: 1}\ncamera: {position: [0, 0, 3]}\nobjects:\n  - {primitive: cube}\n' >scene.yaml
  run render scene.yaml -o out
  [ "$rc" -eq 0 ] || fail "render: $(cat err.txt)"
  [ "$(png_size out/frame_0000.png)" = "200 150" ] || fail "frame size $(png_size out/frame_0000.png)"
  run poses scene.yaml -o poses.json
  [ "$rc" -eq 0 ] || fail "poses: $(cat err.txt)"
  same_poses poses.json out/poses.json
  run poses scene.yaml --format colmap -o colmap
  grep -q "^1 PINHOLE 200 150 181.06601717798213 181.06601717798213 100 75$" colmap/cameras.txt || fail "cameras.txt: $(grep -v '^#' colmap/cameras.txt)"
  # --scale replaces the dpi, for both commands.
  run poses scene.yaml --scale 2 --format colmap -o colmap2
  grep -q "^1 PINHOLE 128 96 " colmap2/cameras.txt || fail "--scale 2: $(grep -v '^#' colmap2/cameras.txt)"
}

# Issue 18, defect 4: `poses MODEL` printed a 2.4 MB error; it now poses the model as render does.
case_poses_of_a_model_file() {
  run render "$BUNNY" -o out --resolution 80x60 --samples 1
  [ "$rc" -eq 0 ] || fail "render: $(cat err.txt)"
  run poses "$BUNNY" --resolution 80x60 -o poses.json
  [ "$rc" -eq 0 ] || fail "poses: $(cat err.txt)"
  same_poses poses.json out/poses.json
  run poses "$BUNNY" --turntable 4 --format tum
  [ "$rc" -eq 0 ] || fail "turntable: $(cat err.txt)"
  [ "$(grep -vc '^#' out.txt)" -eq 4 ] || fail "4 turntable poses expected: $(cat out.txt)"
}

case_f3d_camera_options_place_the_camera() {
  run -q render "$BUNNY" -o out --resolution 80x60 --samples 1 --camera-position 0,0.1,2 --camera-target 0,0.1,0 --fov 30
  [ "$rc" -eq 0 ] || fail "render: $(cat err.txt)"
  [ "$(png_size out/frame_0000.png)" = "80 60" ] || fail "frame size $(png_size out/frame_0000.png)"
  [ ! -s err.txt ] || fail "stderr: $(cat err.txt)"
  # Looking along -Z with +Y up: the OpenCV optical frame is the world turned 180° about X
  # (TUM's qx qy qz qw = 1 0 0 0).
  run poses "$BUNNY" --camera-position 0,0.1,2 --camera-target 0,0.1,0 --format tum
  [ "$(grep -v '^#' out.txt)" = "0 0 0.1 2 1 0 0 0" ] || fail "tum: $(cat out.txt)"
  # Up +X: rolled -90° about the view axis, q_gl = (cos 45°, 0, 0, -sin 45°), so
  # q_cv = q_gl (0, 1, 0, 0) = (0, sin 45°, -sin 45°, 0).
  run poses "$BUNNY" --camera-position 0,0.1,2 --camera-target 0,0.1,0 --up 1,0,0 --format tum
  [ "$(grep -v '^#' out.txt)" = "0 0 0.1 2 0.7071067811865476 -0.7071067811865475 0 0" ] || fail "tum --up: $(cat out.txt)"
}

case_f3d_camera_options_refuse_what_they_cannot_do() {
  printf 'camera: {position: [0, 0, 3]}\n' >scene.yaml
  run render scene.yaml -o out --camera-position 1,2,3
  expect_error 2 "" "--camera-position applies to a model file; 'scene.yaml' is a scene file" out
  expect_absent out
  run render "$BUNNY" -o out --camera-position 1,1,1 --camera-target 1,1,1
  expect_error 2 "$BUNNY: " "place no camera: the target must differ from the position" out
  run render "$BUNNY" -o out --camera-position 1,2
  expect_error 2 "" "--camera-position" out
  run render "$BUNNY" -o out --fov 180
  expect_error 2 "" "--fov 180 is outside (0, 180) degrees" out
  run render "$BUNNY" -o out --turntable 4 --up 0,0,1
  expect_error 2 "" "--turntable and --camera-position/--camera-target/--up all place the camera; give one" out
  run render "$BUNNY" -o out --resolution 80by60
  expect_error 2 "" "'80by60' is not WIDTHxHEIGHT (e.g. 1280x720)" out
  run render "$BUNNY" -o out --resolution 80x60 --width 80
  expect_error 2 "" "excludes" out
  run render "$BUNNY" -o out --background pink
  expect_error 2 "" "--background 'pink': expected '#rrggbb', 'r,g,b' (sRGB, each 0…1) or 'transparent'" out
}

case_background_option_replaces_the_scenes() {
  printf "render: {width: 32, height: 24, samples: 1, background: '#ff8000'}\ncamera: {position: [0, 0, 3]}\n" >orange.yaml
  printf 'render: {width: 32, height: 24, samples: 1}\ncamera: {position: [0, 0, 3]}\n' >plain.yaml
  run render orange.yaml -o a
  [ "$rc" -eq 0 ] || fail "render: $(cat err.txt)"
  run render plain.yaml -o b --background '#ff8000'
  [ "$rc" -eq 0 ] || fail "render --background: $(cat err.txt)"
  [ "$(png_color_type b/frame_0000.png)" = 2 ] || fail "colour type $(png_color_type b/frame_0000.png), expected RGB"
  run compare b/frame_0000.png a/frame_0000.png
  [ "$rc" -eq 0 ] || fail "--background '#ff8000' differs from background: '#ff8000': $(cat out.txt)"
  run render plain.yaml -o c --background 1,0.50196,0
  run compare c/frame_0000.png a/frame_0000.png
  [ "$rc" -eq 0 ] || fail "--background 1,0.50196,0: $(cat out.txt)"
  run render orange.yaml -o d --background transparent
  [ "$(png_color_type d/frame_0000.png)" = 6 ] || fail "colour type $(png_color_type d/frame_0000.png), expected RGBA"
}

# Issue 18, defect 7: a camera given only a position looks along -Z; the README's figure snippet
# rendered an empty view without a word.
case_a_camera_that_sees_nothing_is_warned_about() {
  printf 'render: {width: 32, height: 24, samples: 1}\ncamera: {position: [4, 2, 2]}\nobjects:\n  - {primitive: cube}\n' >away.yaml
  # A warning, not progress: --quiet keeps it.
  run -q render away.yaml -o out
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(cat out.txt)" = "$(printf 'out/frame_0000.png\nout/poses.json')" ] || fail "stdout: $(cat out.txt)"
  [ "$(wc -l <err.txt)" -eq 1 ] || fail "one warning line expected: $(cat err.txt)"
  grep -qF "quatcam: warning: away.yaml: nothing is in the camera's view in the frame; at frame 0 it is at [4, 2, 2] looking along [0, 0, -1]: give the camera an orientation, e.g. orientation: {look_at: [0, 0, 0]}" err.txt || fail "warning: $(cat err.txt)"
  sed -i 's/position: \[4, 2, 2\]}/position: [4, 2, 2], orientation: {look_at: [0, 0, 0]}}/' away.yaml
  run -q render away.yaml -o out
  [ "$rc" -eq 0 ] && [ ! -s err.txt ] || fail "look_at: exit $rc, stderr: $(cat err.txt)"
  # A camera that turns away (22.5° a frame; the cube leaves the 58° wide view after frame 1):
  # the frames without it are named.
  cat >turn.yaml <<'YAML'
render: {width: 32, height: 24, samples: 1, fps: 4, duration: 1}
camera:
  position: [0, 0, 3]
  keyframes:
    - {t: 0, orientation: {axis: [0, 1, 0], angle_deg: 0}}
    - {t: 1, orientation: {axis: [0, 1, 0], angle_deg: 90}}
objects:
  - {primitive: cube}
YAML
  run render turn.yaml -o turn
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  grep -qF "quatcam: warning: turn.yaml: nothing is in the camera's view in frames 2–3 (2 of 4)" err.txt || fail "warning: $(cat err.txt)"
}
# poses takes render's frame options, Blender's inclusive --start/--end among them.
case_poses_takes_start_and_end() {
  cat >moving.yaml <<'YAML'
render: {width: 32, height: 24, fps: 4, duration: 2}
camera:
  keyframes:
    - {t: 0, position: [0, 0, 3]}
    - {t: 2, position: [2, 0, 3]}
YAML
  run poses moving.yaml --format tum --start 2 --end 4
  [ "$(grep -vc '^#' out.txt)" -eq 3 ] || fail "frames 2…4: $(cat out.txt)"
  [ "$(grep -v '^#' out.txt | head -n 1 | cut -d' ' -f1)" = 0.5 ] || fail "frame 2 at t 0.5: $(cat out.txt)"
  run poses moving.yaml --format tum --start 2 --frames 0:3
  expect_error 2 "" "excludes"
  run poses moving.yaml --format tum --frames 5:2
  expect_error 2 "" "ends before it starts"
}

# Issue 18 defect 4 / issue 17: a model file given to figure, and a figure file given to render,
# say what they are and which command takes them (not a 2.4 MB quote of the file).
case_files_given_to_the_wrong_command_say_what_they_are() {
  run figure "$BUNNY" -o f.png
  expect_error 2 "$BUNNY: " "this is a model file; figure takes a figure file (YAML) (render a model with \`quatcam render $BUNNY -o DIR\`)" f.png
  [ "$(wc -c <err.txt)" -lt 300 ] || fail "long error: $(wc -c <err.txt) bytes"
  run figure --card "$BUNNY" -o f.png
  expect_error 2 "$BUNNY: " "this is a model file; --card takes a scene or pose file" f.png
  printf "figure: {title: T}\nviews:\n  - scene: {camera: {position: [0, 0, 3]}}\n" >t.figure.yaml
  run render t.figure.yaml -o out
  expect_error 2 "t.figure.yaml:1:1: " "this is a figure file (it has views:), not a scene; render it with \`quatcam figure t.figure.yaml -o OUT.png\`" out
  expect_absent out
}

# Issue 18 defect 7: the docs' figure snippet rendered an empty view without a word.
case_a_figure_view_that_sees_nothing_is_warned_about() {
  cat >away.figure.yaml <<'YAML'
views:
  - caption: 'Away'
    scene: {render: {width: 32, height: 24, samples: 1}, camera: {position: [4, 2, 2]}, objects: [{primitive: cube}]}
  - caption: 'At it'
    scene: {render: {width: 32, height: 24, samples: 1}, camera: {position: [4, 2, 2], orientation: {look_at: [0, 0, 0]}}, objects: [{primitive: cube}]}
YAML
  run figure away.figure.yaml -o f.png
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(cat out.txt)" = f.png ] || fail "stdout: $(cat out.txt)"
  [ "$(wc -l <err.txt)" -eq 1 ] || fail "one warning expected: $(cat err.txt)"
  grep -qF "quatcam: warning: away.figure.yaml view 1 ('Away'): nothing is in the camera's view in the frame; at frame 0 it is at [4, 2, 2] looking along [0, 0, -1]" err.txt || fail "warning: $(cat err.txt)"
}

run_case
