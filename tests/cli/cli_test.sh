#!/usr/bin/env bash
# Command-line tests of the real `quatcam` executable. Usage: cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
# Each case is a function below; CTest registers one test per case (tests/cli/CMakeLists.txt).
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error, png_size
ASSETS=$3
begin_case "$1" "$2"

# A small valid scene; callers append or replace lines.
write_scene() {
  cat >"${1:-scene.yaml}" <<YAML
render: {width: 64, height: 48, samples: 4}
camera:
  fov_y_deg: 45
  position: [0, 0, 3]
  orientation: {look_at: [0, 0, 0]}
objects:
  - {name: box, primitive: cube}
YAML
}

case_help() {
  run --help
  [ "$rc" -eq 0 ] || fail "--help exit $rc"
  for word in render info compare quat --quiet --verbose; do grep -q -- "$word" out.txt || fail "--help lacks $word"; done
  run render --help
  [ "$rc" -eq 0 ] || fail "render --help exit $rc"
  for word in --output --width --height --samples; do grep -q -- "$word" out.txt || fail "render --help lacks $word"; done
  run info --help
  grep -q -- "--json" out.txt || fail "info --help lacks --json"
}

case_usage_errors() {
  # Bare quatcam prints its usage (exit 2): help_cli_test.sh, no_subcommand_prints_usage.
  run render
  expect_error 2 "" "scene"
  run render scene.yaml -o out --frobnicate
  expect_error 2 "" "frobnicate"
  run render scene.yaml -o out --width abc
  expect_error 2 "" "width"
}

case_render_writes_frame_and_prints_its_path() {
  write_scene
  run render scene.yaml -o out
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(cat out.txt | tr '\n' ' ')" = "out/frame_0000.png out/poses.json " ] || fail "stdout: $(cat out.txt)"
  [ -f out/frame_0000.png ] || fail "no frame written"
  [ "$(png_size out/frame_0000.png)" = "64 48" ] || fail "size $(png_size out/frame_0000.png)"
  [ "$(ls -A out | tr '\n' ' ')" = "frame_0000.png poses.json " ] || fail "stray files: $(ls -A out)"
  for key in "quatcam:frame" "quatcam:time_s" "quatcam:camera_orientation_wxyz" "Software" "llvmpipe"; do
    grep -aq "$key" out/frame_0000.png || fail "PNG text lacks $key"
  done
}

case_render_is_byte_identical_across_runs() {
  write_scene
  run render scene.yaml -o a --quiet
  [ "$rc" -eq 0 ] || fail "first run: $(cat err.txt)"
  run render scene.yaml -o b --quiet
  cmp -s a/frame_0000.png b/frame_0000.png || fail "two renders of one scene differ"
}

case_render_overrides_size_and_samples() {
  write_scene
  run render scene.yaml -o out --width 100 --height 30 --samples 1
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(png_size out/frame_0000.png)" = "100 30" ] || fail "size $(png_size out/frame_0000.png)"
}

case_render_numbers_every_frame() {
  write_scene
  sed -i 's/samples: 4}/samples: 4, fps: 8, duration: 0.375}/' scene.yaml
  run render scene.yaml -o out --quiet
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(ls out | tr '\n' ' ')" = "frame_0000.png frame_0001.png frame_0002.png poses.json " ] || fail "frames: $(ls out)"
  grep -aq "quatcam:time_s.0.25" out/frame_0002.png || fail "frame 2 should be at t = 2/8 s"
}

case_verbose_reports_gl_version_and_quiet_is_silent() {
  write_scene
  run render scene.yaml -o out --verbose
  grep -q "GL_VERSION .*Core Profile" err.txt || fail "no GL_VERSION: $(cat err.txt)"
  grep -q "GL_RENDERER" err.txt || fail "no GL_RENDERER"
  run render scene.yaml -o out --quiet
  [ ! -s err.txt ] || fail "--quiet printed: $(cat err.txt)"
}

case_transparent_background_writes_rgba() {
  write_scene
  sed -i 's/samples: 4}/samples: 4, background: transparent}/' scene.yaml
  run render scene.yaml -o out
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  # IHDR colour type (byte 25): 6 = RGBA, 2 = RGB.
  [ "$(od -An -tu1 -j25 -N1 out/frame_0000.png | tr -d ' ')" = 6 ] || fail "not RGBA"
}

case_missing_scene_file() {
  run render nope.yaml -o out
  expect_error 2 "nope.yaml: " "no such file" out
}

case_malformed_yaml() {
  printf 'render: {width: 64\ncamera: [\n' >bad.yaml
  run render bad.yaml -o out
  expect_error 2 "bad.yaml:[0-9]*:[0-9]*: " "malformed" out
}

case_unknown_key_suggests_nearest() {
  write_scene
  sed -i 's/  position: \[0, 0, 3\]/  positon: [0, 0, 3]/' scene.yaml
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:4:3: " "did you mean 'position'" out
}

case_wrong_type() {
  write_scene
  sed -i 's/width: 64/width: wide/' scene.yaml
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:1:17: " "expected an integer for width" out
}

case_zero_size() {
  write_scene
  sed -i 's/height: 48/height: 0/' scene.yaml
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:1:29: " "must be a positive number" out
}

case_size_beyond_limit() {
  write_scene
  sed -i 's/width: 64/width: 100000/' scene.yaml
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:1:17: " "16384" out
}

case_framebuffer_beyond_memory_limit() {
  write_scene
  run render scene.yaml -o out --width 16000 --height 16000
  expect_error 2 "" "exceeds the limit" out
}

case_samples_beyond_gl_max() {
  write_scene
  sed -i 's/samples: 4/samples: 64/' scene.yaml
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:1:42: " "GL_MAX_SAMPLES" out
}

case_non_unit_quaternion() {
  write_scene
  echo '    orientation: {w: 1, x: 0.1, y: 0, z: 0}' >>scene.yaml
  sed -i 's/  - {name: box, primitive: cube}/  - name: box\n    primitive: cube/' scene.yaml
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:9:18: " "norm" out
}

case_zero_quaternion() {
  write_scene
  sed -i 's/  - {name: box, primitive: cube}/  - {name: box, primitive: cube, orientation: {wxyz: [0, 0, 0, 0]}}/' scene.yaml
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:7:" "wxyz" out
}

case_nan_quaternion() {
  write_scene
  sed -i 's/  - {name: box, primitive: cube}/  - {name: box, primitive: cube, orientation: {w: .nan, x: 0, y: 0, z: 0}}/' scene.yaml
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:7:" "finite" out
}

case_look_at_target_equals_position() {
  write_scene
  sed -i 's/look_at: \[0, 0, 0\]/look_at: [0, 0, 3]/' scene.yaml
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:5:" "equals the position" out
}

case_look_at_up_parallel_to_view() {
  write_scene
  sed -i 's/look_at: \[0, 0, 0\]}/look_at: [0, 0, 0], up: [0, 0, 1]}/' scene.yaml
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:5:" "parallel" out
}

case_missing_model_file() {
  write_scene
  echo '  - {name: thing, model: models/missing.obj}' >>scene.yaml
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:8:26: " "no such file" out
}

case_unsupported_model_format() {
  write_scene
  echo 'not a model' >thing.xyz
  echo '  - {name: thing, model: thing.xyz}' >>scene.yaml
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:8:26: " "unsupported model format: assimp 5.2 has no reader for 'thing.xyz' (neither its extension '.xyz' nor its content" out
}

case_model_rejected_by_assimp() {
  write_scene
  printf 'solid broken\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0\n' >broken.stl
  echo '  - {name: thing, model: broken.stl}' >>scene.yaml
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:8:26: " "assimp cannot load" out
}

case_output_folder_not_writable() {
  write_scene
  echo 'a file' >blocker
  run render scene.yaml -o blocker/out
  expect_error 2 "" "cannot create output folder 'blocker/out'"
  [ "$(cat blocker)" = "a file" ] || fail "blocker changed"
  run render scene.yaml -o blocker
  expect_error 2 "" "it is a file"
}

case_info_describes_a_model() {
  run info /usr/share/glmark2/models/bunny.obj
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  grep -q "69666 triangles" out.txt || fail "no triangle count: $(cat out.txt)"
  grep -q "bounds: min \[-1, " out.txt || fail "no bounds: $(cat out.txt)"
  run info --json /usr/share/assimp/models/glTF2/cameras/Cameras.gltf
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  grep -q '"cameras": \[' out.txt || fail "no cameras key"
  grep -q '"fov_y_deg"' out.txt || fail "no camera fov"
  run info nothing.glb
  expect_error 2 "nothing.glb: " "no such file"
}

case_demo_scene_renders() {
  # Two frames at a quarter of the size: the goldens check the pictures, this the command.
  run render "$ASSETS/demo/demo.yaml" -o demo --quiet --frames 0:2 --width 160 --height 120
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(png_size demo/frame_0000.png)" = "160 120" ] || fail "size $(png_size demo/frame_0000.png)"
  [ "$(ls demo | tr '\n' ' ')" = "frame_0000.png frame_0001.png poses.json " ] || fail "files: $(ls demo)"
}

case_render_writes_poses_json_beside_the_frames() {
  write_moving_scene
  run render scene.yaml -o out --quiet
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(ls out | tr '\n' ' ')" = "frame_0000.png frame_0001.png frame_0002.png frame_0003.png poses.json " ] || fail "files: $(ls out)"
  grep -q '"file": "frame_0002.png"' out/poses.json || fail "poses.json lacks frame 2's file"
  grep -q '"time": 0.5' out/poses.json || fail "poses.json lacks t = 0.5"
  grep -q '"position": \[0.5, 0.0, 3.0\]' out/poses.json || fail "camera not at x = 0.5 at t = 0.5: $(grep -m3 position out/poses.json)"
  grep -aq "quatcam:camera_position.\[0.5, 0, 3\]" out/frame_0002.png || fail "PNG of frame 2 lacks its pose"
}

case_frames_range_renders_a_subset_with_global_numbers() {
  write_moving_scene
  run render scene.yaml -o out --quiet --frames 1:3
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(ls out | tr '\n' ' ')" = "frame_0001.png frame_0002.png poses.json " ] || fail "files: $(ls out)"
  run render scene.yaml -o bad --frames 3:9
  expect_error 2 "" "--frames '3:9'" bad
  run render scene.yaml -o bad --frames x
  expect_error 2 "" "not a frame range" bad
}

case_poses_json_and_tum_go_to_stdout_or_a_file() {
  write_moving_scene
  run poses scene.yaml
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  grep -q '"intrinsics"' out.txt || fail "json lacks intrinsics"
  [ "$(grep -c '"frame":' out.txt)" -eq 4 ] || fail "json should list 4 frames"
  run poses scene.yaml --format tum --frames 2:4
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  # The OpenCV optical frame of an unrotated OpenGL camera is turned 180° about X: q = (1, 0, 0, 0) in xyzw.
  [ "$(grep -v '^#' out.txt | head -n 1)" = "0.5 0.5 0 3 1 0 0 0" ] || fail "tum line: $(grep -v '^#' out.txt | head -n 1)"
  [ "$(grep -vc '^#' out.txt)" -eq 2 ] || fail "tum should have 2 lines"
  run poses scene.yaml --format tum -o traj.txt
  [ "$rc" -eq 0 ] && [ "$(cat out.txt)" = "traj.txt" ] || fail "-o: $(cat out.txt) $(cat err.txt)"
  [ "$(grep -vc '^#' traj.txt)" -eq 4 ] || fail "traj.txt should have 4 lines"
}

case_poses_derivatives_add_velocities_and_nulls_at_corners() {
  write_moving_scene
  run poses scene.yaml --derivatives
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  for key in velocity acceleration angular_velocity_world angular_velocity_body angular_acceleration_world angular_acceleration_body; do
    grep -q "\"$key\"" out.txt || fail "no $key: $(head -c 2000 out.txt)"
  done
  # The moving scene's camera travels linearly between keys: null at a key (a corner), a number between.
  grep -q '"velocity": null' out.txt || fail "no null velocity at a key"
  grep -q '"velocity": \[' out.txt || fail "no velocity between keys"
  run poses scene.yaml --derivatives --format tum
  expect_error 2 "" "--derivatives adds velocities to quatcam's json"
}

case_poses_nerf_and_colmap_write_folders() {
  write_moving_scene
  run poses scene.yaml --format nerf -o nerf
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  grep -q '"camera_angle_x"' nerf/transforms.json || fail "no camera_angle_x"
  grep -q '"file_path": "frame_0003.png"' nerf/transforms.json || fail "no frame 3"
  run poses scene.yaml --format colmap -o colmap
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  for f in cameras.txt images.txt points3D.txt; do [ -f "colmap/$f" ] || fail "no $f"; done
  grep -q "^1 PINHOLE 64 48 " colmap/cameras.txt || fail "cameras.txt: $(cat colmap/cameras.txt)"
  run poses scene.yaml --format colmap
  expect_error 2 "" "-o DIR"
  run poses scene.yaml --format obj
  expect_error 2 "" "format"
}

case_keyframes_out_of_order() {
  write_moving_scene
  sed -i 's/    - {t: 1, position: \[1, 0, 3\]}/    - {t: -1, position: [1, 0, 3]}/' scene.yaml
  run render scene.yaml -o out
  expect_error 2 "scene.yaml:6:11: " "out of order" out
}

# Two renders of the cube: ref.png, and moved.png with the camera 1 mm to the side, so the
# edges move by a fraction of a pixel and only edge pixels change.
write_compare_images() {
  write_scene
  run render scene.yaml -o r1
  [ "$rc" -eq 0 ] || fail "render: $(cat err.txt)"
  sed -i 's/position: \[0, 0, 3\]/position: [0.01, 0, 3]/' scene.yaml
  run render scene.yaml -o r2
  [ "$rc" -eq 0 ] || fail "render: $(cat err.txt)"
  cp r1/frame_0000.png ref.png
  cp r2/frame_0000.png moved.png
}

case_compare_ignore_antialiasing_and_side_by_side() {
  run compare --help
  for word in --ignore-antialiasing --side-by-side --max-position-error --max-angle-deg; do grep -q -- "$word" out.txt || fail "compare --help lacks $word"; done
  write_compare_images
  run compare ref.png ref.png
  [ "$rc" -eq 0 ] || fail "identical: exit $rc: $(cat out.txt) $(cat err.txt)"
  run compare moved.png ref.png --json
  [ "$rc" -eq 1 ] || fail "moved: exit $rc: $(cat out.txt) $(cat err.txt)"
  strict=$(sed 's/.*"differing_pixels":\([0-9]*\).*/\1/' out.txt)
  [ "$strict" -gt 0 ] || fail "no differing pixels: $(cat out.txt)"
  run compare moved.png ref.png --ignore-antialiasing --json --quiet --diff diff.png --side-by-side sbs.png
  grep -q '"antialiased_pixels":[1-9]' out.txt || fail "nothing ignored: $(cat out.txt)"
  loose=$(sed 's/.*"differing_pixels":\([0-9]*\).*/\1/' out.txt)
  [ "$loose" -lt "$strict" ] || fail "ignoring anti-aliasing should count fewer: $loose vs $strict"
  run compare moved.png ref.png --ignore-antialiasing --side-by-side sbs.png
  grep -q 'anti-aliased pixels ignored' out.txt || fail "line lacks the ignored count: $(cat out.txt)"
  # The figures line, then the file written, on stdout like every subcommand's results.
  [ "$(sed -n 2p out.txt)" = "sbs.png" ] && [ "$(wc -l <out.txt)" -eq 2 ] || fail "stdout: $(cat out.txt)"
  [ ! -s err.txt ] || fail "stderr: $(cat err.txt)"
  # expected | actual | difference: 3 panels of 64 and two 4-pixel gaps (200), or wider for the
  # caption text; labels and caption add rows.
  set -- $(png_size sbs.png)
  [ "$1" -ge 200 ] && [ "$2" -gt 48 ] || fail "side-by-side size $1 $2"
  set -- $(png_size diff.png)
  [ "$1" -ge 64 ] && [ "$2" -gt 48 ] || fail "diff size (with caption) $1 $2"
  run compare moved.png ref.png --max-angle-deg 1
  expect_error 2 "" "--max-angle-deg applies to pose files"
}

case_compare_directories() {
  write_compare_images
  mkdir -p a/sub b/sub same1 same2
  cp ref.png a/same.png; cp ref.png b/same.png
  cp moved.png a/sub/changed.png; cp ref.png b/sub/changed.png
  cp ref.png a/only_a.png; cp ref.png b/only_b.png
  cp ref.png same1/x.png; cp ref.png same2/x.png
  run compare a b --diff diffs
  [ "$rc" -eq 1 ] || fail "exit $rc: $(cat out.txt) $(cat err.txt)"
  grep -q '^PASS same.png: ' out.txt || fail "no PASS line: $(cat out.txt)"
  grep -q '^FAIL sub/changed.png: ' out.txt || fail "no FAIL line: $(cat out.txt)"
  grep -q '^ONLY IN ACTUAL only_a.png$' out.txt || fail "only_a: $(cat out.txt)"
  grep -q '^ONLY IN EXPECTED only_b.png$' out.txt || fail "only_b: $(cat out.txt)"
  # The summary, then the file written (compare prints the files it writes last).
  [ "$(tail -n 2 out.txt)" = "2 compared: 1 passed, 1 failed; 1 only in actual, 1 only in expected: failed
diffs/sub/changed.png" ] || fail "summary: $(tail -n 2 out.txt)"
  [ -f diffs/sub/changed.png ] && [ ! -f diffs/same.png ] || fail "diffs: $(find diffs)"
  run compare same1 same2 --json
  [ "$rc" -eq 0 ] || fail "same folders: exit $rc: $(cat out.txt) $(cat err.txt)"
  grep -q '"passed":true' out.txt || fail "json: $(cat out.txt)"
  # One side only is a failure even when every common file matches.
  cp ref.png same1/extra.png
  run compare same1 same2
  [ "$rc" -eq 1 ] || fail "extra file: exit $rc"
  run compare a ref.png
  expect_error 2 "" "two files or two folders"
}

case_compare_pose_files() {
  write_moving_scene
  run poses scene.yaml -o a.json
  run poses scene.yaml --format tum -o a.tum
  run compare a.json a.tum
  [ "$rc" -eq 0 ] || fail "json vs tum: exit $rc: $(cat out.txt) $(cat err.txt)"
  [ "$(grep -c '^frame ' out.txt)" -eq 4 ] || fail "4 frame lines expected: $(cat out.txt)"
  grep -q '^poses: 4 frames, max position error 0 m' out.txt || fail "summary: $(cat out.txt)"
  # Turn the camera by 2 degrees and move it by 1 cm.
  sed -i 's/    - {t: 0, position: \[0, 0, 3\]}/    - {t: 0, position: [0, 0.01, 3], orientation: {axis: [0, 1, 0], angle_deg: 2}}/' scene.yaml
  sed -i 's/    - {t: 1, position: \[1, 0, 3\]}/    - {t: 1, position: [1, 0.01, 3], orientation: {axis: [0, 1, 0], angle_deg: 2}}/' scene.yaml
  run poses scene.yaml --format tum -o b.tum
  [ "$rc" -eq 0 ] || fail "poses: $(cat err.txt)"
  run compare b.tum a.json
  [ "$rc" -eq 1 ] || fail "turned: exit $rc: $(cat out.txt) $(cat err.txt)"
  grep -q '^frame 0 (t 0 s): position error 0.01 m, angle 2 deg: failed$' out.txt || fail "frame line: $(cat out.txt)"
  run compare b.tum a.json --max-angle-deg 2.001 --max-position-error 0.0101 --json
  [ "$rc" -eq 0 ] || fail "within tolerance: exit $rc: $(cat out.txt) $(cat err.txt)"
  grep -q '"passed":true' out.txt || fail "json: $(cat out.txt)"
  run compare b.tum a.json --threshold 3
  expect_error 2 "" "--threshold applies to images"
  run compare b.tum a.json --max-angle-deg 200
  expect_error 2 "" "must be in [0, 180]"
  printf '0 1 2 3 0 0 0\n' >bad.tum
  run compare bad.tum a.json
  expect_error 2 "bad.tum:1:1: " "8 numbers"
  run compare missing.json a.json
  expect_error 2 "missing.json: " "cannot read pose file"
}

case_compare_report() {
  run compare --help
  grep -q -- "--report" out.txt || fail "compare --help lacks --report"
  write_compare_images
  mkdir -p a b
  cp ref.png a/same.png; cp ref.png b/same.png
  cp moved.png 'a/x<y&"z".png'; cp ref.png 'b/x<y&"z".png'
  cp ref.png a/only_a.png
  run compare a b --report rep
  [ "$rc" -eq 1 ] || fail "exit $rc: $(cat out.txt) $(cat err.txt)"
  [ "$(tail -n 1 out.txt)" = "rep/index.html" ] || fail "stdout: $(cat out.txt)"
  [ ! -s err.txt ] || fail "stderr: $(cat err.txt)"
  html=rep/index.html
  grep -q '2 compared, 1 failed, 1 passed; 1 only in actual, 0 only in expected' $html || fail "summary: $(cat $html)"
  grep -qF 'x&lt;y&amp;&quot;z&quot;.png' $html || fail "name not escaped: $(cat $html)"
  ! grep -qF 'x<y' $html || fail "raw name in html"
  # Failures first: the changed file is row 1, the passing one row 2.
  fail_line=$(grep -nF 'x&lt;y' $html | head -n 1 | cut -d: -f1)
  pass_line=$(grep -n '>same.png<' $html | head -n 1 | cut -d: -f1)
  [ -n "$fail_line" ] && [ -n "$pass_line" ] && [ "$fail_line" -lt "$pass_line" ] || fail "order: $fail_line $pass_line"
  for f in 0001-expected 0001-actual 0001-diff 0002-expected 0002-actual 0002-diff; do
    [ -f rep/$f.png ] || fail "no thumbnail $f.png: $(ls rep)"
  done
  [ -z "$(find rep -name '*.tmp*')" ] || fail "temporary files left: $(ls -A rep)"
  # 64 px wide frames need no shrinking: the thumbnail of row 1's expected image is ref.png.
  run compare rep/0001-expected.png ref.png
  [ "$rc" -eq 0 ] || fail "thumbnail differs from its image: $(cat out.txt)"
  run compare ref.png ref.png --report rep2 --quiet
  [ "$rc" -eq 0 ] || fail "pair: exit $rc: $(cat err.txt)"
  grep -q 'PASSED' rep2/index.html && [ -f rep2/0001-diff.png ] || fail "pair report: $(ls rep2)"
  : >not_a_folder
  run compare moved.png ref.png --report not_a_folder
  expect_error 2 "" "cannot write to output folder 'not_a_folder'"
  write_moving_scene
  run poses scene.yaml -o p.json
  run compare p.json p.json --report rep3
  expect_error 2 "" "--report applies to images"
}

run_case
