#pragma once
// The scene's ground-truth keys (docs/ground-truth.md): render's `outputs`, `depth_scale` and
// `ground_truth`, the objects' `id`, `class`, `ground_truth` and `instances`, and the
// instances and classes they give.

#include "document/yaml_reader.h"
#include "scene/scene.h"

namespace quatcam::scene::detail {

/// render's keys `outputs`, `depth_scale`, `ground_truth` of `map` into `out`.
void parse_ground_truth_render(const document::Map& map, GroundTruthSettings& out);

/// An object's keys `id`, `class`, `ground_truth`, `instances` of `map`.
ObjectGroundTruth parse_object_ground_truth(const document::Map& map, bool is_model);

/// Scene::instances and Scene::classes from the objects (models loaded). Throws InputError at an
/// `id:` that repeats an id given before or runs past 65535.
void assign_instances(Scene& scene);

/// Which instance each draw item of object `i` carries: for part p of a model (or 0 for a
/// primitive or shape), the index into Scene::instances, or none when the object is excluded.
std::optional<std::size_t> instance_of(const Scene& scene, std::size_t object, std::size_t part);

}  // namespace quatcam::scene::detail
