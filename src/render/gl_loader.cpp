#include <string>

#include "base/error.h"
#include "render/detail/backend.h"
#include "render/detail/gl.h"

namespace quatcam::render::detail {

GlFunctions gl_api;

void load_gl_functions(GetGlProc get_proc, const char* backend) {
  GlFunctions loaded;
#define QUATCAM_GL_LOAD(type, member)                                                        \
  loaded.member = reinterpret_cast<type>(get_proc("gl" #member));                           \
  if (!loaded.member) {                                                                      \
    throw Error(std::string("the ") + backend + " OpenGL driver does not provide gl" #member \
                " (a core-profile function quatcam needs)");                                \
  }
  QUATCAM_GL_FUNCTIONS(QUATCAM_GL_LOAD)
#undef QUATCAM_GL_LOAD
  gl_api = loaded;
}

}  // namespace quatcam::render::detail
