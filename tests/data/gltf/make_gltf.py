#!/usr/bin/env python3
"""Writes the small glTF 2 test files of tests/data/gltf (run from anywhere; stdlib only).

animated_rotations.gltf — one triangle mesh on five nodes and two cameras:
  node 0 'linear_node'  rotation LINEAR       (3 keys at 0, 0.5, 2 s)
  node 1 'step_node'    rotation STEP         (same keys)
  node 2 'cubic_node'   rotation CUBICSPLINE  (same keys, non-zero in/out tangents)
  node 3 'arm'          translation LINEAR, with child node 4 'hand' (a mesh) and child
                        node 5 'eye' (camera 0 'main_cam', rest translation and rotation)
  node 6 'side_cam_node' camera 1 'side_cam' (no aspectRatio, no zfar)
  animation 0 'spin': the channels above; animation 1 'nudge': one translation of node 0.
Values are chosen so that each glTF rule gives visibly different results from the others.
"""
import base64, json, math, os, struct

def quat_axis_angle(axis, angle):
    n = math.sqrt(sum(a * a for a in axis))
    s = math.sin(angle / 2) / n
    return [axis[0] * s, axis[1] * s, axis[2] * s, math.cos(angle / 2)]  # xyzw, glTF order

times = [0.0, 0.5, 2.0]
rots = [quat_axis_angle([0, 1, 0], 0.0), quat_axis_angle([0, 1, 0], 1.2),
        quat_axis_angle([1, 0, 1], 2.5)]
# CUBICSPLINE output: per key in-tangent, value, out-tangent (glTF 2.0 spec, Appendix C).
tangents_in = [[0.0, 0.0, 0.0, 0.0], [0.1, 0.4, -0.2, 0.05], [0.3, -0.1, 0.2, -0.1]]
tangents_out = [[0.2, 0.5, 0.0, -0.1], [-0.3, 0.2, 0.1, 0.0], [0.0, 0.0, 0.0, 0.0]]
cubic = []
for k in range(3):
    cubic += [tangents_in[k], rots[k], tangents_out[k]]
arm_translations = [[0.0, 0.0, 0.0], [1.0, 0.5, 0.0], [-0.5, 2.0, 1.0]]
nudge_times = [0.0, 1.0]
nudge = [[0.0, 0.0, 0.0], [0.0, 3.0, 0.0]]

blob = bytearray()
views, accessors = [], []

def add(values, kind, comps, minmax=False):
    flat = [x for v in values for x in (v if isinstance(v, list) else [v])]
    while len(blob) % 4:
        blob.append(0)
    offset = len(blob)
    blob.extend(struct.pack('<%df' % len(flat), *flat))
    views.append({"buffer": 0, "byteOffset": offset, "byteLength": 4 * len(flat)})
    acc = {"bufferView": len(views) - 1, "componentType": 5126, "count": len(values), "type": kind}
    if minmax:
        acc["min"] = [min(v[i] for v in values) for i in range(comps)] if comps > 1 else [min(values)]
        acc["max"] = [max(v[i] for v in values) for i in range(comps)] if comps > 1 else [max(values)]
    accessors.append(acc)
    return len(accessors) - 1

positions = add([[-0.5, -0.5, 0.0], [0.5, -0.5, 0.0], [0.0, 0.5, 0.0]], "VEC3", 3, True)
t_keys = add(times, "SCALAR", 1, True)
r_keys = add(rots, "VEC4", 4)
r_cubic = add(cubic, "VEC4", 4)
arm_keys = add(arm_translations, "VEC3", 3)
n_times = add(nudge_times, "SCALAR", 1, True)
n_keys = add(nudge, "VEC3", 3)

eye_rotation = quat_axis_angle([1, 0, 0], -0.3)
doc = {
    "asset": {"version": "2.0", "generator": "quatcam tests/data/gltf/make_gltf.py"},
    "scene": 0,
    "scenes": [{"nodes": [0, 1, 2, 3, 6]}],
    "nodes": [
        {"name": "linear_node", "mesh": 0, "translation": [-2.0, 0.0, 0.0]},
        {"name": "step_node", "mesh": 0, "translation": [0.0, 0.0, 0.0]},
        {"name": "cubic_node", "mesh": 0, "translation": [2.0, 0.0, 0.0]},
        {"name": "arm", "children": [4, 5], "translation": [0.0, -2.0, 0.0]},
        {"name": "hand", "mesh": 0, "translation": [0.0, 0.0, 0.5], "scale": [2.0, 2.0, 2.0]},
        {"name": "eye", "camera": 0, "translation": [0.5, 1.0, 6.0], "rotation": eye_rotation},
        {"name": "side_cam_node", "camera": 1, "translation": [8.0, 0.0, 0.0],
         "rotation": quat_axis_angle([0, 1, 0], math.pi / 2)},
    ],
    "meshes": [{"name": "triangle", "primitives": [{"attributes": {"POSITION": positions}}]}],
    "cameras": [
        {"name": "main_cam", "type": "perspective",
         "perspective": {"yfov": 0.6, "aspectRatio": 1.5, "znear": 0.05, "zfar": 50.0}},
        {"name": "side_cam", "type": "perspective", "perspective": {"yfov": 0.9, "znear": 0.2}},
    ],
    "animations": [
        {"name": "spin",
         "samplers": [
             {"input": t_keys, "output": r_keys, "interpolation": "LINEAR"},
             {"input": t_keys, "output": r_keys, "interpolation": "STEP"},
             {"input": t_keys, "output": r_cubic, "interpolation": "CUBICSPLINE"},
             {"input": t_keys, "output": arm_keys, "interpolation": "LINEAR"}],
         "channels": [
             {"sampler": 0, "target": {"node": 0, "path": "rotation"}},
             {"sampler": 1, "target": {"node": 1, "path": "rotation"}},
             {"sampler": 2, "target": {"node": 2, "path": "rotation"}},
             {"sampler": 3, "target": {"node": 3, "path": "translation"}}]},
        {"name": "nudge",
         "samplers": [{"input": n_times, "output": n_keys, "interpolation": "LINEAR"}],
         "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}]},
    ],
    "buffers": [{"byteLength": len(blob),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
    "bufferViews": views,
    "accessors": accessors,
}
here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "animated_rotations.gltf"), "w") as f:
    json.dump(doc, f, indent=1)
    f.write("\n")
