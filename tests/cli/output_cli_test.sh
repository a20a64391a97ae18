#!/usr/bin/env bash
# Command-line tests of what `quatcam render` writes and where: chunks merged into one
# poses.json (or refused when they would mix renders), output name patterns (Blender's ####,
# ffmpeg's %04d, one file for one frame), --start-number, --overwrite / --no-overwrite,
# --start / --end, and progress on and off a terminal.
# Usage: output_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error, expect_absent, write_moving_scene
begin_case "$1" "$2"

files() { ls -A "$1" | tr '\n' ' '; }

case_chunks_merge_into_the_poses_json_of_one_run() {
  write_moving_scene
  run render scene.yaml -o whole --quiet
  [ "$rc" -eq 0 ] || fail "whole: exit $rc: $(cat err.txt)"
  run render scene.yaml -o chunks --quiet --frames 0:2
  [ "$rc" -eq 0 ] || fail "0:2: exit $rc: $(cat err.txt)"
  run render scene.yaml -o chunks --quiet --frames 2:4
  [ "$rc" -eq 0 ] || fail "2:4: exit $rc: $(cat err.txt)"
  [ "$(files chunks)" = "frame_0000.png frame_0001.png frame_0002.png frame_0003.png poses.json " ] || fail "files: $(files chunks)"
  cmp chunks/poses.json whole/poses.json || fail "poses.json of 0:2 + 2:4 differs from one 0:4 run: $(diff chunks/poses.json whole/poses.json | head)"
  for f in 0 1 2 3; do cmp -s "chunks/frame_000$f.png" "whole/frame_000$f.png" || fail "frame $f differs"; done
  grep -q '"scene": "../scene.yaml"' whole/poses.json || fail "poses.json lacks the scene: $(head -3 whole/poses.json)"
  # In another order, and a frame rendered twice: still the same bytes.
  run render scene.yaml -o shuffled --quiet --frames 3
  run render scene.yaml -o shuffled --quiet --frames 0:4
  run render scene.yaml -o shuffled --quiet --frames 1:3
  cmp shuffled/poses.json whole/poses.json || fail "3, 0:4, 1:3 differs from 0:4"
  # From another working folder, with another path to the same scene.
  mkdir -p sub && (cd sub && "$QUATCAM" render ../scene.yaml -o ../chunks --quiet --frames 1) || fail "from sub: $?"
  cmp chunks/poses.json whole/poses.json || fail "a run from another folder changed poses.json"
}

case_another_scene_or_other_settings_are_refused() {
  write_moving_scene
  run render scene.yaml -o out --quiet --frames 0:2
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  cp out/poses.json before.json
  run render scene.yaml -o out --frames 2:4 --width 40
  expect_error 2 "out/poses.json: " "image size 64x48 there, 40x48 now"
  grep -qF "render into another folder, or give --overwrite to replace out/poses.json" err.txt || fail "no remedy: $(cat err.txt)"
  [ "$(files out)" = "frame_0000.png frame_0001.png poses.json " ] || fail "files: $(files out)"
  cmp -s out/poses.json before.json || fail "poses.json changed by a refused run"
  run render scene.yaml -o out --frames 2:4 --fps 8
  expect_error 2 "out/poses.json: " "fps 4 there, 8 now"
  write_moving_scene other.yaml
  run render other.yaml -o out --frames 2:4
  expect_error 2 "out/poses.json: " "scene '../scene.yaml' there, '../other.yaml' now"
  run render scene.yaml -o out/f_####.png --frames 2:4
  expect_error 2 "out/poses.json: " "frame 0 is 'frame_0000.png' there, 'f_0000.png' now: another -o pattern or --start-number"
  # --overwrite: this render's poses.json replaces the other one.
  run render other.yaml -o out --frames 2:4 --overwrite --quiet
  [ "$rc" -eq 0 ] || fail "--overwrite: exit $rc: $(cat err.txt)"
  grep -q '"scene": "../other.yaml"' out/poses.json || fail "poses.json not replaced"
  [ "$(grep -c '"frame":' out/poses.json)" -eq 2 ] || fail "poses.json should list frames 2 and 3 only: $(grep '"frame":' out/poses.json)"
}

case_an_unreadable_poses_json_is_refused_not_replaced() {
  write_moving_scene
  mkdir out && echo '{"width": 64, "frames": [' >out/poses.json
  run render scene.yaml -o out
  expect_error 2 "out/poses.json:2:1: " "not quatcam's poses json" out
  grep -qF "(the poses.json of the output folder, which this render would update); render into another folder, or give --overwrite" err.txt || fail "no remedy: $(cat err.txt)"
  [ "$(cat out/poses.json)" = '{"width": 64, "frames": [' ] || fail "poses.json replaced"
  echo '{"width": 64}' >out/poses.json
  run render scene.yaml -o out
  expect_error 2 "out/poses.json:1:1: " "needs 'height'" out
  run render scene.yaml -o out --overwrite --quiet
  [ "$rc" -eq 0 ] || fail "--overwrite: exit $rc: $(cat err.txt)"
  [ "$(grep -c '"frame":' out/poses.json)" -eq 4 ] || fail "poses.json not rewritten"
  mkdir -p folder/poses.json
  run render scene.yaml -o folder --overwrite
  expect_error 2 "folder/poses.json: " "is in the way of the frames' poses.json and is not a file" folder
}

case_output_patterns_as_blender_and_ffmpeg() {
  write_moving_scene
  run render scene.yaml -o out/shot_###.png --frames 1:3
  [ "$rc" -eq 0 ] || fail "####: exit $rc: $(cat err.txt)"
  [ "$(tr '\n' ' ' <out.txt)" = "out/shot_001.png out/shot_002.png out/poses.json " ] || fail "stdout: $(cat out.txt)"
  [ "$(files out)" = "poses.json shot_001.png shot_002.png " ] || fail "files: $(files out)"
  grep -q '"file": "shot_002.png"' out/poses.json || fail "poses.json lacks the real name"
  # ffmpeg's %04d and its -start_number: frame i is file i + 1; the frame index stays i.
  run render scene.yaml -o 'ff/img %04d.png' --start-number 1 --quiet
  [ "$rc" -eq 0 ] || fail "%04d: exit $rc: $(cat err.txt)"
  [ "$(files ff)" = "img 0001.png img 0002.png img 0003.png img 0004.png poses.json " ] || fail "files: $(files ff)"
  grep -A2 '"frame": 0,' ff/poses.json | grep -q '"file": "img 0001.png"' || fail "frame 0 is not img 0001.png: $(head -40 ff/poses.json)"
  grep -aq "quatcam:frame.0" "ff/img 0001.png" || fail "the PNG of file 0001 is not frame 0"
  run render scene.yaml -o folder --start-number 10 --frames 0 --quiet
  [ "$(files folder)" = "frame_0010.png poses.json " ] || fail "folder + --start-number: $(files folder)"
  for bad in "out/still.png" "out/f_##_##.png" "out/f_%s.png" "out/f_####.jpg"; do
    run render scene.yaml -o "new/$bad"
    expect_error 2 "" "-o 'new/$bad' "
    grep -qF "expected a folder, or a file name pattern such as frame_####.png (Blender) or frame_%04d.png (ffmpeg)" err.txt || fail "$(cat err.txt)"
    expect_absent new
  done
  run render scene.yaml -o x --start-number -1
  expect_error 2 "" "--start-number -1 is outside 0…10000000"
  expect_absent x
}

case_one_frame_goes_to_the_file_named() {
  # F3D's habit, `--output=out.png`: a job of one frame writes exactly that file.
  write_moving_scene
  run render scene.yaml -o stills/third.png --frames 2
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(tr '\n' ' ' <out.txt)" = "stills/third.png stills/poses.json " ] || fail "stdout: $(cat out.txt)"
  [ "$(files stills)" = "poses.json third.png " ] || fail "files: $(files stills)"
  grep -q '"file": "third.png"' stills/poses.json || fail "poses.json lacks the name: $(grep file stills/poses.json)"
  grep -aq "quatcam:frame.2" stills/third.png || fail "third.png is not frame 2"
  # More than one frame: refused before anything is written, saying how many.
  run render scene.yaml -o many/still.png --frames 1:3
  expect_error 2 "" "-o 'many/still.png' names one file, but the job renders 2 frames: a name needs a place for the frame number ('#' or %d)"
  expect_absent many
}

case_no_overwrite_keeps_frames_on_disk_and_resumes() {
  write_moving_scene
  run render scene.yaml -o whole --quiet
  run render scene.yaml -o out --quiet --frames 0:2
  echo "kept" >out/frame_0001.png  # not a PNG: proves the file is not written again
  run render scene.yaml -o out --no-overwrite
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(tr '\n' ' ' <out.txt)" = "out/frame_0002.png out/frame_0003.png out/poses.json " ] || fail "stdout: $(cat out.txt)"
  [ "$(cat out/frame_0001.png)" = "kept" ] || fail "--no-overwrite replaced a frame"
  cmp out/poses.json whole/poses.json || fail "resumed poses.json differs from the whole run's"
  # The default replaces frames, as Blender does.
  run render scene.yaml -o out --frames 1 --quiet
  cmp -s out/frame_0001.png whole/frame_0001.png || fail "frame 1 not replaced by default"
  run render scene.yaml -o out --overwrite --no-overwrite
  expect_error 2 "" "--no-overwrite"
}

case_start_and_end_are_inclusive_and_exclude_frames() {
  write_moving_scene
  run render scene.yaml -o out --start 1 --end 2 --quiet
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(files out)" = "frame_0001.png frame_0002.png poses.json " ] || fail "files: $(files out)"
  run render scene.yaml -o a --start 3 --quiet
  [ "$(files a)" = "frame_0003.png poses.json " ] || fail "--start alone: $(files a)"
  run render scene.yaml -o bad --frames 0:2 --start 1
  expect_error 2 "" "--frames"
  expect_absent bad
  run render scene.yaml -o bad --start 3 --end 1
  expect_error 2 "" "--end 1 is before --start 3; expected --start A --end B with A <= B (both inclusive)"
  expect_absent bad
  run render scene.yaml -o bad --end 4
  expect_error 2 "" "--end 4 is outside the scene's frames 0:4 (0 … 3); expected 0 <= end <= 3"
  expect_absent bad
}

case_frames_whose_end_is_before_the_start() {
  write_moving_scene
  run render scene.yaml -o bad --frames 3:1
  expect_error 2 "" "--frames '3:1' ends before it starts: the end 1 is before the start 3"
  expect_absent bad
  run poses scene.yaml --frames 3:1
  expect_error 2 "" "--frames '3:1' ends before it starts: the end 1 is before the start 3"
}

case_video_folder_that_is_a_file_is_named() {
  command -v ffmpeg >/dev/null || fail "ffmpeg is missing (scripts/setup.sh installs ffmpeg)"
  write_moving_scene
  echo "a file" >afile
  run render scene.yaml -o out --video afile/x.mp4
  expect_error 2 "" "cannot write to --video's folder 'afile': it is a file, not a folder"
  expect_absent out
  run render scene.yaml -o out --video afile/sub/x.mp4
  expect_error 2 "" "cannot create --video's folder 'afile/sub': 'afile' is a file, not a folder"
  expect_absent out
  [ "$(cat afile)" = "a file" ] || fail "afile changed"
}

case_progress_off_a_terminal_is_a_plain_line_now_and_then() {
  write_moving_scene
  QUATCAM_PROGRESS_INTERVAL=0 run render scene.yaml -o out --frames 1:4
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(tr '\n' ' ' <out.txt)" = "out/frame_0001.png out/frame_0002.png out/frame_0003.png out/poses.json " ] || fail "stdout: $(cat out.txt)"
  [ "$(wc -l <err.txt)" -eq 3 ] || fail "expected a line per frame: $(cat err.txt)"
  grep -Eq '^quatcam: frame 1 \(1/3\), [0-9.]+ frames/s, [0-9.]+ s left$' err.txt || fail "line 1: $(cat err.txt)"
  grep -Eq '^quatcam: frame 2 \(2/3\), ' err.txt || fail "line 2: $(cat err.txt)"
  grep -Eq '^quatcam: frame 3 \(3/3\), [0-9.]+ frames/s, done in [0-9.]+ s$' err.txt || fail "last line: $(cat err.txt)"
  ! grep -q $'\r\|\033' err.txt || fail "terminal control characters in a log: $(od -c err.txt | head)"
  # A long interval: only the line at the end.
  QUATCAM_PROGRESS_INTERVAL=100000 run render scene.yaml -o out
  [ "$(cat err.txt | sed -E 's/[0-9.]+ (frames\/s|s$)/N \1/g')" = "quatcam: frame 3 (4/4), N frames/s, done in N s" ] || fail "stderr: $(cat err.txt)"
  QUATCAM_PROGRESS_INTERVAL=0 run render scene.yaml -o out --quiet
  [ ! -s err.txt ] || fail "--quiet printed: $(cat err.txt)"
  QUATCAM_PROGRESS_INTERVAL=soon run render scene.yaml -o bad
  expect_error 2 "" "QUATCAM_PROGRESS_INTERVAL='soon' is not a number of seconds >= 0"
  expect_absent bad
}

case_progress_on_a_terminal_ends_before_each_printed_path() {
  command -v script >/dev/null || fail "script (util-linux) is missing"
  write_moving_scene
  # script gives the command a terminal for stdout and stderr; its output is what a user sees.
  script -qec "'$QUATCAM' render scene.yaml -o out --frames 1:4" /dev/null >tty.txt || fail "exit $?: $(cat tty.txt)"
  # What stays on screen of each line: the text after its last carriage return or erase.
  sed -e 's/\r$//' -e 's/.*\r//' -e $'s/.*\033\\[K//' tty.txt >screen.txt
  [ "$(grep -c '^out/' screen.txt)" -eq 4 ] || fail "paths: $(cat -A tty.txt)"
  ! grep -q 'quatcam: frame.*out/\|png.*quatcam: frame' screen.txt || fail "progress mixed into a path: $(cat -A tty.txt)"
  # Frames are written at the encoder threads' pace, so which paths follow a progress line varies;
  # poses.json always does (it is written after the last frame's progress), and it is erased first.
  grep -q $'\r\033\\[Kout/' tty.txt || fail "the progress line is not cleared before a path: $(cat -A tty.txt)"
  grep -Eq 'quatcam: frame 2 \(2/3\), ' tty.txt || fail "no progress with global numbers: $(cat -A tty.txt)"
  [ "$(tail -n 1 screen.txt | sed -E 's/[0-9.]+ (frames\/s|s$)/N \1/g')" = "quatcam: frame 3 (3/3), N frames/s, done in N s" ] || fail "last line: $(cat -A tty.txt)"
}

run_case
