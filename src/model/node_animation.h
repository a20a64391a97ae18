#pragma once
// Playing a model's animation: glTF's sampling rules (glTF 2.0 §3.11 and Appendix C) for every
// format, the node hierarchy composed at time t, and the transforms of parts and cameras.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "model/model.h"

namespace quatcam::scene {

/// The animation time a = speed t for scene time t_s. With loop, a wraps into [0, duration):
/// a - duration floor(a / duration); without, a is clamped to [0, duration]. A zero-length
/// animation gives 0. Throws PreconditionError when speed is not positive and finite.
double animation_time(const ModelAnimation& animation, double t_s, double speed, bool loop);

/// The value of a channel at time t_s (seconds of the animation). Before the first key the first
/// value holds, after the last the last value (glTF 2.0 §3.11). Between keys k and k+1 with
/// s = (t - t_k) / (t_{k+1} - t_k):
///  - step: v_k;
///  - linear: (1 - s) v_k + s v_{k+1}; rotations slerp(v_k, v_{k+1}, s) along the shorter arc;
///  - cubic_spline: p(s) = (2s³ - 3s² + 1) v_k + (s³ - 2s² + s) m_k + (-2s³ + 3s²) v_{k+1}
///    + (s³ - s²) m_{k+1}, with m_k = b_k (t_{k+1} - t_k) the out-tangent of key k and
///    m_{k+1} = a_{k+1} (t_{k+1} - t_k) the in-tangent of key k+1; a rotation is the 4-vector
///    result normalised (wxyz and xyzw alike, componentwise).
/// Throws PreconditionError for a channel without keys, times out of order, values and times
/// of different counts, a cubic channel without a tangent pair per key, or a cubic rotation
/// whose result has zero length.
Eigen::Vector3d sample(const KeyChannel<Eigen::Vector3d>& channel, double t_s);
Eigen::Quaterniond sample(const KeyChannel<Eigen::Quaterniond>& channel, double t_s);

/// model_from_node of every node of the model (Model::nodes order) at animation time a_s of
/// `animation` (nullptr: at rest). A keyed node's local transform is T R S from its channels,
/// rest values for the properties it does not key; others keep parent_from_node. A child
/// follows its parent: model_from_node = model_from_parent * parent_from_node.
std::vector<Eigen::Affine3d> model_from_nodes(const Model& model, const ModelAnimation* animation, double a_s);

/// model_from_mesh of every part (Model::parts order) from model_from_nodes' result:
/// model_from_node[part.node]. At rest it equals ModelPart::model_from_mesh.
std::vector<Eigen::Affine3d> part_transforms(const Model& model, const std::vector<Eigen::Affine3d>& model_from_node);

/// model_from_camera of camera `index` from model_from_nodes' result:
/// model_from_node[camera.node] * node_from_camera (may hold the nodes' scale).
/// Throws PreconditionError for an index out of range.
Eigen::Affine3d camera_transform(const Model& model, std::size_t index, const std::vector<Eigen::Affine3d>& model_from_node);

}  // namespace quatcam::scene
