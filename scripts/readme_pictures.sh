#!/usr/bin/env bash
# Remakes the README's before/after pictures (assets/readme/fidelity/*.png, 320 x 240): four
# models auto-framed by `quatcam render MODEL -o DIR --resolution 320x240`, once by quatcam
# before issue 12 ("before": commit 778b818, the main line just before textures and the glTF
# BRDF were merged) and once by this checkout's quatcam ("after"), the same command for both:
#   - the textured glTF box of assimp-testmodels (glTF2/BoxTextured-glTF/BoxTextured.gltf);
#   - the spider OBJ with its textures (OBJ/spider.obj);
#   - a point cloud: the vertices-only PLY of the goldens (assets/golden/fidelity/scan.ply);
#   - nine glTF spheres, metallic 0, 0.5, 1 (bottom to top) by roughness 0.15, 0.5, 0.9 (left
#     to right), written by this script into a temporary folder, seen from the front
#     (--camera-position 0,0,6).
#
#   scripts/readme_pictures.sh
#
# Environment: QUATCAM (default build/quatcam of this checkout, built first if missing),
# QUATCAM_BEFORE (the old quatcam; default: commit 778b818 is exported with `git archive` into
# build-before/src and its quatcam built there once, about 8 minutes of CPU with -j2),
# QUATCAM_ASSIMP_MODELS (default /usr/share/assimp/models, Debian's assimp-testmodels),
# QUATCAM_JOBS (default 2). A model that the old quatcam refuses (the point cloud: "Mesh
# contains no faces") gets no "before" picture; its error line is printed instead.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
models=${QUATCAM_ASSIMP_MODELS:-/usr/share/assimp/models}
jobs=${QUATCAM_JOBS:-2}
before_commit=778b818
out="$root/assets/readme/fidelity"

quatcam=${QUATCAM:-$root/build/quatcam}
if [[ ! -x $quatcam ]]; then
  cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$root/build" -j"$jobs" --target quatcam >/dev/null
fi
before=${QUATCAM_BEFORE:-$root/build-before/build/quatcam}
if [[ ! -x $before ]]; then
  echo "== building quatcam $before_commit (before issue 12) in build-before/" >&2
  rm -rf "$root/build-before"
  mkdir -p "$root/build-before/src"
  git -C "$root" archive "$before_commit" | tar -x -C "$root/build-before/src"
  cmake -S "$root/build-before/src" -B "$root/build-before/build" -DCMAKE_BUILD_TYPE=Release \
        -DQUATCAM_BUILD_TESTS=OFF -DQUATCAM_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build "$root/build-before/build" -j"$jobs" --target quatcam >/dev/null
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The sphere grid: UV spheres of radius 0.5, 1.2 apart, one material each.
python3 - "$work/spheres.gltf" "$root/assets/golden/pbr" <<'PY'
import math, sys
sys.path.insert(0, sys.argv[2])
from make_gltf_assets import Gltf  # assets/golden/pbr/make_gltf_assets.py

g = Gltf()
rings, segments = 24, 48
positions, normals, indices = [], [], []
for i in range(rings + 1):
    theta = math.pi * i / rings
    for j in range(segments + 1):
        phi = 2 * math.pi * j / segments
        n = (math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi))
        normals.append(n)
        positions.append(tuple(0.5 * c for c in n))
for i in range(rings):
    for j in range(segments):
        a, b = i * (segments + 1) + j, (i + 1) * (segments + 1) + j
        indices += [a, b, a + 1, a + 1, b, b + 1]
attributes = {"POSITION": g.accessor("3f", positions, "VEC3", 5126, 34962, True),
              "NORMAL": g.accessor("3f", normals, "VEC3", 5126, 34962)}
index = g.accessor("H", indices, "SCALAR", 5123, 34963)
for row, metallic in enumerate((0.0, 0.5, 1.0)):
    for column, roughness in enumerate((0.15, 0.5, 0.9)):
        name = f"metallic {metallic} roughness {roughness}"
        material = g.material({"name": name, "pbrMetallicRoughness": {
            "baseColorFactor": [0.9, 0.6, 0.2, 1.0], "metallicFactor": metallic, "roughnessFactor": roughness}})
        g.doc["meshes"].append({"name": name, "primitives": [{"attributes": attributes, "indices": index, "material": material}]})
        g.doc["nodes"].append({"name": name, "mesh": len(g.doc["meshes"]) - 1,
                               "translation": [1.2 * (column - 1), 1.2 * (row - 1), 0.0]})
        g.doc["scenes"][0]["nodes"].append(len(g.doc["nodes"]) - 1)
g.write(sys.argv[1])
PY

mkdir -p "$out"
# picture NAME MODEL [ARGS...]: NAME_before.png and NAME_after.png from MODEL (ARGS: more options
# of render, the same for both).
picture() {
  local name=$1 model=$2 side program
  shift 2
  for side in before after; do
    program=$quatcam
    [[ $side == before ]] && program=$before
    rm -rf "$work/$side-$name"
    if "$program" render "$model" -o "$work/$side-$name" --resolution 320x240 --quiet "$@" >/dev/null 2>"$work/err.txt"; then
      cp "$work/$side-$name/frame_0000.png" "$out/$name.$side.tmp.png"
      mv "$out/$name.$side.tmp.png" "$out/${name}_$side.png"
      echo "$out/${name}_$side.png ($(stat -c %s "$out/${name}_$side.png") bytes)"
    else
      rm -f "$out/${name}_$side.png"
      echo "$name, $side: $(cat "$work/err.txt")"
    fi
  done
}
picture box "$models/glTF2/BoxTextured-glTF/BoxTextured.gltf"
picture spider "$models/OBJ/spider.obj"
picture cloud "$root/assets/golden/fidelity/scan.ply"
picture spheres "$work/spheres.gltf" --camera-position 0,0,6
