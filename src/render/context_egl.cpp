// The EGL backend of render::Context: Mesa's surfaceless platform (EGL_MESA_platform_surfaceless)
// or one device of EGL_EXT_platform_device, a core-profile context without any surface
// (EGL_KHR_surfaceless_context, EGL_KHR_no_config_context). libEGL is GLVND's: the driver is
// found at run time (Mesa's libEGL_mesa, NVIDIA's libEGL_nvidia). Compiled to a refusal when the
// build has no EGL (QUATCAM_WITH_EGL=0).

#include <fmt/format.h>

#include <map>
#include <mutex>
#include <string_view>

#include "base/error.h"
#include "render/detail/backend.h"

#if QUATCAM_WITH_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

namespace quatcam::render::detail {

bool egl_built() noexcept { return QUATCAM_WITH_EGL != 0; }

#if QUATCAM_WITH_EGL

namespace {

constexpr const char* kEglPackage = "libegl1-mesa";

bool has_extension(const char* list, std::string_view name) {
  if (!list) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const std::size_t end = rest.find(' ');
    if (rest.substr(0, end) == name) return true;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return false;
}

template <typename Function>
Function egl_function(const char* name) {
  return reinterpret_cast<Function>(eglGetProcAddress(name));
}

const char* client_extensions() { return eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS); }

/// The devices of EGL_EXT_device_enumeration, or an Error saying what is missing.
std::vector<EGLDeviceEXT> query_devices() {
  if (!has_extension(client_extensions(), "EGL_EXT_device_enumeration")) {
    throw Error(fmt::format("--device: libEGL cannot enumerate devices (no EGL_EXT_device_enumeration; "
                            "install {}, or the GPU vendor's EGL driver)",
                            kEglPackage));
  }
  const auto query = egl_function<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  EGLint count = 0;
  if (!query || !query(0, nullptr, &count)) {
    throw Error("--device: eglQueryDevicesEXT failed");
  }
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  if (count > 0 && !query(count, devices.data(), &count)) {
    throw Error("--device: eglQueryDevicesEXT failed");
  }
  devices.resize(static_cast<std::size_t>(count));
  return devices;
}

std::string device_string(EGLDeviceEXT device, EGLint name) {
  const auto query = egl_function<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  const char* text = query ? query(device, name) : nullptr;
  eglGetError();  // a device without that string leaves EGL_BAD_PARAMETER behind: not an error here
  return text ? text : "";
}

EglDevice describe(EGLDeviceEXT device, int index) {
  EglDevice out;
  out.index = index;
  out.extensions = device_string(device, EGL_EXTENSIONS);
  if (has_extension(out.extensions.c_str(), "EGL_EXT_device_drm_render_node")) {
    out.drm_node = device_string(device, EGL_DRM_RENDER_NODE_FILE_EXT);
  }
  if (out.drm_node.empty() && has_extension(out.extensions.c_str(), "EGL_EXT_device_drm")) {
    out.drm_node = device_string(device, EGL_DRM_DEVICE_FILE_EXT);
  }
  return out;
}

std::string device_list(const std::vector<EglDevice>& devices) {
  std::string out;
  for (const EglDevice& d : devices) {
    out += fmt::format("{}{}: {}", out.empty() ? "" : ", ", d.index,
                       d.drm_node.empty() ? d.extensions : d.drm_node);
  }
  return out.empty() ? "none" : out;
}

/// The device `name`d (an index or a DRM node) and how it is reported.
std::pair<EGLDeviceEXT, std::string> pick_device(const std::string& name) {
  const std::vector<EGLDeviceEXT> devices = query_devices();
  std::vector<EglDevice> described;
  for (std::size_t i = 0; i < devices.size(); ++i) described.push_back(describe(devices[i], static_cast<int>(i)));
  int picked = -1;
  const bool is_index = !name.empty() && name.size() <= 6 &&
                        name.find_first_not_of("0123456789") == std::string::npos;
  for (const EglDevice& d : described) {
    if ((is_index && std::stoi(name) == d.index) || (!is_index && name == d.drm_node)) picked = d.index;
  }
  if (picked < 0) {
    throw InputError(fmt::format("--device {}: no such EGL device (expected an index or a DRM node of: {}; "
                                 "`quatcam info --gl` lists them)",
                                 name, device_list(described)));
  }
  const EglDevice& d = described[static_cast<std::size_t>(picked)];
  return {devices[static_cast<std::size_t>(picked)],
          fmt::format("egl device {} ({})", d.index, d.drm_node.empty() ? d.extensions : d.drm_node)};
}

/// eglGetPlatformDisplayEXT gives every context of one platform (or device) the same
/// EGLDisplay, and eglTerminate ends all its contexts: each Context holds a count of the display's
/// users, and the last one terminates it.
std::mutex display_users_mutex;
std::map<EGLDisplay, int> display_users;

struct EglImpl : Context::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;  ///< initialised and counted in display_users
  EGLContext context = EGL_NO_CONTEXT;

  ~EglImpl() override {
    // Destructors never throw; what these return is not checked.
    if (display == EGL_NO_DISPLAY) return;
    if (context != EGL_NO_CONTEXT) {
      if (eglGetCurrentContext() == context) eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display, context);
    }
    const std::lock_guard<std::mutex> lock(display_users_mutex);
    if (--display_users[display] == 0) {
      display_users.erase(display);
      eglTerminate(display);
    }
  }

  bool make_current() override {
    return eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) == EGL_TRUE;
  }
};

GlProc egl_proc(const char* name) { return eglGetProcAddress(name); }

}  // namespace

MadeContext make_egl_context(const std::string& device) {
  const auto get_display = egl_function<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  const char* where = device.empty() ? "--backend egl" : "--device";
  auto impl = std::make_unique<EglImpl>();
  MadeContext made;
  if (device.empty()) {
    if (!get_display || !has_extension(client_extensions(), "EGL_MESA_platform_surfaceless")) {
      throw Error(fmt::format("--backend egl: no EGL surfaceless platform (install {})", kEglPackage));
    }
    impl->display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    made.backend = "egl surfaceless";
  } else {
    if (!get_display || !has_extension(client_extensions(), "EGL_EXT_platform_device")) {
      throw Error(fmt::format("--device: no EGL device platform (EGL_EXT_platform_device; install {}, "
                              "or the GPU vendor's EGL driver)",
                              kEglPackage));
    }
    auto [picked, description] = pick_device(device);
    impl->display = get_display(EGL_PLATFORM_DEVICE_EXT, picked, nullptr);
    made.backend = std::move(description);
  }
  EGLint egl_major = 0;
  EGLint egl_minor = 0;
  {
    const std::lock_guard<std::mutex> lock(display_users_mutex);
    if (impl->display == EGL_NO_DISPLAY || !eglInitialize(impl->display, &egl_major, &egl_minor)) {
      const EGLint code = eglGetError();
      impl->display = EGL_NO_DISPLAY;  // nothing to terminate
      throw Error(fmt::format("{}: cannot initialise the EGL display of {} (EGL error 0x{:x}; install {})",
                              where, made.backend, code, kEglPackage));
    }
    ++display_users[impl->display];
  }
  const char* display_extensions = eglQueryString(impl->display, EGL_EXTENSIONS);
  for (const char* needed : {"EGL_KHR_surfaceless_context", "EGL_KHR_create_context"}) {
    if (!has_extension(display_extensions, needed)) {
      throw Error(fmt::format("{}: the EGL driver of {} lacks {}, which quatcam needs to render without "
                              "a window",
                              where, made.backend, needed));
    }
  }
  // No config: the context draws only into framebuffer objects (EGL_KHR_no_config_context,
  // core in EGL 1.5); a driver without it gets the first config that supports OpenGL.
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(display_extensions, "EGL_KHR_no_config_context") && !(egl_major > 1 || egl_minor >= 5)) {
    const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLint found = 0;
    if (!eglChooseConfig(impl->display, wanted, &config, 1, &found) || found < 1) {
      throw Error(fmt::format("{}: the EGL driver of {} has no OpenGL config", where, made.backend));
    }
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    throw Error(fmt::format("{}: the EGL driver of {} does not offer desktop OpenGL (eglBindAPI failed)",
                            where, made.backend));
  }
  for (const auto& [major, minor] : kCoreVersions) {
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, major, EGL_CONTEXT_MINOR_VERSION, minor,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_NONE};
    impl->context = eglCreateContext(impl->display, config, EGL_NO_CONTEXT, attribs);
    if (impl->context != EGL_NO_CONTEXT) {
      made.major = major;
      made.minor = minor;
      break;
    }
  }
  if (impl->context == EGL_NO_CONTEXT) {
    throw Error(fmt::format("{}: the EGL driver of {} grants no OpenGL core profile of version 4.5 down to "
                            "3.3 (EGL error 0x{:x}; on Mesa install libgl1-mesa-dri)",
                            where, made.backend, eglGetError()));
  }
  if (!impl->make_current()) {
    throw Error(fmt::format("{}: cannot make the EGL context current without a surface (EGL error 0x{:x})",
                            where, eglGetError()));
  }
  impl->get_proc = egl_proc;
  impl->loader_name = "EGL";
  made.impl = std::move(impl);
  return made;
}

std::vector<EglDevice> list_egl_devices() {
  const std::vector<EGLDeviceEXT> devices = query_devices();
  std::vector<EglDevice> out;
  for (std::size_t i = 0; i < devices.size(); ++i) out.push_back(describe(devices[i], static_cast<int>(i)));
  return out;
}

#else

MadeContext make_egl_context(const std::string& /*device*/) {
  throw Error("--backend egl: this quatcam was built without EGL (QUATCAM_WITH_EGL=OFF; install "
              "libegl-dev and build again, or use --backend osmesa)");
}

std::vector<EglDevice> list_egl_devices() {
  throw Error("EGL devices: this quatcam was built without EGL (QUATCAM_WITH_EGL=OFF; install "
              "libegl-dev and build again)");
}

#endif

}  // namespace quatcam::render::detail
