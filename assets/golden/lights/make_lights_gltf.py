#!/usr/bin/env python3
"""Writes model_lights.gltf, the glTF of the lights-from-model-files goldens and tests: a grey
floor (4 x 4 m, y = 0) and back wall (z = -1.5), a spot light (KHR_lights_punctual) 2 m above
the floor pointing straight down, and a point light with a range on a node that an animation
('slide') moves from x = -1 to x = +1 in one second. Run from this folder; the output is
committed. Deterministic: the same bytes every run."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pbr"))
from make_gltf_assets import Gltf  # noqa: E402

# -90 degrees about X (glTF quaternions are x, y, z, w): +Z turns to +Y, -Z to -Y.
DOWN = [-math.sqrt(0.5), 0.0, 0.0, math.sqrt(0.5)]


def model_lights():
    g = Gltf()
    grey = g.material({"name": "grey", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1.0],
                                                                "metallicFactor": 0.0, "roughnessFactor": 0.8}})
    g.quad("floor", (0.0, 0.0, 0.0), 4.0, grey)
    g.doc["nodes"][-1]["rotation"] = DOWN
    g.quad("wall", (0.0, 1.0, -1.5), 4.0, grey)
    g.doc["extensionsUsed"] = ["KHR_lights_punctual"]
    g.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "spot", "type": "spot", "color": [1.0, 0.85, 0.6], "intensity": 12.0,
         "spot": {"innerConeAngle": math.radians(20), "outerConeAngle": math.radians(30)}},
        {"name": "bulb", "type": "point", "color": [0.5, 0.7, 1.0], "intensity": 3.0, "range": 2.0},
    ]}}
    nodes = g.doc["nodes"]
    nodes.append({"name": "spot_node", "translation": [-0.6, 2.0, 0.2], "rotation": DOWN,
                  "extensions": {"KHR_lights_punctual": {"light": 0}}})
    nodes.append({"name": "bulb_node", "translation": [-1.0, 0.6, -1.2],
                  "extensions": {"KHR_lights_punctual": {"light": 1}}})
    g.doc["scenes"][0]["nodes"] += [len(nodes) - 2, len(nodes) - 1]
    times = g.accessor("f", [0.0, 1.0], "SCALAR", 5126, None)
    g.doc["accessors"][times]["min"] = [0.0]
    g.doc["accessors"][times]["max"] = [1.0]
    slide = g.accessor("3f", [(-1.0, 0.6, -1.2), (1.0, 0.6, -1.2)], "VEC3", 5126, None)
    for view in g.doc["bufferViews"]:
        if view.get("target") is None:
            del view["target"]
    g.doc["animations"] = [{"name": "slide", "samplers": [{"input": times, "output": slide, "interpolation": "LINEAR"}],
                            "channels": [{"sampler": 0, "target": {"node": len(nodes) - 1, "path": "translation"}}]}]
    g.write("model_lights.gltf")


if __name__ == "__main__":
    model_lights()
