// The OSMesa backend of render::Context (libOSMesa, Mesa's llvmpipe). Compiled to a refusal when
// the build has no OSMesa (QUATCAM_WITH_OSMESA=0, e.g. Mesa >= 25.1, which removed it).

#include "base/error.h"
#include "render/detail/backend.h"

#if QUATCAM_WITH_OSMESA
#include <GL/osmesa.h>
#endif

namespace quatcam::render::detail {

bool osmesa_built() noexcept { return QUATCAM_WITH_OSMESA != 0; }

#if QUATCAM_WITH_OSMESA

namespace {

struct OsmesaImpl : Context::Impl {
  OSMesaContext osmesa = nullptr;
  std::array<unsigned char, 4> surface{};  // the token 1x1 RGBA surface OSMesa requires

  ~OsmesaImpl() override {
    // Destructors never throw; OSMesaDestroyContext reports nothing to check.
    if (osmesa) OSMesaDestroyContext(osmesa);
  }

  bool make_current() override {
    return OSMesaMakeCurrent(osmesa, surface.data(), GL_UNSIGNED_BYTE, 1, 1) != 0;
  }
};

GlProc osmesa_proc(const char* name) { return OSMesaGetProcAddress(name); }

}  // namespace

MadeContext make_osmesa_context() {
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
    impl->osmesa = OSMesaCreateContextAttribs(attribs, nullptr);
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
