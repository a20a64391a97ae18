#pragma once
// The two implementations of render::Context (context_osmesa.cpp, context_egl.cpp); context.cpp
// picks one and loads the GL functions from it. Only src/render/*.cpp include this header; it
// declares no GL, so a backend's own headers (<GL/osmesa.h>, <EGL/egl.h>) may come before or
// after it, never together with render/detail/gl.h's macros.

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "render/context.h"

namespace quatcam::render {
namespace detail {

/// A GetProcAddress: OSMesaGetProcAddress or eglGetProcAddress (nullptr for a name the driver
/// lacks).
using GlProc = void (*)();
using GetGlProc = GlProc (*)(const char* name);

}  // namespace detail

/// A context of one backend; its destructor releases it (never throws).
struct Context::Impl {
  virtual ~Impl() = default;
  /// Makes the context current on this thread; false when the backend refuses.
  virtual bool make_current() = 0;
  detail::GetGlProc get_proc = nullptr;  ///< where its GL functions come from
  const char* loader_name = "";          ///< for load_gl_functions' errors: "OSMesa", "EGL"
};

namespace detail {

/// Fills gl_api (render/detail/gl.h) from get_proc: every entry, again for each new Context, as
/// a backend's pointers dispatch through its own current context. Throws quatcam::Error naming
/// the first function the driver does not give, and `backend` ("OSMesa", "EGL").
void load_gl_functions(GetGlProc get_proc, const char* backend);

/// The core-profile versions asked for, highest first: the first one granted is taken.
inline constexpr std::array<std::pair<int, int>, 7> kCoreVersions{
    {{4, 5}, {4, 4}, {4, 3}, {4, 2}, {4, 1}, {4, 0}, {3, 3}}};

/// A context made current on this thread, and where its GL functions come from.
struct MadeContext {
  std::unique_ptr<Context::Impl> impl;  ///< with its get_proc and loader_name
  std::string backend;           ///< ContextInfo::backend
  int major = 0;
  int minor = 0;
};

/// Whether this quatcam was built with the backend (QUATCAM_WITH_OSMESA, QUATCAM_WITH_EGL).
bool osmesa_built() noexcept;
bool egl_built() noexcept;

/// OSMesa's core-profile context with a 1x1 buffer. Throws quatcam::Error (built without
/// OSMesa; no core profile granted; OSMesaMakeCurrent failed).
MadeContext make_osmesa_context();

/// EGL's context without a surface: on the surfaceless platform (device empty) or on the device
/// that `device` names (an index of egl_devices() or a DRM node). Throws quatcam::Error for a
/// missing platform, extension or core profile, InputError for a device that is not there.
MadeContext make_egl_context(const std::string& device);

/// render::egl_devices() behind the build switch.
std::vector<EglDevice> list_egl_devices();

}  // namespace detail
}  // namespace quatcam::render
