#pragma once
// The GLSL files of shaders/, compiled into the binary at build time by cmake/embed_shaders.cmake
// so that an installed quatcam runs from any folder.

#include <span>
#include <string>
#include <string_view>

namespace quatcam::render {

struct EmbeddedShader {
  const char* name;    ///< file name in shaders/, e.g. "mesh.frag"; used in error messages
  const char* source;  ///< the file's text
};

/// Every shader of shaders/, sorted by name.
std::span<const EmbeddedShader> embedded_shaders();

/// The shader called `name`. Throws PreconditionError when there is none (a build defect).
const EmbeddedShader& find_shader(std::string_view name);

/// The source of shader `name` with `defines` (lines of `#define NAME VALUE`) after its
/// `#version` line and a `#line 2`, so that driver messages keep the file's own line numbers.
/// Throws PreconditionError when the shader does not begin with a #version line.
std::string shader_with_defines(std::string_view name, std::string_view defines);

}  // namespace quatcam::render
