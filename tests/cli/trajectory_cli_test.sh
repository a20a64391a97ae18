#!/usr/bin/env bash
# Command-line tests of recorded trajectories (`trajectory:` in a scene) and of
# `quatcam poses --format kitti`. Usage: trajectory_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
# Round trips: poses out of a keyframed scene, read back by a scene whose camera follows them,
# poses out again; `quatcam compare` then checks every frame to 1e-9 (position, metres) and
# 1e-9 rad (angle).
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error, png_size
begin_case "$1" "$2"

# A camera that moves and turns (slerp between keys about a slanted axis), 12 frames at 4 fps.
write_source_scene() {
  cat >source.yaml <<YAML
render: {width: 64, height: 48, samples: 1, fps: 4, duration: 3}
camera:
  fov_y_deg: 45
  keyframes:
    - {t: 0, position: [0, 0.5, 3], orientation: {axis: [0.2, 1, 0.1], angle_deg: -20}}
    - {t: 1.3, position: [1.25, 0.1, 2.5], orientation: {axis: [0.2, 1, 0.1], angle_deg: 35}}
    - {t: 3, position: [-0.7, 1, 4], orientation: {axis: [1, 0.3, 0], angle_deg: 110}}
objects:
  - {name: box, primitive: cube}
YAML
}

# follower.yaml: the same render settings, the camera on the trajectory given as $1.
write_follower_scene() {
  cat >follower.yaml <<YAML
render: {width: 64, height: 48, samples: 1, fps: 4, duration: 3}
camera:
  fov_y_deg: 45
  trajectory: $1
objects:
  - {name: box, primitive: cube}
YAML
}

# same_poses A B: quatcam compare of two pose files, every frame within 1e-9 m and 1e-9 rad.
same_poses() {
  run compare "$1" "$2" --max-position-error 1e-9 --max-angle-deg 5.7e-8
  [ "$rc" -eq 0 ] || fail "$1 vs $2: exit $rc: $(cat out.txt) $(cat err.txt)"
  grep -q "poses: 12 frames" out.txt || fail "expected 12 frames compared: $(cat out.txt)"
  echo "ok: $1 = $2: $(grep '^poses:' out.txt)"
}

case_tum_round_trip() {
  write_source_scene
  run poses source.yaml --format json -o source.json
  [ "$rc" -eq 0 ] || fail "json: $(cat err.txt)"
  run poses source.yaml --format tum -o traj.tum
  [ "$rc" -eq 0 ] || fail "tum: $(cat err.txt)"
  write_follower_scene "{file: traj.tum, format: tum}"
  run poses follower.yaml --format json -o back.json
  [ "$rc" -eq 0 ] || fail "follower: $(cat err.txt)"
  same_poses back.json source.json
  run poses follower.yaml --format tum -o back.tum
  same_poses back.tum traj.tum
  # A shifted clock: time_offset moves the whole path, so frame 0 now shows the pose of t = 1 s.
  write_follower_scene "{file: traj.tum, format: tum, time_offset: -1}"
  run poses follower.yaml --format json -o shifted.json
  run compare shifted.json source.json --max-position-error 1e-9 --max-angle-deg 5.7e-8
  [ "$rc" -eq 1 ] || fail "a shifted path must differ: exit $rc: $(cat out.txt)"
  run poses follower.yaml --format tum --frames 0:1
  [ "$(grep -v '^#' out.txt | cut -d' ' -f2-)" = "$(grep -v '^#' traj.tum | sed -n 5p | cut -d' ' -f2-)" ] ||
    fail "time_offset -1: $(grep -v '^#' out.txt) vs $(grep -v '^#' traj.tum | sed -n 5p)"
}

case_kitti_round_trip() {
  write_source_scene
  run poses source.yaml --format json -o source.json
  run poses source.yaml --format kitti -o traj.kitti --times times.txt
  [ "$rc" -eq 0 ] || fail "kitti: $(cat err.txt)"
  [ "$(cat out.txt | tr '\n' ' ')" = "times.txt traj.kitti " ] || fail "printed paths: $(cat out.txt)"
  [ "$(wc -l <traj.kitti)" -eq 12 ] && [ "$(wc -l <times.txt)" -eq 12 ] || fail "12 lines each expected"
  awk 'NF != 12 { exit 1 }' traj.kitti || fail "a KITTI line has 12 numbers: $(head -n 2 traj.kitti)"
  [ "$(sed -n 2p times.txt)" = "0.25" ] || fail "times.txt: $(head -n 3 times.txt)"
  write_follower_scene "{file: traj.kitti, format: kitti, times: times.txt}"
  run poses follower.yaml --format json -o back.json
  [ "$rc" -eq 0 ] || fail "follower: $(cat err.txt)"
  same_poses back.json source.json
  run poses follower.yaml --format kitti -o back.kitti
  write_follower_scene "{file: back.kitti, format: kitti, rate: 4}"
  run poses follower.yaml --format json -o back_rate.json
  same_poses back_rate.json source.json
  # To stdout: the 12 numbers a line and nothing else, the times file still written.
  run poses source.yaml --format kitti --times t2.txt
  [ "$rc" -eq 0 ] && cmp -s out.txt traj.kitti && cmp -s t2.txt times.txt || fail "stdout kitti differs"
  run poses source.yaml --format tum --times t3.txt
  expect_error 2 "" "--times writes KITTI's times file"
}

case_colmap_round_trip() {
  write_source_scene
  run poses source.yaml --format json -o source.json
  run poses source.yaml --format colmap -o model
  [ "$rc" -eq 0 ] || fail "colmap: $(cat err.txt)"
  write_follower_scene "{file: model/images.txt, format: colmap, rate: 4}"
  run poses follower.yaml --format json -o back.json
  [ "$rc" -eq 0 ] || fail "follower: $(cat err.txt)"
  same_poses back.json source.json
}

# CONVENTIONS: a quaternion typed with 4 decimals (0.7071 for sqrt(1/2)) is normalised, and
# --verbose says where the largest correction was; poses writes unit quaternions.
case_four_decimal_quaternions_are_normalised() {
  cat >scene.yaml <<'YAML'
render: {width: 64, height: 48, samples: 1, fps: 4, duration: 0.5}
camera:
  position: [0, 0, 5]
  orientation: {w: 0.7071, x: 0, y: 0.7071, z: 0}
objects:
  - {primitive: cube}
YAML
  run poses scene.yaml --format tum
  [ "$rc" -eq 0 ] || fail "poses: exit $rc: $(cat err.txt)"
  [ ! -s err.txt ] || fail "stderr without --verbose: $(cat err.txt)"
  run --verbose poses scene.yaml --format tum
  [ "$rc" -eq 0 ] || fail "poses --verbose: exit $rc: $(cat err.txt)"
  grep -qF "quatcam: normalised 1 quaternion; largest correction 9.5" err.txt || fail "no report: $(cat err.txt)"
  grep -qF "at scene.yaml:4:16" err.txt || fail "report lacks the place: $(cat err.txt)"
  # Beyond 1e-3 it is an error naming the value, its norm and the remedy.
  sed -i 's/w: 0.7071, x: 0, y: 0.7071/w: 0.7, x: 0, y: 0.7/' scene.yaml
  run poses scene.yaml
  expect_error 2 "scene.yaml:4:16: " "quaternion wxyz(0.7, 0, 0.7, 0) has norm 0.98994949"
  grep -qF "normalise it" err.txt || fail "no remedy: $(cat err.txt)"
}

case_malformed_trajectory_line() {
  write_source_scene
  run poses source.yaml --format tum -o traj.tum
  # The 4th pose line (file line 10, after six header lines) loses its qw.
  sed -i '10s/ [^ ]*$//' traj.tum
  write_follower_scene "{file: traj.tum, format: tum}"
  run render follower.yaml -o out --quiet
  expect_error 2 "traj.tum:10:1: " "a TUM line has 8 numbers" out
  write_follower_scene "{file: traj.tum, format: tum, camera_axes: opengl}"
  run render follower.yaml -o out --quiet
  expect_error 2 "follower.yaml:4:58: " "tum fixes the camera axes" out
  printf '0 0 0 0 0 0 0 1\n1 0 0 0 0 0.5 0 0.5\n' >bad.tum
  write_follower_scene "{file: bad.tum, format: tum}"
  run render follower.yaml -o out --quiet
  expect_error 2 "bad.tum:2:9: " "has norm 0.70710678" out
}

run_case
