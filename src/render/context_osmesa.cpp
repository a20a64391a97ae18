// The OSMesa backend of render::Context (libOSMesa, Mesa's llvmpipe). Compiled to a refusal when
// the build has no OSMesa (QUATCAM_WITH_OSMESA=0, e.g. Mesa >= 25.1, which removed it).
//
// libOSMesa is opened with dlopen when the first OSMesa context is made, not linked: linking it
// loads LLVM and runs Mesa's constructors in every quatcam process, 0.1-0.2 s of start-up
// (relocations of libLLVM) that `quatcam quat`, `info`, `poses` and `compare` never need.

#include "base/error.h"
#include "render/detail/backend.h"

#if QUATCAM_WITH_OSMESA
#include <dlfcn.h>
#include <fmt/format.h>
#include <GL/osmesa.h>
#endif

namespace quatcam::render::detail {

bool osmesa_built() noexcept { return QUATCAM_WITH_OSMESA != 0; }

#if QUATCAM_WITH_OSMESA

namespace {

/// The four entry points quatcam calls, from libOSMesa opened once per process (and never
/// closed: Mesa's threads and atexit handlers outlive any context).
struct OsmesaLibrary {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
};

/// The soname of Debian's libosmesa6 (Mesa's OSMesa has been .so.8 since Mesa 10).
constexpr const char* kOsmesaSoname = "libOSMesa.so.8";

template <class Fn>
void bind(void* handle, const char* name, Fn& fn) {
  fn = reinterpret_cast<Fn>(dlsym(handle, name));
  if (!fn) {
    throw Error(fmt::format("--backend osmesa: {} has no {} (is it Mesa's OSMesa? package libosmesa6)",
                            kOsmesaSoname, name));
  }
}

const OsmesaLibrary& osmesa_library() {
  static const OsmesaLibrary library = [] {
    void* handle = dlopen(kOsmesaSoname, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      throw Error(fmt::format("--backend osmesa: cannot load {} ({}): install Mesa's OSMesa, package "
                              "libosmesa6, or use --backend egl",
                              kOsmesaSoname, why ? why : "dlopen failed"));
    }
    OsmesaLibrary lib;
    bind(handle, "OSMesaCreateContextAttribs", lib.create_context_attribs);
    bind(handle, "OSMesaMakeCurrent", lib.make_current);
    bind(handle, "OSMesaGetProcAddress", lib.get_proc_address);
    bind(handle, "OSMesaDestroyContext", lib.destroy_context);
    return lib;
  }();
  return library;
}

struct OsmesaImpl : Context::Impl {
  OSMesaContext osmesa = nullptr;
  std::array<unsigned char, 4> surface{};  // the token 1x1 RGBA surface OSMesa requires

  ~OsmesaImpl() override {
    // Destructors never throw; OSMesaDestroyContext reports nothing to check.
    if (osmesa) osmesa_library().destroy_context(osmesa);
  }

  bool make_current() override {
    return osmesa_library().make_current(osmesa, surface.data(), GL_UNSIGNED_BYTE, 1, 1) != 0;
  }
};

GlProc osmesa_proc(const char* name) { return osmesa_library().get_proc_address(name); }

}  // namespace

MadeContext make_osmesa_context() {
  const OsmesaLibrary& lib = osmesa_library();
  auto impl = std::make_unique<OsmesaImpl>();
  MadeContext made;
  for (const auto& [major, minor] : kCoreVersions) {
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
    impl->osmesa = lib.create_context_attribs(attribs, nullptr);
    if (impl->osmesa) {
      made.major = major;
      made.minor = minor;
      break;
    }
  }
  if (!impl->osmesa) {
    throw Error("--backend osmesa: cannot create an OSMesa OpenGL context: no core profile of "
                "version 4.5 down to 3.3 was granted (is Mesa's libOSMesa installed? package "
                "libosmesa6)");
  }
  if (!impl->make_current()) {
    throw Error("--backend osmesa: cannot make the OSMesa context current (OSMesaMakeCurrent failed)");
  }
  impl->get_proc = osmesa_proc;
  impl->loader_name = "OSMesa";
  made.impl = std::move(impl);
  made.backend = "osmesa";
  return made;
}

#else

MadeContext make_osmesa_context() {
  throw Error("--backend osmesa: this quatcam was built without OSMesa (QUATCAM_WITH_OSMESA=OFF; "
              "install libosmesa6-dev and build again, or use --backend egl)");
}

#endif

}  // namespace quatcam::render::detail
