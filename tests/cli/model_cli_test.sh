#!/usr/bin/env bash
# Command-line tests of reading real model files (assimp-testmodels): the format from the content
# when the name has no extension, files of cameras only, glTF 1.0 left to assimp, names that are
# not UTF-8, assimp's own messages kept off the terminal (stderr with --verbose, prefixed), and
# files of points or lines only, which have nothing to draw.
# Usage: model_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error, png_size
ASSIMP_MODELS=$4
begin_case "$1" "$2"

# Issue 17: "unsupported model format '(no extension)'" for files assimp reads by content.
case_extensionless_files_are_read_by_content() {
  run info "$ASSIMP_MODELS/STL/formatDetection"
  [ "$rc" -eq 0 ] || fail "STL: exit $rc: $(cat err.txt)"
  grep -q "Stereolithography (STL) Importer" out.txt || fail "STL importer: $(head -n 1 out.txt)"
  run info "$ASSIMP_MODELS/3DS/testFormatDetection"
  [ "$rc" -eq 0 ] || fail "3DS: exit $rc: $(cat err.txt)"
  grep -q "meshes: 4 (4104 vertices, 1368 triangles)" out.txt || fail "3DS meshes: $(cat out.txt)"
  run render "$ASSIMP_MODELS/STL/formatDetection" -o out --resolution 32x24 --samples 1
  [ "$rc" -eq 0 ] || fail "render: exit $rc: $(cat err.txt)"
  printf 'not a model\n' >notes
  run info notes
  expect_error 2 "notes: " "unsupported model format: assimp 5.2 has no reader for 'notes' (neither its extension '(none)' nor its content"
}

# Issue 17: "the file holds no complete scene" for a file of cameras that `info` should list.
case_files_assimp_calls_incomplete_are_read() {
  run info "$ASSIMP_MODELS/Collada/cameras.dae"
  [ "$rc" -eq 0 ] || fail "cameras.dae: exit $rc: $(cat err.txt)"
  grep -q "^  cameras: 3$" out.txt || fail "cameras: $(cat out.txt)"
  grep -q "'Camera_003': fov_y 17.06 deg" out.txt || fail "Camera_003: $(cat out.txt)"
  run info "$ASSIMP_MODELS/Collada/lights.dae"
  [ "$rc" -eq 0 ] || fail "lights.dae: exit $rc: $(cat err.txt)"
  grep -q "^  lights: 5$" out.txt || fail "lights: $(cat out.txt)"
  run render "$ASSIMP_MODELS/Collada/cameras.dae" -o out --resolution 32x24 --samples 1 --camera Camera_003
  [ "$rc" -eq 0 ] || fail "render through Camera_003: exit $rc: $(cat err.txt)"
}

# Issue 17: glTF 1.0 files failed in the glTF 2 fix-up reader.
case_gltf1_files_are_left_to_assimp() {
  for f in glTF/BoxTextured-glTF/BoxTextured.gltf glTF/CesiumMilkTruck/CesiumMilkTruck.gltf; do
    run info "$ASSIMP_MODELS/$f"
    [ "$rc" -eq 0 ] || fail "$f: exit $rc: $(cat err.txt)"
    grep -q ": glTF Importer$" out.txt || fail "$f importer: $(head -n 1 out.txt)"
  done
  run render "$ASSIMP_MODELS/glTF/BoxTextured-glTF/BoxTextured.gltf" -o out --resolution 32x24 --samples 1
  [ "$rc" -eq 0 ] || fail "render: exit $rc: $(cat err.txt)"
}

# Issue 17: `info --json` stopped with "invalid UTF-8 byte" on Latin-1 names.
case_names_that_are_not_utf8_are_replaced_and_said() {
  for f in OBJ/regr01.obj OBJ/box_mat_with_spaces.obj; do
    run info --json "$ASSIMP_MODELS/$f"
    [ "$rc" -eq 0 ] || fail "$f: exit $rc: $(cat err.txt)"
    head -c 1 out.txt | grep -q '{' || fail "$f: not JSON: $(head -c 80 out.txt)"
    tail -n 1 out.txt | grep -q '^}$' || fail "$f: JSON not complete"
  done
  run info --json "$ASSIMP_MODELS/OBJ/regr01.obj"
  grep -q $'\xef\xbf\xbd' out.txt || fail "no U+FFFD in the JSON"
  [ "$(cat err.txt)" = "quatcam: warning: $ASSIMP_MODELS/OBJ/regr01.obj: some names are not valid UTF-8; their invalid bytes are replaced by U+FFFD in the JSON" ] || fail "stderr: $(cat err.txt)"
}

# Issue 17: assimp's OpenGEX parser printed "nullptr returned by creating DDLNode." itself.
case_assimps_own_messages_appear_with_verbose_only() {
  run info "$ASSIMP_MODELS/OpenGEX/empty_camera.ogex"
  expect_error 2 "$ASSIMP_MODELS/OpenGEX/empty_camera.ogex: " "assimp cannot load"
  run -v info "$ASSIMP_MODELS/OpenGEX/empty_camera.ogex"
  [ "$rc" -eq 2 ] || fail "exit $rc"
  [ ! -s out.txt ] || fail "stdout: $(cat out.txt)"
  grep -qF "quatcam: assimp: $ASSIMP_MODELS/OpenGEX/empty_camera.ogex: nullptr returned by creating DDLNode." err.txt || fail "stderr: $(cat err.txt)"
  [ "$(grep -vc '^quatcam: assimp: \|^quatcam: error: ' err.txt)" -eq 0 ] || fail "unprefixed lines: $(cat err.txt)"
  [ "$(tail -n 1 err.txt | cut -c1-15)" = "quatcam: error:" ] || fail "the error line comes last: $(cat err.txt)"
}


# Issue 17 (corpus sweep): files of points or lines only loaded in `info` but `render` said
# "assimp cannot load 'testpoints.obj': No meshes remaining", as if the file were broken; then
# "holds no triangles to draw". Issue 12: they render (points as splats, lines as lines).
case_files_of_points_or_lines_render() {
  run info "$ASSIMP_MODELS/OBJ/testpoints.obj"
  [ "$rc" -eq 0 ] || fail "info: exit $rc: $(cat err.txt)"
  for file in OBJ/testpoints.obj OBJ/testline.obj AC/openLine.ac; do
    run render "$ASSIMP_MODELS/$file" -o "out_${file//\//_}" --resolution 32x24 --samples 1 --quiet
    [ "$rc" -eq 0 ] || fail "$file: exit $rc: $(cat err.txt)"
    [ -f "out_${file//\//_}/frame_0000.png" ] || fail "$file: no frame"
  done
}

run_case
