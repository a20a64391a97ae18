#!/usr/bin/env python3
"""Writes sky.hdr: a small equirectangular Radiance (RGBE) environment for tests and docs.

A blue sky brightening towards the horizon, a bright sun disc (elevation 35 degrees, radius 4
degrees, towards +X+Z), and a grey-brown ground below the horizon; 128 x 64 pixels, linear RGB,
flat (not run-length encoded) scanlines. The map's layout is quatcam's (docs/lighting.md):
pixel (i, j) looks along theta = pi (j + 0.5) / H from +Y and phi = 2 pi (i + 0.5) / W, the
direction (sin theta cos phi, cos theta, sin theta sin phi).

    python3 assets/environments/make_sky_hdr.py assets/environments/sky.hdr
"""
import math
import sys

WIDTH, HEIGHT = 128, 64
SUN_ELEVATION = math.radians(35.0)
SUN_AZIMUTH = math.radians(45.0)
SUN_RADIUS = math.radians(4.0)
SUN_RADIANCE = (60.0, 55.0, 45.0)


def radiance(d):
    x, y, z = d
    sun = (math.cos(SUN_ELEVATION) * math.cos(SUN_AZIMUTH), math.sin(SUN_ELEVATION),
           math.cos(SUN_ELEVATION) * math.sin(SUN_AZIMUTH))
    if x * sun[0] + y * sun[1] + z * sun[2] >= math.cos(SUN_RADIUS):
        return SUN_RADIANCE
    if y < 0.0:
        return (0.12, 0.10, 0.08)
    t = y ** 0.5  # 0 at the horizon, 1 at the zenith
    horizon, zenith = (0.9, 0.95, 1.0), (0.15, 0.3, 0.7)
    return tuple(h + (z_ - h) * t for h, z_ in zip(horizon, zenith))


def rgbe(rgb):
    m = max(rgb)
    if m < 1e-32:
        return bytes(4)
    mantissa, exponent = math.frexp(m)
    scale = mantissa * 256.0 / m
    return bytes([int(c * scale) for c in rgb] + [exponent + 128])


def main(path):
    rows = []
    for j in range(HEIGHT):
        theta = math.pi * (j + 0.5) / HEIGHT
        row = bytearray()
        for i in range(WIDTH):
            phi = 2.0 * math.pi * (i + 0.5) / WIDTH
            d = (math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi))
            row += rgbe(radiance(d))
        rows.append(bytes(row))
    header = f"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y {HEIGHT} +X {WIDTH}\n".encode()
    with open(path, "wb") as f:
        f.write(header + b"".join(rows))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "sky.hdr")
