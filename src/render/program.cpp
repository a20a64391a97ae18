#include "render/program.h"

#include <string>
#include <vector>

#include "base/error.h"
#include "render/detail/gl.h"
#include "render/shader_sources.h"

namespace quatcam::render {
namespace {

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '\0'))
    text.pop_back();
  return text;
}

GLuint compile(GLenum stage, std::string_view name, std::string_view source) {
  const GLuint shader = glCreateShader(stage);
  if (shader == 0) throw Error("cannot create a GL shader object for " + std::string(name));
  const char* text = source.data();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint log_length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &log_length);
    std::string log(static_cast<std::size_t>(log_length > 0 ? log_length : 1), '\0');
    glGetShaderInfoLog(shader, log_length, nullptr, log.data());
    glDeleteShader(shader);
    throw Error("cannot compile shader " + std::string(name) + ": " + trimmed(log));
  }
  return shader;
}

}  // namespace

Program::Program(std::string_view vertex_name, std::string_view vertex_source,
                 std::string_view fragment_name, std::string_view fragment_source)
    : Program({{GL_VERTEX_SHADER, vertex_name, vertex_source}, {GL_FRAGMENT_SHADER, fragment_name, fragment_source}}) {}

Program::Program(std::initializer_list<Stage> stages) {
  std::vector<GLuint> shaders;
  std::string names;
  try {
    for (const Stage& stage : stages) {
      shaders.push_back(compile(stage.type, stage.name, stage.source));
      names += (names.empty() ? "" : " + ") + std::string(stage.name);
    }
  } catch (...) {
    for (GLuint shader : shaders) glDeleteShader(shader);
    throw;
  }
  id_ = glCreateProgram();
  for (GLuint shader : shaders) glAttachShader(id_, shader);
  glLinkProgram(id_);
  for (GLuint shader : shaders) glDeleteShader(shader);
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint log_length = 0;
    glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &log_length);
    std::string log(static_cast<std::size_t>(log_length > 0 ? log_length : 1), '\0');
    glGetProgramInfoLog(id_, log_length, nullptr, log.data());
    glDeleteProgram(id_);
    id_ = 0;
    throw Error("cannot link program " + names + ": " + trimmed(log));
  }
}

Program::Program(std::string_view vertex_name, std::string_view fragment_name)
    : Program(vertex_name, find_shader(vertex_name).source, fragment_name,
              find_shader(fragment_name).source) {}

Program::Program(std::string_view vertex_name, std::string_view geometry_name,
                 std::string_view fragment_name)
    : Program({{GL_VERTEX_SHADER, vertex_name, find_shader(vertex_name).source},
               {GL_GEOMETRY_SHADER, geometry_name, find_shader(geometry_name).source},
               {GL_FRAGMENT_SHADER, fragment_name, find_shader(fragment_name).source}}) {}

Program::~Program() {
  if (id_ != 0) glDeleteProgram(id_);
}

int Program::uniform(const std::string& name) {
  auto it = uniforms_.find(name);
  if (it == uniforms_.end()) {
    it = uniforms_.emplace(name, glGetUniformLocation(id_, name.c_str())).first;
  }
  return it->second;
}

}  // namespace quatcam::render
