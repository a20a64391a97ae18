#include "render/detail/environment_pass.h"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include "base/error.h"

namespace quatcam::render::detail {

Eigen::Matrix3f env_from_world(const Environment& environment) {
  return Eigen::AngleAxisf(-environment.rotation_rad, Eigen::Vector3f::UnitY()).toRotationMatrix();
}

EnvironmentPass::~EnvironmentPass() {
  release();
  if (empty_vao_) glDeleteVertexArrays(1, &empty_vao_);
}

void EnvironmentPass::release() {
  if (texture_) glDeleteTextures(1, &texture_);
  texture_ = 0;
  levels_ = 0;
  source_.reset();
}

int EnvironmentPass::bind_specular(const Environment& environment) {
  const std::shared_ptr<const std::vector<image::RadianceMap>>& chain = environment.specular;
  if (!chain || chain->empty()) return 0;
  if (!texture_ || source_.lock() != chain) {
    release();
    const std::vector<image::RadianceMap>& levels = *chain;
    for (std::size_t k = 0; k < levels.size(); ++k) {
      const image::RadianceMap& m = levels[k];
      if (m.width != std::max(1, levels[0].width >> k) || m.height != std::max(1, levels[0].height >> k) ||
          m.rgb.size() != 3 * static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height)) {
        throw PreconditionError("Renderer::render", fmt::format("environment level {} of {}x{} pixels ({} floats) is not "
                                                                "the mipmap level of a {}x{} map",
                                                                k, m.width, m.height, m.rgb.size(), levels[0].width,
                                                                levels[0].height));
      }
    }
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Rows top first, as RadianceMap holds them: t = 0 is the zenith. 32-bit floats: a real
    // sun's radiance overflows half floats.
    for (std::size_t k = 0; k < levels.size(); ++k) {
      glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(k), GL_RGB32F, levels[k].width, levels[k].height, 0, GL_RGB,
                   GL_FLOAT, levels[k].rgb.data());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(levels.size() - 1));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    source_ = chain;
    levels_ = static_cast<int>(levels.size());
  }
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + kEnvironmentUnit));
  glBindTexture(GL_TEXTURE_2D, texture_);
  glActiveTexture(GL_TEXTURE0);
  return levels_;
}

void EnvironmentPass::draw_background(const Environment& environment, const Eigen::Matrix4d& clip_from_camera,
                                      const Eigen::Matrix4d& camera_from_world) {
  const int levels = bind_specular(environment);
  if (levels == 0) return;
  if (!program_) {
    program_.emplace("environment_background.vert", "environment_background.frag");
    glGenVertexArrays(1, &empty_vao_);
  }
  const Eigen::Matrix4f camera_from_clip = clip_from_camera.inverse().cast<float>();
  const Eigen::Matrix3f env_from_camera =
      env_from_world(environment) * camera_from_world.topLeftCorner<3, 3>().transpose().cast<float>();
  glUseProgram(program_->id());
  glUniform1i(program_->uniform("u_environment"), kEnvironmentUnit);
  glUniformMatrix4fv(program_->uniform("u_camera_from_clip"), 1, GL_FALSE, camera_from_clip.data());
  glUniformMatrix3fv(program_->uniform("u_env_from_camera"), 1, GL_FALSE, env_from_camera.data());
  glUniform1f(program_->uniform("u_lod"), environment.background_blur * static_cast<float>(levels - 1));
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

}  // namespace quatcam::render::detail
