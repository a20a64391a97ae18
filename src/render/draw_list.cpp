#include "render/draw_list.h"

#include <cmath>

namespace quatcam::render {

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

}  // namespace quatcam::render
