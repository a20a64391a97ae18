#pragma once
// Renderer internals (no other module includes this): shadow maps (docs/lighting.md "Shadows").
// One depth-only pass per shadowed light (shaders/shadow.vert, shadow.frag) into a layer of one
// GL_TEXTURE_2D_ARRAY of 32-bit float depth with compare mode, which mesh.frag samples through
// a sampler2DArrayShadow on texture unit kShadowTextureUnit with a 4-lookup PCF kernel (3x3 texels). Needs a
// current Context.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "render/detail/gl.h"
#include "render/draw_list.h"
#include "render/program.h"
#include "render/shadow_view.h"

namespace quatcam::render::detail {

/// The texture unit of the shadow maps (mesh.frag's u_shadow_map; units 0-4 are the
/// material's, 5 the environment's).
inline constexpr int kShadowTextureUnit = 6;

/// An opaque triangle item as the shadow pass draws it.
struct ShadowCaster {
  GLuint vao = 0;  ///< the mesh's vertex array with its element buffer
  GLsizei index_count = 0;
  Eigen::Matrix4d world_from_object = Eigen::Matrix4d::Identity();
  Sphere bounds;  ///< world frame
  /// Alpha mask (glTF MASK): fragments with base alpha (factor x vertex colour x texture) below
  /// the cutoff cast no shadow. mask_texture is the base colour texture (0 when none).
  bool mask = false;
  float base_alpha = 1.0f;
  float alpha_cutoff = 0.5f;
  GLuint mask_texture = 0;
  GLint wrap_s = 0, wrap_t = 0;  ///< GL wrap modes of mask_texture
  int uv_set = 0;
  Eigen::Matrix3f uv_transform = Eigen::Matrix3f::Identity();
};

class ShadowPass {
 public:
  ShadowPass() = default;
  ShadowPass(const ShadowPass&) = delete;
  ShadowPass& operator=(const ShadowPass&) = delete;
  ~ShadowPass();

  /// Draws the maps of the list's shadowed lights (DrawList::shadows, Light::casts_shadow, the
  /// first kMaxShadowedLights directional and spot lights) and binds them to
  /// kShadowTextureUnit. Leaves the framebuffer and viewport to the caller to restore. Returns
  /// whether any light is shadowed. Throws quatcam::Error when the framebuffer cannot be made.
  /// `clip_from_camera`: the frame's projection, for cascades (Shadows::cascades).
  bool render(const DrawList& list, const std::vector<ShadowCaster>& casters, const Eigen::Matrix4d& clip_from_camera);

  /// Sets mesh.frag's shadow uniforms for the lights of the last render: u_light_shadow[i]
  /// (the first layer, or -1), u_light_cascades[i], u_shadow_from_world, u_shadow_texel,
  /// u_shadow_far, u_camera_forward, u_shadow_map.
  void set_uniforms(Program& program, std::size_t light_count) const;

 private:
  void allocate(int size, int layers);
  void release();

  std::optional<Program> program_;
  GLuint texture_ = 0;
  GLuint fbo_ = 0;
  int size_ = 0;
  int layers_ = 0;
  std::vector<int> layer_of_light_;       ///< per light of the last list: its first layer or -1
  std::vector<int> cascades_of_light_;    ///< per light of the last list: its layers (1 unless cascaded)
  Eigen::Vector3d camera_forward_ = -Eigen::Vector3d::UnitZ();  ///< of the last list's camera, world
  std::vector<ShadowView> views_;         ///< per layer
};

}  // namespace quatcam::render::detail
