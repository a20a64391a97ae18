#include "camera/camera.h"

#include <fmt/format.h>

#include <cmath>

#include "base/error.h"

namespace quatcam::camera {

Intrinsics intrinsics_from_fov_y(double fov_y_rad, int width, int height) {
  const double fy = 0.5 * height / std::tan(0.5 * fov_y_rad);
  return Intrinsics{fy, fy, 0.5 * (width - 1), 0.5 * (height - 1)};
}

Eigen::Matrix4d clip_from_camera(const Intrinsics& k, int width, int height, double near_m,
                                 double far_m) {
  // OpenCV pixel u (centre of pixel 0 at u = 0) is GL window x = u + 0.5. With z = -Z_gl > 0:
  //   x_ndc = 2 (fx X/z + cx + 0.5) / W - 1,  so x_clip = (2 fx / W) X - (2 (cx + 0.5) / W - 1) Z_gl.
  // Image rows are read back top first, so v = H - 0.5 - y_window and Y_cv = -Y_gl:
  //   y_ndc = 1 - 2 (v + 0.5) / H,            so y_clip = (2 fy / H) Y + (2 (cy + 0.5) / H - 1) Z_gl.
  const double w = width;
  const double h = height;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 2.0 * k.fx / w;
  m(0, 2) = 1.0 - 2.0 * (k.cx + 0.5) / w;
  m(1, 1) = 2.0 * k.fy / h;
  m(1, 2) = 2.0 * (k.cy + 0.5) / h - 1.0;
  m(2, 2) = -(far_m + near_m) / (far_m - near_m);
  m(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Matrix4d clip_from_camera(const Camera& camera, int width, int height) {
  if (camera.projection == Projection::perspective) {
    return clip_from_camera(camera.intrinsics, width, height, camera.near_m, camera.far_m);
  }
  if (!(camera.ortho_height_m > 0.0) || !(camera.far_m > camera.near_m)) {
    throw PreconditionError("clip_from_camera",
                            fmt::format("orthographic camera needs ortho_height_m > 0 and far_m > "
                                        "near_m; got ortho_height_m {}, near_m {}, far_m {}",
                                        camera.ortho_height_m, camera.near_m, camera.far_m));
  }
  // u = s X + cx with X = X_gl; v = s Y_cv + cy with Y_cv = -Y_gl (see the perspective case):
  //   x_ndc = 2 (u + 0.5) / W - 1  = (2 s / W) X_gl + 2 (cx + 0.5) / W - 1,
  //   y_ndc = 1 - 2 (v + 0.5) / H  = (2 s / H) Y_gl + 1 - 2 (cy + 0.5) / H,
  //   z_ndc = -2 / (f - n) Z_gl - (f + n) / (f - n)   (Z_gl = -n -> -1, Z_gl = -f -> 1).
  const Intrinsics& k = camera.intrinsics;
  const double w = width;
  const double h = height;
  const double s = h / camera.ortho_height_m;
  const double n = camera.near_m;
  const double f = camera.far_m;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 2.0 * s / w;
  m(0, 3) = 2.0 * (k.cx + 0.5) / w - 1.0;
  m(1, 1) = 2.0 * s / h;
  m(1, 3) = 1.0 - 2.0 * (k.cy + 0.5) / h;
  m(2, 2) = -2.0 / (f - n);
  m(2, 3) = -(f + n) / (f - n);
  m(3, 3) = 1.0;
  return m;
}

PixelProjection project_to_pixel(const Camera& camera, int width, int height,
                                 const Eigen::Vector3d& point_world) {
  (void)width;
  const Eigen::Vector3d gl = camera.world_from_camera.inverse() * point_world;
  const Eigen::Vector3d cv(gl.x(), -gl.y(), -gl.z());  // OpenCV frame: Y down, Z forward
  const Intrinsics& k = camera.intrinsics;
  PixelProjection out;
  out.depth_m = cv.z();
  if (camera.projection == Projection::orthographic) {
    const double s = height / camera.ortho_height_m;
    out.uv = Eigen::Vector2d(s * cv.x() + k.cx, s * cv.y() + k.cy);
  } else {
    out.uv = Eigen::Vector2d(k.fx * cv.x() / cv.z() + k.cx, k.fy * cv.y() / cv.z() + k.cy);
  }
  return out;
}

}  // namespace quatcam::camera
