#include "model/node_animation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "math/interpolation.h"
#include "math/quaternion.h"

namespace quatcam::scene {
namespace {

template <typename T>
void check(const KeyChannel<T>& channel) {
  if (channel.times_s.empty() || channel.values.size() != channel.times_s.size()) {
    throw PreconditionError("sample", fmt::format("{} times and {} values; expected as many, at least one",
                                                  channel.times_s.size(), channel.values.size()));
  }
  if (channel.interpolation == KeyInterpolation::cubic_spline &&
      (channel.in_tangents.size() != channel.times_s.size() || channel.out_tangents.size() != channel.times_s.size())) {
    throw PreconditionError("sample", "a cubic_spline channel needs an in and an out tangent per key");
  }
}

/// The segment [k, k+1] holding t and s in [0, 1]; nullopt-like k = npos when t is outside the
/// keys (then `at_end` tells which value holds).
struct Segment {
  std::size_t k = 0;
  double s = 0.0;
  bool inside = false;
};

template <typename T>
Segment segment_of(const KeyChannel<T>& channel, double t_s) {
  const std::vector<double>& times = channel.times_s;
  Segment seg;
  if (!(t_s > times.front())) return seg;  // first value (also for NaN: the first key holds)
  if (t_s >= times.back()) {
    seg.k = times.size() - 1;
    return seg;
  }
  const auto it = std::upper_bound(times.begin(), times.end(), t_s);
  seg.k = static_cast<std::size_t>(it - times.begin()) - 1;
  const double dt = times[seg.k + 1] - times[seg.k];
  if (!(dt > 0.0)) throw PreconditionError("sample", fmt::format("key times out of order at key {}", seg.k));
  seg.s = (t_s - times[seg.k]) / dt;
  seg.inside = true;
  return seg;
}

/// Hermite basis (glTF 2.0 Appendix C) at s.
struct Hermite {
  double h00, h10, h01, h11;
  explicit Hermite(double s) {
    const double s2 = s * s, s3 = s2 * s;
    h00 = 2 * s3 - 3 * s2 + 1;
    h10 = s3 - 2 * s2 + s;
    h01 = -2 * s3 + 3 * s2;
    h11 = s3 - s2;
  }
};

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

Eigen::Vector3d sample(const KeyChannel<Eigen::Vector3d>& channel, double t_s) {
  check(channel);
  const Segment seg = segment_of(channel, t_s);
  if (!seg.inside) return channel.values[seg.k];
  const std::size_t k = seg.k;
  switch (channel.interpolation) {
    case KeyInterpolation::step: return channel.values[k];
    case KeyInterpolation::linear: return (1.0 - seg.s) * channel.values[k] + seg.s * channel.values[k + 1];
    case KeyInterpolation::cubic_spline: {
      const double dt = channel.times_s[k + 1] - channel.times_s[k];
      const Hermite h(seg.s);
      return h.h00 * channel.values[k] + h.h10 * dt * channel.out_tangents[k] + h.h01 * channel.values[k + 1] +
             h.h11 * dt * channel.in_tangents[k + 1];
    }
  }
  throw PreconditionError("sample", "unknown interpolation");
}

Eigen::Quaterniond sample(const KeyChannel<Eigen::Quaterniond>& channel, double t_s) {
  check(channel);
  const Segment seg = segment_of(channel, t_s);
  if (!seg.inside) return channel.values[seg.k];
  const std::size_t k = seg.k;
  switch (channel.interpolation) {
    case KeyInterpolation::step: return channel.values[k];
    case KeyInterpolation::linear: return math::slerp(channel.values[k], channel.values[k + 1], seg.s);
    case KeyInterpolation::cubic_spline: {
      // Componentwise on the stored 4-vectors (Eigen's coeffs(), x y z w), then normalised: the
      // glTF rule; no hemisphere alignment (the tangents are relative to the values as stored).
      const double dt = channel.times_s[k + 1] - channel.times_s[k];
      const Hermite h(seg.s);
      const Eigen::Vector4d p = h.h00 * channel.values[k].coeffs() + h.h10 * dt * channel.out_tangents[k].coeffs() +
                                h.h01 * channel.values[k + 1].coeffs() + h.h11 * dt * channel.in_tangents[k + 1].coeffs();
      const double n = p.norm();
      if (!(n > 0.0) || !std::isfinite(n)) {
        throw PreconditionError("sample", fmt::format("cubic rotation of zero or non-finite length at t = {} s", t_s));
      }
      return Eigen::Quaterniond(p / n);  // Eigen's Vector4 constructor reads x, y, z, w
    }
  }
  throw PreconditionError("sample", "unknown interpolation");
}

std::vector<Eigen::Affine3d> model_from_nodes(const Model& model, const ModelAnimation* animation, double a_s) {
  const std::size_t n = model.nodes.size();
  std::vector<Eigen::Affine3d> local(n);
  for (std::size_t i = 0; i < n; ++i) local[i] = model.nodes[i].parent_from_node;
  if (animation) {
    for (const NodeChannel& channel : animation->channels) {
      if (channel.node >= n) throw PreconditionError("model_from_nodes", fmt::format("channel of node {} in a model of {} nodes", channel.node, n));
      const ModelNode& node = model.nodes[channel.node];
      local[channel.node] = trs(channel.translation ? sample(*channel.translation, a_s) : node.rest_translation,
                                channel.rotation ? sample(*channel.rotation, a_s) : node.rest_rotation,
                                channel.scale ? sample(*channel.scale, a_s) : node.rest_scale);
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

}  // namespace quatcam::scene
