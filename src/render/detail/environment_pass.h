#pragma once
// Renderer internals (no other module includes this): the environment's prefiltered specular
// radiance (Environment::specular) as one texture whose mipmap levels are the chain's levels,
// bound to texture unit kEnvironmentUnit for mesh.frag, and the environment drawn behind the
// scene (Environment::background) by a full-screen pass at the far plane
// (shaders/environment_background.vert, .frag). Needs a current Context.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "render/detail/gl.h"
#include "render/draw_list.h"
#include "render/program.h"

namespace quatcam::render::detail {

/// The texture unit of the specular chain (mesh.frag's units 0–4 are the material's).
inline constexpr int kEnvironmentUnit = 5;

/// The rotation that turns world directions into the environment's frame (the environment is
/// the world's turned by rotation_rad about +Y).
Eigen::Matrix3f env_from_world(const Environment& environment);

class EnvironmentPass {
 public:
  EnvironmentPass() = default;
  EnvironmentPass(const EnvironmentPass&) = delete;
  EnvironmentPass& operator=(const EnvironmentPass&) = delete;
  ~EnvironmentPass();

  /// Uploads `environment.specular` when it is not on the GPU yet (RGB32F, level k of the
  /// texture = level k of the chain, wrapping in u, clamped in v, trilinear) and binds it to
  /// kEnvironmentUnit. Returns the number of levels, 0 (and binds nothing) without a chain.
  int bind_specular(const Environment& environment);

  /// Draws the environment at the far plane where nothing has been drawn (depth test LEQUAL
  /// against the cleared 1.0, no depth write): each pixel the radiance along its view ray
  /// (through the inverse of `clip_from_camera`, so perspective and orthographic cameras alike),
  /// turned into the environment's frame, at level background_blur × (levels − 1). Leaves the
  /// blend, depth and program state as drawing the opaque items left it. Does nothing without
  /// a chain.
  void draw_background(const Environment& environment, const Eigen::Matrix4d& clip_from_camera,
                       const Eigen::Matrix4d& camera_from_world);

 private:
  void release();

  std::weak_ptr<const std::vector<image::RadianceMap>> source_;
  GLuint texture_ = 0;
  int levels_ = 0;
  std::optional<Program> program_;
  GLuint empty_vao_ = 0;
};

}  // namespace quatcam::render::detail
