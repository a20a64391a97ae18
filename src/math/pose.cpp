#include "math/pose.h"

#include "math/rotation.h"

#include <algorithm>

namespace quatcam::math {

Eigen::Isometry3d Pose::isometry() const {
  require_unit(rotation, "Pose::isometry", "rotation");
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.linear() = to_rotation_matrix(rotation);
  iso.translation() = translation;
  return iso;
}

Eigen::Matrix4d Pose::matrix() const { return isometry().matrix(); }

Pose Pose::inverse() const {
  require_unit(rotation, "Pose::inverse", "rotation");
  const Eigen::Quaterniond inverse_rotation = conjugate(rotation);
  return Pose{inverse_rotation, -rotate(inverse_rotation, translation)};
}

Eigen::Vector3d Pose::operator*(const Eigen::Vector3d& p) const {
  require_unit(rotation, "Pose::operator*", "rotation");
  return rotate(rotation, p) + translation;
}

Pose operator*(const Pose& a_from_b, const Pose& b_from_c) {
  require_unit(a_from_b.rotation, "operator*(Pose, Pose)", "a_from_b.rotation");
  require_unit(b_from_c.rotation, "operator*(Pose, Pose)", "b_from_c.rotation");
  return Pose{multiply(a_from_b.rotation, b_from_c.rotation), a_from_b * b_from_c.translation};
}

PoseRates truncated_rates(PoseRates r) {
  if (r.linear_order < 2) r.acceleration.setZero();
  if (r.linear_order < 1) r.velocity.setZero();
  if (r.angular_order < 2) r.angular_acceleration_world.setZero();
  if (r.angular_order < 1) r.angular_velocity_world.setZero();
  return r;
}

PoseRates composed_rates(const Pose& world_from_parent, const PoseRates& parent, const Pose& parent_from_local,
                         const PoseRates& local) {
  require_unit(world_from_parent.rotation, "composed_rates", "world_from_parent.rotation");
  const PoseRates& p = parent;
  const PoseRates& l = local;
  const Eigen::Matrix3d rotation = to_rotation_matrix(world_from_parent.rotation);
  const Eigen::Vector3d r = rotation * parent_from_local.translation;
  const Eigen::Vector3d v_l = rotation * l.velocity, w_l = rotation * l.angular_velocity_world;
  PoseRates out;
  out.angular_velocity_world = p.angular_velocity_world + w_l;
  out.angular_acceleration_world = p.angular_acceleration_world + p.angular_velocity_world.cross(w_l) +
                                   rotation * l.angular_acceleration_world;
  out.velocity = p.velocity + p.angular_velocity_world.cross(r) + v_l;
  out.acceleration = p.acceleration + p.angular_acceleration_world.cross(r) +
                     p.angular_velocity_world.cross(p.angular_velocity_world.cross(r)) +
                     2.0 * p.angular_velocity_world.cross(v_l) + rotation * l.acceleration;
  out.angular_order = std::min(p.angular_order, l.angular_order);
  out.linear_order = std::min({p.linear_order, p.angular_order, l.linear_order});
  return truncated_rates(out);
}

}  // namespace quatcam::math
