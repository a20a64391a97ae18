#include "cli/backend_options.h"

#include <cstdlib>

namespace quatcam::cli {

void add_backend_options(CLI::App& cmd, BackendFlags& flags) {
  cmd.add_option("--backend", flags.backend,
                 "GL context: osmesa, egl (Mesa's surfaceless platform, or --device) or auto (the "
                 "default: OSMesa where built and working, else EGL); QUATCAM_BACKEND sets it too. "
                 "See docs/backends.md");
  cmd.add_option("--device", flags.device,
                 "EGL device by index or DRM node (/dev/dri/renderD128), as `quatcam info --gl` "
                 "lists them; implies the EGL backend");
}

render::ContextOptions context_options(const BackendFlags& flags) {
  return {render::choose_backend(flags.backend, std::getenv("QUATCAM_BACKEND")), flags.device};
}

}  // namespace quatcam::cli
