#include "render/detail/tone_map.h"

#include <fmt/format.h>

#include <cmath>

#include "base/error.h"

namespace quatcam::render::detail {
namespace {

void check_complete(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error(fmt::format("cannot set up the {} framebuffer: status 0x{:04x}", what, status));
  }
}

}  // namespace

ToneMapPass::~ToneMapPass() {
  release();
  if (empty_vao_) glDeleteVertexArrays(1, &empty_vao_);
}

void ToneMapPass::release() {
  if (input_fbo_) glDeleteFramebuffers(1, &input_fbo_);
  if (input_texture_) glDeleteTextures(1, &input_texture_);
  if (output_fbo_) glDeleteFramebuffers(1, &output_fbo_);
  if (output_color_) glDeleteRenderbuffers(1, &output_color_);
  input_fbo_ = input_texture_ = output_fbo_ = output_color_ = 0;
  width_ = height_ = 0;
}

GLuint ToneMapPass::apply(GLuint source_fbo, int width, int height, float exposure_ev, ToneMapping curve) {
  if (!program_) {
    program_.emplace("fullscreen.vert", "tone_map.frag");
    glGenVertexArrays(1, &empty_vao_);
  }
  if (width != width_ || height != height_) {
    release();
    width_ = width;
    height_ = height;
    glGenTextures(1, &input_texture_);
    glBindTexture(GL_TEXTURE_2D, input_texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, width, height, 0, GL_RGBA, GL_HALF_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &input_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, input_fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, input_texture_, 0);
    check_complete("tone-mapping input");
    glGenRenderbuffers(1, &output_color_);
    glBindRenderbuffer(GL_RENDERBUFFER, output_color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA16F, width, height);
    glGenFramebuffers(1, &output_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, output_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, output_color_);
    check_complete("tone-mapping output");
  }
  // Resolve (or copy) the frame into the input texture.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, source_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, input_fbo_);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);

  glBindFramebuffer(GL_FRAMEBUFFER, output_fbo_);
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glUseProgram(program_->id());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, input_texture_);
  glUniform1i(program_->uniform("u_frame"), 0);
  glUniform1f(program_->uniform("u_exposure_scale"), std::exp2(exposure_ev));
  glUniform1i(program_->uniform("u_curve"), curve == ToneMapping::aces ? 1 : curve == ToneMapping::khronos_pbr_neutral ? 2 : 0);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glEnable(GL_DEPTH_TEST);
  return output_fbo_;
}

}  // namespace quatcam::render::detail
