// `quatcam compare ACTUAL.png EXPECTED.png [tolerances] [--diff FILE] [--json]`: the figures of
// two images and whether they are within tolerance (exit 0) or not (exit 1). The work is
// image::compare_files; this file maps options and prints.

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "image/compare.h"
#include "quatcam_version.h"

namespace quatcam::cli {
namespace {

struct CompareArgs {
  std::string actual;
  std::string expected;
  int threshold = 0;
  long max_differing_pixels = 0;
  double max_differing_fraction = 0.0;
  double max_mean_delta = 0.0;
  double min_ssim = 0.0;
  std::string diff;
  bool json = false;
};

template <typename T>
nlohmann::json or_null(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

// The keys of issue 6: max_delta, mean_delta, differing_pixels, differing_fraction, psnr (null
// when identical), ssim (null below 11x11), width, height, passed; and a few more. With a size
// mismatch the figures are null: there are none.
nlohmann::json to_json(const image::Comparison& c, const CompareArgs& args) {
  const bool figures = !c.size_mismatch;
  nlohmann::json out;
  out["actual"] = args.actual;
  out["expected"] = args.expected;
  out["width"] = c.width;
  out["height"] = c.height;
  out["expected_width"] = c.expected_width;
  out["expected_height"] = c.expected_height;
  out["size_mismatch"] = c.size_mismatch;
  out["threshold"] = c.threshold;
  out["max_delta"] = figures ? nlohmann::json(c.max_delta) : nlohmann::json(nullptr);
  out["mean_delta"] = figures ? nlohmann::json(c.mean_delta) : nlohmann::json(nullptr);
  out["differing_pixels"] = figures ? nlohmann::json(c.differing_pixels) : nlohmann::json(nullptr);
  out["differing_fraction"] =
      figures ? nlohmann::json(c.differing_fraction) : nlohmann::json(nullptr);
  out["psnr"] = or_null(c.psnr);
  out["ssim"] = or_null(c.ssim);
  out["passed"] = c.passed;
  return out;
}

}  // namespace

void add_compare_command(CLI::App& app, const GlobalFlags& flags, int& exit_code) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Compare two PNG images (8- or 16-bit; grey, grey+alpha, RGB, RGBA or palette) and print "
      "max delta, mean delta, differing pixels, PSNR and SSIM. Exit 0 within tolerance, 1 "
      "beyond it or for a size mismatch, 2 for unreadable files or bad options. Deltas are in "
      "0..255 units; images with different channel counts are compared as RGBA.");
  cmd->add_option("actual", args->actual, "The image under test (PNG)")->required();
  cmd->add_option("expected", args->expected, "The reference image (PNG)")->required();
  cmd->add_option("--threshold", args->threshold,
                  "Per-channel delta (0..255) that still counts as equal (default 0)");
  CLI::Option* max_pixels = cmd->add_option(
      "--max-differing-pixels", args->max_differing_pixels,
      "Pass with at most N pixels differing beyond the threshold (default 0)");
  CLI::Option* max_fraction = cmd->add_option(
      "--max-differing-fraction", args->max_differing_fraction,
      "Pass with at most this share (0..1) of pixels differing beyond the threshold");
  max_pixels->excludes(max_fraction);
  CLI::Option* max_mean = cmd->add_option("--max-mean-delta", args->max_mean_delta,
                                          "Pass only with a mean delta (0..255 units) of at most M");
  CLI::Option* min_ssim = cmd->add_option(
      "--min-ssim", args->min_ssim, "Pass only with a mean SSIM of at least S (images >= 11x11)");
  cmd->add_option("--diff", args->diff,
                  "Write a difference image: expected dimmed to grey, differing pixels from "
                  "yellow (small) to red (large); magenta where only one image has pixels");
  cmd->add_flag("--json", args->json, "Print one JSON object instead of a line of text");

  cmd->callback([args, max_pixels, max_fraction, max_mean, min_ssim, &flags, &exit_code] {
    image::CompareOptions options;
    options.threshold = args->threshold;
    if (max_pixels->count() > 0) options.max_differing_pixels = args->max_differing_pixels;
    if (max_fraction->count() > 0) options.max_differing_fraction = args->max_differing_fraction;
    if (max_mean->count() > 0) options.max_mean_delta = args->max_mean_delta;
    if (min_ssim->count() > 0) options.min_ssim = args->min_ssim;

    const std::vector<image::PngText> diff_text = {
        {"Software", "quatcam " QUATCAM_VERSION},
        {"Description", fmt::format("quatcam compare: '{}' against '{}', threshold {}",
                                    args->actual, args->expected, args->threshold)}};
    const image::Comparison comparison =
        image::compare_files(args->actual, args->expected, options, args->diff, diff_text);

    if (args->json) {
      fmt::print("{}\n", to_json(comparison, *args).dump());
    } else {
      fmt::print("{}\n", image::to_string(comparison));
    }
    if (!args->diff.empty() && !flags.quiet)
      fmt::print(stderr, "quatcam: wrote difference image {}\n", args->diff);
    exit_code = comparison.passed ? 0 : 1;
  });
}

}  // namespace quatcam::cli
