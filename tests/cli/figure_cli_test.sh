#!/usr/bin/env bash
# `quatcam figure`: figure files, the convention card of scene and pose files, located errors.
# Usage: figure_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error, png_size
ASSETS=$3
TEST_DATA=$6
begin_case "$1" "$2"

write_figure() {
  cat >fig.yaml <<'YAML'
figure: {title: 'Two views', columns: 2, gap: 10}
definitions:
  view: &view
    render: {width: 120, height: 90, samples: 1, background: '#ffffff'}
    camera: {position: [0, 0, 4]}
views:
  - caption: 'left'
    scene: {<<: *view, objects: [{primitive: cube}]}
  - caption: 'right'
    scene: {<<: *view, objects: [{primitive: sphere}]}
YAML
}

case_composes_views_in_a_grid() {
  write_figure
  run figure fig.yaml -o out.png
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(cat out.txt)" = "out.png" ] || fail "stdout: $(cat out.txt)"
  read -r w h < <(png_size out.png)
  # 2 views of 120 px, gap 10, margins 16 (the minimum) on both sides; scaled: gap and margins 20.
  [ "$w" -eq $((16 + 120 + 10 + 120 + 16)) ] || fail "width $w"
  [ "$h" -gt 90 ] || fail "height $h"
  run figure fig.yaml -o big.png --scale 2
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  read -r w2 h2 < <(png_size big.png)
  [ "$w2" -eq $((20 + 240 + 20 + 240 + 20)) ] || fail "scaled width $w2"
  echo "ok: ${w}x${h}, scaled ${w2}x${h2}"
}

case_card_of_scene_and_pose_files() {
  cat >cam.yaml <<'YAML'
render: {width: 64, height: 48, samples: 1}
camera: {position: [1, 2, 3], orientation: {look_at: [0, 0, 0]}}
YAML
  run figure --card cam.yaml -o card.png
  [ "$rc" -eq 0 ] || fail "scene card: exit $rc: $(cat err.txt)"
  run render cam.yaml -o frames
  [ "$rc" -eq 0 ] || fail "render: $(cat err.txt)"
  run figure --card frames/poses.json -o card_json.png
  [ "$rc" -eq 0 ] || fail "json card: exit $rc: $(cat err.txt)"
  printf '0.0 1 2 3 0 0 0 1\n' >traj.txt
  run figure --card traj.txt -o card_tum.png
  [ "$rc" -eq 0 ] || fail "TUM card: exit $rc: $(cat err.txt)"
  run figure --card traj.txt --frame 5 -o out.png
  expect_error 2 "traj.txt" "frame 5 is beyond" out.png
}

case_errors_are_located() {
  write_figure
  sed -i 's/columns: 2/columns: 0/' fig.yaml
  run figure fig.yaml -o out.png
  expect_error 2 "fig.yaml:1:" "columns 0 is outside" out.png
  printf 'views:\n  - {scene: {diagrams: [{gimbal: {angles_deg: [1, 2]}}]}}\n' >bad.yaml
  run figure bad.yaml -o out.png
  expect_error 2 "bad.yaml:2:" "sequence of 3" out.png
  run figure -o out.png
  expect_error 2 "" "exactly one of" out.png
  run figure missing.yaml -o out.png
  expect_error 2 "missing.yaml" "no such file" out.png
  # Label markup is checked when the scene is read, at the label: no output, one short line.
  printf "views:\n  - {scene: {objects: [{primitive: cube, label: 'v_'}]}}\n" >label.yaml
  run figure label.yaml -o out.png
  expect_error 2 "label.yaml:2:49: " "label 'v_': " out.png
  # A model file given where a scene is expected: the error quotes a few dozen characters.
  for i in $(seq 1 20000); do echo "v 0.2965 0.1234 -0.5678"; done >bunny.yaml
  run figure --card bunny.yaml -o out.png
  expect_error 2 "bunny.yaml:1:1: " "expected a mapping for the scene, got 'v 0.2965" out.png
  [ "$(wc -c <err.txt)" -lt 200 ] || fail "error line of $(wc -c <err.txt) bytes"
}

# COLMAP's images.txt is told by its content (the file in tests/data is not named images.txt)
# and needs no rate: frame N is the Nth image in IMAGE_ID order.
case_card_of_colmap_images() {
  cp "$TEST_DATA/trajectories/colmap_images.txt" colmap_images.txt
  cp colmap_images.txt images.txt
  for f in colmap_images.txt images.txt; do
    run figure --card "$f" --frame 1 -o "card_$f.png"
    [ "$rc" -eq 0 ] || fail "COLMAP card of $f: exit $rc: $(cat err.txt)"
    [ -s "card_$f.png" ] || fail "no card_$f.png"
  done
  run figure --card images.txt --frame 2 -o out.png
  expect_error 2 "images.txt: " "frame 2 is beyond the file's 2 pose(s)" out.png
}

# TUM RGB-D's 4-decimal quaternions load (CONVENTIONS: within 1e-3 normalised) and --verbose
# reports the largest correction and where it was made.
case_verbose_reports_normalisation() {
  cp "$TEST_DATA/trajectories/tum_rgbd_4_decimals.txt" groundtruth.txt
  run figure --card groundtruth.txt -o card.png
  [ "$rc" -eq 0 ] || fail "TUM card: exit $rc: $(cat err.txt)"
  grep -q "normalised" err.txt && fail "normalisation reported without --verbose: $(cat err.txt)"
  run --verbose figure --card groundtruth.txt -o card.png
  [ "$rc" -eq 0 ] || fail "TUM card --verbose: exit $rc: $(cat err.txt)"
  grep -qF "quatcam: normalised 1 quaternion; largest correction 4.27" err.txt || fail "no report: $(cat err.txt)"
  grep -qF "at groundtruth.txt:4:40" err.txt || fail "report lacks the place: $(cat err.txt)"
  echo "ok: $(grep normalised err.txt)"
}

run_case
