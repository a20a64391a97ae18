#pragma once
// A headless OpenGL context, core profile, no window system, no X server, no DISPLAY, from one
// of two backends (docs/backends.md):
//   - OSMesa: Mesa's llvmpipe on the CPU (libOSMesa; Mesa removed it in 25.1);
//   - EGL: Mesa's surfaceless platform (EGL_MESA_platform_surfaceless, llvmpipe on the CPU
//     unless Mesa finds a GPU driver), or one device of EGL_EXT_platform_device (a GPU without
//     a display, or Mesa's software device).
// Rendering goes into framebuffer objects (see Renderer), never into a window surface: OSMesa
// gets a token 1x1 buffer, EGL none (EGL_KHR_surfaceless_context).

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace quatcam::render {

/// Which implementation makes the context. `automatic`: OSMesa where this quatcam was built with
/// it and libOSMesa grants a context, else EGL.
enum class Backend { automatic, osmesa, egl };

/// "auto", "osmesa" or "egl".
std::string_view backend_name(Backend backend) noexcept;

/// The backend named `text` ("osmesa", "egl" or "auto"); `what` names where it was given
/// ("--backend", "QUATCAM_BACKEND"). Throws InputError "--backend 'gl': expected osmesa, egl
/// or auto".
Backend parse_backend(std::string_view text, std::string_view what);

/// The backend of the command line (`option`, when given), else of the environment variable
/// QUATCAM_BACKEND (`env_value`, the result of getenv: nullptr or empty when unset), else
/// automatic. Throws InputError as parse_backend for a bad value of either.
Backend choose_backend(const std::optional<std::string>& option, const char* env_value);

/// The backends this quatcam was built with (QUATCAM_WITH_OSMESA, QUATCAM_WITH_EGL), in the
/// order `automatic` tries them.
std::vector<Backend> built_backends();

/// What a Context is asked for.
struct ContextOptions {
  Backend backend = Backend::automatic;
  /// --device: empty for EGL's surfaceless platform; else an index of egl_devices() ("0") or
  /// a device's DRM node ("/dev/dri/renderD128"), which implies the EGL backend.
  std::string device;
};

/// One device of EGL_EXT_device_enumeration.
struct EglDevice {
  int index = 0;
  std::string drm_node;    ///< EGL_DRM_RENDER_NODE_FILE_EXT, else EGL_DRM_DEVICE_FILE_EXT; may be empty
  std::string extensions;  ///< the device's EGL_EXTENSIONS ("EGL_MESA_device_software" for llvmpipe)
};

/// The EGL devices (EGL_EXT_device_enumeration). Throws quatcam::Error when this quatcam has no
/// EGL backend or libEGL lacks device enumeration (naming the package to install).
std::vector<EglDevice> egl_devices();

/// What the driver reports about the context.
struct ContextInfo {
  std::string backend;      ///< "osmesa", "egl surfaceless" or "egl device 0 (/dev/dri/renderD128)"
  std::string gl_version;   ///< GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
  std::string gl_renderer;  ///< GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string gl_vendor;    ///< GL_VENDOR
  int major = 0;            ///< the core-profile version that was granted
  int minor = 0;
  int max_samples = 1;            ///< GL_MAX_SAMPLES
  int max_renderbuffer_size = 0;  ///< GL_MAX_RENDERBUFFER_SIZE, pixels per side
};

/// A core-profile context, made current on the thread that creates it. Asks for the highest of
/// 4.5, 4.4, ... 3.3 and takes the first the driver grants. The GL functions are those of the
/// context created or made current last (one table per process): a program that holds two
/// contexts calls make_current() before it draws with the other one. Not copyable or movable:
/// GL objects belong to it.
class Context {
 public:
  /// Throws quatcam::Error in one line naming what is missing and the Debian package to install:
  /// a backend this quatcam was built without, no EGL surfaceless platform or device, a driver
  /// that grants no core profile of 3.3 or newer. InputError for a --device that names no
  /// device (the message lists them) or --device with --backend osmesa.
  explicit Context(const ContextOptions& options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const ContextInfo& info() const noexcept { return info_; }

  /// Makes this context current on the calling thread again and loads its GL functions (after
  /// another Context was created or made current). Throws quatcam::Error when the backend
  /// refuses.
  void make_current();

  /// The implementation of one backend (render/detail/backend.h).
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  ContextInfo info_;
};

}  // namespace quatcam::render
