#!/usr/bin/env bash
# Command-line tests of diagram shapes, labels and ghosts (diagram/shapes.h) with the real
# `quatcam`. Usage: diagram_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error, png_size
ASSETS=$3
begin_case "$1" "$2"

# scene_with OBJECT_LINES...: a small scene whose objects are the given lines.
scene_with() {
  {
    echo "render: {width: 64, height: 48, samples: 1, background: '#ffffff'}"
    echo "camera: {position: [0, 1, 4], orientation: {look_at: [0, 0, 0]}}"
    echo "objects:"
    for line in "$@"; do echo "$line"; done
  } >scene.yaml
}

case_errors() {
  scene_with "  - {name: u, arrow: {from: [0, 0, 0], to: [0, 0, 0]}}"
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:4:44:" "arrow has zero length (from [0, 0, 0] to [0, 0, 0])" out
  scene_with "  - {name: t, arc: {axis: [0, 0, 1], from: [1, 0, 0], angle_dg: 30}}"
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:4:55:" "unknown key 'angle_dg' in arc (did you mean 'angle_deg'?)" out
  scene_with "  - {name: p, trace: {object: bunny}}"
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:4:31:" "trace object 'bunny' names no object" out
  scene_with "  - {name: g, grid: {size: 1, step: 0.3}}"
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:4:37:" "not a whole number of steps" out
  scene_with "  - {name: b, primitive: cube, ghost: {count: 0, from: 0, to: 1}}"
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:4:47:" "count must be within 1…1000, got 0" out
  scene_with "  - {name: b, primitive: cube, label: {txt: hello}}"
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:4:40:" "unknown key 'txt' in label (did you mean 'text'?)" out
}

case_shapes_render() {
  scene_with \
    "  - {name: frame, triad: {length: 0.8}}" \
    "  - {name: u, arrow: {origin: [0, 0, 0], vector: [0.5, 0.5, 0]}, material: {color: '#3070ff'}, label: u}" \
    "  - {name: theta, arc: {axis: [0, 1, 0], from: [1, 0, 0], angle_deg: 120, radius: 0.5}, label: 'θ'}" \
    "  - {name: ring, torus: {radius: 1, tube_radius: 0.02}}" \
    "  - {name: ball, sphere: {radius: 1}, material: {opacity: 0.2}}" \
    "  - {name: ground, grid: {size: 2, step: 0.5}, position: [0, -1, 0]}" \
    "  - {name: cam, frustum: {fov_y_deg: 40, depth: 0.4}, position: [1, 0.5, 1], orientation: {look_at: [0, 0, 0]}}" \
    "  - {name: dots, points: {points: [[0, 1, 0], [1, 1, 0]]}}" \
    "  - {name: line, polyline: {points: [[0, 1, 0], [1, 1, 0], [1, 1, 1]]}}"
  run render scene.yaml -o out
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ -f out/frame_0000.png ] || fail "no frame: $(cat out.txt) $(ls out)"
  # Not a blank image: the same view without the shapes differs beyond tolerance (exit 1).
  scene_with "  - {name: u, arrow: {to: [0, 0, 0.001]}, scale: 0.001}"
  run render scene.yaml -o empty
  [ "$rc" -eq 0 ] || fail "empty scene: exit $rc: $(cat err.txt)"
  run compare out/frame_0000.png empty/frame_0000.png
  [ "$rc" -eq 1 ] || fail "the shapes drew nothing visible: compare exit $rc: $(cat out.txt)"
  echo ok
}

case_flythrough_figure_renders() {
  run render "$ASSETS/figures/flythrough.yaml" -o out --width 160 --height 105
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ -f out/frame_0000.png ] || fail "no frame: $(ls out)"
  echo ok
}

run_case
