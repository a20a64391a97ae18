#include "render/context.h"

#include <fmt/format.h>

#include <utility>

#include "base/error.h"
#include "render/detail/backend.h"
#include "render/detail/gl.h"

namespace quatcam::render {

namespace {

std::string gl_string(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text ? text : "";
}

detail::MadeContext make_context(const ContextOptions& options) {
  switch (options.backend) {
    case Backend::osmesa:
      if (!options.device.empty()) {
        throw InputError(fmt::format("--device {}: devices are EGL's; --backend osmesa renders on the CPU only "
                                     "(use --backend egl)",
                                     options.device));
      }
      return detail::make_osmesa_context();
    case Backend::egl:
      return detail::make_egl_context(options.device);
    case Backend::automatic:
      break;
  }
  // automatic: a device is EGL's; else OSMesa where built and granted, else EGL.
  if (!options.device.empty() || !detail::osmesa_built()) return detail::make_egl_context(options.device);
  if (!detail::egl_built()) return detail::make_osmesa_context();
  try {
    return detail::make_osmesa_context();
  } catch (const Error& osmesa_error) {
    try {
      return detail::make_egl_context("");
    } catch (const Error& egl_error) {
      throw Error(fmt::format("--backend auto: no OpenGL context from either backend: {}; {}", osmesa_error.what(),
                              egl_error.what()));
    }
  }
}

}  // namespace

std::string_view backend_name(Backend backend) noexcept {
  switch (backend) {
    case Backend::osmesa:
      return "osmesa";
    case Backend::egl:
      return "egl";
    case Backend::automatic:
      break;
  }
  return "auto";
}

Backend parse_backend(std::string_view text, std::string_view what) {
  for (const Backend b : {Backend::osmesa, Backend::egl, Backend::automatic}) {
    if (text == backend_name(b)) return b;
  }
  throw InputError(fmt::format("{} '{}': expected osmesa, egl or auto", what, text));
}

Backend choose_backend(const std::optional<std::string>& option, const char* env_value) {
  if (option) return parse_backend(*option, "--backend");
  if (env_value && *env_value) return parse_backend(env_value, "QUATCAM_BACKEND");
  return Backend::automatic;
}

std::vector<Backend> built_backends() {
  std::vector<Backend> out;
  if (detail::osmesa_built()) out.push_back(Backend::osmesa);
  if (detail::egl_built()) out.push_back(Backend::egl);
  return out;
}

std::vector<EglDevice> egl_devices() { return detail::list_egl_devices(); }

Context::Context(const ContextOptions& options) {
  detail::MadeContext made = make_context(options);
  impl_ = std::move(made.impl);
  detail::load_gl_functions(impl_->get_proc, impl_->loader_name);
  info_.backend = std::move(made.backend);
  info_.major = made.major;
  info_.minor = made.minor;
  info_.gl_version = gl_string(GL_VERSION);
  info_.gl_renderer = gl_string(GL_RENDERER);
  info_.gl_vendor = gl_string(GL_VENDOR);
  glGetIntegerv(GL_MAX_SAMPLES, &info_.max_samples);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &info_.max_renderbuffer_size);
}

Context::~Context() = default;

void Context::make_current() {
  if (!impl_->make_current()) throw Error(fmt::format("cannot make the {} context current again", info_.backend));
  detail::load_gl_functions(impl_->get_proc, impl_->loader_name);
}

}  // namespace quatcam::render
