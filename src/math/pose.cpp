#include "math/pose.h"

#include "math/rotation.h"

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

}  // namespace quatcam::math
