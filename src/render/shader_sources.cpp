#include "render/shader_sources.h"

#include <string>

#include "base/error.h"

namespace quatcam::render {

const EmbeddedShader& find_shader(std::string_view name) {
  for (const EmbeddedShader& shader : embedded_shaders()) {
    if (name == shader.name) return shader;
  }
  throw PreconditionError("find_shader", "no embedded shader named '" + std::string(name) + "'");
}

}  // namespace quatcam::render
