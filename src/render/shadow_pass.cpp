#include "render/detail/shadow_pass.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "base/error.h"

namespace quatcam::render::detail {

namespace {

// Slope-scaled depth bias of the depth pass (glPolygonOffset's factor, in units of a texel's
// depth slope) and its constant part; mesh.frag adds the normal offset (kShadowNormalOffset).
constexpr float kSlopeBias = 2.0f;
constexpr float kConstantBias = 4.0f;

}  // namespace

ShadowPass::~ShadowPass() { release(); }

void ShadowPass::release() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (texture_) glDeleteTextures(1, &texture_);
  fbo_ = 0;
  texture_ = 0;
  size_ = 0;
  layers_ = 0;
}

void ShadowPass::allocate(int size, int layers) {
  if (size == size_ && layers <= layers_) return;
  release();
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT32F, size, size, layers, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
               nullptr);
  // Hardware PCF: bilinear weights of four depth comparisons per tap.
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  // Outside the map: depth 1, the far end, so nothing there is shadowed.
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glTexParameterfv(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BORDER_COLOR, border);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  glGenFramebuffers(1, &fbo_);
  size_ = size;
  layers_ = layers;
}

bool ShadowPass::render(const DrawList& list, const std::vector<ShadowCaster>& casters,
                        const Eigen::Matrix4d& clip_from_camera) {
  layer_of_light_.assign(list.lights.size(), -1);
  cascades_of_light_.assign(list.lights.size(), 1);
  camera_forward_ = -list.camera.world_from_camera.linear().col(2);
  views_.clear();
  if (!list.shadows.enabled || casters.empty()) return false;
  Sphere bounds;
  for (const ShadowCaster& c : casters) bounds = merge(bounds, c.bounds);
  for (std::size_t i = 0; i < list.lights.size() && static_cast<int>(views_.size()) < kMaxShadowedLights; ++i) {
    const Light& light = list.lights[i];
    if (!light.casts_shadow) continue;
    if (light.type == Light::Type::directional) {
      const Eigen::Isometry3d& eye = list.camera.world_from_camera;
      const int wanted = list.shadows.cascades > 0 ? list.shadows.cascades : auto_cascades(bounds, eye, clip_from_camera);
      const int count = std::min(wanted, kMaxShadowedLights - static_cast<int>(views_.size()));
      if (count > 1) {
        const std::vector<ShadowView> cascades = cascade_views(light, bounds, eye, clip_from_camera, list.shadows.map_size, count);
        if (!cascades.empty()) {
          layer_of_light_[i] = static_cast<int>(views_.size());
          cascades_of_light_[i] = static_cast<int>(cascades.size());
          views_.insert(views_.end(), cascades.begin(), cascades.end());
          continue;
        }
      }
    }
    const std::optional<ShadowView> view = shadow_view(light, bounds, list.shadows.map_size);
    if (!view) continue;
    layer_of_light_[i] = static_cast<int>(views_.size());
    views_.push_back(*view);
  }
  if (views_.empty()) return false;

  const int size = list.shadows.map_size;
  allocate(size, static_cast<int>(views_.size()));
  if (!program_) program_.emplace("shadow.vert", "shadow.frag");
  Program& program = *program_;
  glUseProgram(program.id());
  glUniform1i(program.uniform("u_base_color"), 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  glViewport(0, 0, size, size);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);  // both faces cast: models may be open or single-sided
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(kSlopeBias, kConstantBias);
  glActiveTexture(GL_TEXTURE0);
  for (std::size_t layer = 0; layer < views_.size(); ++layer) {
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, texture_, 0, static_cast<GLint>(layer));
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw Error(fmt::format("cannot set up the shadow-map framebuffer: status 0x{:04x}", status));
    }
    glClear(GL_DEPTH_BUFFER_BIT);
    for (const ShadowCaster& c : casters) {
      const Eigen::Matrix4f clip = (views_[layer].clip_from_world * c.world_from_object).cast<float>();
      glUniformMatrix4fv(program.uniform("u_clip_from_object"), 1, GL_FALSE, clip.data());
      const bool textured = c.mask && c.mask_texture != 0;
      glUniform1i(program.uniform("u_mask"), c.mask ? 1 : 0);
      if (c.mask) {
        glUniform1f(program.uniform("u_base_alpha"), c.base_alpha);
        glUniform1f(program.uniform("u_alpha_cutoff"), c.alpha_cutoff);
        glUniform1i(program.uniform("u_has_texture"), textured ? 1 : 0);
      }
      if (textured) {
        glBindTexture(GL_TEXTURE_2D, c.mask_texture);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, c.wrap_s);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, c.wrap_t);
        glUniform1i(program.uniform("u_uv_set"), c.uv_set);
        glUniformMatrix3fv(program.uniform("u_uv_transform"), 1, GL_FALSE, c.uv_transform.data());
      }
      glBindVertexArray(c.vao);
      glDrawElements(GL_TRIANGLES, c.index_count, GL_UNSIGNED_INT, nullptr);
    }
  }
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(0.0f, 0.0f);
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + kShadowTextureUnit));
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
  glActiveTexture(GL_TEXTURE0);
  return true;
}

void ShadowPass::set_uniforms(Program& program, std::size_t light_count) const {
  glUniform1i(program.uniform("u_shadow_map"), kShadowTextureUnit);
  for (std::size_t i = 0; i < light_count; ++i) {
    const int layer = i < layer_of_light_.size() ? layer_of_light_[i] : -1;
    glUniform1i(program.uniform(fmt::format("u_light_shadow[{}]", i)), layer);
    const int cascades = i < cascades_of_light_.size() ? cascades_of_light_[i] : 1;
    glUniform1i(program.uniform(fmt::format("u_light_cascades[{}]", i)), cascades);
  }
  const Eigen::Vector3f forward = camera_forward_.cast<float>();
  glUniform3fv(program.uniform("u_camera_forward"), 1, forward.data());
  // Clip to texture coordinates: (clip + w) / 2 for x, y and depth.
  Eigen::Matrix4d tex_from_clip = Eigen::Matrix4d::Identity() * 0.5;
  tex_from_clip.block<3, 1>(0, 3) = Eigen::Vector3d::Constant(0.5);
  tex_from_clip(3, 3) = 1.0;
  for (std::size_t k = 0; k < views_.size(); ++k) {
    const Eigen::Matrix4f m = (tex_from_clip * views_[k].clip_from_world).cast<float>();
    glUniformMatrix4fv(program.uniform(fmt::format("u_shadow_from_world[{}]", k)), 1, GL_FALSE, m.data());
    const float texel[2] = {static_cast<float>(views_[k].texel), views_[k].perspective ? 1.0f : 0.0f};
    glUniform2fv(program.uniform(fmt::format("u_shadow_texel[{}]", k)), 1, texel);
    glUniform1f(program.uniform(fmt::format("u_shadow_far[{}]", k)), static_cast<float>(views_[k].far_m));
  }
}

}  // namespace quatcam::render::detail
