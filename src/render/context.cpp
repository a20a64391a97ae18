#include "render/context.h"

#include <array>
#include <cstdio>
#include <utility>

#include "base/error.h"
#include "render/detail/gl.h"

namespace quatcam::render {

struct Context::Impl {
  OSMesaContext osmesa = nullptr;
  std::array<unsigned char, 4> surface{};  // the token 1x1 RGBA surface OSMesa requires
};

namespace {

std::string gl_string(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text ? text : "";
}

}  // namespace

Context::Context() : impl_(std::make_unique<Impl>()) {
  // Highest first: the context reports the version it really gives in GL_VERSION.
  constexpr std::array<std::pair<int, int>, 7> kVersions{
      {{4, 5}, {4, 4}, {4, 3}, {4, 2}, {4, 1}, {4, 0}, {3, 3}}};
  for (const auto& [major, minor] : kVersions) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           major,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           minor,
                           0};
    impl_->osmesa = OSMesaCreateContextAttribs(attribs, nullptr);
    if (impl_->osmesa) {
      info_.major = major;
      info_.minor = minor;
      break;
    }
  }
  if (!impl_->osmesa) {
    throw Error("cannot create an OSMesa OpenGL context: no core profile of version 4.5 down to "
                "3.3 was granted (is Mesa's libOSMesa installed? package libosmesa6)");
  }
  if (!OSMesaMakeCurrent(impl_->osmesa, impl_->surface.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    OSMesaDestroyContext(impl_->osmesa);
    throw Error("cannot make the OSMesa context current (OSMesaMakeCurrent failed)");
  }
  info_.gl_version = gl_string(GL_VERSION);
  info_.gl_renderer = gl_string(GL_RENDERER);
  info_.gl_vendor = gl_string(GL_VENDOR);
  glGetIntegerv(GL_MAX_SAMPLES, &info_.max_samples);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &info_.max_renderbuffer_size);
}

Context::~Context() {
  if (impl_ && impl_->osmesa) {
    // Destructors never throw; OSMesaDestroyContext reports nothing to check.
    OSMesaDestroyContext(impl_->osmesa);
  }
}

}  // namespace quatcam::render
