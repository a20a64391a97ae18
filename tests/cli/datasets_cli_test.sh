#!/usr/bin/env bash
# Command-line tests of `quatcam imu` and `quatcam render --layout` (docs/datasets.md).
# Usage: datasets_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
# Each layout is read back by tests/cli/dataset_reader.py, a reader written apart from quatcam
# (Python's standard library): it parses the index files as the datasets' tools do, decodes the
# frames and checks that a marker's known world position, projected with the layout's own
# poses and intrinsics, lands on the marker's pixels in every frame.
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error
READER="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/dataset_reader.py"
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
READ_ARGS=(--point "$MARKER" --fov-y-deg 50 --width 64 --height 48 --fps 10 --frames 5)

# A scene whose camera ($1: the camera's YAML) follows a trajectory file of the dataset in ds/
# must have the poses of ds/poses.json at every frame ($2 names the file in the message).
follows_the_scene() {
  cat >follower.yaml <<YAML
render: {width: 64, height: 48, samples: 1, fps: 10, duration: 0.5}
camera: $1
objects:
  - {name: marker, primitive: sphere, position: [$MARKER], scale: 0.5}
YAML
  run poses follower.yaml -o follower.json
  [ "$rc" -eq 0 ] || fail "poses follower.yaml: exit $rc: $(cat err.txt)"
  run compare ds/poses.json follower.json --max-position-error 1e-9 --max-angle-deg 1e-7
  [ "$rc" -eq 0 ] || fail "$2 read back differs from the scene's poses: $(cat out.txt) $(cat err.txt)"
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

case_layout_euroc() {
  write_scene "  imu: {rate_hz: 100, gyro: {noise_density: 1e-4, random_walk: 1e-5}, accel: {noise_density: 1e-3}, seed: 1}"
  run render scene.yaml -o ds --layout euroc
  [ "$rc" -eq 0 ] || fail "render --layout euroc: exit $rc: $(cat err.txt)"
  for f in ds/mav0/cam0/data.csv ds/mav0/cam0/sensor.yaml ds/mav0/imu0/data.csv ds/mav0/imu0/sensor.yaml \
           ds/mav0/state_groundtruth_estimate0/data.csv ds/poses.json ds/mav0/cam0/data/100000000.png; do
    grep -qxF "$f" out.txt || fail "$f not listed on stdout: $(cat out.txt)"
  done
  python3 "$READER" euroc ds "${READ_ARGS[@]}" --imu-rate 100 || fail "the EuRoC reader refused the dataset"
}

case_layout_euroc_body_imu() {
  # The IMU is the rig body; the camera sits 5 cm to its right, turned 10° about its y.
  write_scene "  imu: {rate_hz: 50, T_body_camera: {position: [0.05, 0, 0], orientation: {axis: [0, 1, 0], angle_deg: 10}}}"
  run render scene.yaml -o ds --layout euroc
  [ "$rc" -eq 0 ] || fail "render --layout euroc: exit $rc: $(cat err.txt)"
  python3 "$READER" euroc ds "${READ_ARGS[@]}" --imu-rate 50 || fail "the EuRoC reader refused the dataset"
}

case_layout_euroc_without_imu() {
  write_scene ""
  run render scene.yaml -o ds --layout euroc
  [ "$rc" -eq 0 ] || fail "render --layout euroc: exit $rc: $(cat err.txt)"
  [ ! -e ds/mav0/imu0 ] || fail "imu0 written for a camera without imu"
  python3 "$READER" euroc ds "${READ_ARGS[@]}" || fail "the EuRoC reader refused the dataset"
  # quatcam's own CSV trajectory reader (poses/trajectory.h, which knows EuRoC's columns by their
  # header) follows the ground truth: without an IMU the body is the camera's OpenGL frame.
  follows_the_scene "{fov_y_deg: 50, trajectory: {file: ds/mav0/state_groundtruth_estimate0/data.csv, format: csv,
          time_unit: ns, direction: camera_to_world, camera_axes: opengl}}" "the ground truth"
  echo "ok: state_groundtruth_estimate0 read back by quatcam's CSV reader matches poses.json"
}

case_layout_tum_rgbd() {
  write_scene ""
  run render scene.yaml -o ds --layout tum-rgbd
  [ "$rc" -eq 0 ] || fail "render --layout tum-rgbd: exit $rc: $(cat err.txt)"
  [ -f ds/rgb/0.100000.png ] || fail "no ds/rgb/0.100000.png: $(cat out.txt)"
  python3 "$READER" tum-rgbd ds "${READ_ARGS[@]}" || fail "the TUM reader refused the dataset"
  # quatcam's own TUM trajectory reader (poses/trajectory.h, written apart from the writer) follows
  # groundtruth.txt: its poses are the scene's at every frame.
  follows_the_scene "{fov_y_deg: 50, trajectory: {file: ds/groundtruth.txt, format: tum}}" "groundtruth.txt"
  echo "ok: groundtruth.txt read back by quatcam's TUM reader matches poses.json"
}

# render.outputs' depth goes into the layout: depth/<t>.png at TUM's 5000 per metre, listed in
# depth.txt, read back by the independent reader at the marker; another scale is refused.
case_layout_tum_rgbd_carries_depth() {
  write_scene ""
  sed -i 's/^render: {/render: {outputs: [color, depth], /' scene.yaml
  run render scene.yaml -o ds --layout tum-rgbd
  [ "$rc" -eq 0 ] || fail "render --layout tum-rgbd with depth: exit $rc: $(cat err.txt)"
  [ -f ds/depth/0.100000.png ] || fail "no ds/depth/0.100000.png: $(ls -R ds)"
  [ -f ds/depth.txt ] || fail "no ds/depth.txt"
  python3 "$READER" tum-rgbd ds "${READ_ARGS[@]}" || fail "the TUM reader refused the dataset's depth"
  sed -i 's/^render: {/render: {depth_scale: 1000, /' scene.yaml
  run render scene.yaml -o ds2 --layout tum-rgbd
  expect_error 2 "scene.yaml:1:" "--layout tum-rgbd writes depth at 5000 per metre" ds2
}

case_layout_nerfstudio() {
  write_scene ""
  run render scene.yaml -o ds --layout nerfstudio
  [ "$rc" -eq 0 ] || fail "render --layout nerfstudio: exit $rc: $(cat err.txt)"
  [ -f ds/images/frame_0004.png ] || fail "no ds/images/frame_0004.png: $(cat out.txt)"
  python3 "$READER" nerfstudio ds "${READ_ARGS[@]}" || fail "the nerfstudio reader refused the dataset"
}

# With instance among the outputs, each frame gets nerfstudio's mask_path: 255 on the objects, 0
# (left out of training) on the background.
case_layout_nerfstudio_masks() {
  write_scene ""
  run render scene.yaml -o ds --layout nerfstudio --outputs color,instance
  [ "$rc" -eq 0 ] || fail "render --layout nerfstudio --outputs color,instance: exit $rc: $(cat err.txt)"
  grep -qxF ds/masks/frame_0004.png out.txt || fail "no ds/masks/frame_0004.png: $(cat out.txt)"
  python3 "$READER" nerfstudio ds "${READ_ARGS[@]}" --masks || fail "the nerfstudio reader refused the masks"
}

# BOP: a red unlit ball (obj_id 5 by its `id:`, its model origin at its centre) partly hidden by a
# green box, from a moving camera, read back by the independent reader: cam_K, cam_*_w2c and
# cam_*_m2c put the ball's centre on its rgb pixels and in its masks, depth × depth_scale is its
# distance in mm, boxes, counts and visib_fract agree with the masks; --bop-scene-id names the folder.
case_layout_bop() {
  cat >bop.yaml <<YAML
render: {width: 64, height: 48, samples: 4, background: '#000000', fps: 10, duration: 0.3}
camera:
  fov_y_deg: 50
  keyframes:
    - {t: 0.0, position: [0.0, 0.0, 4.0], orientation: {look_at: [0, 0, 0]}}
    - {t: 0.2, position: [0.4, 0.2, 3.8], orientation: {look_at: [0, 0, 0]}}
objects:
  - {name: ball, id: 5, primitive: sphere, material: {color: '#ff0000', unlit: true}}
  - {name: box, primitive: cube, scale: 0.4, position: [0.45, 0.1, 1.5], material: {color: '#00ff00', unlit: true}}
YAML
  run render bop.yaml -o ds --layout bop --bop-scene-id 3
  [ "$rc" -eq 0 ] || fail "render --layout bop: exit $rc: $(cat err.txt)"
  for f in ds/000003/scene_camera.json ds/000003/scene_gt.json ds/000003/scene_gt_info.json ds/000003/rgb/000002.png \
           ds/000003/depth/000002.png ds/000003/mask/000002_000001.png ds/000003/mask_visib/000002_000001.png; do
    grep -qxF "$f" out.txt || fail "$f not listed on stdout: $(cat out.txt)"
  done
  python3 "$READER" bop ds --point 0,0,0 --fov-y-deg 50 --width 64 --height 48 --fps 10 --frames 3 \
    --obj-id 5 --bop-scene 3 || fail "the BOP reader refused the dataset"
  grep -q '"obj_id":6' ds/000003/scene_gt.json || fail "the box (the next id) is not obj_id 6"
  # A depth scale that cannot hold the near plane (0.1 m) is refused.
  sed -i 's/^render: {/render: {depth_scale: 1000000, /' bop.yaml
  run render bop.yaml -o ds2 --layout bop
  expect_error 2 "" "--layout bop: render.depth_scale 1000000 per metre puts the near plane" ds2
  run render bop.yaml -o ds3 --bop-scene-id 2
  expect_error 2 "" "--bop-scene-id names the scene folder of --layout bop" ds3
}

case_layout_frames_chunks_give_the_whole_dataset() {
  # Two --frames runs into one folder list every frame, as one run does.
  write_scene ""
  run render scene.yaml -o whole --layout tum-rgbd
  run render scene.yaml -o parts --layout tum-rgbd --frames 0:2
  run render scene.yaml -o parts --layout tum-rgbd --frames 2:5
  [ "$rc" -eq 0 ] || fail "render --frames 2:5: exit $rc: $(cat err.txt)"
  for f in rgb.txt groundtruth.txt; do cmp -s "whole/$f" "parts/$f" || fail "$f of the chunks differs"; done
  echo "ok: rgb.txt and groundtruth.txt of two chunks equal the whole run's"
}

case_layout_bad_input_exits_2() {
  write_scene ""
  run render scene.yaml -o 'ds/shot_####.png' --layout euroc
  expect_error 2 "" "--layout euroc writes a dataset folder: give -o DIR" ds
  run render scene.yaml -o ds --layout tum-rgbd --shard 0/2
  expect_error 2 "" "it does not go with --shard" ds
  run render scene.yaml -o ds --layout kitti
  [ "$rc" -eq 2 ] || fail "--layout kitti: exit $rc"
  grep -q "kitti" err.txt || fail "--layout kitti: $(cat err.txt)"
  [ ! -e ds ] || fail "ds written for a bad layout"
  # A path an IMU cannot follow (linear keys: a corner at t = 0.2) is refused before any frame.
  cat >corner.yaml <<YAML
render: {width: 64, height: 48, fps: 10, duration: 0.5}
camera:
  keyframes: [{t: -1, position: [0, 0, 4]}, {t: 0.2, position: [1, 0, 4]}, {t: 2, position: [2, 0, 4]}]
  imu: {rate_hz: 100}
YAML
  run render corner.yaml -o ds --layout euroc
  expect_error 2 "corner.yaml:4:8: " "the camera has no acceleration at t = 0.2 s" ds
}

run_case
