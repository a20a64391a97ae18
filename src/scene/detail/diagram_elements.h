#pragma once
// The figure-level `diagrams:` of a scene file (docs/scene-files.md "Figure diagrams"): a few plain
// parameters per entry (an axis, an angle, two orientations, an Euler sequence) expanded, when
// the scene is read, into ordinary diagram objects and labels (diagram/shapes.h), built directly
// (no YAML is written), whose geometry is computed by diagram/figure_geometry.h with the math module. Change θ and the whole figure follows.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace quatcam::scene::detail {

/// The keys an entry of `diagrams:` may be (one per entry).
inline constexpr const char* kDiagramElementKeys =
    "rodrigues, gimbal, interpolation, composition, axis_angle, quaternion_circle, camera_card";

/// The objects and world labels that a document's `diagrams:` expand into, element by element:
/// the scene parser appends them after the user's own `objects:` and `labels:`.
struct ExpandedDiagrams {
  std::vector<ObjectSpec> objects;  ///< diagram shapes without meshes yet (build_diagram_mesh)
  std::vector<diagram::LabelSpec> labels;    ///< world labels
};

/// When the document `root` has a top-level `diagrams:` sequence, removes it and returns the
/// objects and world labels it expands into, built as the parser builds the same `objects:`
/// entries. Generated object names start with the element's key and its index ("rodrigues0.v"),
/// so they do not clash with names a user picks. Throws InputError at the offending value
/// (file:line:column of `file_name`) for an unknown element or key, a wrong type, a v along the
/// axis, a zero axis and so on. Orientations normalised by the input rule are noted in
/// `normalisations` (when not nullptr).
ExpandedDiagrams expand_diagrams(YAML::Node& root, const std::string& file_name,
                                 math::NormalisationReport* normalisations = nullptr);

/// The objects and world labels of one camera_card element given by value (card_scene), named
/// camera_card0.…, as expand_diagrams makes them from the written element; labels are placed
/// for the camera `view` when given. Generated things name `file_name` without a line.
ExpandedDiagrams expand_camera_card(const CameraCardElement& element, const std::optional<math::Pose>& view,
                                    const std::string& file_name);

/// Builds the mesh of an object from expand_diagrams, as it joins the scene (so errors come in
/// the order of the objects). First refuses, with the scene parser's messages, a shape that the
/// element's values make degenerate (an arrow shorter than its head, an arc of no angle, two
/// tube points in one place, a frustum too wide, a triad too short for its heads); the values
/// are computed, not written, so the error names the file without a line (the object's loc).
void build_diagram_mesh(ObjectSpec& object);

/// The scene of a parsed document `root` (a mapping) as if read from `file`: what
/// parse_scene does after YAML parsing, `diagrams:` expansion included. Figure files use it for
/// the inline scenes of their views, so errors keep their file:line:column.
Scene parse_scene_node(YAML::Node root, const std::filesystem::path& file);

}  // namespace quatcam::scene::detail
