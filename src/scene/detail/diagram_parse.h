#pragma once
// Parsing of the diagram parts of a scene file (diagram/shapes.h): shape keys of objects,
// `label:`, `ghost:` and the top-level `labels:`; and what is computed once the whole scene is
// known (traces, ghost poses).

#include <optional>
#include <string>
#include <vector>

#include "diagram/shapes.h"
#include "document/yaml_reader.h"
#include "render/draw_list.h"

namespace quatcam::scene {
struct Scene;
struct ObjectSpec;
struct RenderSettings;
}  // namespace quatcam::scene

namespace quatcam::scene::detail {

/// The shape key an object gives (arrow, arc, torus, sphere, cylinder, cone, plane, grid, tube,
/// polyline, points, frustum, triad, trace), or nullopt. Throws InputError at the second one
/// when it gives two.
std::optional<std::string> diagram_key(const document::Map& object);

/// The diagram source given by `key` (its value is `value`); its mesh is built, except for a
/// trace (built by finish_diagrams). Frustum width and height default to render's.
/// Throws InputError with the location of the offending value.
diagram::DiagramSource parse_diagram(const document::Value& value, const std::string& key, const RenderSettings& render);

/// `label:` of an object: a string (the text), a mapping, or a sequence of those.
std::vector<diagram::LabelSpec> parse_object_labels(const document::Value& value);
/// Throws InputError at a label whose named anchor (start, middle, end) the object's shape does
/// not have: only arrows, arcs, tubes, cylinders and cones have them (`shape` null: a model or
/// primitive, which has only the origin).
void check_label_anchors(const std::vector<diagram::LabelSpec>& labels, const diagram::Shape* shape);
/// Top-level `labels:`: a sequence of mappings, each with `text` and `at: [x, y, z]` (world).
std::vector<diagram::LabelSpec> parse_world_labels(const document::Value& value);
/// Checks that every label of the scene (objects' and world labels, those of diagrams too) can
/// be drawn: its markup parses and the label font has each of its glyphs. Throws InputError at
/// the label's place with the markup's message, so a bad label fails when the scene is read,
/// before any output exists.
void check_label_texts(const Scene& scene);

/// `ghost:` {count, from, to} | {times: [...]} | {poses: [{position, orientation}, ...]},
/// with `opacity: [first, last]`.
diagram::Ghost parse_ghost(const document::Value& value);

/// Once every object is read and names are resolved: resolves trace names and builds trace
/// tubes, and computes ghost poses. Throws InputError at the trace or ghost.
void finish_diagrams(Scene& scene);

/// The labels of an object placed at world_from_object (its own `label:` and a triad's axis
/// labels), appended to `out`.
void append_object_labels(const ObjectSpec& object, const Eigen::Affine3d& world_from_object,
                          std::vector<render::Label>& out);
/// A world label as the renderer takes it.
render::Label to_render_label(const diagram::LabelSpec& label, const Eigen::Vector3d& anchor_world);

}  // namespace quatcam::scene::detail
