#pragma once
// The figure-level `diagrams:` of a scene file (README "Figure diagrams"): a few plain
// parameters per entry (an axis, an angle, two orientations, an Euler sequence) expanded, when
// the scene is read, into ordinary diagram objects and labels (diagram/shapes.h) whose geometry
// is computed by diagram/figure_geometry.h with the math module. Change θ and the whole figure follows.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace quatcam::scene::detail {

/// The keys an entry of `diagrams:` may be (one per entry).
inline constexpr const char* kDiagramElementKeys =
    "rodrigues, gimbal, interpolation, composition, axis_angle, quaternion_circle, camera_card";

/// When the document `root` has a top-level `diagrams:` sequence, removes it and appends the
/// objects (to `objects:`) and world labels (to `labels:`) it expands into. Generated object
/// names start with the element's key and its index ("rodrigues0.v"), so they do not clash with
/// names a user picks. Throws InputError at the offending value (file:line:column of `file_name`)
/// for an unknown element or key, a wrong type, a v along the axis, a zero axis and so on.
void expand_diagrams(YAML::Node& root, const std::string& file_name);

/// The scene of a parsed document `root` (a mapping) as if read from `file`: what
/// parse_scene does after YAML parsing, `diagrams:` expansion included. Figure files use it for
/// the inline scenes of their views, so errors keep their file:line:column.
Scene parse_scene_node(YAML::Node root, const std::filesystem::path& file);

}  // namespace quatcam::scene::detail
