#pragma once
// A linked GLSL program. Needs a current Context.

#include <initializer_list>
#include <string>
#include <string_view>
#include <unordered_map>

namespace quatcam::render {

class Program {
 public:
  /// Compiles and links a vertex and a fragment shader. The names (shader file names) appear
  /// in errors: throws quatcam::Error "cannot compile shader NAME: <driver's info log>" or
  /// "cannot link program VERT + FRAG: <log>".
  Program(std::string_view vertex_name, std::string_view vertex_source,
          std::string_view fragment_name, std::string_view fragment_source);
  /// Compiles the embedded shaders/ files `vertex_name` and `fragment_name`.
  Program(std::string_view vertex_name, std::string_view fragment_name);
  /// Compiles the embedded vertex, geometry and fragment shaders of those names.
  Program(std::string_view vertex_name, std::string_view geometry_name, std::string_view fragment_name);
  /// One shader stage: its GL type (GL_VERTEX_SHADER, …), name and source.
  struct Stage {
    unsigned int type;
    std::string_view name;
    std::string_view source;
  };
  /// Compiles and links the stages; the link error names them all, joined by " + ".
  explicit Program(std::initializer_list<Stage> stages);
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  unsigned int id() const noexcept { return id_; }
  /// Location of a uniform, -1 when the program has none of that name (GL's convention: then
  /// setting it does nothing). Looked up once and cached.
  int uniform(const std::string& name);

 private:
  unsigned int id_ = 0;
  std::unordered_map<std::string, int> uniforms_;
};

}  // namespace quatcam::render
