#!/usr/bin/env bash
# `quatcam figure`: figure files, the convention card of scene and pose files, located errors.
# Usage: figure_cli_test.sh QUATCAM CASE ASSETS
set -uo pipefail
QUATCAM=$1
CASE=$2
ASSETS=$3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cd "$TMP" || exit 1

fail() { echo "FAIL [$CASE]: $*" >&2; exit 1; }
run() { "$QUATCAM" "$@" >out.txt 2>err.txt; rc=$?; }
png_size() { python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print(*struct.unpack('>II', d[16:24]))" "$1"; }

expect_error() {
  local where=$1 part=$2
  [ "$rc" -eq 2 ] || fail "exit code $rc, expected 2; stderr: $(cat err.txt)"
  [ "$(wc -l <err.txt)" -eq 1 ] || fail "expected one line on stderr, got: $(cat err.txt)"
  grep -q "^quatcam: error: $where" err.txt || fail "stderr does not start with 'quatcam: error: $where': $(cat err.txt)"
  grep -qF -- "$part" err.txt || fail "stderr lacks '$part': $(cat err.txt)"
  [ ! -e out.png ] || fail "a PNG was left behind"
  echo "ok: $(cat err.txt)"
}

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
  expect_error "traj.txt" "frame 5 is beyond"
}

case_errors_are_located() {
  write_figure
  sed -i 's/columns: 2/columns: 0/' fig.yaml
  run figure fig.yaml -o out.png
  expect_error "fig.yaml:1:" "columns 0 is outside"
  printf 'views:\n  - {scene: {diagrams: [{gimbal: {angles_deg: [1, 2]}}]}}\n' >bad.yaml
  run figure bad.yaml -o out.png
  expect_error "bad.yaml:2:" "sequence of 3"
  run figure -o out.png
  expect_error "" "exactly one of"
  run figure missing.yaml -o out.png
  expect_error "missing.yaml" "no such file"
}

"case_$CASE"
