#pragma once
// Plain data that the renderer draws: meshes, materials, lights and a camera. It names no file
// format and includes neither GL nor assimp, so scene code builds it and any backend draws it.
//
// Colours here are LINEAR RGB (the scene converts sRGB input); the renderer lights in linear
// space and encodes sRGB on output.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace quatcam::render {

/// Largest accepted image side in pixels (scene files and the renderer check it).
inline constexpr int kMaxImageSide = 16384;
/// Lights one frame takes (the uniform arrays of shaders/mesh.frag).
inline constexpr int kMaxLights = 16;

/// Triangle mesh in its own (object) frame. Every per-vertex array has positions.size()
/// entries or is empty; indices hold three entries per triangle.
struct Mesh {
  std::string name;
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  ///< unit length; the renderer requires them
  std::vector<Eigen::Vector4f> colors;   ///< linear RGBA vertex colours, or empty
  std::vector<std::uint32_t> indices;
};

/// Surface appearance. base_color is linear RGB.
struct Material {
  Eigen::Vector3f base_color{0.8f, 0.8f, 0.8f};
  float roughness = 0.5f;  ///< 0 mirror-like highlight … 1 fully diffuse
  float metallic = 0.0f;   ///< 0 dielectric … 1 metal (tints the highlight, removes diffuse)
  bool unlit = false;      ///< shows base_color (times vertex colour) without lighting
};

/// One mesh placed in the world. The mesh is shared: renderers may cache GPU buffers per mesh.
struct DrawItem {
  std::shared_ptr<const Mesh> mesh;
  Eigen::Affine3d world_from_object = Eigen::Affine3d::Identity();  ///< may include scale
  Material material;
};

struct Light {
  enum class Type { directional, point, ambient };
  Type type = Type::directional;
  Eigen::Vector3d direction_world{0.0, -1.0, 0.0};  ///< directional: where the light travels
  Eigen::Vector3d position_world{0.0, 0.0, 0.0};    ///< point
  Eigen::Vector3f color{1.0f, 1.0f, 1.0f};          ///< linear RGB
  float intensity = 1.0f;  ///< directional, ambient: multiplier; point: W/sr-like, falls off 1/d²
};

/// Pinhole intrinsics in pixels, OpenCV convention: u right, v down, centre of the top-left
/// pixel at (0, 0); a point (X, Y, Z) of the OpenCV camera frame lands at
/// u = fx X / Z + cx, v = fy Y / Z + cy.
struct Intrinsics {
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
};

/// A camera. world_from_camera turns the OpenGL camera frame (looks along -Z, +Y up, +X right)
/// into world coordinates; it is a rigid motion (no scale).
struct Camera {
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  Intrinsics intrinsics;
  double near_m = 0.1;
  double far_m = 100.0;
};

/// Everything one frame needs.
struct DrawList {
  std::vector<DrawItem> items;
  std::vector<Light> lights;
  Camera camera;
  Eigen::Vector3f background{0.0f, 0.0f, 0.0f};  ///< linear RGB
  bool transparent_background = false;            ///< RGBA output with alpha 0 where empty
};

/// Size and anti-aliasing of the image to draw.
struct RenderSize {
  int width = 640;
  int height = 480;
  int samples = 4;  ///< multisample count; 1 disables multisampling
};

/// Intrinsics of a vertical field of view, as CONVENTIONS.md defines them:
/// fy = (height/2) / tan(fov_y/2), fx = fy, cx = (width-1)/2, cy = (height-1)/2.
Intrinsics intrinsics_from_fov_y(double fov_y_rad, int width, int height);

/// OpenGL clip-from-camera matrix for `intrinsics` at width x height so that a camera-frame
/// point lands on exactly the OpenCV pixel (u, v) the intrinsics predict (rows of the image
/// counted from the top). Depth maps [near, far] to NDC [-1, 1].
Eigen::Matrix4d clip_from_camera(const Intrinsics& intrinsics, int width, int height,
                                 double near_m, double far_m);

}  // namespace quatcam::render
