#pragma once
// The one place that includes OpenGL and OSMesa headers. Only src/render/*.cpp include it.
// Debian's libOSMesa exports every core entry point, so prototypes are used directly.

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
