#!/usr/bin/env bash
# Command-line tests of `quatcam render --video` (ffmpeg, checked with ffprobe) and of rendering a
# model file directly (auto-framing, --turntable, --camera, --animation).
# Usage: render_video_model_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error, png_size
ASSIMP_MODELS=$4
GLMARK2_MODELS=$5
TEST_DATA=$6
begin_case "$1" "$2"

# A half-second animated scene at 24 fps: 12 frames of a turning cube.
write_moving_scene() {
  cat >scene.yaml <<YAML
render: {width: 64, height: 48, samples: 1, fps: 24}
camera: {fov_y_deg: 45, position: [0, 1, 3], orientation: {look_at: [0, 0, 0]}}
objects:
  - name: box
    primitive: cube
    keyframes:
      - {t: 0, orientation: {axis: [0, 1, 0], angle_deg: 0}}
      - {t: 0.5, orientation: {axis: [0, 1, 0], angle_deg: 90}}
YAML
}

# probe FILE: "codec,width,height,r_frame_rate,frames" of the first video stream.
probe() {
  ffprobe -v error -count_frames -select_streams v:0 \
    -show_entries stream=codec_name,width,height,r_frame_rate,nb_read_frames -of csv=p=0 "$1"
}

png_count() { find "$1" -name '*.png' | wc -l; }

case_render_video_readable_by_ffprobe() {
  command -v ffprobe >/dev/null || fail "ffprobe is missing (scripts/setup.sh installs ffmpeg)"
  write_moving_scene
  # A folder and a name with spaces: ffmpeg is spawned without a shell.
  run render scene.yaml -o frames --video "my videos/the clip.mp4"
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(png_count frames)" -eq 12 ] || fail "$(png_count frames) PNG frames, expected 12"
  [ "$(sed -n 13p out.txt)" = "my videos/the clip.mp4" ] || fail "stdout: $(cat out.txt)"
  [ "$(tail -n 1 out.txt)" = "frames/poses.json" ] || fail "stdout: $(cat out.txt)"
  [ "$(probe "my videos/the clip.mp4")" = "h264,64,48,24/1,12" ] || fail "mp4: $(probe "my videos/the clip.mp4")"
  [ "$(ls -A "my videos")" = "the clip.mp4" ] || fail "stray files: $(ls -A "my videos")"
  run render scene.yaml -o frames --video clip.webm --quiet
  [ "$rc" -eq 0 ] || fail "webm: exit $rc: $(cat err.txt)"
  [ "$(probe clip.webm)" = "vp9,64,48,24/1,12" ] || fail "webm: $(probe clip.webm)"
  # --fps changes the timeline: 0.5 s at 10 fps is 5 frames, each shown 1/10 s (exact in GIF).
  run render scene.yaml -o frames10 --video clip.gif --fps 10
  [ "$rc" -eq 0 ] || fail "gif: exit $rc: $(cat err.txt)"
  [ "$(probe clip.gif)" = "gif,64,48,10/1,5" ] || fail "gif: $(probe clip.gif)"
  [ "$(png_count frames10)" -eq 5 ] || fail "$(png_count frames10) frames at 10 fps"
  grep -q '"fps": 10.0,' frames10/poses.json || fail "poses.json fps: $(head -c 300 frames10/poses.json)"
}

case_render_no_frames_leaves_no_pngs() {
  write_moving_scene
  run render scene.yaml -o out --video out/clip.mp4 --no-frames
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(png_count out)" -eq 0 ] || fail "PNG frames written: $(ls -A out)"
  [ "$(ls -A out | tr '\n' ' ')" = "clip.mp4 poses.json " ] || fail "files: $(ls -A out)"
  [ "$(cat out.txt | tr '\n' ' ')" = "out/clip.mp4 out/poses.json " ] || fail "stdout: $(cat out.txt)"
  [ "$(probe out/clip.mp4)" = "h264,64,48,24/1,12" ] || fail "mp4: $(probe out/clip.mp4)"
  # poses.json lists the frames' poses but names no file that is not there.
  [ "$(grep -c '"frame": ' out/poses.json)" -eq 12 ] || fail "poses.json frames: $(head -c 400 out/poses.json)"
  if grep -q '"file"' out/poses.json; then fail "poses.json names frame files: $(grep -m 3 '"file"' out/poses.json)"; fi
  run render scene.yaml -o out2 --no-frames
  expect_error 2 "" "--no-frames requires --video"
  expect_absent out2
}

case_render_video_without_ffmpeg_says_how_to_install_it() {
  write_moving_scene
  QUATCAM_FFMPEG=/nonexistent/ffmpeg run render scene.yaml -o out --video clip.mp4
  expect_error 2 "" "install ffmpeg: sudo apt-get install -y ffmpeg"
  expect_absent out
  grep -qF "/nonexistent/ffmpeg" err.txt || fail "the path is not named: $(cat err.txt)"
  [ ! -e clip.mp4 ] || fail "a video was written"
  mkdir empty_bin
  PATH="$TMP/empty_bin" run render scene.yaml -o out --video clip.mp4
  expect_error 2 "" "which is not on PATH; install ffmpeg: sudo apt-get install -y ffmpeg"
  expect_absent out
}

case_render_video_refuses_bad_names_and_sizes() {
  write_moving_scene
  run render scene.yaml -o out --video clip.avi
  expect_error 2 "" "'clip.avi': unknown video format '.avi'; expected .mp4, .webm or .gif"
  expect_absent out
  run render scene.yaml -o out --video clip.mp4 --width 65
  expect_error 2 "" "needs an even width and height; the frames are 65x48"
  expect_absent out
  run render scene.yaml -o out --video clip.webm --width 65 --quiet
  [ "$rc" -eq 0 ] || fail "odd-sized webm: exit $rc: $(cat err.txt)"
  run render scene.yaml -o out2 --fps 0
  expect_error 2 "" "--fps 0 is outside (0, 1000]"
  expect_absent out2
}

case_render_model_auto_frames_it() {
  run render "$GLMARK2_MODELS/bunny.obj" -o out --width 96 --height 64
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(cat out.txt | tr '\n' ' ')" = "out/frame_0000.png out/poses.json " ] || fail "stdout: $(cat out.txt)"
  [ "$(grep -c '"frame"' out/poses.json)" -eq 1 ] || fail "poses.json: $(cat out/poses.json)"
  # The frame shows the model: more than a tenth of its pixels differ from the empty background.
  echo "render: {width: 96, height: 64}" >empty.yaml
  run render empty.yaml -o empty
  run compare out/frame_0000.png empty/frame_0000.png --max-differing-fraction 0.1
  [ "$rc" -eq 1 ] || fail "the model hardly shows: $(cat out.txt)"
}

case_render_model_turntable() {
  run render "$ASSIMP_MODELS/PLY/Wuson.ply" -o out --turntable 6 --width 64 --height 48 --samples 1 --video out/turn.gif
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(png_count out)" -eq 6 ] || fail "$(png_count out) frames, expected 6"
  [ "$(probe out/turn.gif | cut -d, -f1-3,5)" = "gif,64,48,6" ] || fail "gif: $(probe out/turn.gif)"
  # Frames 0 and 3 are half a turn apart: different pictures.
  run compare out/frame_0000.png out/frame_0003.png
  [ "$rc" -eq 1 ] || fail "frames 0 and 3 are the same: $(cat out.txt)"
}

case_render_model_camera_and_animation() {
  local gltf="$TEST_DATA/gltf/animated_rotations.gltf"
  # First camera, first animation ('spin', 2 s): 48 frames at 24 fps.
  run render "$gltf" -o spin --width 32 --height 24 --samples 1
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(png_count spin)" -eq 48 ] || fail "$(png_count spin) frames of 'spin' (2 s), expected 48"
  run compare spin/frame_0000.png spin/frame_0024.png
  [ "$rc" -eq 1 ] || fail "the animation does not move: $(cat out.txt)"
  run render "$gltf" -o nudge --width 48 --height 32 --samples 1 --camera side_cam --animation nudge
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(png_count nudge)" -eq 24 ] || fail "$(png_count nudge) frames of 'nudge' (1 s), expected 24"
  run render "$gltf" -o x --camera nope
  expect_error 2 "" "--camera 'nope': the model has no camera of that name; its cameras: 'main_cam', 'side_cam'"
  expect_absent x
  run render "$gltf" -o x --animation nope
  expect_error 2 "" "--animation 'nope': the model has no animation of that name; its animations: 'spin', 'nudge'"
  expect_absent x
  run render "$gltf" -o x --camera side_cam --turntable 8
  expect_error 2 "" "--camera and --turntable both place the camera; give one"
  expect_absent x
  run render "$gltf" -o x --turntable 0
  expect_error 2 "" "--turntable 0 is outside 1…86400"
  expect_absent x
}

case_render_model_options_refused_for_scene_files() {
  write_moving_scene
  for option in "--turntable 8" "--animation walk" "--camera main"; do
    # shellcheck disable=SC2086
    run render scene.yaml -o out $option
    expect_error 2 "" "${option%% *} applies to a model file; 'scene.yaml' is a scene file"
    expect_absent out
  done
  run render "$ASSIMP_MODELS/invalid/empty.obj" -o out
  [ "$rc" -eq 2 ] || fail "empty model: exit $rc"
  [ ! -e out ] || fail "output folder created for a bad model"
}

run_case
