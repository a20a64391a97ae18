#!/usr/bin/env bash
# Command-line tests of the per-format support table (docs/materials.md, "Support per format"):
# each case renders real models of assimp-testmodels (or a few lines written here) with the
# quatcam under test, small and with one sample, and reads the pixels back to check that what a
# "yes" of the table claims shows in the frame: textures of FBX, Collada and 3DS, vertex colours
# of OBJ, Collada, PLY and glTF, emission of glTF and OBJ, an OBJ's opacity, an FBX file's camera and
# lamp, a 3DS node animation. The cells the goldens already show (glTF's textures, BRDF, normal
# maps, alpha modes, lights, cameras; the OBJ spider's texture; points and lines) are not repeated.
# Usage: model_formats_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"
SUPPORT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../support" && pwd)
begin_case "$1" "$2"
ASSIMP_MODELS=$4

# count_pixels PNG CONDITION: prints how many pixels of PNG satisfy CONDITION, a Python
# expression in r, g, b (0…255).
count_pixels() {
  PYTHONPATH="$SUPPORT" python3 - "$1" "$2" <<'PY'
import sys
import png_read  # tests/support/png_read.py
w, h, c, rows = png_read.read_png(sys.argv[1])
test = eval('lambda r, g, b: ' + sys.argv[2])
print(sum(1 for row in rows for x in range(w) if test(*row[x * c:x * c + 3])))
PY
}

# expect_pixels PNG MIN CONDITION WHAT: at least MIN pixels of PNG satisfy CONDITION.
expect_pixels() {
  local n
  n=$(count_pixels "$1" "$3") || fail "cannot read $1"
  [ "$n" -ge "$2" ] || fail "$4: $n pixels of $1 satisfy '$3', expected at least $2"
  echo "ok: $4 ($n pixels)"
}

# render_model MODEL DIR [ARGS...]: the model auto-framed at 64 x 48, one sample, no warning.
render_model() {
  local model=$1 dir=$2
  shift 2
  run render "$model" -o "$dir" --resolution 64x48 --samples 1 --quiet "$@"
  [ "$rc" -eq 0 ] || fail "$model: exit $rc: $(cat err.txt)"
  [ ! -s err.txt ] || fail "$model: unexpected stderr: $(cat err.txt)"
}

# Saturated pixels: a texture or vertex colours, where the untextured material is grey or white.
SATURATED='max(r, g, b) - min(r, g, b) > 80'

case_fbx_embedded_texture_shows() {
  # The box's uv_test.png, embedded in the FBX file, runs through every hue; without it the box
  # is grey (and FBX/box.fbx, a yellow box, has no green or blue pixels).
  render_model "$ASSIMP_MODELS/FBX/embedded_ascii/box.FBX" out
  expect_pixels out/frame_0000.png 20 'g > r + 50 and g > b + 50' "FBX embedded texture (green)"
  expect_pixels out/frame_0000.png 20 'b > r + 50 and b > g + 50' "FBX embedded texture (blue)"
}

case_collada_texture_shows() {
  # duck.dae's duckCM.tga beside it: a yellow duck (its material without the texture is grey).
  render_model "$ASSIMP_MODELS/Collada/duck.dae" out
  expect_pixels out/frame_0000.png 40 'r > 120 and g > 90 and b < 0.5 * g' "Collada diffuse texture (yellow)"
}

case_3ds_texture_shows() {
  # The 3DS file names its texture TEST.PNG; assimp-testmodels ships it as test.png, which a
  # case-sensitive file system does not find. Copied here under the name the file asks for.
  cp "$ASSIMP_MODELS/3DS/cube_with_diffuse_texture.3DS" cube.3DS || fail "cannot copy the 3DS model"
  cp "$ASSIMP_MODELS/3DS/test.png" TEST.PNG || fail "cannot copy its texture"
  render_model cube.3DS out
  # test.png's teal quarter (the missing-texture checker is magenta and black).
  expect_pixels out/frame_0000.png 40 'g > r + 60 and b > r + 60' "3DS diffuse texture (teal)"
}

case_vertex_colours_of_obj_collada_and_ply() {
  local model
  for model in OBJ/cube_with_vertexcolors.obj Collada/kwxport_test_vcolors.dae PLY/float-color.ply; do
    render_model "$ASSIMP_MODELS/$model" "out_${model//\//_}"
    expect_pixels "out_${model//\//_}/frame_0000.png" 100 "$SATURATED" "$model vertex colours"
  done
}

case_emission_and_colours_of_gltf_and_obj_and_opacity_of_obj() {
  # Black quads that glow red by their emission (glTF emissiveFactor, OBJ Ke), a white glTF quad
  # tinted green by COLOR_0, and a white OBJ quad of opacity d 0.3 over a blue background, each
  # filling the view of an orthographic camera.
  python3 - <<'PY'
import base64, json, struct
pos = struct.pack('<18f', -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, -1, 0, 1, 1, 0, -1, 1, 0)
json.dump({
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
    "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1]}, "emissiveFactor": [1, 0, 0]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 6, "type": "VEC3",
                   "min": [-1, -1, 0], "max": [1, 1, 0]}],
    "bufferViews": [{"buffer": 0, "byteLength": len(pos)}],
    "buffers": [{"byteLength": len(pos),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(pos).decode()}],
}, open('glow.gltf', 'w'))
# The same quad white, tinted green by its vertex colours (COLOR_0).
doc = json.load(open('glow.gltf'))
colors = struct.pack('<18f', *([0, 1, 0] * 6))
doc["materials"] = [{"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1]}}]
doc["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = 1
doc["accessors"].append({"bufferView": 1, "componentType": 5126, "count": 6, "type": "VEC3"})
doc["bufferViews"] = [{"buffer": 0, "byteLength": len(pos)}, {"buffer": 0, "byteOffset": len(pos), "byteLength": len(colors)}]
doc["buffers"] = [{"byteLength": len(pos) + len(colors),
                   "uri": "data:application/octet-stream;base64," + base64.b64encode(pos + colors).decode()}]
json.dump(doc, open('tint.gltf', 'w'))
PY
  printf 'newmtl glow\nKd 0 0 0\nKe 1 0 0\nnewmtl veil\nKd 1 1 1\nd 0.3\n' >quads.mtl
  printf 'mtllib quads.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\nusemtl %s\nf 1//1 2//1 3//1 4//1\n' glow >glow.obj
  sed 's/usemtl glow/usemtl veil/' glow.obj >veil.obj
  local model
  for model in glow.gltf tint.gltf glow.obj veil.obj; do
    cat >"$model.yaml" <<YAML
render: {width: 32, height: 24, samples: 1, background: '#0000ff'}
camera: {projection: orthographic, ortho_height: 1, position: [0, 0, 2], orientation: {look_at: [0, 0, 0]}}
objects:
  - {model: $model}
YAML
    run render "$model.yaml" -o "out_$model" --quiet
    [ "$rc" -eq 0 ] || fail "$model: exit $rc: $(cat err.txt)"
  done
  expect_pixels out_glow.gltf/frame_0000.png 768 'r > 200 and g < 60 and b < 60' "glTF emissiveFactor"
  expect_pixels out_tint.gltf/frame_0000.png 768 'g > 60 and r < 20 and b < 20' "glTF COLOR_0 on triangles"
  expect_pixels out_glow.obj/frame_0000.png 768 'r > 200 and g < 60 and b < 60' "OBJ Ke"
  # Opacity 0.3 of a lit white over blue: blue shows through, and so does the white.
  expect_pixels out_veil.obj/frame_0000.png 768 'b > 200 and 40 < r < 230 and abs(r - g) < 10' "OBJ d 0.3"
}

case_fbx_camera_and_lamp_are_used() {
  # huesitos.fbx (Blender) holds a camera of 37.85 degrees vertical field of view and a point
  # 'Lamp'. The render looks through that camera: fy = 24 / tan(37.85 deg / 2) = 70 pixels.
  render_model "$ASSIMP_MODELS/FBX/huesitos.fbx" cam --frames 0
  python3 - <<'PY' || fail "the FBX camera's intrinsics are not in poses.json: $(head -c 400 cam/poses.json)"
import json
fy = json.load(open('cam/poses.json'))['intrinsics']['fy']
assert abs(fy - 70.0) < 0.05, fy
PY
  # The lamp replaces the default lights: the same view with lights: false on the object differs.
  local pose
  pose=$(python3 -c "import json; c = json.load(open('cam/poses.json'))['frames'][0]['camera']; print(json.dumps(c['position']) + '|' + json.dumps(c['orientation']))")
  cat >scene.yaml <<YAML
render: {width: 64, height: 48, samples: 1}
camera: {fov_y_deg: 37.85, near: 10, far: 10000, position: ${pose%%|*}, orientation: ${pose#*|}}
objects:
  - {model: $ASSIMP_MODELS/FBX/huesitos.fbx, lights: false}
YAML
  run render scene.yaml -o unlit_by_lamp --quiet
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  run compare unlit_by_lamp/frame_0000.png cam/frame_0000.png --threshold 0.1
  [ "$rc" -eq 1 ] || fail "the FBX lamp changed nothing (compare exit $rc): $(cat out.txt err.txt)"
  echo "ok: the FBX lamp lights the model"
}

case_3ds_node_animation_moves_the_cube() {
  # RotatingCube.3DS: one node channel, 7.24 s. Frames 0 and 40 (1.67 s) differ.
  render_model "$ASSIMP_MODELS/3DS/RotatingCube.3DS" anim --frames 0
  render_model "$ASSIMP_MODELS/3DS/RotatingCube.3DS" anim --frames 40
  run compare anim/frame_0000.png anim/frame_0040.png
  [ "$rc" -eq 1 ] || fail "the 3DS animation moved nothing (compare exit $rc): $(cat out.txt err.txt)"
  echo "ok: the 3DS node animation turns the cube"
}

run_case
