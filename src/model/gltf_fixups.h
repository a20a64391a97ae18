#pragma once
// What quatcam reads from a glTF 2 file itself, because assimp 5.2.5 (Debian 12) loses it or
// gets it wrong:
//  - animation samplers: assimp drops the interpolation mode (STEP and CUBICSPLINE play as
//    LINEAR) and the CUBICSPLINE in/out tangents (assimp issue 4890);
//  - lights (KHR_lights_punctual): assimp names each light after its node and drops its range;
//  - cameras: assimp stores yfov * aspectRatio as the horizontal field of view (fixed upstream
//    by PR 4886), names the camera after its node, and copies the node's translation into
//    aiCamera::mPosition, so the camera sits at twice its translation (PR 5055).
// The animations and cameras of a glTF model are therefore built from the file's JSON (and its
// buffers), placed on the node hierarchy that assimp imported.

#include <filesystem>

#include "base/error.h"
#include "math/quaternion.h"
#include "model/model.h"

namespace quatcam::model {

/// Whether `file` is a glTF 2 file by its extension (.gltf or .glb, any case).
bool is_gltf_file(const std::filesystem::path& file);

/// Replaces model.animations, model.cameras and model.lights by those of the glTF file model.file, read from
/// its JSON (a .gltf, or the JSON chunk of a .glb) and buffers (data: URIs, files beside it, or
/// the .glb's BIN chunk), and records in model.corrections each field where assimp's import
/// (the model as passed in) differed. Matching glTF nodes to model.nodes: assimp keeps a glTF
/// scene's root nodes in order under a "ROOT" node (or makes a single root node the root) and
/// each node's children in order, so the two trees are walked side by side; each pair must
/// agree by name (assimp names an unnamed glTF node "nodes[i]"). Where the walk disagrees, a
/// node is matched by its unique name instead; a glTF node that neither finds is an InputError.
/// Accessors: float, or normalised (u)int8/(u)int16 for rotations; sparse accessors are an
/// InputError. Rotation keys are normalised when within kModelUnitTolerance of unit length.
/// Throws InputError(loc, ...) for malformed JSON or a glTF structure that breaks the spec.
void apply_gltf_fixups(Model& model, const SourceLoc& loc);

/// Tolerance on the norm of a rotation key in a model file: CONVENTIONS' input rule, the same
/// for every input (files store 32-bit floats, often rounded further by exporters); a key
/// farther off than 1e-3 is an InputError.
inline constexpr double kModelUnitTolerance = math::kInputUnitTolerance;

}  // namespace quatcam::model
