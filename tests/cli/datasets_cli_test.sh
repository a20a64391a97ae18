#!/usr/bin/env bash
# Command-line tests of `quatcam imu` (docs/datasets.md).
# Usage: datasets_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error
begin_case "$1" "$2"

# 5 frames at 10 fps of a red unlit ball (the marker, centre at MARKER) seen from a camera on a
# C² path (B-spline keys from before the first frame to after the last), on black.
MARKER=0.8,0.5,0
write_scene() {  # $1: extra lines of the camera (an imu)
  cat >scene.yaml <<YAML
render: {width: 64, height: 48, samples: 1, background: '#000000', fps: 10, duration: 0.5}
camera:
  fov_y_deg: 50
  interpolation: bspline
  keyframes:
    - {t: -0.5, position: [-0.6, 0.2, 4.2], orientation: {look_at: [0, 0, 0]}}
    - {t: 0.0, position: [0.0, 0.4, 4.0], orientation: {look_at: [0, 0, 0]}}
    - {t: 0.5, position: [0.8, 0.8, 3.8], orientation: {look_at: [0.1, 0, 0]}}
    - {t: 1.0, position: [1.4, 1.0, 3.4], orientation: {look_at: [0, 0, 0]}}
$1
objects:
  - {name: marker, primitive: sphere, position: [$MARKER], scale: 0.5, material: {color: '#ff0000', unlit: true}}
YAML
}

case_imu_writes_csv() {
  write_scene "  imu: {rate_hz: 100, gyro: {noise_density: 1e-4}, seed: 3}"
  run imu scene.yaml -o imu.csv
  [ "$rc" -eq 0 ] || fail "imu: exit $rc: $(cat err.txt)"
  [ "$(cat out.txt)" = "imu.csv" ] || fail "stdout: $(cat out.txt)"
  head -1 imu.csv | grep -qx '#timestamp \[ns\],w_RS_S_x \[rad s^-1\],w_RS_S_y \[rad s^-1\],w_RS_S_z \[rad s^-1\],a_RS_S_x \[m s^-2\],a_RS_S_y \[m s^-2\],a_RS_S_z \[m s^-2\]' ||
    fail "header: $(head -1 imu.csv)"
  # 0 … 0.4 s at 100 Hz: 41 samples, 10 ms apart, 7 fields each.
  [ "$(tail -n +2 imu.csv | wc -l)" -eq 41 ] || fail "$(tail -n +2 imu.csv | wc -l) samples, expected 41"
  awk -F, 'NR > 1 && (NF != 7 || $1 != (NR - 2) * 10000000) { print "bad line " NR ": " $0; exit 1 }' imu.csv ||
    fail "timestamps or fields"
  # The same seed gives the same file; another seed another.
  cp imu.csv first.csv
  run imu scene.yaml -o imu.csv
  cmp -s imu.csv first.csv || fail "a second run differs"
  sed -i 's/seed: 3/seed: 4/' scene.yaml
  run imu scene.yaml -o imu.csv
  ! cmp -s imu.csv first.csv || fail "another seed gives the same readings"
  echo "ok: 41 samples at 100 Hz, deterministic for a seed"
}

case_imu_bad_input_exits_2() {
  write_scene "  imu: {rate_hz: 100, gyro: {noise_densty: 1e-4}}"
  run imu scene.yaml -o imu.csv
  expect_error 2 "scene.yaml:10:30: " "unknown key 'noise_densty'" imu.csv
  write_scene "  imu: {rate_hz: -5}"
  run imu scene.yaml -o imu.csv
  expect_error 2 "scene.yaml:10:18: " "rate_hz must be positive, got -5" imu.csv
  write_scene ""
  run imu scene.yaml -o imu.csv
  expect_error 2 "scene.yaml: " "the camera has no imu" imu.csv
  write_scene "  imu: {rate_hz: 100}"
  run imu scene.yaml -o imu.csv --object nothing
  expect_error 2 "" "the scene has no object named 'nothing'" imu.csv
}

run_case
