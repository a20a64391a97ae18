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

std::string shader_with_defines(std::string_view name, std::string_view defines) {
  const std::string_view source = find_shader(name).source;
  const std::size_t end_of_version = source.find('\n');
  if (!source.starts_with("#version") || end_of_version == std::string_view::npos) {
    throw PreconditionError("shader_with_defines", "shaders/" + std::string(name) + " must begin with a #version line");
  }
  std::string out(source.substr(0, end_of_version + 1));
  out += defines;
  out += "#line 2\n";
  out += source.substr(end_of_version + 1);
  return out;
}

}  // namespace quatcam::render
