#!/usr/bin/env bash
# Command-line tests of the ground truth beside frames (docs/ground-truth.md): render.outputs and
# --outputs, the files' contents read back with readers written here (Python's standard library:
# .npy, 16-bit PNG, .flo), poses.json's legend and per-object records, byte-identical reruns and
# --frames, and bad input.
# Usage: ground_truth_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"
begin_case "$1" "$2"
ASSIMP_MODELS=$4
SUPPORT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../support" && pwd)

# A wall (a cube face) 2.5 m in front of the camera, filling the view, and a box before it.
write_gt_scene() {
  cat >scene.yaml <<YAML
render: {width: 64, height: 48, samples: 4, fps: 2, duration: 1, outputs: [color, depth, normal, instance, class, flow],
         ground_truth: {float_files: [npy, exr]}}
camera: {fov_y_deg: 45, keyframes: [{t: 0, position: [0, 0, 0]}, {t: 1, position: [0.1, 0, 0]}]}
objects:
  - {name: wall, primitive: cube, position: [0, 0, -3], scale: [20, 20, 1], class: wall}
  - {name: box, primitive: cube, position: [0.6, 0, -1.5], scale: 0.4, class: thing, id: 10}
  - {name: marker, arrow: {from: [0, 0, -1], to: [0, 0.3, -1]}}
YAML
}

# python3 reading the files back with its standard library only (numpy is not required).
read_back() {
  PYTHONPATH="$SUPPORT" python3 - "$@" <<'PY'
import json, struct, sys, zlib
import png_read  # tests/support/png_read.py

def npy(path):
    data = open(path, 'rb').read()
    assert data[:8] == b'\x93NUMPY\x01\x00', data[:8]
    n = struct.unpack('<H', data[8:10])[0]
    header = eval(data[10:10 + n].decode('latin1'))
    assert header['descr'] == '<f4' and not header['fortran_order'], header
    assert (10 + n) % 64 == 0
    count = 1
    for s in header['shape']: count *= s
    return header['shape'], struct.unpack('<%df' % count, data[10 + n:])

def png(path):
    w, h, _, rows = png_read.read_png(path)
    return w, h, rows

def flo(path):
    data = open(path, 'rb').read()
    tag, w, h = struct.unpack('<fii', data[:12])
    assert tag == 202021.25
    return w, h, struct.unpack('<%df' % (2 * w * h), data[12:])

exec(sys.argv[1])
PY
}

case_files_beside_each_frame_hold_the_ground_truth() {
  write_gt_scene
  run render scene.yaml -o out --quiet
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  for f in frame_0000.png frame_0000.depth.png frame_0000.depth.npy frame_0000.depth.exr frame_0000.normal.png \
           frame_0000.normal.npy frame_0000.normal.exr frame_0000.instance.png frame_0000.class.png frame_0000.flow.flo \
           frame_0000.flow.png frame_0001.depth.png poses.json; do
    [ -s "out/$f" ] || fail "out/$f missing: $(ls out)"
  done
  grep -qF 'out/frame_0000.depth.npy' out.txt || fail "the files written are not listed: $(cat out.txt)"
  [ "$(head -c 4 out/frame_0000.depth.exr | od -An -tx1 | tr -d ' ')" = "762f3101" ] || fail "not an OpenEXR file"
  read_back '
shape, z = npy("out/frame_0000.depth.npy")
assert shape == (48, 64), shape
# the wall'"'"'s front face at z = -2.5: depth 2.5 m wherever the box does not stand before it
assert abs(z[0] - 2.5) < 1e-4, z[0]
w, h, d16 = png("out/frame_0000.depth.png")
assert (w, h) == (64, 48)
assert d16[0][0] == 2500, d16[0][0]
shape, n = npy("out/frame_0000.normal.npy")
assert shape == (48, 64, 3), shape
assert abs(n[0]) < 1e-6 and abs(n[1]) < 1e-6 and abs(n[2] + 1) < 1e-6, n[:3]   # facing the camera: -z
w, h, ids = png("out/frame_0000.instance.png")
w, h, cls = png("out/frame_0000.class.png")
seen = set(v for r in ids for v in r)
assert seen == {1, 10}, seen          # the arrow is a diagram helper: not in the ground truth
assert set(v for r in cls for v in r) == {1, 2}
poses = json.load(open("out/poses.json"))
gt = poses["ground_truth"]
assert [i["id"] for i in gt["instances"]] == [1, 10], gt["instances"]
assert [c["name"] for c in gt["classes"]] == ["wall", "thing"]
assert gt["depth_scale"] == 1000
box = [o for o in poses["frames"][0]["ground_truth"]["objects"] if o["id"] == 10][0]
assert box["visib_fract"] == 1.0 and box["px_count_visib"] == sum(r.count(10) for r in ids), box
assert abs(box["cam_t_m2c"][2] - 1500) < 1e-6 and abs(box["cam_t_m2c"][0] - 600) < 1e-6, box
wall = [o for o in poses["frames"][0]["ground_truth"]["objects"] if o["id"] == 1][0]
assert 0 < wall["visib_fract"] < 1 and wall["px_count_all"] == 64 * 48, wall
# the camera moves +x by 0.05 m per frame: the wall (2.5 m away) flows left by fx 0.05 / 2.5
w, h, f = flo("out/frame_0000.flow.flo")
fx = poses["intrinsics"]["fx"]
assert abs(f[0] + fx * 0.05 / 2.5) < 0.01, (f[0], fx)
'
  [ $? -eq 0 ] || fail "the files do not read back as documented"
}

case_reruns_and_frame_ranges_write_the_same_bytes() {
  write_gt_scene
  run render scene.yaml -o a --quiet
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  run render scene.yaml -o b --quiet --frames 1:2 --threads 0
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  for f in b/frame_0001*; do cmp -s "$f" "a/$(basename "$f")" || fail "$f differs from the whole run's"; done
  [ ! -e b/frame_0000.depth.png ] || fail "--frames 1:2 wrote frame 0"
  run render scene.yaml -o b --quiet --frames 0:1
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  for f in a/*; do cmp -s "$f" "b/$(basename "$f")" || fail "b/$(basename "$f") differs from $f"; done
  # --skip-existing renders a frame whose ground truth is missing, and only that one.
  rm b/frame_0001.normal.png
  run render scene.yaml -o b --skip-existing
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  grep -qF b/frame_0001.normal.png out.txt || fail "the missing file was not written: $(cat out.txt)"
  ! grep -qF b/frame_0000 out.txt || fail "a whole frame was rendered again: $(cat out.txt)"
  cmp -s a/poses.json b/poses.json || fail "poses.json after the resume differs"
}

case_outputs_option_replaces_the_scene_list_and_color_may_be_left_out() {
  write_moving_scene
  run render scene.yaml -o out --quiet --outputs depth
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ -s out/frame_0000.depth.png ] && [ -s out/frame_0000.depth.exr ] || fail "no depth: $(ls out)"
  [ ! -e out/frame_0000.png ] || fail "colour written without color in --outputs"
  [ ! -e out/frame_0000.normal.png ] || fail "normal written"
  # Other outputs into the same folder would mix two renders under one poses.json: refused.
  cp out/poses.json before.json
  run render scene.yaml -o out --quiet --outputs depth,normal
  expect_error 2 "out/poses.json: " 'ground-truth outputs ["depth"] there, ["depth","normal"] now'
  [ ! -e out/frame_0000.normal.png ] && cmp -s before.json out/poses.json || fail "the refused run wrote files"
  # The default is today's: colour only.
  run render scene.yaml -o plain --quiet
  [ "$(ls plain)" = "$(printf 'frame_0000.png\nframe_0001.png\nframe_0002.png\nframe_0003.png\nposes.json')" ] || fail "$(ls plain)"
  ! grep -q ground_truth plain/poses.json || fail "poses.json of a colour render has a ground_truth section"
}

# The encoders run on the frame writer's threads and reuse their buffers (and the pass's) from
# frame to frame: no thread count changes a byte of any file, poses.json included.
case_any_thread_count_writes_the_same_ground_truth_bytes() {
  write_gt_scene
  sed -i 's/float_files: \[npy, exr\]}/float_files: [npy, exr], flow: both}/; s/duration: 1,/duration: 2,/' scene.yaml
  run render scene.yaml -o serial --quiet --threads 0
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  run render scene.yaml -o threads --quiet --threads 3
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(ls serial | wc -l)" -eq 53 ] || fail "expected 4 frames of 13 files and poses.json: $(ls serial)"
  [ "$(ls serial)" = "$(ls threads)" ] || fail "other files: $(ls serial) against $(ls threads)"
  for f in serial/*; do cmp -s "$f" "threads/$(basename "$f")" || fail "threads/$(basename "$f") differs from $f"; done
}

# poses.json names the files a render writes: without color among the outputs its frames name no
# colour file (the ground-truth files follow from the frame number), and a layout, which lists
# colour frames, needs color.
case_poses_json_names_no_colour_file_without_color() {
  write_moving_scene
  run render scene.yaml -o out --quiet --outputs depth,instance
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  read_back '
d = json.load(open("out/poses.json"))
assert len(d["frames"]) == 4, d["frames"]
for f in d["frames"]:
    assert "file" not in f, f
assert d["ground_truth"]["files"] == ["depth.png", "depth.exr", "instance.png"], d["ground_truth"]
' || fail "poses.json of a render without colour names a colour file: $(head -c 600 out/poses.json)"
  # The folder is resumed and extended as one with colour frames is.
  cp out/poses.json before.json
  rm out/frame_0002.depth.exr
  run render scene.yaml -o out --skip-existing --outputs depth,instance
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(cat out.txt)" = "$(printf 'out/frame_0002.depth.png\nout/frame_0002.depth.exr\nout/frame_0002.instance.png\nout/poses.json')" ] ||
    fail "the resumed run wrote other files: $(cat out.txt)"
  cmp -s before.json out/poses.json || fail "poses.json changed on resuming"
  # With colour, each frame names its PNG, as before.
  run render scene.yaml -o colour --quiet --outputs color,depth
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  read_back '
d = json.load(open("colour/poses.json"))
assert [f["file"] for f in d["frames"]] == ["frame_%04d.png" % i for i in range(4)], d["frames"]
' || fail "poses.json with colour does not name the frames"
  run render scene.yaml -o ds --layout tum-rgbd --outputs depth
  expect_error 2 "--outputs" "--layout tum-rgbd lists the colour frames; expected color among the outputs" ds
}

# The issue's warp test: a surface point of pixel p in frame i, back-projected with its depth and
# the intrinsics, carried into frame j = i + 1 (forward flow) or i - 1 (ground_truth.flow: both's
# backward flow) by the object's poses in the two camera frames (poses.json's cam_R_m2c,
# cam_t_m2c: camera AND object move), projected again, is p + flow(p); and p + forward flow,
# then the next frame's backward flow there (bilinear, inside the object), comes back to p.
case_a_point_warped_by_the_flow_lands_where_the_next_frame_puts_it() {
  cat >scene.yaml <<YAML
render: {width: 64, height: 48, samples: 1, fps: 4, duration: 0.75, outputs: [depth, instance, flow],
         ground_truth: {float_files: [npy], flow: both}}
camera:
  fov_y_deg: 45
  keyframes: [{t: 0, position: [0, 0, 3]}, {t: 1, position: [0.4, 0.2, 2.8], orientation: {axis: [0, 1, 0], angle_deg: 6}}]
objects:
  - name: box
    primitive: cube
    keyframes: [{t: 0, position: [0, 0, 0]}, {t: 1, position: [0.3, -0.1, 0.2], orientation: {axis: [1, 1, 0], angle_deg: 40}}]
YAML
  run render scene.yaml -o w --quiet
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  read_back '
import math
P = json.load(open("w/poses.json"))
K = P["intrinsics"]
fx, fy, cx, cy = K["fx"], K["fy"], K["cx"], K["cy"]
frames = P["frames"]
def pose(i):
    o = frames[i]["ground_truth"]["objects"][0]
    return o["cam_R_m2c"], [x / 1000.0 for x in o["cam_t_m2c"]]
def check_warp(i, j, kind):
    (ra, ta), (rb, tb) = pose(i), pose(j)
    (h, w), depth = npy("w/frame_%04d.depth.npy" % i)
    _, _, flow = flo("w/frame_%04d.%s.flo" % (i, kind))
    _, _, ids = png("w/frame_%04d.instance.png" % i)
    worst, count, moved = 0.0, 0, 0.0
    for v in range(h):
        for u in range(w):
            if ids[v][u] != 1:
                continue
            z = depth[v * w + u]
            x = [(u - cx) / fx * z, (v - cy) / fy * z, z]
            m = [sum(ra[3 * k + j2] * (x[k] - ta[k]) for k in range(3)) for j2 in range(3)]  # R_a^T (x - t_a)
            y = [sum(rb[3 * j2 + k] * m[k] for k in range(3)) + tb[j2] for j2 in range(3)]
            du, dv = fx * y[0] / y[2] + cx - u, fy * y[1] / y[2] + cy - v
            f = flow[2 * (v * w + u)], flow[2 * (v * w + u) + 1]
            worst = max(worst, abs(du - f[0]), abs(dv - f[1]))
            moved = max(moved, abs(du), abs(dv))
            count += 1
    assert count > 200 and moved > 1.0, (kind, i, count, moved)
    assert worst < 0.05, "%s flow of frame %d: a warped point off by %g px" % (kind, i, worst)
    return count, worst
n, worst = 0, 0.0
for i in range(len(frames) - 1):
    c, e = check_warp(i, i + 1, "flow"); n += c; worst = max(worst, e)
for i in range(1, len(frames)):
    c, e = check_warp(i, i - 1, "flow_backward"); n += c; worst = max(worst, e)
print("ok: %d pixels warped by the forward and backward flows land where depth and poses put them (worst %.2e px)" % (n, worst))
# Forward, then backward at the landing point (bilinear among four pixels of the object), is p.
(h, w), _ = npy("w/frame_0000.depth.npy")
_, _, fwd = flo("w/frame_0000.flow.flo")
_, _, bwd = flo("w/frame_0001.flow_backward.flo")
_, _, ids1 = png("w/frame_0001.instance.png")
_, _, ids0 = png("w/frame_0000.instance.png")
back, count = 0.0, 0
for v in range(h):
    for u in range(w):
        if ids0[v][u] != 1:
            continue
        q = u + fwd[2 * (v * w + u)], v + fwd[2 * (v * w + u) + 1]
        u0, v0 = math.floor(q[0]), math.floor(q[1])
        if not (0 <= u0 < w - 1 and 0 <= v0 < h - 1) or any(ids1[v0 + b][u0 + a] != 1 for a in (0, 1) for b in (0, 1)):
            continue
        a, b = q[0] - u0, q[1] - v0
        def at(c):
            g = lambda uu, vv: bwd[2 * (vv * w + uu) + c]
            return (1 - a) * (1 - b) * g(u0, v0) + a * (1 - b) * g(u0 + 1, v0) + (1 - a) * b * g(u0, v0 + 1) + a * b * g(u0 + 1, v0 + 1)
        back = max(back, abs(q[0] + at(0) - u), abs(q[1] + at(1) - v))
        count += 1
assert count > 200 and back < 0.05, (count, back)
print("ok: forward then backward flow returns %d pixels to themselves (worst %.2e px)" % (count, back))
' || fail "the flows do not carry points where the frames put them"
}

case_a_model_split_per_mesh_gives_one_instance_per_mesh_in_the_legend_and_the_mask() {
  cat >scene.yaml <<YAML
render: {width: 96, height: 72, outputs: [instance, class]}
camera: {position: [0, 0, 1000], far: 5000}
objects:
  - {name: engine, model: $ASSIMP_MODELS/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb, instances: per_mesh, id: 100}
  - {name: whole, model: $ASSIMP_MODELS/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb, position: [0, 0, 3000]}  # behind the camera: listed, not seen
YAML
  run render scene.yaml -o out --quiet
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  read_back '
gt = json.load(open("out/poses.json"))["ground_truth"]
inst = gt["instances"]
engine = [i for i in inst if i["object"] == "engine"]
assert len(engine) > 5 and [i["id"] for i in engine] == list(range(100, 100 + len(engine))), engine
assert all(i["mesh"] is not None and i["node"] is not None for i in engine)
whole = [i for i in inst if i["object"] == "whole"]
assert len(whole) == 1 and whole[0]["id"] == 100 + len(engine) and whole[0]["node"] is None, whole
assert [c["name"] for c in gt["classes"]] == ["engine", "whole"]
w, h, ids = png("out/frame_0000.instance.png")
seen = set(v for r in ids for v in r) - {0}
assert len(seen) > 3 and seen <= set(i["id"] for i in inst), seen
w, h, cls = png("out/frame_0000.class.png")
assert set(v for r in cls for v in r) - {0} <= {1, 2}
'
  [ $? -eq 0 ] || fail "the split does not read back as documented"
}

# refused SCENE_TEXT LOCATION MESSAGE: rendering a scene of SCENE_TEXT fails at LOCATION with MESSAGE.
refused() {
  printf '%s\n' "$1" >bad.yaml
  run render bad.yaml -o out
  expect_error 2 "$2" "$3" out
}

case_bad_ground_truth_input_is_one_line_and_writes_nothing() {
  write_moving_scene
  run render scene.yaml -o out --outputs depth,bogus
  expect_error 2 "--outputs" "unknown output 'bogus'" out
  refused 'render: {width: 32, height: 24, outputs: [color, depht]}' "bad.yaml:1:50" "unknown output 'depht'"
  refused 'render: {width: 32, height: 24, depth_scale: 0}' "bad.yaml:1:46" "depth_scale must be positive"
  refused 'render: {width: 32, height: 24, outputs: [depth], ground_truth: {exr_compression: piz}}' "bad.yaml:1:" \
    "unknown exr compression 'piz'; expected zip or none"
  refused 'render: {width: 32, height: 24, outputs: [flow]}' "bad.yaml:1:42" "this scene has one frame"
  refused 'objects: [{primitive: cube, id: 3}, {primitive: sphere, id: 3}]' "bad.yaml:1:" "instance id 3"
  refused 'objects: [{primitive: cube, instances: per_node}]' "bad.yaml:1:" "instances: per_node and per_mesh split a model"
  expect_absent out
}

run_case
