#!/usr/bin/env python3
"""Writes scan.ply, the point-cloud golden's input: 4000 points of a hilly ground and a
column on it, sampled on a jittered grid as a scanner would, with colours by height; vertices
only (no faces), ASCII. Run from this folder; the output is committed. Deterministic."""
import math
import random

rng = random.Random(20261221)
points = []
for i in range(60):
    for j in range(60):
        x = -3.0 + 6.0 * (i + rng.random()) / 60
        z = -3.0 + 6.0 * (j + rng.random()) / 60
        y = 0.35 * math.sin(1.3 * x) * math.cos(0.9 * z)
        points.append((x, y, z))
for k in range(400):
    a = 2 * math.pi * rng.random()
    h = 1.8 * rng.random()
    points.append((0.3 * math.cos(a), h, 0.3 * math.sin(a)))
with open("scan.ply", "w") as out:
    out.write("ply\nformat ascii 1.0\ncomment quatcam assets/golden/fidelity/make_scan.py\n")
    out.write(f"element vertex {len(points)}\nproperty float x\nproperty float y\nproperty float z\n")
    out.write("property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n")
    for x, y, z in points:
        t = max(0.0, min(1.0, (y + 0.35) / 2.2))
        r, g, b = (int(40 + 215 * t), int(160 - 60 * t), int(220 - 180 * t))
        out.write(f"{x:.4f} {y:.4f} {z:.4f} {r} {g} {b}\n")
