#!/usr/bin/env python3
"""Writes the small glTF files of the PBR goldens (alpha_modes.gltf, normal_map_plane.gltf,
missing_texture.gltf, points_and_lines.gltf, icosphere.gltf),
everything embedded as data URIs. Run from this folder; the output is committed, so the tests
need no Python. Deterministic: the same bytes every run."""
import base64
import json
import math
import struct
import zlib


def png(width, height, rgba_of):
    """An 8-bit RGBA PNG of rgba_of(x, y) -> (r, g, b, a), rows top first."""
    raw = b"".join(b"\0" + bytes(c for x in range(width) for c in rgba_of(x, y)) for y in range(height))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def data_uri(mime, data):
    return f"data:{mime};base64," + base64.b64encode(data).decode()


class Gltf:
    def __init__(self):
        self.doc = {"asset": {"version": "2.0", "generator": "quatcam assets/golden/pbr/make_gltf_assets.py"},
                    "scene": 0, "scenes": [{"nodes": []}], "nodes": [], "meshes": [], "materials": [],
                    "textures": [], "images": [], "samplers": [{"wrapS": 10497, "wrapT": 10497}],
                    "accessors": [], "bufferViews": [], "buffers": []}
        self.blob = bytearray()

    def accessor(self, fmt, values, kind, ctype, target, minmax=False):
        offset = len(self.blob)
        for v in values:
            self.blob += struct.pack("<" + fmt, *v) if isinstance(v, tuple) else struct.pack("<" + fmt, v)
        while len(self.blob) % 4:
            self.blob += b"\0"
        self.doc["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": len(self.blob) - offset, "target": target})
        acc = {"bufferView": len(self.doc["bufferViews"]) - 1, "componentType": ctype, "count": len(values), "type": kind}
        if minmax:
            acc["min"] = [min(v[i] for v in values) for i in range(3)]
            acc["max"] = [max(v[i] for v in values) for i in range(3)]
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def texture(self, png_bytes):
        self.doc["images"].append({"uri": data_uri("image/png", png_bytes)})
        self.doc["textures"].append({"source": len(self.doc["images"]) - 1, "sampler": 0})
        return len(self.doc["textures"]) - 1

    def quad(self, name, centre, size, material):
        """A square in the XY plane facing +Z, texture (0, 0) at its top-left corner."""
        cx, cy, cz = centre
        h = size / 2
        positions = [(cx - h, cy + h, cz), (cx + h, cy + h, cz), (cx + h, cy - h, cz), (cx - h, cy - h, cz)]
        uvs = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
        attributes = {"POSITION": self.accessor("3f", positions, "VEC3", 5126, 34962, True),
                      "NORMAL": self.accessor("3f", [(0.0, 0.0, 1.0)] * 4, "VEC3", 5126, 34962),
                      "TEXCOORD_0": self.accessor("2f", uvs, "VEC2", 5126, 34962)}
        indices = self.accessor("H", [0, 3, 2, 0, 2, 1], "SCALAR", 5123, 34963)
        self.doc["meshes"].append({"name": name, "primitives": [{"attributes": attributes, "indices": indices, "material": material}]})
        self.doc["nodes"].append({"name": name, "mesh": len(self.doc["meshes"]) - 1})
        self.doc["scenes"][0]["nodes"].append(len(self.doc["nodes"]) - 1)

    def material(self, spec):
        self.doc["materials"].append(spec)
        return len(self.doc["materials"]) - 1

    def write(self, path):
        self.doc["buffers"].append({"byteLength": len(self.blob), "uri": data_uri("application/octet-stream", bytes(self.blob))})
        for key in ("textures", "images"):
            if not self.doc[key]:
                del self.doc[key]
        with open(path, "w") as out:
            json.dump(self.doc, out, indent=1)
            out.write("\n")


def alpha_modes():
    """Three quads with one RGBA texture (a disc whose alpha falls from 1 at the centre to 0 at
    the rim, on a transparent corner) as OPAQUE, MASK (cutoff 0.5) and BLEND, in front of a
    striped backdrop."""
    g = Gltf()
    def disc(x, y):
        r = math.hypot(x + 0.5 - 32, y + 0.5 - 32) / 30
        a = max(0.0, min(1.0, 1.0 - r))
        return (230, 120, 30, round(255 * a))
    tex = g.texture(png(64, 64, disc))
    stripes = g.texture(png(64, 64, lambda x, y: (40, 90, 200, 255) if (x // 8) % 2 == 0 else (235, 235, 235, 255)))
    backdrop = g.material({"name": "backdrop", "pbrMetallicRoughness": {"baseColorTexture": {"index": stripes}, "metallicFactor": 0.0, "roughnessFactor": 0.9}})
    g.quad("backdrop", (0.0, 0.0, -0.5), 4.0, backdrop)
    for i, (mode, x) in enumerate((("OPAQUE", -1.2), ("MASK", 0.0), ("BLEND", 1.2))):
        spec = {"name": mode.lower(), "alphaMode": mode, "doubleSided": True,
                "pbrMetallicRoughness": {"baseColorTexture": {"index": tex}, "metallicFactor": 0.0, "roughnessFactor": 0.6}}
        if mode == "MASK":
            spec["alphaCutoff"] = 0.5
        g.quad(mode.lower(), (x, 0.0, 0.0), 1.0, g.material(spec))
    g.write("alpha_modes.gltf")


def normal_map_plane():
    """One grey quad with a normal map of 4 x 4 round bumps (tangent space, +Y up in the image),
    to be lit by a grazing light."""
    g = Gltf()
    def bumps(x, y):
        cell = 32
        u = ((x % cell) + 0.5) / cell * 2 - 1
        v = ((y % cell) + 0.5) / cell * 2 - 1
        r2 = u * u + v * v
        if r2 >= 0.64:
            n = (0.0, 0.0, 1.0)
        else:
            # a spherical cap of radius 0.8: normal (u, -v, sqrt(0.64 - r2)) normalised; image
            # rows run down while tangent-space +Y runs up, hence -v.
            z = math.sqrt(0.64 - r2)
            length = math.sqrt(r2 + z * z)
            n = (u / length, -v / length, z / length)
        return tuple(round(255 * (c * 0.5 + 0.5)) for c in n) + (255,)
    normal = g.texture(png(128, 128, bumps))
    plane = g.material({"name": "bumps", "normalTexture": {"index": normal, "scale": 1.0},
                        "pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.7, 0.7, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.5}})
    g.quad("plane", (0.0, 0.0, 0.0), 2.0, plane)
    g.write("normal_map_plane.gltf")


def missing_texture():
    """A unit cube whose one material ('Texture') takes its base
    colour from no_such_texture.png, a file that does not exist: the missing-texture golden."""
    g = Gltf()
    image = len(g.doc["images"])
    g.doc["images"].append({"uri": "no_such_texture.png"})
    g.doc["textures"].append({"source": image, "sampler": 0})
    material = g.material({"name": "Texture", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0.0}})
    positions, normals, uvs, indices = [], [], [], []
    for axis in range(3):
        for sign in (1.0, -1.0):
            n = [0.0, 0.0, 0.0]
            n[axis] = sign
            u_axis, v_axis = [a for a in range(3) if a != axis]
            base = len(positions)
            for (u, v) in ((-0.5, 0.5), (0.5, 0.5), (0.5, -0.5), (-0.5, -0.5)):
                p = [0.0, 0.0, 0.0]
                p[axis] = 0.5 * sign
                p[u_axis] = u * sign
                p[v_axis] = v
                positions.append(tuple(p))
                normals.append(tuple(n))
                uvs.append((u + 0.5, 0.5 - v))
            a, b, c = (positions[base + i] for i in (0, 3, 2))
            cross = [(b[(i + 1) % 3] - a[(i + 1) % 3]) * (c[(i + 2) % 3] - a[(i + 2) % 3])
                     - (b[(i + 2) % 3] - a[(i + 2) % 3]) * (c[(i + 1) % 3] - a[(i + 1) % 3]) for i in range(3)]
            if sum(x * y for x, y in zip(cross, n)) > 0:  # counter-clockwise seen from outside
                indices += [base, base + 3, base + 2, base, base + 2, base + 1]
            else:
                indices += [base, base + 2, base + 3, base, base + 1, base + 2]
    attributes = {"POSITION": g.accessor("3f", positions, "VEC3", 5126, 34962, True),
                  "NORMAL": g.accessor("3f", normals, "VEC3", 5126, 34962),
                  "TEXCOORD_0": g.accessor("2f", uvs, "VEC2", 5126, 34962)}
    ind = g.accessor("H", indices, "SCALAR", 5123, 34963)
    g.doc["meshes"].append({"name": "cube", "primitives": [{"attributes": attributes, "indices": ind, "material": material}]})
    g.doc["nodes"].append({"name": "cube", "mesh": 0})
    g.doc["scenes"][0]["nodes"].append(0)
    g.write("missing_texture.gltf")


def points_and_lines():
    """Points, lines and triangles in one file (issue 12): a helix as a LINE_STRIP and a circle
    as a LINE_LOOP, both with vertex colours, 240 POINTS on a sphere coloured by direction, and a
    grey square of triangles under them."""
    g = Gltf()
    grey = g.material({"name": "floor", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1.0], "metallicFactor": 0.0}})
    white = g.material({"name": "white", "pbrMetallicRoughness": {"baseColorFactor": [1.0, 1.0, 1.0, 1.0], "metallicFactor": 0.0}})

    def primitive(name, mode, positions, colors, material):
        attributes = {"POSITION": g.accessor("3f", positions, "VEC3", 5126, 34962, True)}
        if colors:
            attributes["COLOR_0"] = g.accessor("3f", colors, "VEC3", 5126, 34962)
        g.doc["meshes"].append({"name": name, "primitives": [{"attributes": attributes, "mode": mode, "material": material}]})
        g.doc["nodes"].append({"name": name, "mesh": len(g.doc["meshes"]) - 1})
        g.doc["scenes"][0]["nodes"].append(len(g.doc["nodes"]) - 1)

    n = 120
    helix = [(0.6 * math.cos(6 * math.pi * i / n) - 1.2, -0.8 + 1.6 * i / n, 0.6 * math.sin(6 * math.pi * i / n)) for i in range(n + 1)]
    primitive("helix", 3, helix, [(i / n, 0.2, 1.0 - i / n) for i in range(n + 1)], white)
    m = 48
    circle = [(1.2 + 0.7 * math.cos(2 * math.pi * i / m), 0.0, 0.7 * math.sin(2 * math.pi * i / m)) for i in range(m)]
    primitive("circle", 2, circle, [(1.0, 0.8, 0.1)] * m, white)
    k = 240
    golden = math.pi * (3 - math.sqrt(5))
    sphere = []
    for i in range(k):
        y = 1 - 2 * (i + 0.5) / k
        r = math.sqrt(1 - y * y)
        sphere.append((0.5 * r * math.cos(golden * i), 0.5 * y + 0.9, 0.5 * r * math.sin(golden * i)))
    primitive("sphere_points", 0, sphere, [(0.5 + (x) / 1.0, 0.5 + (y - 0.9) / 1.0, 0.5 + z / 1.0) for x, y, z in sphere], white)
    floor = [(-2.2, -1.0, -1.2), (2.2, -1.0, -1.2), (2.2, -1.0, 1.2), (-2.2, -1.0, 1.2)]
    attributes = {"POSITION": g.accessor("3f", floor, "VEC3", 5126, 34962, True),
                  "NORMAL": g.accessor("3f", [(0.0, 1.0, 0.0)] * 4, "VEC3", 5126, 34962)}
    indices = g.accessor("H", [0, 2, 1, 0, 3, 2], "SCALAR", 5123, 34963)
    g.doc["meshes"].append({"name": "floor", "primitives": [{"attributes": attributes, "indices": indices, "material": grey}]})
    g.doc["nodes"].append({"name": "floor", "mesh": len(g.doc["meshes"]) - 1})
    g.doc["scenes"][0]["nodes"].append(len(g.doc["nodes"]) - 1)
    g.write("points_and_lines.gltf")


def icosphere():
    """An icosahedron subdivided once (80 triangles, 42 vertices) of radius 0.5 with smooth
    normals: few enough facets for the shading-mode golden to show flat against smooth and
    every edge of its wireframe."""
    t = (1 + math.sqrt(5)) / 2
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
             (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
             (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5),
             (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    def unit(v):
        n = math.sqrt(sum(c * c for c in v))
        return tuple(c / n for c in v)
    verts = [unit(v) for v in verts]
    middle = {}
    def mid(a, b):
        key = (min(a, b), max(a, b))
        if key not in middle:
            verts.append(unit(tuple((verts[a][i] + verts[b][i]) / 2 for i in range(3))))
            middle[key] = len(verts) - 1
        return middle[key]
    sub = []
    for a, b, c in faces:
        ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
        sub += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
    g = Gltf()
    material = g.material({"name": "clay", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1.0], "metallicFactor": 0.0}})
    attributes = {"POSITION": g.accessor("3f", [tuple(0.5 * c for c in v) for v in verts], "VEC3", 5126, 34962, True),
                  "NORMAL": g.accessor("3f", verts, "VEC3", 5126, 34962)}
    indices = g.accessor("H", [i for f in sub for i in f], "SCALAR", 5123, 34963)
    g.doc["meshes"].append({"name": "icosphere", "primitives": [{"attributes": attributes, "indices": indices, "material": material}]})
    g.doc["nodes"].append({"name": "icosphere", "mesh": 0})
    g.doc["scenes"][0]["nodes"].append(0)
    g.write("icosphere.gltf")


if __name__ == "__main__":
    icosphere()
    alpha_modes()
    normal_map_plane()
    missing_texture()
    points_and_lines()
