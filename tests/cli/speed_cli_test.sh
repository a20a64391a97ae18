#!/usr/bin/env bash
# Command-line tests of the frame loop's speed settings: PNG encoding on worker threads
# (--threads) gives the same bytes for any thread count, --png-compression and the scene's
# render.png.compression choose the deflate effort without changing a pixel, and every setting's
# files decode with Python's zlib (tests/support/png_read.py) as well as with libpng.
# Usage: speed_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error, write_moving_scene
begin_case "$1" "$2"
SUPPORT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../support" && pwd)
GLMARK2=$5

# same_frames A B: every file of folder A is in B with the same bytes, and B has no other.
same_frames() {
  [ "$(ls -A "$1")" = "$(ls -A "$2")" ] || fail "$1 holds $(ls -A "$1" | tr '\n' ' '), $2 $(ls -A "$2" | tr '\n' ' ')"
  local f
  for f in "$1"/*; do cmp -s "$f" "$2/$(basename "$f")" || fail "$f differs from $2/$(basename "$f")"; done
}

case_any_thread_count_writes_the_same_bytes() {
  write_moving_scene
  for threads in 0 1 2 5; do
    run render scene.yaml -o "t$threads" --quiet --threads "$threads"
    [ "$rc" -eq 0 ] || fail "--threads $threads: exit $rc: $(cat err.txt)"
    [ "$(wc -l <out.txt)" -eq 5 ] || fail "--threads $threads: expected 4 frames and poses.json listed: $(cat out.txt)"
  done
  run render scene.yaml -o default --quiet
  # The files are listed in frame order, whatever thread encoded them first.
  [ "$(head -4 out.txt | tr '\n' ' ')" = "default/frame_0000.png default/frame_0001.png default/frame_0002.png default/frame_0003.png " ] ||
    fail "frames not listed in order: $(cat out.txt)"
  for threads in 0 1 2 5; do same_frames default "t$threads"; done
  run render scene.yaml -o x --threads -1
  expect_error 2 "" "--threads" x
}

case_png_compression_changes_bytes_not_pixels() {
  write_moving_scene
  run render scene.yaml -o default --quiet
  run render scene.yaml -o named_default --quiet --png-compression default
  same_frames default named_default
  for level in fast small; do
    run render scene.yaml -o "$level" --quiet --png-compression "$level"
    [ "$rc" -eq 0 ] || fail "$level: exit $rc: $(cat err.txt)"
    for f in 0 1 2 3; do
      run compare "$level/frame_000$f.png" "default/frame_000$f.png"
      [ "$rc" -eq 0 ] || fail "$level frame $f: the pixels differ from default: $(cat out.txt err.txt)"
    done
    cmp -s "$level/poses.json" default/poses.json || fail "$level: poses.json differs"
  done
  cmp -s fast/frame_0001.png default/frame_0001.png && fail "fast wrote the bytes of default"
  # The scene's key gives the bytes of the option; the option overrides the key.
  sed 's/render: {width: 64, height: 48, samples: 1, fps: 4}/render: {width: 64, height: 48, samples: 1, fps: 4, png: {compression: fast}}/' scene.yaml >fast.yaml
  # (Another scene file: the frames' text names it, so they are compared with renders of it.)
  run render fast.yaml -o keyed --quiet
  [ "$rc" -eq 0 ] || fail "render.png.compression: exit $rc: $(cat err.txt)"
  run render fast.yaml -o keyed_fast --quiet --png-compression fast
  run render fast.yaml -o overridden --quiet --png-compression default
  for f in 0 1 2 3; do
    cmp -s "keyed/frame_000$f.png" "keyed_fast/frame_000$f.png" || fail "render.png: fast differs from --png-compression fast"
    cmp -s "keyed/frame_000$f.png" "overridden/frame_000$f.png" && fail "--png-compression default did not override the scene"
  done
}

case_every_compression_decodes_with_pythons_zlib_to_the_same_pixels() {
  write_moving_scene
  for level in fast default small; do
    run render scene.yaml -o "$level" --quiet --png-compression "$level"
    [ "$rc" -eq 0 ] || fail "$level: exit $rc: $(cat err.txt)"
  done
  # The frames of each setting, decoded without quatcam or libpng: the same size and samples for
  # every setting, and not one flat colour (a scene in view).
  PYTHONPATH="$SUPPORT" python3 - <<'PY' || fail "python's decoding differs between the settings"
import sys
import png_read  # tests/support/png_read.py
for f in range(4):
    frames = {level: png_read.read_png(f"{level}/frame_{f:04d}.png") for level in ("fast", "default", "small")}
    w, h, channels, rows = frames["default"]
    if (w, h, channels) != (64, 48, 3) or len({tuple(r) for r in rows}) < 2:
        sys.exit(f"frame {f}: {w}x{h}x{channels}, {len({tuple(r) for r in rows})} distinct rows")
    for level, decoded in frames.items():
        if decoded != frames["default"]:
            sys.exit(f"frame {f}: {level} decodes to other pixels than default")
PY
}

case_verbose_timings_count_the_model_import() {
  # --verbose's `load` is the scene and model import: the bunny's 69,666 triangles take a
  # visible time (it read 0.000 s when the timer started after the import).
  run render "$GLMARK2/bunny.obj" -o bunny --turntable 1 --width 32 --height 24 --samples 1 --quiet --verbose
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  local load
  load=$(sed -n 's/^quatcam: timings: load \([0-9.]*\) s, .*/\1/p' err.txt)
  [ -n "$load" ] || fail "no timings line: $(cat err.txt)"
  awk -v s="$load" 'BEGIN {exit !(s > 0.0005)}' || fail "load $load s for a 69,666-triangle model"
  echo "ok: load $load s"
}

case_png_compression_errors_name_the_place() {
  write_moving_scene
  sed 's/render: {width: 64, height: 48, samples: 1, fps: 4}/render: {width: 64, height: 48, samples: 1, fps: 4, png: {compression: tiny}}/' scene.yaml >bad.yaml
  run render bad.yaml -o out
  expect_error 2 "bad.yaml:1:72: " "png compression 'tiny' is unknown; expected fast, default or small" out
  sed 's/render: {width: 64, height: 48, samples: 1, fps: 4}/render: {width: 64, height: 48, samples: 1, fps: 4, png: {level: 3}}/' scene.yaml >bad.yaml
  run render bad.yaml -o out
  expect_error 2 "bad.yaml:1:" "level" out
  run render scene.yaml -o out --png-compression tiny
  expect_error 2 "" "--png-compression" out
}

run_case
