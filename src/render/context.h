#pragma once
// A headless OpenGL context: OSMesa (Mesa's llvmpipe on the CPU), core profile, no window
// system, no X server, no DISPLAY. Rendering goes into framebuffer objects (see Renderer), so
// the context's own buffer is a token 1x1 surface.

#include <memory>
#include <string>

namespace quatcam::render {

/// What the driver reports about the context.
struct ContextInfo {
  std::string gl_version;   ///< GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
  std::string gl_renderer;  ///< GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string gl_vendor;    ///< GL_VENDOR
  int major = 0;            ///< the core-profile version that was granted
  int minor = 0;
  int max_samples = 1;            ///< GL_MAX_SAMPLES
  int max_renderbuffer_size = 0;  ///< GL_MAX_RENDERBUFFER_SIZE, pixels per side
};

/// An OSMesa core-profile context, current on the thread that created it for its lifetime.
/// Asks for the highest of 4.5, 4.4, ... 3.3 and takes the first the driver grants.
/// Not copyable or movable: GL objects belong to it.
class Context {
 public:
  /// Throws quatcam::Error when OSMesa grants no core profile of 3.3 or newer.
  Context();
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const ContextInfo& info() const noexcept { return info_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  ContextInfo info_;
};

}  // namespace quatcam::render
