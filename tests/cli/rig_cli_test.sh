#!/usr/bin/env bash
# Command-line tests of camera rigs: `cameras:` with `rig:`, the `stereo:` preset, their frames,
# poses.json and EuRoC layout (docs/rigs.md).
# Usage: rig_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error, png_size
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
READER="$HERE/dataset_reader.py"
SUPPORT="$HERE/../support"
begin_case "$1" "$2"

# A moving rig of two cameras of different sizes and lenses looking at a red marker.
write_rig() {
  cat >rig.yaml <<'YAML'
render: {width: 64, height: 48, samples: 1, background: '#000000', fps: 10, duration: 0.2}
rig:
  keyframes:
    - {t: 0.0, position: [0, 0, 4], orientation: {axis: [0, 1, 0], angle_deg: 0}}
    - {t: 0.2, position: [0.4, 0.1, 4], orientation: {axis: [0, 1, 0], angle_deg: 6}}
cameras:
  - {name: left, fov_y_deg: 50}
  - name: up
    T_body_camera: {position: [0.3, 0.5, 0.1], orientation: {axis: [1, 2, 0], angle_deg: 8}}
    intrinsics: {fx: 40, fy: 40, cx: 15.5, cy: 11.5}
    width: 32
    height: 24
objects:
  - {name: marker, primitive: sphere, position: [0.2, 0.2, 0], scale: 0.5, material: {color: '#ff0000', unlit: true}}
YAML
}

case_renders_each_camera() {
  write_rig
  run render rig.yaml -o out
  [ "$rc" -eq 0 ] || fail "render: exit $rc: $(cat err.txt)"
  [ "$(png_size out/left/frame_0000.png)" = "64 48" ] || fail "left: $(png_size out/left/frame_0000.png)"
  [ "$(png_size out/up/frame_0001.png)" = "32 24" ] || fail "up: $(png_size out/up/frame_0001.png)"
  [ ! -e out/frame_0000.png ] || fail "a rig's frames go to its cameras' folders, not out/"
  for f in out/poses.json out/left/poses.json out/up/poses.json; do [ -f "$f" ] || fail "no $f"; done
  # The rig record: each camera's pose is the body's times T_body_camera, and the same as the
  # camera's own poses.json; `poses` gives the same record.
  run poses rig.yaml -o rig_poses.json
  [ "$rc" -eq 0 ] || fail "poses: exit $rc: $(cat err.txt)"
  python3 - out rig_poses.json <<'PY' || fail "rig record"
import json, math, sys
out, printed = sys.argv[1], json.load(open(sys.argv[2]))
rig = json.load(open(out + "/poses.json"))
assert rig["format"] == "quatcam-rig", rig["format"]
def qmul(a, b):
    w1, x1, y1, z1 = a; w2, x2, y2, z2 = b
    return [w1*w2 - x1*x2 - y1*y2 - z1*z2, w1*x2 + x1*w2 + y1*z2 - z1*y2,
            w1*y2 - x1*z2 + y1*w2 + z1*x2, w1*z2 + x1*y2 - y1*x2 + z1*w2]
def rotate(q, v):
    return qmul(qmul(q, [0.0] + v), [q[0], -q[1], -q[2], -q[3]])[1:]
def wxyz(pose):
    o = pose["orientation"]
    return [o["w"], o["x"], o["y"], o["z"]]
cams = {c["name"]: c for c in rig["cameras"]}
assert list(cams) == ["left", "up"], list(cams)
up = cams["up"]
assert (up["width"], up["height"], up["intrinsics"]["fx"]) == (32, 24, 40), up
half = math.radians(8) / 2
axis = [1 / math.sqrt(5), 2 / math.sqrt(5), 0]
want_q = [math.cos(half)] + [math.sin(half) * a for a in axis]
assert max(abs(a - b) for a, b in zip(wxyz(up["T_body_camera"]), want_q)) < 1e-12, up["T_body_camera"]
assert len(rig["frames"]) == 2, len(rig["frames"])
own = {n: json.load(open(f"{out}/{n}/poses.json"))["frames"] for n in cams}
for k, f in enumerate(rig["frames"]):
    body = f["body"]
    for name, cam in cams.items():
        t = cam["T_body_camera"]
        q = qmul(wxyz(body), wxyz(t))
        p = [a + b for a, b in zip(body["position"], rotate(wxyz(body), t["position"]))]
        got = f["cameras"][name]
        assert max(abs(a - b) for a, b in zip(got["position"], p)) < 1e-12, (k, name, got, p)
        assert max(abs(a - b) for a, b in zip(wxyz(got), q)) < 1e-12, (k, name, got, q)
        mine = own[name][k]
        assert got["file"] == f"{name}/{mine['file']}", (got["file"], mine["file"])
        assert got["position"] == mine["camera"]["position"], (name, k)
        assert got["orientation"] == mine["camera"]["orientation"], (name, k)
        assert printed["frames"][k]["cameras"][name]["position"] == got["position"], (name, k)
print("ok: camera = body * T_body_camera at every frame, as in each camera's poses.json and `poses`")
PY
  # One camera of the rig in any format, as its folder's poses.json.
  run poses rig.yaml --rig-camera up -o up.json
  [ "$rc" -eq 0 ] || fail "poses --rig-camera: exit $rc: $(cat err.txt)"
  run compare out/up/poses.json up.json --max-position-error 1e-12 --max-angle-deg 1e-9
  [ "$rc" -eq 0 ] || fail "poses --rig-camera up differs from out/up/poses.json: $(cat out.txt) $(cat err.txt)"
  echo "ok: out/left/ 64x48, out/up/ 32x24, the rig's poses.json and each camera's"
}

case_bad_rig_exits_2() {
  write_rig
  sed 's/name: up/name: left/' rig.yaml >dup.yaml
  run render dup.yaml -o out
  expect_error 2 "dup.yaml:8:11: " "duplicate camera name 'left'" out
  sed 's/axis: \[1, 2, 0\], angle_deg: 8/w: 2, x: 0, y: 0, z: 0/' rig.yaml >badt.yaml
  run render badt.yaml -o out
  expect_error 2 "badt.yaml:9:61: " "has norm 2; expected a unit quaternion" out
  { echo "camera: {fov_y_deg: 40}"; cat rig.yaml; } >both.yaml
  run render both.yaml -o out
  expect_error 2 "both.yaml:8:3: " "both camera: and cameras:" out
  sed '/^cameras:/,/height: 24/d' rig.yaml >norig.yaml
  run render norig.yaml -o out
  expect_error 2 "norig.yaml:3:3: " "needs cameras:" out
  run render rig.yaml -o out --layout tum-rgbd
  expect_error 2 "" "--layout tum-rgbd describes one camera" out
  run poses rig.yaml --format tum
  expect_error 2 "" "give --rig-camera NAME"
  run poses rig.yaml --rig-camera right
  expect_error 2 "" "expected one of left, up"
  # A folder holding another render's poses.json is not overwritten by a rig's record.
  mkdir single && printf 'camera: {fov_y_deg: 40}\nrender: {width: 8, height: 8}\n' >one.yaml
  run render one.yaml -o single
  [ "$rc" -eq 0 ] || fail "render one.yaml: exit $rc: $(cat err.txt)"
  cp single/poses.json before.json
  run render rig.yaml -o single
  expect_error 2 "single/poses.json: " "not a camera rig's record"
  cmp -s single/poses.json before.json || fail "the single camera's poses.json was changed"
  [ ! -e single/left ] || fail "a camera was rendered before the refusal"
  printf 'camera: {fov_y_deg: 40, stereo: {baseline_m: -0.1}}\n' >stereo.yaml
  run render stereo.yaml -o out
  expect_error 2 "stereo.yaml:1:46: " "baseline_m must be positive" out
  expect_absent out
}

# Stereo: three fronto-parallel white squares at depths 2, 4 and 8 m seen by a rectified pair of
# baseline 0.2 m. A square's image is a scaled copy of it (parallel to the image plane), so the
# coverage-weighted centroid of its pixels (sRGB decoded to linear coverage) is the projection of
# its centre: the disparity x_left − x_right of each must be f·B/Z, and y the same in both. The
# squares are turned 10° in their plane so that their edges cross the pixels at every offset and
# the 4-sample coverage's steps average out (axis-aligned edges put up to 0.06 px into a centroid).
case_stereo_disparity_is_f_b_over_z() {
  cat >stereo.yaml <<'YAML'
render: {width: 160, height: 120, samples: 4, background: '#000000'}
camera: {fov_y_deg: 60, position: [0, 0, 0], stereo: {baseline_m: 0.2}}
objects:
  - {name: near, primitive: plane, position: [0.1, 0.8, -2], scale: 0.4, orientation: {wxyz: [0.7044160264027587, 0.7044160264027586, 0.061628416716219346, 0.06162841671621935]}, material: {color: '#ffffff', unlit: true}}
  - {name: mid, primitive: plane, position: [0.1, 0.0, -4], scale: 0.8, orientation: {wxyz: [0.7044160264027587, 0.7044160264027586, 0.061628416716219346, 0.06162841671621935]}, material: {color: '#ffffff', unlit: true}}
  - {name: far, primitive: plane, position: [0.1, -3.2, -8], scale: 1.6, orientation: {wxyz: [0.7044160264027587, 0.7044160264027586, 0.061628416716219346, 0.06162841671621935]}, material: {color: '#ffffff', unlit: true}}
YAML
  run render stereo.yaml -o out
  [ "$rc" -eq 0 ] || fail "render: exit $rc: $(cat err.txt)"
  python3 - out "$SUPPORT" <<'PY' || fail "disparity"
import json, math, sys
sys.path.insert(0, sys.argv[2])
import png_read
out = sys.argv[1]
rig = json.load(open(out + "/poses.json"))
c0, c1 = rig["cameras"]
assert (c0["name"], c1["name"]) == ("cam0", "cam1")
assert c0["intrinsics"] == c1["intrinsics"], "stereo cameras share their intrinsics"
assert c1["T_body_camera"]["position"] == [0.2, 0, 0] and c1["T_body_camera"]["orientation"] == {"w": 1, "x": 0, "y": 0, "z": 0}
f = c0["intrinsics"]["fy"]
def linear(v):
    s = v / 255.0
    return s / 12.92 if s <= 0.04045 else ((s + 0.055) / 1.055) ** 2.4
def centroids(path):
    w, h, ch, rows = png_read.read_png(path)
    bands = {"near": (0, 40), "mid": (40, 80), "far": (80, 120)}  # rows of each square
    found = {}
    for name, (r0, r1) in bands.items():
        m = sx = sy = 0.0
        for y in range(r0, r1):
            for x in range(w):
                a = linear(rows[y][x * ch])
                m += a; sx += a * x; sy += a * y
        assert m > 1.0, (path, name, m)
        found[name] = (sx / m, sy / m)
    return found
left, right = centroids(out + "/cam0/frame_0000.png"), centroids(out + "/cam1/frame_0000.png")
worst = 0.0
for name, z in (("near", 2.0), ("mid", 4.0), ("far", 8.0)):
    d = left[name][0] - right[name][0]
    want = f * 0.2 / z
    err = abs(d - want)
    worst = max(worst, err)
    assert err < 0.1, f"{name}: disparity {d:.4f} px, f·B/Z = {want:.4f} px"
    assert abs(left[name][1] - right[name][1]) < 0.05, f"{name}: rows {left[name][1]} {right[name][1]}"
    print(f"ok: {name} (Z = {z} m): disparity {d:.4f} px, f·B/Z = {want:.4f} px, rows apart {abs(left[name][1] - right[name][1]):.4f} px")
print(f"ok: worst disparity error {worst:.4f} px")
PY
}

# EuRoC: a stereo rig on an orbit with an IMU on its body: mav0/cam0 and mav0/cam1, each T_BS
# the camera's OpenCV frame in the body; the independent reader projects the marker through each.
case_euroc_stereo_with_imu() {
  cat >scene.yaml <<'YAML'
render: {width: 64, height: 48, samples: 1, background: '#000000', fps: 10, duration: 0.5}
camera:
  fov_y_deg: 50
  stereo: {baseline_m: 0.25}
  imu: {rate_hz: 50}
  orbit: {radius: 4, height: 0.4, turns: 0.1, start_deg: -10, start: -0.1, end: 0.6}
objects:
  - {name: marker, primitive: sphere, position: [0.8, 0.5, 0], scale: 0.5, material: {color: '#ff0000', unlit: true}}
YAML
  run render scene.yaml -o ds --layout euroc
  [ "$rc" -eq 0 ] || fail "render: exit $rc: $(cat err.txt)"
  python3 "$READER" euroc ds --point 0.8,0.5,0 --fov-y-deg 50 --width 64 --height 48 --fps 10 --frames 5 \
    --imu-rate 50 --cameras 2 || fail "the reader refuses the rig's EuRoC folder"
  grep -A6 '^T_BS:' ds/mav0/cam1/sensor.yaml | tr -d '\n ' | grep -qF 'data:[1,0,0,0.25,0,-1,0,0,0,0,-1,0,0,0,0,1]' ||
    fail "cam1's T_BS: $(cat ds/mav0/cam1/sensor.yaml)"
  for f in ds/poses.json ds/poses.cam0.json ds/poses.cam1.json ds/mav0/imu0/data.csv; do [ -f "$f" ] || fail "no $f"; done
  echo "ok: mav0/cam0, mav0/cam1 (T_BS translated 0.25 m along x, OpenCV axes), imu0 on the body"
}

# An orbit in closed form carries an IMU (before, its Catmull-Rom keys had no acceleration): a
# noise-free IMU on a camera circling at radius r with rate ω, looking at the centre at its own
# height, reads |ω| = ω and |specific force| = |a − g| = √((r ω²)² + g²) at every sample.
case_orbit_carries_an_imu() {
  cat >orbit.yaml <<'YAML'
render: {width: 32, height: 24, fps: 10, duration: 1}
camera:
  orbit: {radius: 4, turns: 1, start: -0.1, end: 1.1}
  imu: {rate_hz: 100}
YAML
  run imu orbit.yaml -o imu.csv
  [ "$rc" -eq 0 ] || fail "imu on an orbit: exit $rc: $(cat err.txt)"
  python3 - imu.csv <<'PY' || fail "orbit IMU readings"
import csv, math, sys
rows = list(csv.reader(open(sys.argv[1])))[1:]
assert len(rows) == 91, len(rows)
w = 2 * math.pi / 1.2
want_a = math.hypot(4 * w * w, 9.81)
for r in rows:
    gyro = math.sqrt(sum(float(x) ** 2 for x in r[1:4]))
    acc = math.sqrt(sum(float(x) ** 2 for x in r[4:7]))
    assert abs(gyro - w) < 1e-9 * w, (r[0], gyro, w)
    assert abs(acc - want_a) < 1e-9 * want_a, (r[0], acc, want_a)
print(f"ok: 91 samples, |gyro| = {w:.6f} rad/s and |specific force| = {want_a:.6f} m/s² at each, to 1e-9")
PY
}

run_case
