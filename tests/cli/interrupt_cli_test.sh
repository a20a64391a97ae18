#!/usr/bin/env bash
# Command-line tests of renders that are stopped: SIGINT (Ctrl-C) and SIGTERM stop after the
# current frame with exit status 130 / 143, no temporary file left, every frame on disk whole and
# poses.json listing exactly those frames; a second Ctrl-C stops at once and still leaves no
# temporary file; a file size limit (a full disk) fails with one error line naming the file, and
# an output folder that cannot be written is refused before rendering.
# Usage: interrupt_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error, expect_absent, write_moving_scene
begin_case "$1" "$2"

# Job control: a background job of a script otherwise starts with SIGINT ignored, which quatcam
# (as every program) leaves ignored.
set -m

# A long render: write_moving_scene's second at 2400 fps, 2400 frames of 64 x 48; interrupted long
# before its end.
write_long_scene() {
  write_moving_scene
  sed -i 's/fps: 4}/fps: 2400}/' scene.yaml
  grep -q 'fps: 2400}' scene.yaml || fail "write_moving_scene changed: $(head -1 scene.yaml)"
}

# start_render ARGS...: `quatcam render ARGS...` in the background; $pid is its process.
start_render() {
  "$QUATCAM" render "$@" >out.txt 2>err.txt &
  pid=$!
}

# await_file FILE: waits until FILE exists; fails (never hangs) when the render ends first or
# after a generous bound that says nothing about speed (600 polls of 0.1 s).
await_file() {
  local i
  for i in $(seq 600); do
    [ -e "$1" ] && return 0
    kill -0 "$pid" 2>/dev/null || fail "the render ended before $1 existed: $(cat err.txt)"
    sleep 0.1
  done
  kill -KILL "$pid"
  fail "no $1 after 60 s"
}

# stop_render SIGNAL: sends SIGNAL to the render and sets $rc to its exit status.
stop_render() {
  kill "-$1" "$pid"
  wait "$pid"
  rc=$?
}

# expect_whole_frames DIR: no temporary file in DIR, every PNG there decodes, and poses.json
# (which must exist unless $2 is "maybe") lists exactly the PNGs on disk.
expect_whole_frames() {
  local dir=$1 f
  [ -z "$(find "$dir" -name '*.tmp*')" ] || fail "temporary files left: $(ls -A "$dir" | grep tmp)"
  for f in "$dir"/*.png; do
    "$QUATCAM" compare "$f" "$f" >/dev/null 2>compare_err.txt || fail "$f does not decode: $(cat compare_err.txt)"
  done
  if [ ! -e "$dir/poses.json" ] && [ "${2:-}" = maybe ]; then return 0; fi
  [ -f "$dir/poses.json" ] || fail "no poses.json in $dir: $(ls -A "$dir" | tail -3)"
  local listed on_disk
  listed=$(grep -o '"file": "[^"]*"' "$dir/poses.json" | sed 's/^"file": "//; s/"$//' | sort | tr '\n' ' ')
  on_disk=$(cd "$dir" && ls ./*.png | sed 's|^\./||' | sort | tr '\n' ' ')
  [ "$listed" = "$on_disk" ] || fail "poses.json lists '$listed', the folder holds '$on_disk'"
}

case_sigint_stops_after_a_frame_and_lists_the_frames_done() {
  write_long_scene
  start_render scene.yaml -o out --quiet
  await_file out/frame_0002.png
  stop_render INT
  [ "$rc" -eq 130 ] || fail "exit status $rc, expected 130; stderr: $(cat err.txt)"
  expect_whole_frames out
  local count last
  count=$(ls out/*.png | wc -l)
  [ "$count" -lt 2400 ] || fail "all 2400 frames were rendered"
  last=$(printf '%d' "$(ls out/*.png | tail -n 1 | sed 's/.*frame_0*\([0-9]\)/\1/; s/\.png$//')")
  # One line (--quiet: no progress lines).
  grep -qx "quatcam: interrupted by SIGINT after frame $last: $count of 2400 frames done, out/poses.json lists them; the same command with --no-overwrite renders the rest" err.txt ||
    fail "stderr: $(cat err.txt)"
  [ "$(tail -n 1 out.txt)" = "out/poses.json" ] || fail "stdout does not end with poses.json: $(tail -n 2 out.txt)"
  # The merge rule holds for the interrupted run too: a resumed run's poses.json is that of
  # frames 0:count rendered in one go.
  run render scene.yaml -o again --frames "0:$count" --quiet
  cmp -s again/poses.json out/poses.json || fail "poses.json differs from a run of 0:$count: $(diff again/poses.json out/poses.json | head -5)"
}

case_sigterm_with_video_removes_the_video_and_its_temporary() {
  write_long_scene
  start_render scene.yaml -o out --video clips/v.webm
  await_file out/frame_0002.png
  stop_render TERM
  [ "$rc" -eq 143 ] || fail "exit status $rc, expected 143; stderr: $(cat err.txt)"
  expect_whole_frames out
  [ -z "$(ls -A clips)" ] || fail "the video's folder holds $(ls -A clips)"
  grep -q "^quatcam: interrupted by SIGTERM after frame [0-9]*: [0-9]* of 2400 frames done, out/poses.json lists them; clips/v.webm not written; " err.txt ||
    fail "stderr: $(cat err.txt)"
  [ "$(wc -l <err.txt)" -eq 1 ] || fail "more than one line on stderr: $(cat err.txt)"
  # ffmpeg was killed and reaped, not left running on the removed file.
  ! pgrep -f "clips/.v.webm.tmp-" >/dev/null || fail "ffmpeg still runs: $(pgrep -af 'clips/.v.webm.tmp-')"
}

case_a_second_sigint_stops_at_once_and_leaves_no_temporary_file() {
  write_long_scene
  # Large frames, so that the second signal is likely to land inside a frame or its PNG write.
  start_render scene.yaml -o out --width 1600 --height 1200
  await_file out/frame_0000.png
  kill -INT "$pid"
  sleep 0.2  # time for the first to be taken, so that the second is not merged with it
  stop_render INT
  [ "$rc" -eq 130 ] || fail "exit status $rc, expected 130; stderr: $(cat err.txt)"
  # Stopped at once (poses.json is then not updated), or both taken as one stop after the frame.
  grep -qE "^quatcam: interrupted (again by SIGINT: stopped at once; the frames on disk are whole, out/poses.json is not updated|by SIGINT after frame)" err.txt ||
    fail "stderr: $(cat err.txt)"
  expect_whole_frames out maybe
  echo "ok: $(cat err.txt)"
}

case_a_file_size_limit_fails_with_one_line_naming_the_file() {
  write_long_scene
  # ulimit -f 1: files up to 1024 bytes; every frame's PNG (640 x 480) is larger. quatcam ignores
  # SIGXFSZ, so the write fails with EFBIG instead of the signal killing it. --quiet: with frames
  # that render faster than the first is encoded, the last frame's progress line would come first.
  (ulimit -f 1 && "$QUATCAM" render scene.yaml -o out --frames 0:3 --width 640 --height 480 --quiet >out.txt 2>err.txt)
  rc=$?
  expect_error 2 "" "cannot write 'out/frame_0000.png': File too large" out
  expect_absent out/poses.json
}

case_an_unwritable_output_folder_is_refused_before_rendering() {
  write_long_scene
  mkdir locked
  chmod 555 locked
  if [ "$(id -u)" -eq 0 ]; then
    # root writes anywhere: run as nobody, who may read the scene and enter the temporary folder,
    # with a copy of the executable in it (the build folder may lie in a folder nobody may not
    # enter, such as a clone in a mktemp -d folder; shaders are embedded, so the copy runs).
    chmod 755 "$TMP"
    cp "$QUATCAM" "$TMP/quatcam-copy"
    chmod 755 "$TMP/quatcam-copy"
    setpriv --reuid=65534 --regid=65534 --clear-groups -- env HOME="$TMP" \
      "$TMP/quatcam-copy" render scene.yaml -o locked >out.txt 2>err.txt
    rc=$?
  else
    run render scene.yaml -o locked
  fi
  expect_error 2 "" "cannot write to output folder 'locked': Permission denied" locked
  [ -z "$(ls -A locked)" ] || fail "locked holds $(ls -A locked)"
}

run_case
