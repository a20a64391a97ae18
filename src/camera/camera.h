#pragma once
// Camera models in OpenCV pixels: pinhole intrinsics and orthographic cameras, their OpenGL
// clip matrices and the projection of world points to pixels (CONVENTIONS.md "Frames and
// cameras"). Plain math on Eigen: no GL, no file formats.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace quatcam::camera {

/// Pinhole intrinsics in pixels, OpenCV convention: u right, v down, centre of the top-left
/// pixel at (0, 0); a point (X, Y, Z) of the OpenCV camera frame lands at
/// u = fx X / Z + cx, v = fy Y / Z + cy.
struct Intrinsics {
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
};

/// How a Camera maps its frame onto pixels.
enum class Projection { perspective, orthographic };

/// A camera. world_from_camera turns the OpenGL camera frame (looks along -Z, +Y up, +X right)
/// into world coordinates; it is a rigid motion (no scale).
///
/// Pixel mapping, both in OpenCV pixels (u right, v down, centre of the top-left pixel at
/// (0, 0)) for a point (X, Y, Z) of the OpenCV camera frame (X right, Y down, Z forward =
/// -Z of the GL frame), in an image width x height:
///  - perspective:  u = fx X / Z + cx,  v = fy Y / Z + cy   (the Intrinsics)
///  - orthographic: u = s X + cx,       v = s Y + cy,  with s = height / ortho_height_m pixels
///    per metre (square pixels; fx and fy are not used, cx and cy are). The image shows exactly
///    ortho_height_m metres vertically and width / s horizontally, whatever the resolution,
///    so a higher-resolution render of the same framing needs no change here.
/// Depth: geometry with near_m <= Z <= far_m is drawn, in both projections (orthographic
/// near_m may be 0 or negative, then geometry behind the camera position is drawn too).
struct Camera {
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  Intrinsics intrinsics;
  double near_m = 0.1;
  double far_m = 100.0;
  Projection projection = Projection::perspective;
  double ortho_height_m = 2.0;  ///< orthographic only: visible world height in metres, > 0
};

/// Intrinsics of a vertical field of view, as CONVENTIONS.md defines them:
/// fy = (height/2) / tan(fov_y/2), fx = fy, cx = (width-1)/2, cy = (height-1)/2.
Intrinsics intrinsics_from_fov_y(double fov_y_rad, int width, int height);

/// OpenGL clip-from-camera matrix for `intrinsics` at width x height so that a camera-frame
/// point lands on exactly the OpenCV pixel (u, v) the intrinsics predict (rows of the image
/// counted from the top). Depth maps [near, far] to NDC [-1, 1].
Eigen::Matrix4d clip_from_camera(const Intrinsics& intrinsics, int width, int height,
                                 double near_m, double far_m);

/// OpenGL clip-from-camera matrix for `camera` at width x height: the perspective matrix above
/// for Projection::perspective; for Projection::orthographic the affine matrix with
/// u = s X + cx, v = s Y + cy, s = height / ortho_height_m (see Camera), depth [near, far] to
/// NDC [-1, 1]. Throws PreconditionError for an orthographic camera with ortho_height_m <= 0
/// or far_m <= near_m.
Eigen::Matrix4d clip_from_camera(const Camera& camera, int width, int height);

/// Where a world point lands in an image width x height seen by `camera`: the OpenCV pixel
/// (u, v) (see Camera; rows from the top, centre of the top-left pixel at (0, 0)) and the
/// point's camera depth Z in metres (OpenCV frame, forward positive). The result may lie
/// outside the image. Perspective with Z <= 0 gives non-finite or mirrored u, v: check depth.
struct PixelProjection {
  Eigen::Vector2d uv{0.0, 0.0};
  double depth_m = 0.0;
};
PixelProjection project_to_pixel(const Camera& camera, int width, int height,
                                 const Eigen::Vector3d& point_world);

}  // namespace quatcam::camera
