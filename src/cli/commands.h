#pragma once
// The subcommands of `quatcam`. Each file src/cli/<name>_command.cpp defines one add_*_command:
// it maps CLI11 options onto an options struct, calls one library function and prints what it
// returns. When its subcommand runs, the callback stores the process exit code in `exit_code`
// (0 success, 1 a comparison beyond tolerance, 2 bad input). Errors are thrown, never printed:
// main turns them into one `quatcam: error: ...` line and exit code 2.

#include <CLI/CLI.hpp>

namespace quatcam::cli {

/// Flags given before or after the subcommand name (`quatcam --quiet render ...`).
struct GlobalFlags {
  bool quiet = false;    ///< no progress or informational output on stderr
  bool verbose = false;  ///< extra diagnostics on stderr (GL version and renderer, timings)
};

void add_render_command(CLI::App& app, const GlobalFlags& flags, int& exit_code);
void add_poses_command(CLI::App& app, const GlobalFlags& flags, int& exit_code);
void add_info_command(CLI::App& app, const GlobalFlags& flags, int& exit_code);
void add_compare_command(CLI::App& app, const GlobalFlags& flags, int& exit_code);
void add_quat_command(CLI::App& app, const GlobalFlags& flags, int& exit_code);
void add_figure_command(CLI::App& app, const GlobalFlags& flags, int& exit_code);

}  // namespace quatcam::cli
