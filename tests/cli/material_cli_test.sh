#!/usr/bin/env bash
# Command-line tests of model materials (docs/materials.md): a texture that is missing is one
# warning line and a checker, or with --strict an error before anything is written; scene
# material keys of the glTF BRDF and their errors.
# Usage: material_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error
ASSETS=$3
ASSIMP_MODELS=$4
begin_case "$1" "$2"

# Issue 12: a missing texture is one warning naming the file and the material; frames are written.
case_missing_texture_warns_once_and_renders() {
  run render "$ASSETS/golden/pbr/missing_texture.gltf" -o out --resolution 32x24 --samples 1 --quiet
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(wc -l <err.txt)" -eq 1 ] || fail "expected one warning line, got: $(cat err.txt)"
  grep -qF "quatcam: warning: model '$ASSETS/golden/pbr/missing_texture.gltf', material 'Texture': texture '$ASSETS/golden/pbr/no_such_texture.png' cannot be read: no such file; the material is drawn as a magenta and black checker" err.txt \
    || fail "warning: $(cat err.txt)"
  [ -f out/frame_0000.png ] || fail "no frame written: $(ls -A out)"
}

# Issue 12: --strict turns the missing texture into an error, exit 2, nothing written.
case_strict_refuses_a_missing_texture() {
  run render "$ASSETS/golden/pbr/missing_texture.gltf" -o out --resolution 32x24 --samples 1 --strict
  expect_error 2 "model '" "material 'Texture': texture '$ASSETS/golden/pbr/no_such_texture.png' cannot be read: no such file (--strict refuses a material it cannot draw)" out
  expect_absent out/poses.json
  # A model whose textures are all there renders with --strict.
  run render "$ASSIMP_MODELS/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb" -o ok --resolution 32x24 --samples 1 --strict --quiet
  [ "$rc" -eq 0 ] || fail "textured box with --strict: exit $rc: $(cat err.txt)"
  [ ! -s err.txt ] || fail "unexpected stderr: $(cat err.txt)"
}

# Issue 12: the glTF material keys of a scene, and their errors at file:line:column.
case_scene_material_keys_of_the_gltf_brdf() {
  cat >scene.yaml <<'YAML'
render: {width: 32, height: 24, samples: 1}
camera: {position: [0, 0, 3], orientation: {look_at: [0, 0, 0]}}
objects:
  - {name: s, primitive: sphere, material: {brdf: gltf, emissive: '#202020', alpha_mode: mask, alpha_cutoff: 0.3, double_sided: false}}
YAML
  run render scene.yaml -o out --quiet
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  sed -i 's/brdf: gltf/brdf: pbr/' scene.yaml
  run render scene.yaml -o bad
  expect_error 2 "scene.yaml:4:51: " "brdf must be classic or gltf, got 'pbr'" bad
  sed -i 's/brdf: pbr/brdf: gltf/; s/alpha_mode: mask/alpha_mode: cutout/' scene.yaml
  run render scene.yaml -o bad
  expect_error 2 "scene.yaml:4:" "alpha_mode must be opaque, mask or blend, got 'cutout'" bad
}

# Issue 12: points and lines render; the draw keys' errors are one line, exit 2, nothing written.
case_points_lines_and_draw_keys() {
  run render "$ASSETS/golden/fidelity/scan.ply" -o cloud --resolution 32x24 --samples 1 --quiet
  [ "$rc" -eq 0 ] || fail "point cloud: exit $rc: $(cat err.txt)"
  [ -f cloud/frame_0000.png ] || fail "no frame of the point cloud: $(ls -A cloud)"
  run render "$ASSIMP_MODELS/glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_03.gltf" -o strip --resolution 32x24 --samples 1 --quiet
  [ "$rc" -eq 0 ] || fail "line strip: exit $rc: $(cat err.txt)"
  cat >scene.yaml <<'YAML'
render: {width: 32, height: 24, samples: 1, tone_mapping: khronos_pbr_neutral, exposure: 0.5}
camera: {position: [0, 0, 3], orientation: {look_at: [0, 0, 0]}}
objects:
  - {name: s, primitive: sphere, shading: edges, line_width: 2}
YAML
  run render scene.yaml -o out --quiet
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  sed -i 's/shading: edges/shading: toon/' scene.yaml
  run render scene.yaml -o bad
  expect_error 2 "scene.yaml:4:" "unknown shading 'toon'; expected flat, smooth, unlit, normals, wireframe or edges" bad
  sed -i 's/shading: toon/point_size: -1/' scene.yaml
  run render scene.yaml -o bad
  expect_error 2 "scene.yaml:4:" "point_size (pixels) must be a positive size, got -1" bad
  sed -i 's/point_size: -1/line_width: 2/; s/tone_mapping: khronos_pbr_neutral/tone_mapping: reinhard/' scene.yaml
  run render scene.yaml -o bad
  expect_error 2 "scene.yaml:1:" "unknown tone_mapping 'reinhard'" bad
}

run_case
