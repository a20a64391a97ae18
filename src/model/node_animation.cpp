#include "model/node_animation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "anim/key_channel.h"

namespace quatcam::model {
namespace {

Eigen::Affine3d trs(const Eigen::Vector3d& t, const Eigen::Quaterniond& r, const Eigen::Vector3d& s) {
  Eigen::Affine3d out = Eigen::Affine3d::Identity();
  out.translation() = t;
  out.linear() = r.toRotationMatrix() * s.asDiagonal();
  return out;
}

}  // namespace

double animation_time(const ModelAnimation& animation, double t_s, double speed, bool loop) {
  if (!(speed > 0.0) || !std::isfinite(speed)) {
    throw PreconditionError("animation_time", fmt::format("speed must be positive and finite, got {}", speed));
  }
  const double d = animation.duration_s;
  if (!(d > 0.0)) return 0.0;
  const double a = speed * t_s;
  if (loop) {
    const double wrapped = a - d * std::floor(a / d);
    return wrapped >= d ? 0.0 : wrapped;  // rounding can land on d itself
  }
  return std::clamp(a, 0.0, d);
}

std::vector<Eigen::Affine3d> model_from_nodes(const Model& model, const ModelAnimation* animation, double a_s) {
  const std::size_t n = model.nodes.size();
  std::vector<Eigen::Affine3d> local(n);
  for (std::size_t i = 0; i < n; ++i) local[i] = model.nodes[i].parent_from_node;
  if (animation) {
    for (const NodeChannel& channel : animation->channels) {
      if (channel.node >= n) throw PreconditionError("model_from_nodes", fmt::format("channel of node {} in a model of {} nodes", channel.node, n));
      const ModelNode& node = model.nodes[channel.node];
      local[channel.node] = trs(channel.translation ? anim::sample(*channel.translation, a_s) : node.rest_translation,
                                channel.rotation ? anim::sample(*channel.rotation, a_s) : node.rest_rotation,
                                channel.scale ? anim::sample(*channel.scale, a_s) : node.rest_scale);
    }
  }
  std::vector<Eigen::Affine3d> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Parents come first (Model::nodes is depth-first).
    const auto& parent = model.nodes[i].parent;
    out[i] = parent ? out[*parent] * local[i] : local[i];
  }
  return out;
}

std::vector<Eigen::Affine3d> part_transforms(const Model& model, const std::vector<Eigen::Affine3d>& model_from_node) {
  std::vector<Eigen::Affine3d> out;
  out.reserve(model.parts.size());
  for (const ModelPart& part : model.parts) out.push_back(model_from_node.at(part.node));
  return out;
}

Eigen::Affine3d camera_transform(const Model& model, std::size_t index, const std::vector<Eigen::Affine3d>& model_from_node) {
  if (index >= model.cameras.size()) {
    throw PreconditionError("camera_transform", fmt::format("camera {} of a model with {} cameras", index, model.cameras.size()));
  }
  const ModelCamera& camera = model.cameras[index];
  return model_from_node.at(camera.node) * camera.node_from_camera;
}

}  // namespace quatcam::model
