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
/// `flags` is written too: the calculator's own parser reads -q/--quiet and -v/--verbose after
/// its arguments (`quatcam quat show Q -v`), where the other subcommands fall through to main's.
void add_quat_command(CLI::App& app, GlobalFlags& flags, int& exit_code);
void add_figure_command(CLI::App& app, const GlobalFlags& flags, int& exit_code);
/// `quatcam imu SCENE -o FILE`: the synthetic IMU (pipeline/imu_record.h) as CSV.
void add_imu_command(CLI::App& app, const GlobalFlags& flags, int& exit_code);

/// `quatcam help [TOPIC]`: the overview (usage, subcommands, topics) with no TOPIC; the --help
/// of a subcommand, the text of a help topic (cli/help_topics.h), or both for a name that is
/// both, on stdout. An unknown TOPIC throws InputError naming the topics and subcommands.
void add_help_command(CLI::App& app, int& exit_code);

/// Ends each subcommand's --help with its examples (each one a doc-tested command of the
/// README or docs/) and the help topic that says more; ends the overview with a pointer to
/// `quatcam help`. Call after every add_*_command.
void add_examples(CLI::App& app);

/// The overview of `quatcam --help` (or of `quatcam quat --help` for the quat app): usage,
/// flags, subcommands, whatever is selected.
std::string overview(CLI::App& app);

/// After parsing: the command that was given without one of its subcommands (`quatcam`,
/// `quatcam -q`, `quatcam quat`), whose overview main prints as the usage; nullptr when the
/// command line names a complete command.
CLI::App* unfinished_command(CLI::App& app);

/// Throws InputError "unknown subcommand 'rendr' (did you mean 'render'?); the subcommands are
/// ..." when the first argument that is not a flag names no subcommand of `app`. Nothing when
/// there is no such argument (main then prints the usage).
void check_subcommand_name(CLI::App& app, int argc, char** argv);

}  // namespace quatcam::cli
