#pragma once
// Playing a model's animation: its key channels sampled by glTF's rules for every format
// (anim::sample, anim/key_channel.h), the node hierarchy composed at time t, and the transforms
// of parts and cameras.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "model/model.h"

namespace quatcam::model {

/// The animation time a = speed t for scene time t_s. With loop, a wraps into [0, duration):
/// a - duration floor(a / duration); without, a is clamped to [0, duration]. A zero-length
/// animation gives 0. Throws PreconditionError when speed is not positive and finite.
double animation_time(const ModelAnimation& animation, double t_s, double speed, bool loop);

/// model_from_node of every node of the model (Model::nodes order) at animation time a_s of
/// `animation` (nullptr: at rest). A keyed node's local transform is T R S from its channels
/// (anim::sample at a_s), rest values for the properties it does not key; others keep
/// parent_from_node. A child follows its parent: model_from_node = model_from_parent *
/// parent_from_node.
std::vector<Eigen::Affine3d> model_from_nodes(const Model& model, const ModelAnimation* animation, double a_s);

/// model_from_mesh of every part (Model::parts order) from model_from_nodes' result:
/// model_from_node[part.node]. At rest it equals ModelPart::model_from_mesh.
std::vector<Eigen::Affine3d> part_transforms(const Model& model, const std::vector<Eigen::Affine3d>& model_from_node);

/// model_from_camera of camera `index` from model_from_nodes' result:
/// model_from_node[camera.node] * node_from_camera (may hold the nodes' scale).
/// Throws PreconditionError for an index out of range.
Eigen::Affine3d camera_transform(const Model& model, std::size_t index, const std::vector<Eigen::Affine3d>& model_from_node);

}  // namespace quatcam::model
