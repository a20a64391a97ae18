#pragma once
// Renderer internals (no other module includes this): exposure and the tone curve of a frame
// (DrawList::exposure_ev, tone_mapping) as a pass over the whole frame (shaders/tone_map.frag),
// between drawing and the readback, so that the readback's sRGB table stays exact. Frames that
// ask for neither skip it and are read back as before. Needs a current Context.

#include <optional>

#include "render/detail/gl.h"
#include "render/draw_list.h"
#include "render/program.h"

namespace quatcam::render::detail {

/// Whether the draw list asks for a tone-mapping pass.
inline bool needs_tone_mapping(const DrawList& list) {
  return list.tone_mapping != ToneMapping::none || list.exposure_ev != 0.0f;
}

class ToneMapPass {
 public:
  ToneMapPass() = default;
  ToneMapPass(const ToneMapPass&) = delete;
  ToneMapPass& operator=(const ToneMapPass&) = delete;
  ~ToneMapPass();

  /// Resolves the frame of `source_fbo` (multisampled or not) into a texture, maps it into a
  /// framebuffer of its own and returns that framebuffer, to be read back. Throws quatcam::Error
  /// when a framebuffer cannot be made.
  GLuint apply(GLuint source_fbo, int width, int height, float exposure_ev, ToneMapping curve);

 private:
  void release();

  std::optional<Program> program_;
  int width_ = 0, height_ = 0;
  GLuint input_fbo_ = 0, input_texture_ = 0;
  GLuint output_fbo_ = 0, output_color_ = 0;
  GLuint empty_vao_ = 0;
};

}  // namespace quatcam::render::detail
