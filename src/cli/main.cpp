// quatcam: render scenes headlessly, pose cameras and objects with quaternions.
// The only place that turns exceptions into `quatcam: error: ...` and exit code 2.

#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <string>

#include "base/error.h"
#include "base/interrupt.h"
#include "cli/commands.h"
#include "model/model.h"
#include "quatcam_version.h"

namespace {

void print_error(const std::string& message) {
  // One line: fold any newline of a driver's log so the error stays greppable.
  std::string line = message;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  fmt::print(stderr, "quatcam: error: {}\n", line);
}

}  // namespace

int main(int argc, char** argv) {
  // First, before Mesa or anything else starts a thread: SIGINT and SIGTERM go to quatcam's own
  // signal thread, which removes temporary files before the process ends (base/interrupt.h).
  try {
    quatcam::base::install_interrupt_handling();
  } catch (const quatcam::Error& e) {
    print_error(e.what());
    return 2;
  }
  CLI::App app{"quatcam " QUATCAM_VERSION
               ": render 3D scenes headlessly (OSMesa or EGL) and pose cameras and objects with "
               "quaternions.\nExit codes: 0 success, 1 compare found differences beyond "
               "tolerance, 2 bad input or any failure, 130 / 143 stopped by SIGINT (Ctrl-C) / SIGTERM.",
               "quatcam"};
  app.set_version_flag("--version", "quatcam " QUATCAM_VERSION);
  // At most one subcommand; none is answered below with the usage (not CLI11's "A subcommand
  // is required"), an unknown one by check_subcommand_name before CLI11 reads it as an extra.
  app.require_subcommand(0, 1);
  app.fallthrough();
  quatcam::cli::GlobalFlags flags;
  app.add_flag("-q,--quiet", flags.quiet, "No progress or informational output on stderr");
  app.add_flag("-v,--verbose", flags.verbose,
               "More diagnostics on stderr (GL_VERSION, GL_RENDERER, timings)");
  // assimp's own messages: with --verbose on stderr, prefixed; else dropped.
  quatcam::model::set_import_log([&flags](const std::filesystem::path& file, const std::string& line) {
    if (flags.verbose) fmt::print(stderr, "quatcam: assimp: {}: {}\n", file.string(), line);
  });
  int exit_code = 0;
  quatcam::cli::add_render_command(app, flags, exit_code);
  quatcam::cli::add_poses_command(app, flags, exit_code);
  quatcam::cli::add_info_command(app, flags, exit_code);
  quatcam::cli::add_compare_command(app, flags, exit_code);
  quatcam::cli::add_quat_command(app, flags, exit_code);
  quatcam::cli::add_figure_command(app, flags, exit_code);
  quatcam::cli::add_imu_command(app, flags, exit_code);
  quatcam::cli::add_help_command(app, exit_code);
  quatcam::cli::add_examples(app);

  try {
    quatcam::cli::check_subcommand_name(app, argc, argv);
    app.parse(argc, argv);
    if (CLI::App* unfinished = quatcam::cli::unfinished_command(app)) {
      // Bare `quatcam` (or only global flags, or `quatcam quat`): the usage, on stderr since it
      // is no result, and exit 2 as for any usage error (CONVENTIONS allows 0, 1 for compare's
      // verdict, and 2).
      fmt::print(stderr, "{}", quatcam::cli::overview(*unfinished));
      return 2;
    }
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const quatcam::base::Interrupted& e) {
    // A stop asked by SIGINT or SIGTERM and honoured (render: after the current frame): one
    // line, then the process ends by that signal, so the shell sees 130 or 143.
    fmt::print(stderr, "quatcam: {}\n", e.what());
    quatcam::base::end_by_signal(e.signal_number());
  } catch (const CLI::ParseError& e) {
    print_error(fmt::format("{} (see quatcam --help)", e.what()));
    return 2;
  } catch (const quatcam::Error& e) {
    print_error(e.what());
    return 2;
  } catch (const std::exception& e) {
    print_error(fmt::format("unexpected failure: {}", e.what()));
    return 2;
  }
  return exit_code;
}
