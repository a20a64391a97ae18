// `quatcam compare ACTUAL EXPECTED [tolerances] [--diff FILE] [--side-by-side FILE] [--report DIR]
// [--json]`:
// the figures of two images (or of every PNG in two folders, or the per-frame errors of two
// pose files) and whether they are within tolerance (exit 0) or not (exit 1). The work is
// image::compare_files / compare_directories, image::write_report and
// scene::compare_camera_paths; this file maps options and prints.

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "image/atomic_file.h"
#include "image/compare.h"
#include "image/png_io.h"
#include "image/report.h"
#include "math/error.h"
#include "scene/pose_compare.h"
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
  std::string side_by_side;
  std::string report;
  bool ignore_antialiasing = false;
  double max_position_error = 0.0;
  double max_angle_deg = 0.0;
  bool json = false;
};

template <typename T>
nlohmann::json or_null(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

// The keys of issue 6: max_delta, mean_delta, differing_pixels, differing_fraction, psnr (null
// when identical), ssim (null below 11x11), width, height, passed; and a few more. With a size
// mismatch the figures are null: there are none.
nlohmann::json to_json(const image::Comparison& c, const std::string& actual,
                       const std::string& expected) {
  const bool figures = !c.size_mismatch;
  nlohmann::json out;
  out["actual"] = actual;
  out["expected"] = expected;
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
  out["antialiased_pixels"] = figures ? nlohmann::json(c.antialiased_pixels) : nlohmann::json(nullptr);
  out["psnr"] = or_null(c.psnr);
  out["ssim"] = or_null(c.ssim);
  out["passed"] = c.passed;
  return out;
}

// Directory mode: {"actual", "expected", "files": [one object per file, as above, plus "name"],
// "only_in_actual", "only_in_expected", "passed"}.
nlohmann::json to_json(const image::DirectoryComparison& d, const CompareArgs& args) {
  nlohmann::json files = nlohmann::json::array();
  for (const image::FileComparison& f : d.files) {
    nlohmann::json one = to_json(f.comparison, args.actual + "/" + f.name,
                                 args.expected + "/" + f.name);
    one["name"] = f.name;
    files.push_back(one);
  }
  nlohmann::json out;
  out["actual"] = args.actual;
  out["expected"] = args.expected;
  out["files"] = files;
  out["only_in_actual"] = d.only_in_actual;
  out["only_in_expected"] = d.only_in_expected;
  out["passed"] = d.passed;
  return out;
}

// Directory mode as text: one line per file ("PASS name: figures" / "FAIL name: figures"), one
// per file on one side only ("ONLY IN ACTUAL name"), then the summary.
void print_directory(const image::DirectoryComparison& d) {
  for (const image::FileComparison& f : d.files)
    fmt::print("{} {}: {}\n", f.comparison.passed ? "PASS" : "FAIL", f.name,
               image::to_string(f.comparison));
  for (const std::string& name : d.only_in_actual) fmt::print("ONLY IN ACTUAL {}\n", name);
  for (const std::string& name : d.only_in_expected) fmt::print("ONLY IN EXPECTED {}\n", name);
  fmt::print("{}\n", image::summary(d));
}

// Pose mode: {"actual", "expected", "format_actual", "format_expected", "frames": [{"frame",
// "time", "expected_time", "position_error", "angle_deg", "passed"}], "actual_count",
// "expected_count", "max_position_error", "max_angle_deg", "passed"}.
nlohmann::json to_json(const scene::PoseComparison& c, const scene::CameraPath& actual,
                       const scene::CameraPath& expected, const CompareArgs& args) {
  const auto deg = [](double rad) { return rad * 180.0 / std::numbers::pi; };
  nlohmann::json frames = nlohmann::json::array();
  for (const scene::FramePoseError& f : c.frames)
    frames.push_back({{"frame", f.frame},
                      {"time", f.time_s},
                      {"expected_time", f.expected_time_s},
                      {"position_error", f.position_error},
                      {"angle_deg", deg(f.angle_rad)},
                      {"passed", f.passed}});
  nlohmann::json out;
  out["actual"] = args.actual;
  out["expected"] = args.expected;
  out["format_actual"] = actual.format;
  out["format_expected"] = expected.format;
  out["frames"] = frames;
  out["actual_count"] = c.actual_count;
  out["expected_count"] = c.expected_count;
  out["max_position_error"] = c.max_position_error;
  out["max_angle_deg"] = deg(c.max_angle_rad);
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
      "0..255 units; images with different channel counts are compared as RGBA. Given two "
      "folders, compares every PNG present in both (one line each and a summary) and lists "
      "those present on one side only (exit 1 if any differ or is on one side only). Given two "
      "pose files (quatcam's json or TUM, as `quatcam poses` writes them), reports per frame "
      "the camera's position error and rotation angle (q and -q equal).");
  cmd->add_option("actual", args->actual, "The image under test (PNG), or a folder of them")
      ->required();
  cmd->add_option("expected", args->expected, "The reference image (PNG), or a folder of them")
      ->required();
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
                  "yellow (small) to red (large), blue where anti-aliasing was ignored; magenta "
                  "where only one image has pixels; a caption strip below states the figures. "
                  "With folders: a folder, one image per failing file");
  cmd->add_option("--side-by-side", args->side_by_side,
                  "Write expected | actual | difference in one PNG, with the caption strip. With "
                  "folders: a folder, one image per failing file");
  CLI::Option* report = cmd->add_option(
      "--report", args->report,
      "Write an HTML report into folder DIR (created if missing): index.html with every "
      "comparison as thumbnails (expected, actual, difference; at most 256 px wide) and its "
      "figures, failures first; written whether or not the comparison passes");
  cmd->add_flag("--ignore-antialiasing", args->ignore_antialiasing,
                "Do not count a differing pixel that lies on an edge in either image and matches "
                "(within the threshold) one of its 8 neighbours in the other, both ways; report "
                "how many were ignored");
  CLI::Option* max_position = cmd->add_option(
      "--max-position-error", args->max_position_error,
      "Pose files: pass with a camera position error of at most E (scene units) per frame "
      "(default 0)");
  CLI::Option* max_angle = cmd->add_option(
      "--max-angle-deg", args->max_angle_deg,
      "Pose files: pass with a rotation angle of at most A degrees per frame (default 0)");
  cmd->add_flag("--json", args->json, "Print one JSON object instead of a line of text");

  cmd->callback([args, cmd, max_pixels, max_fraction, max_mean, min_ssim, max_position, max_angle,
                 report, &flags, &exit_code] {
    const bool actual_dir = std::filesystem::is_directory(args->actual);
    const bool expected_dir = std::filesystem::is_directory(args->expected);
    const bool images = actual_dir || expected_dir || image::is_png_file(args->actual) ||
                        image::is_png_file(args->expected);
    if (!images) {
      for (const char* name : {"--threshold", "--max-differing-pixels", "--max-differing-fraction",
                               "--max-mean-delta", "--min-ssim", "--diff", "--side-by-side",
                               "--report", "--ignore-antialiasing"})
        if (cmd->count(name) > 0)
          throw InputError(fmt::format("{} applies to images; '{}' and '{}' are pose files", name,
                                       args->actual, args->expected));
      scene::PoseCompareOptions pose_options;
      pose_options.max_position_error = args->max_position_error;
      pose_options.max_angle_rad = args->max_angle_deg * std::numbers::pi / 180.0;
      scene::validate(pose_options);
      const scene::CameraPath actual = scene::read_camera_path(args->actual);
      const scene::CameraPath expected = scene::read_camera_path(args->expected);
      const scene::PoseComparison c = scene::compare_camera_paths(actual, expected, pose_options);
      if (args->json) {
        fmt::print("{}\n", to_json(c, actual, expected, *args).dump());
      } else {
        for (const scene::FramePoseError& f : c.frames) fmt::print("{}\n", scene::to_string(f));
        fmt::print("{}\n", scene::to_string(c));
      }
      exit_code = c.passed ? 0 : 1;
      return;
    }
    for (const CLI::Option* pose_option : {max_position, max_angle})
      if (pose_option->count() > 0)
        throw InputError(fmt::format("{} applies to pose files, not images",
                                     pose_option->get_name()));

    image::CompareOptions options;
    options.threshold = args->threshold;
    if (max_pixels->count() > 0) options.max_differing_pixels = args->max_differing_pixels;
    if (max_fraction->count() > 0) options.max_differing_fraction = args->max_differing_fraction;
    if (max_mean->count() > 0) options.max_mean_delta = args->max_mean_delta;
    if (min_ssim->count() > 0) options.min_ssim = args->min_ssim;
    options.ignore_antialiasing = args->ignore_antialiasing;

    const std::vector<image::PngText> diff_text = {
        {"Software", "quatcam " QUATCAM_VERSION},
        {"Description", fmt::format("quatcam compare: '{}' against '{}', threshold {}",
                                    args->actual, args->expected, args->threshold)}};
    if (actual_dir != expected_dir)
      throw InputError(fmt::format("compare takes two files or two folders; '{}' is a folder "
                                   "and '{}' is not",
                                   actual_dir ? args->actual : args->expected,
                                   actual_dir ? args->expected : args->actual));
    // The report folder is proven writable before any comparison (an error, exit 2).
    const bool want_report = report->count() > 0;
    if (want_report && args->report.empty()) throw InputError("--report needs a folder");
    if (want_report) image::prepare_output_folder(args->report);
    image::Report html_report;
    html_report.title =
        fmt::format("quatcam compare {} against {}", args->actual, args->expected);
    const auto write_html_report = [&] {
      image::write_report(args->report, html_report);
      if (!flags.quiet)
        fmt::print(stderr, "quatcam: wrote report {}\n",
                   (std::filesystem::path(args->report) / "index.html").string());
    };
    if (actual_dir) {
      const image::DirectoryComparison d = image::compare_directories(
          args->actual, args->expected, options, args->diff, args->side_by_side, diff_text);
      if (args->json) {
        fmt::print("{}\n", to_json(d, *args).dump());
      } else {
        print_directory(d);
      }
      if (want_report) {
        for (const image::FileComparison& f : d.files)
          html_report.entries.push_back({f.name, std::filesystem::path(args->actual) / f.name,
                                         std::filesystem::path(args->expected) / f.name,
                                         f.comparison});
        html_report.only_in_actual = d.only_in_actual;
        html_report.only_in_expected = d.only_in_expected;
        write_html_report();
      }
      exit_code = d.passed ? 0 : 1;
      return;
    }

    const image::Comparison comparison = image::compare_files(
        args->actual, args->expected, options, args->diff, diff_text, args->side_by_side);

    if (args->json) {
      fmt::print("{}\n", to_json(comparison, args->actual, args->expected).dump());
    } else {
      fmt::print("{}\n", image::to_string(comparison));
    }
    if (!args->diff.empty() && !flags.quiet)
      fmt::print(stderr, "quatcam: wrote difference image {}\n", args->diff);
    if (!args->side_by_side.empty() && !flags.quiet)
      fmt::print(stderr, "quatcam: wrote side-by-side image {}\n", args->side_by_side);
    if (want_report) {
      html_report.entries.push_back({args->actual, args->actual, args->expected, comparison});
      write_html_report();
    }
    exit_code = comparison.passed ? 0 : 1;
  });
}

}  // namespace quatcam::cli
