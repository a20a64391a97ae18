#pragma once
// The one place that declares OpenGL for quatcam's code. Only src/render/*.cpp (and the
// render_floor benchmark) include it.
//
// No gl* symbol is linked: OSMesa and EGL are two providers that can sit in one process, and
// only libOSMesa exports the core entry points. Each gl* name of the renderer is a macro for a
// function pointer of one table (quatcam_gl_functions.h, generated at build time from the calls
// in src/render/*.cpp by cmake/gl_functions.cmake), filled by load_gl_functions from the
// GetProcAddress of the backend whose context is current (render/gl_loader.cpp,
// render/detail/backend.h). Types and
// enums come from <GL/glcorearb.h>, the core profile's header, without prototypes.

#include <GL/glcorearb.h>

#include "quatcam_gl_functions.h"

namespace quatcam::render::detail {

/// One pointer per OpenGL function that quatcam calls, named without the gl prefix.
struct GlFunctions {
#define QUATCAM_GL_MEMBER(type, member) type member = nullptr;
  QUATCAM_GL_FUNCTIONS(QUATCAM_GL_MEMBER)
#undef QUATCAM_GL_MEMBER
};

/// The table the gl* macros call through; valid while the Context that filled it is current.
extern GlFunctions gl_api;

}  // namespace quatcam::render::detail
