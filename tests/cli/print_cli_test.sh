#!/usr/bin/env bash
# Print output of `quatcam render`: --scale, render.scale, render.dpi and the PNG's pHYs chunk.
# Usage: print_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error, png_size
DATA=$6
begin_case "$1" "$2"

# Pixels per metre (x) of the pHYs chunk, or "none".
png_ppm() {
  local at
  at=$(grep -abo pHYs "$1" | head -n 1 | cut -d: -f1)
  [ -n "$at" ] || { echo none; return; }
  od -An -tu1 -j$((at + 4)) -N4 "$1" | awk '{printf "%d\n", $1*16777216+$2*65536+$3*256+$4}'
}

case_scale_renders_the_same_framing_bigger() {
  cp "$DATA/render/print_figure.yaml" scene.yaml
  run render scene.yaml -o s1 --quiet
  [ "$rc" -eq 0 ] || fail "scale 1: exit $rc: $(cat err.txt)"
  [ "$(png_size s1/frame_0000.png)" = "200 120" ] || fail "scale 1 size $(png_size s1/frame_0000.png)"
  [ "$(png_ppm s1/frame_0000.png)" = none ] || fail "scale 1 has a pHYs chunk"
  run render scene.yaml -o s2 --scale 2 --quiet
  [ "$rc" -eq 0 ] || fail "--scale 2: exit $rc: $(cat err.txt)"
  [ "$(png_size s2/frame_0000.png)" = "400 240" ] || fail "--scale 2 size $(png_size s2/frame_0000.png)"
  # 192 dpi = 7559.06 pixels per metre.
  [ "$(png_ppm s2/frame_0000.png)" = 7559 ] || fail "--scale 2 pHYs $(png_ppm s2/frame_0000.png)"
  # render.scale: 2 in the file is the same as --scale 2, pixel for pixel.
  sed 's/samples: 4,/samples: 4, scale: 2,/' scene.yaml >scaled.yaml
  run render scaled.yaml -o f2 --quiet
  [ "$rc" -eq 0 ] || fail "render.scale 2: exit $rc: $(cat err.txt)"
  run compare f2/frame_0000.png s2/frame_0000.png  # defaults: threshold 0, no pixel may differ
  [ "$rc" -eq 0 ] || fail "render.scale 2 differs from --scale 2: $(cat out.txt) $(cat err.txt)"
  # --scale overrides the file's scale.
  run render scaled.yaml -o o3 --scale 3 --quiet
  [ "$(png_size o3/frame_0000.png)" = "600 360" ] || fail "--scale 3 over scale 2: $(png_size o3/frame_0000.png)"
}

case_dpi_sets_scale_and_phys() {
  cp "$DATA/render/print_figure.yaml" scene.yaml
  sed -i 's/samples: 4,/samples: 4, dpi: 300,/' scene.yaml
  run render scene.yaml -o d --quiet
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  # 300 / 96 = 3.125: 200 x 120 becomes 625 x 375; 300 dpi = 11811.02 pixels per metre.
  [ "$(png_size d/frame_0000.png)" = "625 375" ] || fail "size $(png_size d/frame_0000.png)"
  [ "$(png_ppm d/frame_0000.png)" = 11811 ] || fail "pHYs $(png_ppm d/frame_0000.png)"
}

case_scale_errors() {
  cp "$DATA/render/print_figure.yaml" scene.yaml
  run render scene.yaml -o e --scale 9
  expect_error 2 "--scale 9 " "is outside 1…8" e
  sed 's/samples: 4,/samples: 4, scale: 2, dpi: 300,/' scene.yaml >both.yaml
  run render both.yaml -o e
  expect_error 2 "both.yaml:3:[0-9][0-9]*: " "render has both scale and dpi" e
}

run_case
