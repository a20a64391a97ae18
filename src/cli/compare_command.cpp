// `quatcam compare ACTUAL EXPECTED [tolerances] [--diff FILE] [--side-by-side FILE] [--report DIR]
// [--json]`:
// the figures of two images (or of every PNG in two folders, or the per-frame errors of two
// pose files) and whether they are within tolerance (exit 0) or not (exit 1). The work is
// compare::run_compare; this file maps options and prints.

#include <fmt/format.h>

#include <memory>
#include <optional>
#include <string>

#include "base/error.h"
#include "cli/commands.h"
#include "compare/compare_run.h"

namespace quatcam::cli {
namespace {

// What CLI11 parses into; compare::CompareRequest holds only the options given.
struct CompareArgs {
  std::string actual;
  std::string expected;
  double threshold = 0.0;
  long max_differing_pixels = 0;
  double max_differing_fraction = 0.0;
  double max_mean_delta = 0.0;
  double min_ssim = 0.0;
  std::string diff;
  std::string side_by_side;
  std::string report;
  bool ignore_antialiasing = false;
  double max_position_error = 0.0;
  double max_angle_deg = 0.0;
  bool json = false;
};

/// `value` when the option `name` was given on the command line, else nullopt.
template <typename T>
std::optional<T> if_given(const CLI::App& cmd, const char* name, const T& value) {
  return cmd.count(name) > 0 ? std::optional<T>(value) : std::nullopt;
}

compare::CompareRequest compare_options(const CLI::App& cmd, const CompareArgs& args) {
  compare::CompareRequest options;
  options.actual = args.actual;
  options.expected = args.expected;
  options.threshold = if_given(cmd, "--threshold", args.threshold);
  options.max_differing_pixels = if_given(cmd, "--max-differing-pixels", args.max_differing_pixels);
  options.max_differing_fraction = if_given(cmd, "--max-differing-fraction", args.max_differing_fraction);
  options.max_mean_delta = if_given(cmd, "--max-mean-delta", args.max_mean_delta);
  options.min_ssim = if_given(cmd, "--min-ssim", args.min_ssim);
  options.diff = if_given(cmd, "--diff", args.diff);
  options.side_by_side = if_given(cmd, "--side-by-side", args.side_by_side);
  options.report = if_given(cmd, "--report", args.report);
  options.ignore_antialiasing = if_given(cmd, "--ignore-antialiasing", args.ignore_antialiasing);
  options.max_position_error = if_given(cmd, "--max-position-error", args.max_position_error);
  options.max_angle_deg = if_given(cmd, "--max-angle-deg", args.max_angle_deg);
  options.json = args.json;
  return options;
}

}  // namespace

void add_compare_command(CLI::App& app, const GlobalFlags& flags, int& exit_code) {
  (void)flags;  // compare prints results only (stdout); it has no progress to silence
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Compare two PNG images (8- or 16-bit; grey, grey+alpha, RGB, RGBA or palette) and print "
      "max delta, mean delta, differing pixels, PSNR and SSIM. Exit 0 within tolerance, 1 "
      "beyond it or for a size mismatch, 2 for unreadable files or bad options. Deltas are in "
      "0..255 units, exact for 16-bit images (one 16-bit level is 1/257); images with different "
      "channel counts are compared as RGBA. Given two folders, compares every PNG present in "
      "both (one line each and a summary) and lists those present on one side only (exit 1 if "
      "any differ or is on one side only). Given two "
      "pose files (quatcam's json or TUM, as `quatcam poses` writes them), reports per frame "
      "the camera's position error and rotation angle (q and -q equal).");
  cmd->add_option("actual", args->actual, "The image under test (PNG), or a folder of them")
      ->required();
  cmd->add_option("expected", args->expected, "The reference image (PNG), or a folder of them")
      ->required();
  cmd->add_option("--threshold", args->threshold,
                  "Per-channel delta (0..255, fractions allowed: one 16-bit level is 1/257 = "
                  "0.00389...) that still counts as equal (default 0)");
  CLI::Option* max_pixels = cmd->add_option(
      "--max-differing-pixels", args->max_differing_pixels,
      "Pass with at most N pixels differing beyond the threshold (default 0)");
  CLI::Option* max_fraction = cmd->add_option(
      "--max-differing-fraction", args->max_differing_fraction,
      "Pass with at most this share (0..1) of pixels differing beyond the threshold");
  max_pixels->excludes(max_fraction);
  cmd->add_option("--max-mean-delta", args->max_mean_delta,
                                          "Pass only with a mean delta (0..255 units) of at most M");
  cmd->add_option(
      "--min-ssim", args->min_ssim, "Pass only with a mean SSIM of at least S (images >= 11x11)");
  cmd->add_option("--diff", args->diff,
                  "Write a difference image: expected dimmed to grey, differing pixels from "
                  "yellow (small) to red (large), blue where anti-aliasing was ignored; magenta "
                  "where only one image has pixels; a caption strip below states the figures. "
                  "With folders: a folder, one image per failing file");
  cmd->add_option("--side-by-side", args->side_by_side,
                  "Write expected | actual | difference in one PNG, with the caption strip. With "
                  "folders: a folder, one image per failing file");
  cmd->add_option(
      "--report", args->report,
      "Write an HTML report into folder DIR (created if missing): index.html with every "
      "comparison as thumbnails (expected, actual, difference; at most 256 px wide) and its "
      "figures, failures first; written whether or not the comparison passes");
  cmd->add_flag("--ignore-antialiasing", args->ignore_antialiasing,
                "Do not count a differing pixel that lies on an edge in either image and matches "
                "(within the threshold) one of its 8 neighbours in the other, both ways; report "
                "how many were ignored");
  cmd->add_option(
      "--max-position-error", args->max_position_error,
      "Pose files: pass with a camera position error of at most E (scene units) per frame "
      "(default 0)");
  cmd->add_option(
      "--max-angle-deg", args->max_angle_deg,
      "Pose files: pass with a rotation angle of at most A degrees per frame (default 0)");
  cmd->add_flag("--json", args->json,
                "Print one JSON object instead of lines of text; its \"written\" lists the files "
                "written");

  cmd->callback([args, cmd, &exit_code] {
    // The figures, then the files written (as render prints its frames): results, on stdout.
    const compare::CompareResult result = compare::run_compare(compare_options(*cmd, *args));
    fmt::print("{}", result.text);
    exit_code = result.exit_code;
  });
}

}  // namespace quatcam::cli
