#pragma once
// --backend and --device, the GL context options of every subcommand that renders (render,
// figure, info --gl): one definition, so they take the same names with the same meaning.

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "render/context.h"

namespace quatcam::cli {

/// What the command line says about the GL context.
struct BackendFlags {
  std::optional<std::string> backend;  ///< --backend osmesa | egl | auto
  std::string device;                  ///< --device N or a DRM node (EGL)
};

/// Adds --backend and --device to `cmd`.
void add_backend_options(CLI::App& cmd, BackendFlags& flags);

/// The context options: --backend, else QUATCAM_BACKEND, else auto (render::choose_backend);
/// throws InputError for a bad value of either.
render::ContextOptions context_options(const BackendFlags& flags);

}  // namespace quatcam::cli
