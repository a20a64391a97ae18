#!/usr/bin/env python3
"""An independent reader of the dataset layouts that `quatcam render --layout` writes
(docs/datasets.md), for tests/cli/datasets_cli_test.sh. Standard library only: it parses the
index files as the datasets' own tools do (EuRoC's CSV and sensor.yaml, TUM RGB-D's text files,
nerfstudio's transforms.json, BOP's scene_camera.json, scene_gt.json and scene_gt_info.json), decodes
the PNG frames itself (tests/support/png_read.py: zlib
and the five PNG filters), and checks that a known world point, projected with the layout's own poses and intrinsics in
the layout's own conventions, lands on the pixels of the unlit marker drawn there.

usage: dataset_reader.py LAYOUT DIR --point X,Y,Z --fov-y-deg F --width W --height H
                         --fps FPS --frames N [--imu-rate HZ] [--marker-radius R]
                         [--cameras N]  (euroc: a rig's mav0/cam0 … cam<N-1>)
                         [--obj-id ID] [--bop-scene S] [--masks]
Prints one "ok: ..." line per check; exits 1 with "FAIL: ..." at the first failure.
"""

import argparse
import csv
import json
import math
import os
import struct
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import png_read  # noqa: E402  (tests/support/png_read.py)


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


# --- PNG ----------------------------------------------------------------------------------

def read_png(path):
    """(width, height, rows of (r, g, b) tuples) of an 8-bit RGB or RGBA PNG."""
    try:
        width, height, channels, rows = png_read.read_png(path)
    except ValueError as e:
        fail(str(e))
    check(channels in (3, 4) and max(max(r) for r in rows) < 256, f"{path}: not 8-bit RGB(A)")
    return width, height, [[tuple(r[x * channels:x * channels + 3]) for x in range(width)] for r in rows]


def is_marker(pixel):
    r, g, b = pixel
    return r > 200 and g < 60 and b < 60


# --- small linear algebra -----------------------------------------------------------------

def quat_to_matrix(w, x, y, z):
    """Rotation matrix (rows) of the unit Hamilton quaternion w + xi + yj + zk."""
    n = math.sqrt(w * w + x * x + y * y + z * z)
    check(abs(n - 1.0) < 1e-9, f"quaternion norm {n}")
    w, x, y, z = w / n, x / n, y / n, z / n
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def transpose_apply(r, v):
    return [sum(r[k][i] * v[k] for k in range(3)) for i in range(3)]


def to_camera(r_world_from_cam, t, point):
    """The point in the camera's axes: Rᵀ (p − t)."""
    return transpose_apply(r_world_from_cam, [point[i] - t[i] for i in range(3)])


def check_marker_opencv(png, fx, fy, cx, cy, r, t, point, what):
    """OpenCV: x right, y down, z forward; pixel centres at integers (u = fx X/Z + cx)."""
    width, height, rows = read_png(png)
    xc = to_camera(r, t, point)
    check(xc[2] > 0, f"{what}: the marker is behind the camera (z = {xc[2]})")
    u, v = fx * xc[0] / xc[2] + cx, fy * xc[1] / xc[2] + cy
    col, row = int(round(u)), int(round(v))
    check(0 <= col < width and 0 <= row < height, f"{what}: the marker projects outside the image at ({u}, {v})")
    check(is_marker(rows[row][col]), f"{what}: pixel ({col}, {row}) at the projected marker is {rows[row][col]}")
    return u, v


# --- layouts ------------------------------------------------------------------------------

def expected_intrinsics(args):
    fy = (args.height / 2.0) / math.tan(math.radians(args.fov_y_deg) / 2.0)
    return fy, fy, (args.width - 1) / 2.0, (args.height - 1) / 2.0


def read_sensor_yaml(path):
    """The keys of a EuRoC sensor.yaml that matter here: scalars, [lists] and T_BS's data."""
    with open(path) as f:
        text = f.read()
    values = {}
    for line in text.splitlines():
        line = line.split("#", 1)[0].rstrip()
        if ":" in line and not line.startswith(" "):
            key, value = line.split(":", 1)
            values[key.strip()] = value.strip()
    start = text.index("data:", text.index("T_BS:"))
    data = text[text.index("[", start) + 1:text.index("]", start)]
    values["T_BS"] = [float(x) for x in data.replace("\n", " ").split(",")]
    return values


def euroc(args):
    root = os.path.join(args.dir, "mav0")
    fx, fy, cx, cy = expected_intrinsics(args)
    with open(os.path.join(root, "state_groundtruth_estimate0", "data.csv")) as f:
        truth = list(csv.reader(f))
    check(truth[0][0] == "#timestamp" and truth[0][4].strip() == "q_RS_w []", f"ground truth header {truth[0][:5]}")
    gt = {int(r[0]): [float(x) for x in r[1:]] for r in truth[1:]}
    check(all(len(v) == 16 for v in gt.values()), "ground truth rows of 17 columns")
    # A rig (--cameras N): mav0/cam0 … cam<N-1>, each its own T_BS in the one body.
    for k in range(args.cameras):
        cam = f"cam{k}"
        sensor = read_sensor_yaml(os.path.join(root, cam, "sensor.yaml"))
        check(sensor["sensor_type"] == "camera" and sensor["camera_model"] == "pinhole", f"{cam} sensor.yaml type and model")
        intrinsics = [float(x) for x in sensor["intrinsics"].strip("[]").split(",")]
        check(all(abs(a - b) < 1e-9 for a, b in zip(intrinsics, [fx, fy, cx, cy])), f"intrinsics {intrinsics}")
        check(sensor["resolution"] == f"[{args.width}, {args.height}]", f"resolution {sensor['resolution']}")
        check(float(sensor["rate_hz"]) == args.fps, f"rate_hz {sensor['rate_hz']}")
        t_bs = sensor["T_BS"]
        check(len(t_bs) == 16 and t_bs[12:] == [0, 0, 0, 1], f"T_BS {t_bs}")
        r_bs = [t_bs[0:3], t_bs[4:7], t_bs[8:11]]
        p_bs = [t_bs[3], t_bs[7], t_bs[11]]
        print(f"ok: {cam}/sensor.yaml: pinhole {intrinsics}, {args.width}x{args.height}, T_BS p {p_bs}")

        with open(os.path.join(root, cam, "data.csv")) as f:
            rows = list(csv.reader(f))
        check(rows[0][0].startswith("#timestamp"), f"{cam}/data.csv header {rows[0]}")
        frames = rows[1:]
        check(len(frames) == args.frames, f"{len(frames)} frames in {cam}/data.csv")
        for i, (stamp, name) in enumerate(frames):
            check(int(stamp) == round(i / args.fps * 1e9), f"frame {i} timestamp {stamp}")
            check(name == f"{stamp}.png", f"frame {i} file {name}")
            check(os.path.isfile(os.path.join(root, cam, "data", name)), f"missing {name}")
        print(f"ok: {cam}/data.csv: {len(frames)} frames, timestamps round(i / fps * 1e9) ns")

        for i, (stamp, name) in enumerate(frames):
            check(int(stamp) in gt, f"no ground truth at frame {i}'s timestamp {stamp}")
            p, q = gt[int(stamp)][0:3], gt[int(stamp)][3:7]  # EuRoC: p xyz, then q w x y z
            r_rb = quat_to_matrix(*q)
            # world_from_cam = world_from_body * T_BS (body_from_sensor).
            r = [[sum(r_rb[i][k] * r_bs[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
            t = [p[i] + sum(r_rb[i][k] * p_bs[k] for k in range(3)) for i in range(3)]
            check_marker_opencv(os.path.join(root, cam, "data", name), fx, fy, cx, cy, r, t, args.point,
                                f"euroc {cam} frame {i}")
        print(f"ok: state_groundtruth_estimate0 (p, q_wxyz) composed with {cam}'s T_BS puts the marker on its "
              f"pixels in all {len(frames)} frames")

    if args.imu_rate:
        with open(os.path.join(root, "imu0", "data.csv")) as f:
            imu = list(csv.reader(f))
        check(imu[0][0] == "#timestamp [ns]" and len(imu[0]) == 7, f"imu0 header {imu[0]}")
        samples = imu[1:]
        span = (args.frames - 1) / args.fps
        check(len(samples) == math.floor(span * args.imu_rate + 1e-6) + 1, f"{len(samples)} IMU samples")
        for k, s in enumerate(samples):
            check(int(s[0]) == round(k / args.imu_rate * 1e9), f"IMU sample {k} timestamp {s[0]}")
        stamps = {int(s[0]) for s in samples}
        check(all(int(stamp) in stamps for stamp, _ in frames), "a frame timestamp is not an IMU timestamp")
        check(set(gt) == stamps, "the ground truth is not at the IMU's timestamps")
        # The accelerometer feels gravity: its mean specific force is about 9.81 m/s² long.
        mean = [sum(float(s[4 + a]) for s in samples) / len(samples) for a in range(3)]
        g = math.sqrt(sum(m * m for m in mean))
        check(5.0 < g < 15.0, f"mean specific force {g} m/s²")
        imu_yaml = read_sensor_yaml(os.path.join(root, "imu0", "sensor.yaml"))
        check(float(imu_yaml["rate_hz"]) == args.imu_rate, f"imu0 rate_hz {imu_yaml['rate_hz']}")
        print(f"ok: imu0: {len(samples)} samples at {args.imu_rate} Hz sharing every frame's timestamp, "
              f"|mean specific force| {g:.2f} m/s²")


def tum(args):
    fx, fy, cx, cy = expected_intrinsics(args)

    def read_list(name):
        with open(os.path.join(args.dir, name)) as f:
            return [line.split() for line in f if line.strip() and not line.startswith("#")]

    rgb = read_list("rgb.txt")
    check(len(rgb) == args.frames, f"{len(rgb)} lines in rgb.txt")
    truth = read_list("groundtruth.txt")
    check(len(truth) == args.frames and all(len(r) == 8 for r in truth), "groundtruth.txt: 8 fields a frame")
    depth = read_list("depth.txt") if os.path.exists(os.path.join(args.dir, "depth.txt")) else None
    check(depth is None or len(depth) == args.frames, "depth.txt: a line a frame")
    for i, ((stamp, name), gt) in enumerate(zip(rgb, truth)):
        check(abs(float(stamp) - i / args.fps) < 1e-6, f"rgb.txt timestamp {stamp}")
        check(name == f"rgb/{stamp}.png", f"rgb.txt file {name}")
        # TUM's associate.py pairs the nearest times within 0.02 s.
        check(abs(float(gt[0]) - float(stamp)) < 0.02, f"groundtruth time {gt[0]} far from {stamp}")
        t = [float(x) for x in gt[1:4]]
        qx, qy, qz, qw = (float(x) for x in gt[4:8])  # TUM's order
        r = quat_to_matrix(qw, qx, qy, qz)
        u, v = check_marker_opencv(os.path.join(args.dir, name), fx, fy, cx, cy, r, t, args.point, f"tum frame {i}")
        if depth is not None:
            d_stamp, d_name = depth[i]
            check(d_stamp == stamp and d_name == f"depth/{stamp}.png", f"depth.txt line {i + 1}: {depth[i]}")
            width, height, channels, rows = png_read.read_png(os.path.join(args.dir, d_name))
            check(channels == 1, f"{d_name}: {channels} channels, not one (16-bit grey)")
            # TUM RGB-D: 5000 units per metre, 0 where nothing is; the marker's front surface lies
            # between its centre's depth and one radius nearer.
            z_centre = to_camera(r, t, args.point)[2]
            z = rows[int(round(v))][int(round(u))] / 5000.0
            check(z_centre - args.marker_radius <= z <= z_centre,
                  f"{d_name}: depth {z} m at the marker, whose centre is {z_centre} m away")
            check(rows[0][0] == 0, f"{d_name}: {rows[0][0]} in the corner, where nothing is drawn")
    print(f"ok: rgb.txt and groundtruth.txt (tx ty tz qx qy qz qw, OpenCV optical frame) put the marker on "
          f"its pixels in all {len(rgb)} frames" + ("" if depth is None else
          ", and depth.txt's pictures hold its depth at 5000 per metre"))


def nerfstudio(args):
    with open(os.path.join(args.dir, "transforms.json")) as f:
        meta = json.load(f)
    check(meta["camera_model"] == "OPENCV", f"camera_model {meta.get('camera_model')}")
    check(meta["w"] == args.width and meta["h"] == args.height, "w, h")
    check(all(meta[k] == 0 for k in ("k1", "k2", "p1", "p2")), "distortion")
    frames = meta["frames"]
    check(len(frames) == args.frames, f"{len(frames)} frames")
    for i, frame in enumerate(frames):
        path = os.path.join(args.dir, frame["file_path"])
        check(frame["file_path"].startswith("images/") and os.path.isfile(path), f"file {frame['file_path']}")
        m = frame["transform_matrix"]
        check(m[3] == [0, 0, 0, 1], "last row")
        r = [row[:3] for row in m[:3]]
        t = [row[3] for row in m[:3]]
        # nerfstudio's camera: +X right, +Y up, looking along −Z; its pixel centres at +0.5 (rays
        # through (j + 0.5, i + 0.5)), so pixel column floor(u), row floor(v).
        x, y, z = to_camera(r, t, args.point)
        check(z < 0, f"nerfstudio frame {i}: the marker is behind the camera")
        u = meta["fl_x"] * x / -z + meta["cx"]
        v = -meta["fl_y"] * y / -z + meta["cy"]
        width, height, rows = read_png(path)
        col, row = math.floor(u), math.floor(v)
        check(0 <= col < width and 0 <= row < height, f"nerfstudio frame {i}: outside at ({u}, {v})")
        check(is_marker(rows[row][col]), f"nerfstudio frame {i}: pixel ({col}, {row}) is {rows[row][col]}")
        check(("mask_path" in frame) == args.masks, f"nerfstudio frame {i}: mask_path {frame.get('mask_path')}")
        if args.masks:
            # nerfstudio leaves the pixels where the mask is 0 out; the mask is the objects (here the
            # marker, drawn with one sample on black: exactly its non-black pixels).
            mw, mh, mch, mask = png_read.read_png(os.path.join(args.dir, frame["mask_path"]))
            check(mch == 1 and (mw, mh) == (width, height), f"{frame['mask_path']}: not 8-bit grey W x H")
            for y in range(height):
                for x in range(width):
                    check(mask[y][x] == (255 if rows[y][x] != (0, 0, 0) else 0),
                          f"{frame['mask_path']}: {mask[y][x]} at ({x}, {y}), where the frame is {rows[y][x]}")
    print(f"ok: transforms.json (OpenGL camera axes, pixel centres at +0.5) puts the marker on its pixels "
          f"in all {len(frames)} frames")


def bop(args):
    """BOP (the BOP toolkit's docs/bop_datasets_format.md): per image id, cam_K row-major, depth in
    mm = value × depth_scale, cam_R_w2c / cam_t_w2c (mm), per object cam_R_m2c / cam_t_m2c (mm) and
    obj_id; masks mask/<im>_<gt>.png (whole silhouette) and mask_visib/ (visible), 0/255."""
    fx, fy, cx, cy = expected_intrinsics(args)
    root = os.path.join(args.dir, f"{args.bop_scene:06d}")

    def load(name):
        with open(os.path.join(root, name)) as f:
            return {int(k): v for k, v in json.load(f).items()}

    cameras, gts, infos = load("scene_camera.json"), load("scene_gt.json"), load("scene_gt_info.json")
    check(sorted(cameras) == list(range(args.frames)) and sorted(gts) == sorted(cameras) == sorted(infos),
          f"image ids {sorted(cameras)}, {sorted(gts)}, {sorted(infos)}")
    occluded = 0
    for im in sorted(cameras):
        cam = cameras[im]
        k = cam["cam_K"]
        check(all(abs(a - b) < 1e-9 for a, b in zip(k, [fx, 0, cx, 0, fy, cy, 0, 0, 1])), f"image {im}: cam_K {k}")
        rgb_w, rgb_h, rgb = read_png(os.path.join(root, "rgb", f"{im:06d}.png"))
        check((rgb_w, rgb_h) == (args.width, args.height), f"image {im}: rgb size")
        dw, dh, dch, depth = png_read.read_png(os.path.join(root, "depth", f"{im:06d}.png"))
        check(dch == 1 and (dw, dh) == (args.width, args.height), f"image {im}: depth is not 16-bit grey W x H")
        r_w2c = [cam["cam_R_w2c"][0:3], cam["cam_R_w2c"][3:6], cam["cam_R_w2c"][6:9]]
        t_w2c = cam["cam_t_w2c"]
        check(len(gts[im]) == len(infos[im]), f"image {im}: scene_gt and scene_gt_info differ in length")
        for gt_id, (gt, info) in enumerate(zip(gts[im], infos[im])):
            check(isinstance(gt["obj_id"], int) and gt["obj_id"] > 0, f"obj_id {gt['obj_id']}")
            r = [gt["cam_R_m2c"][0:3], gt["cam_R_m2c"][3:6], gt["cam_R_m2c"][6:9]]
            t = gt["cam_t_m2c"]
            for i in range(3):
                for j in range(3):
                    dot = sum(r[i][n] * r[j][n] for n in range(3))
                    check(abs(dot - (i == j)) < 1e-9, f"image {im} gt {gt_id}: cam_R_m2c is not a rotation")

            def mask(folder):
                w, h, ch, rows = png_read.read_png(os.path.join(root, folder, f"{im:06d}_{gt_id:06d}.png"))
                check(ch == 1 and (w, h) == (args.width, args.height), f"{folder} {im}_{gt_id}: not W x H grey")
                check(all(v in (0, 255) for row in rows for v in row), f"{folder} {im}_{gt_id}: not 0/255")
                return rows

            whole, visible = mask("mask"), mask("mask_visib")
            pixels = [(u, v) for v in range(args.height) for u in range(args.width)]
            on_all = [(u, v) for u, v in pixels if whole[v][u]]
            on_vis = [(u, v) for u, v in pixels if visible[v][u]]
            check(all(whole[v][u] for u, v in on_vis), f"image {im} gt {gt_id}: mask_visib outside mask")

            def box(on):
                if not on:
                    return [-1, -1, -1, -1]
                us, vs = [u for u, _ in on], [v for _, v in on]
                return [min(us), min(vs), max(us) - min(us) + 1, max(vs) - min(vs) + 1]

            check(info["px_count_all"] == len(on_all) and info["px_count_visib"] == len(on_vis),
                  f"image {im} gt {gt_id}: pixel counts {info} vs masks {len(on_all)}, {len(on_vis)}")
            check(info["bbox_obj"] == box(on_all) and info["bbox_visib"] == box(on_vis),
                  f"image {im} gt {gt_id}: boxes {info['bbox_obj']} {info['bbox_visib']} vs masks")
            check(info["px_count_valid"] == sum(1 for u, v in on_all if depth[v][u] > 0), "px_count_valid")
            fract = len(on_vis) / len(on_all) if on_all else 0.0
            check(abs(info["visib_fract"] - fract) < 1e-12, f"visib_fract {info['visib_fract']} vs {fract}")
            if gt["obj_id"] != args.obj_id:
                continue
            # The marker: its model origin is the ball's centre, at --point in the world. The
            # world point through cam_R_w2c, cam_t_w2c is the model origin through cam_t_m2c.
            p_cam = [sum(r_w2c[i][n] * args.point[n] * 1000.0 for n in range(3)) + t_w2c[i] for i in range(3)]
            check(all(abs(p_cam[i] - t[i]) < 1e-6 for i in range(3)),
                  f"image {im}: the marker in the camera frame: {p_cam} by cam_*_w2c, {t} by cam_t_m2c")
            u, v = fx * t[0] / t[2] + cx, fy * t[1] / t[2] + cy
            col, row = int(round(u)), int(round(v))
            check(0 <= col < args.width and 0 <= row < args.height, f"image {im}: the marker projects outside")
            check(is_marker(rgb[row][col]), f"image {im}: rgb pixel ({col}, {row}) at the marker is {rgb[row][col]}")
            check(visible[row][col] == 255 and whole[row][col] == 255, f"image {im}: the marker's centre not in its masks")
            # Depth in mm = value × depth_scale: the ball's front surface on the ray through the
            # centre is (|c| - radius) / |c| of the centre's z (to the pixel's offset, and 1 unit).
            z_mm = depth[row][col] * cam["depth_scale"]
            norm = math.sqrt(sum(x * x for x in t))
            expected = t[2] * (norm - args.marker_radius * 1000.0) / norm
            check(abs(z_mm - expected) < 3.0 + cam["depth_scale"], f"image {im}: depth {z_mm} mm, expected {expected}")
            occluded += 1 if 0.0 < info["visib_fract"] < 1.0 else 0
    check(occluded > 0, "no image where the marker is partly hidden (visib_fract strictly between 0 and 1)")
    print(f"ok: bop: {len(cameras)} images; cam_K, cam_*_w2c and cam_*_m2c put the marker on its rgb pixels and "
          f"masks, its depth x depth_scale is its distance in mm, boxes, counts and visib_fract agree with the "
          f"masks (partly hidden in {occluded})")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("layout", choices=["euroc", "tum-rgbd", "nerfstudio", "bop"])
    parser.add_argument("dir")
    parser.add_argument("--point", required=True)
    parser.add_argument("--fov-y-deg", type=float, required=True)
    parser.add_argument("--width", type=int, required=True)
    parser.add_argument("--height", type=int, required=True)
    parser.add_argument("--fps", type=float, required=True)
    parser.add_argument("--frames", type=int, required=True)
    parser.add_argument("--imu-rate", type=float, default=0.0)
    parser.add_argument("--cameras", type=int, default=1)
    parser.add_argument("--marker-radius", type=float, default=0.5)
    parser.add_argument("--masks", action="store_true", help="nerfstudio: frames have mask_path")
    parser.add_argument("--obj-id", type=int, default=1, help="bop: the marker's obj_id")
    parser.add_argument("--bop-scene", type=int, default=0, help="bop: the scene id")
    args = parser.parse_args()
    args.point = [float(x) for x in args.point.split(",")]
    {"euroc": euroc, "tum-rgbd": tum, "nerfstudio": nerfstudio, "bop": bop}[args.layout](args)


if __name__ == "__main__":
    main()
